    vec2 p = viewDir.xy / viewDir.z * (height * height_scale);
    text_coords = text_coords - p;
