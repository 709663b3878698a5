// Where the compute passes read the density's samples.
// Without DENSITY_FORMULA: the texture build_density wrote (density_texture.glsl).
// With DENSITY_FORMULA: the density function itself, evaluated wherever a sample is needed, so
// no volume is written at all (on llvmpipe writing a 256³ float volume takes longer than the
// whole extraction).  A corner's value is the expression build_density.frag evaluates, so the
// signs, and the vertices placed between corners, are the same; sample_density is the texture
// unit's trilinear filter (clamped to the grid) written out over eight corners.
// The snippets are always resolved (tplib's #include ignores #ifdef); without DENSITY_FORMULA
// the compute path gives a placeholder body that nothing calls.
#ifdef DENSITY_FORMULA
uniform vec3 origin;              // world position of sample (0, 0, 0)
uniform vec3 spacing;             // world size of one cell
uniform vec3 corners;             // samples per axis, (nx + 1, ny + 1, nz + 1)

#snippet library

float density_at(vec3 ws) {
#snippet density
}

float corner_density(ivec3 corner) {
    return density_at(origin + vec3(corner) * spacing);
}

float sample_density(vec3 ws) {
    vec3 texel = (ws - origin) / spacing;  // in corner units
    vec3 below = floor(texel);
    vec3 f = texel - below;
    ivec3 top = ivec3(corners) - 1;
    ivec3 c0 = clamp(ivec3(below), ivec3(0), top);
    ivec3 c1 = clamp(ivec3(below) + 1, ivec3(0), top);
    float d000 = corner_density(c0);
    float d100 = corner_density(ivec3(c1.x, c0.y, c0.z));
    float d010 = corner_density(ivec3(c0.x, c1.y, c0.z));
    float d110 = corner_density(ivec3(c1.x, c1.y, c0.z));
    float d001 = corner_density(ivec3(c0.x, c0.y, c1.z));
    float d101 = corner_density(ivec3(c1.x, c0.y, c1.z));
    float d011 = corner_density(ivec3(c0.x, c1.y, c1.z));
    float d111 = corner_density(c1);
    float y0 = mix(mix(d000, d100, f.x), mix(d010, d110, f.x), f.y);
    float y1 = mix(mix(d001, d101, f.x), mix(d011, d111, f.x), f.y);
    return mix(y0, y1, f.z);
}
#else
#include "marching_cubes/include/density_texture.glsl"
#endif
