#version 430
// Pass 3 (gen_vertices): each record (cell, 3 edges) becomes one triangle, captured by transform
// feedback: world position (outvert), normal (outnorm), ambient occlusion (outocc, 1 = open).
// INTERPOLATION: 0 midpoint of the edge, 1 linear (where the density crosses 0).
// NORMALS: 0 face normal, 1 gradient of the density (central differences, step in cells).
// OCCLUSION: 0 no rays (outocc = 1), 1 occlusion_rays rays marched through the density.
#include "marching_cubes/include/cube.glsl"
layout(points) in;
layout(triangle_strip, max_vertices = 3) out;

flat in ivec3 v_tripos[];
flat in ivec3 v_triedge[];
out vec3 outvert;
out vec3 outnorm;
out float outocc;

// edge_position, gradient_normal and occlusion over the density texture, with their uniforms
// (origin, spacing, ...): the formulas both extraction paths share
#include "marching_cubes/include/density_texture.glsl"
#include "marching_cubes/include/vertex.glsl"

vec3 edge_vertex(ivec3 cell, int edge) {
    return edge_position(cell + CORNER[EDGE_A[edge]], cell + CORNER[EDGE_B[edge]]);
}

void main() {
    vec3 p[3];
    for (int i = 0; i < 3; ++i) p[i] = edge_vertex(v_tripos[0], v_triedge[0][i]);
    vec3 c = cross(p[1] - p[0], p[2] - p[0]);
    vec3 face = dot(c, c) > 0.0 ? normalize(c) : gradient_normal(p[0]);  // a zero-area triangle
    for (int i = 0; i < 3; ++i) {
#if NORMALS == 1
        vec3 n = gradient_normal(p[i]);
#else
        vec3 n = face;
#endif
        outvert = p[i];
        outnorm = n;
        outocc = occlusion(p[i], n);
        EmitVertex();
    }
    EndPrimitive();
}
