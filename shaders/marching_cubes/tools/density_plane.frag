#version 430
// A density evaluated on a plane of world space, one value per pixel: the slice pictures of
// the density notebooks and the tests of the noise volumes.
#include "common/noise.glsl"
in vec2 uv;               // 0..1 across the picture (pixel centres)
out vec4 value;
uniform vec3 origin;      // world position of uv = (0, 0)
uniform vec3 axis_u;      // world offset from uv = (0, 0) to uv = (1, 0)
uniform vec3 axis_v;      // world offset from uv = (0, 0) to uv = (0, 1)

float density(vec3 ws) {
#snippet density
}

void main() {
    vec3 ws = origin + uv.x * axis_u + uv.y * axis_v;
    value = vec4(density(ws), 0.0, 0.0, 1.0);
}
