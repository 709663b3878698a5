// How a vertex is placed and shaded: the lab's gen_vertices pass (gen_vertices.geom)
// includes this file; tplib's other extraction path (notebook 07) includes it too, so both
// give the same vertex records.
// INTERPOLATION 0 midpoint, 1 linear (from the edge's lower sample a to the higher one b);
// NORMALS 0 face, 1 gradient of the trilinear density (its step gradient_step, in cells).
// OCCLUSION 0: no occlusion rays (occlusion 1), 1: occlusion_rays rays.
// The density's samples come from the includer: corner_density(corner) and the trilinear
// sample_density(ws), with the uniforms origin, spacing and corners (density_texture.glsl
// here; notebook 07 shows the other includer, compute/density.glsl).
uniform float gradient_step;      // in cells
uniform int occlusion_rays;       // 0: no occlusion, occlusion = 1
uniform int occlusion_steps;
uniform float occlusion_length;   // world distance a ray travels
uniform vec3 ray_directions[MAX_RAYS];

vec3 edge_position(ivec3 a, ivec3 b) {
    float t = 0.5;
#if INTERPOLATION == 1
    float da = corner_density(a);
    float db = corner_density(b);
    // Q10: where along the edge the density crosses 0
#begin snippet edge_interpolation
    // Q10's code goes here (the exercise cell of notebook 04): it sets t
#end snippet
#endif
    return origin + (vec3(a) + t * vec3(b - a)) * spacing;
}

// The normal from the trilinear density around ws, h = gradient_step cells away.  Next to
// the box's faces a sample point would leave the grid (where the texture only repeats its
// last sample): the lab clamps it to the grid.
// Q9 (h, the step in world units, is given to the block).
vec3 gradient_normal(vec3 ws) {
    vec3 h = gradient_step * spacing;
#begin snippet gradient_normal
    // Q9's code goes here (the exercise cell of notebook 04): it returns the unit normal
#end snippet
}

float occlusion(vec3 ws, vec3 n) {
#if OCCLUSION == 0
    return 1.0;  // no rays: compiled out (it would make every pass's code much larger)
#endif
    if (occlusion_rays == 0) return 1.0;
    float step_length = occlusion_length / float(occlusion_steps);
    int open = 0;
    for (int r = 0; r < occlusion_rays; ++r) {
        vec3 dir = ray_directions[r];
        if (dot(dir, n) < 0.0) dir = -dir;  // the hemisphere above the surface
        bool blocked = false;
        for (int s = 1; s <= occlusion_steps && !blocked; ++s)
            blocked = sample_density(ws + dir * (float(s) * step_length)) >= 0.0;
        open += blocked ? 0 : 1;
    }
    return float(open) / float(occlusion_rays);
}
