#version 430
// One quad per slice of a 3D texture: 4 vertices (triangle strip), one instance per slice.
// The slice index travels to the geometry shader, which writes gl_Layer.
uniform int slice_offset;  // set by the host before each draw (Q6: to what, and why?)
out int v_slice;

void main() {
    vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);  // (0,0) (1,0) (0,1) (1,1)
    // Q6: the slice (layer) this quad writes
#begin snippet slice_layer
    // Q6's code goes here (the exercise cell of notebook 03): it sets v_slice
#end snippet
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
