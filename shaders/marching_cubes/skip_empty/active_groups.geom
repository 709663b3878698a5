#version 430
// Pass 2, first step (list_triangles): keep only the groups of cells the surface crosses.
// A group of GROUP = (gx, gy, gz) cells is active when its corners are not all inside (Q5's
// rule, include/inside.glsl) nor all outside; only active groups go on to the cell step (GPU Gems 3 skips empty
// blocks the same way).  Captured by transform feedback: the group's index (outgroup).
layout(points) in;
layout(points, max_vertices = 1) out;

uniform ivec3 groups;
uniform ivec3 cells;
uniform sampler3D density;  // corner samples, texelFetch
flat in ivec3 v_group[];
flat out int outgroup;
#include "marching_cubes/include/inside.glsl"

void main() {
    ivec3 first = v_group[0] * GROUP;
    ivec3 last = min(first + GROUP, cells);  // corners first..last inclusive
    bool inside = false, outside = false;
    for (int k = first.z; k <= last.z; ++k)
        for (int j = first.y; j <= last.y; ++j)
            for (int i = first.x; i <= last.x; ++i) {
                bool in_solid = sample_inside(texelFetch(density, ivec3(i, j, k), 0).r);
                inside = inside || in_solid;
                outside = outside || !in_solid;
            }
    if (inside && outside) {
        outgroup = v_group[0].x + groups.x * (v_group[0].y + groups.y * v_group[0].z);
        EmitVertex();
        EndPrimitive();
    }
}
