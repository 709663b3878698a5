#version 430
// A check's pass 1, one z slice per draw (no layered draw: a check never depends on another
// question's answer).  The pixel (i, j) of slice k holds the density at origin + (i, j, k) * spacing.
uniform int slice;       // k
uniform vec3 origin;     // world position of corner (0, 0, 0)
uniform vec3 spacing;    // world size of one cell
out float density;

#snippet library

float density_at(vec3 ws) {
#snippet density
}

void main() {
    ivec3 corner = ivec3(ivec2(gl_FragCoord.xy), slice);
    vec3 ws = origin + vec3(corner) * spacing;
    density = density_at(ws);
}
