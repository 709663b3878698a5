    v_slice = gl_InstanceID + slice_offset;
