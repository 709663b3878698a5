#version 430
// Pass 6 (generate): one invocation per triangle record writes the triangle's three vertex
// records (VERTEX, 7 floats each), as the lab's gen_vertices pass captures them, or, with
// OUTPUT_INDICES, the indices of its three shared vertices (a welded mesh).  Each vertex is
// looked up where pass 5 made it: the edge's lower sample names a word of sign bits, whose
// vertex offset plus the edge's rank among the word's cut edges is the vertex's index.
layout(local_size_x = LOCAL_SIZE) in;
#include "marching_cubes/compute/grid.glsl"
#include "marching_cubes/compute/vertex_formulas.glsl"
layout(std430, binding = 3) restrict readonly buffer Records { uvec2 records[]; };
#if OUTPUT_INDICES
layout(std430, binding = 4) restrict writeonly buffer Triangles { uint triangles[]; };
#else
layout(std430, binding = 4) restrict writeonly buffer Vertices { float vertices[]; };
#endif
layout(std430, binding = 5) restrict readonly buffer TriangleTable { int triangle_table[256 * 16]; };
layout(std430, binding = 6) restrict readonly buffer Shared { float shared_vertices[]; };
layout(std430, binding = 7) restrict readonly buffer VertexOffsets { uint vertex_offsets[]; };
uniform uint invocations;
uniform ivec2 edge_corners[12];   // EDGE_CORNERS: a -> b is one step up the edge's axis
uniform int edge_axis[12];        // EDGE_AXIS

uint vertex_index(ivec3 cell, int edge) {
    ivec3 a = cell + corner_offset[edge_corners[edge].x];
    int axis = edge_axis[edge];
    uint rows[4], shifted[4], mx, my, mz;
    load_rows(a.x >> 5, a.y, a.z, rows, shifted);  // the compiler drops the unused row
    word_edges(a.x >> 5, a.y, a.z, rows, shifted, mx, my, mz);
    uint below = (1u << uint(a.x & 31)) - 1u;
    uint mask = axis == 0 ? mx : (axis == 1 ? my : mz);
    int rank = bitCount(mask & below) + (axis > 0 ? bitCount(mx) : 0) + (axis > 1 ? bitCount(my) : 0);
    return vertex_offsets[word_index(a)] + uint(rank);
}

vec3 shared_at(uint v, uint k) {
    return vec3(shared_vertices[7u * v + k], shared_vertices[7u * v + k + 1u], shared_vertices[7u * v + k + 2u]);
}

void main() {
    uint id = flat_index();
    if (id >= invocations) return;
    uvec2 record = records[id];
    ivec3 cell = ivec3(record.x & 0xffffu, record.x >> 16, record.y >> 11);
    int first_edge = int(record.y & 255u) * 16 + 3 * int((record.y >> 8) & 7u);
    uint v[3];
    for (int i = 0; i < 3; ++i) v[i] = vertex_index(cell, triangle_table[first_edge + i]);
#if OUTPUT_INDICES
    for (int i = 0; i < 3; ++i) triangles[3u * id + uint(i)] = v[i];
#else
    vec3 p[3];
    for (int i = 0; i < 3; ++i) p[i] = shared_at(v[i], 0u);
#if NORMALS == 0
    vec3 c = cross(p[1] - p[0], p[2] - p[0]);
    vec3 face;
    if (dot(c, c) > 0.0) face = normalize(c);
    else face = gradient_normal(p[0]);  // a zero-area triangle (an if: the rare case only)
#endif
    for (int i = 0; i < 3; ++i) {
#if NORMALS == 1
        vec3 n = shared_at(v[i], 3u);
        float occ = shared_vertices[7u * v[i] + 6u];
#else
        vec3 n = face;
        float occ = occlusion(p[i], n);
#endif
        uint at = 21u * id + 7u * uint(i);
        vertices[at] = p[i].x;
        vertices[at + 1u] = p[i].y;
        vertices[at + 2u] = p[i].z;
        vertices[at + 3u] = n.x;
        vertices[at + 4u] = n.y;
        vertices[at + 5u] = n.z;
        vertices[at + 6u] = occ;
    }
#endif
}
