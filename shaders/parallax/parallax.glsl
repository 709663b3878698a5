// Q4 and beyond: where to read the textures so that the flat quad looks carved.
// height_tex holds depth, as the lab's texture: 0 on the tile faces, 1 at the bottom of the grout.
// view_dir is the unit vector from the fragment to the eye, in tangent space.

// The lab's parallax mapping: one height read, one offset.
vec2 parallax_mapping(vec2 text_coords, vec3 viewDir) {
    float height = texture(height_tex, text_coords).r;
    // Q4 (the exercise runs its own lines in offset_exercise.frag)
#begin snippet parallax_offset
    // Q4's code goes here (the exercise cell of notebook 02): it shifts text_coords
#end snippet
    return text_coords;
}

// The offset parallax_mapping gives a point `height` deep seen along viewDir (the same block,
// from text_coords = (0, 0)): the modes below step along it.
vec2 parallax_step(vec3 viewDir, float height) {
    vec2 text_coords = vec2(0.0);
#begin snippet parallax_offset
    // Q4's code again
#end snippet
    return -text_coords;
}

// Offset limiting: the same offset as if the eye looked straight down the normal, so it
// stays bounded at grazing angles.
vec2 offset_limited_mapping(vec2 text_coords, vec3 viewDir) {
    float height = texture(height_tex, text_coords).r;
    vec2 p = parallax_step(vec3(viewDir.xy, 1.0), height);
    return text_coords - p;
}

// Steep parallax: walk down the view ray in layers until it is below the surface.
// occlusion = true: parallax occlusion mapping, interpolate between the last two layers.
// depth returns the depth where the ray hit (for self-shadowing).
vec2 steep_parallax_mapping(vec2 text_coords, vec3 viewDir, bool occlusion, out float depth) {
    float layers = mix(float(max_layers), float(min_layers), abs(viewDir.z));
    float layer_depth = 1.0 / layers;
    vec2 delta = parallax_step(viewDir, 1.0) / layers;  // one layer of the full depth
    float ray_depth = 0.0;
    vec2 uv = text_coords;
    float surface = textureLod(height_tex, uv, 0.0).r;
    for (int i = 0; i < max_layers && ray_depth < surface; ++i) {
        uv -= delta;
        surface = textureLod(height_tex, uv, 0.0).r;
        ray_depth += layer_depth;
    }
    depth = ray_depth;
    if (!occlusion) return uv;
    vec2 before = uv + delta;
    float after_gap = surface - ray_depth;                                    // <= 0: below
    float before_gap = textureLod(height_tex, before, 0.0).r - (ray_depth - layer_depth);  // > 0
    float w = after_gap / (after_gap - before_gap);
    depth = mix(ray_depth, ray_depth - layer_depth, w);
    return mix(uv, before, w);
}

// Self-shadowing: walk from the hit point towards the light; 0 when the relief blocks it.
float parallax_shadow(vec2 text_coords, float depth, vec3 lightDir) {
    if (lightDir.z <= 0.0) return 0.0;
    float layers = mix(float(max_layers), float(min_layers), abs(lightDir.z));
    float layer_depth = depth / layers;
    vec2 delta = parallax_step(lightDir, depth) / layers;  // towards the light
    float ray_depth = depth - layer_depth;
    vec2 uv = text_coords + delta;
    for (int i = 0; i < max_layers && ray_depth > 0.0; ++i) {
        if (textureLod(height_tex, uv, 0.0).r < ray_depth - 1e-3) return 0.0;
        uv += delta;
        ray_depth -= layer_depth;
    }
    return 1.0;
}
