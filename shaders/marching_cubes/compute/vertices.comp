#version 430
// Pass 5 (vertices): one invocation per cut grid edge computes its vertex once -- GPU Gems 3's
// third method, and what flying edges does -- for every triangle that shares it.  With
// gradient normals the whole vertex record (VERTEX: position, normal, occlusion; 7 floats) is
// made here; with face normals only the position (the rest depends on each triangle).
layout(local_size_x = LOCAL_SIZE) in;
#include "marching_cubes/compute/vertex_formulas.glsl"
layout(std430, binding = 6) restrict readonly buffer VertexRecords { uvec2 vertex_records[]; };
layout(std430, binding = 4) restrict writeonly buffer Shared { float shared_vertices[]; };
uniform uint invocations;

void main() {
    uint id = flat_index();
    if (id >= invocations) return;
    uvec2 record = vertex_records[id];
    ivec3 a = ivec3(record.x & 0xffffu, record.x >> 16, record.y & 0xffffu);
    ivec3 b = a;
    b[record.y >> 16] += 1;
    vec3 p = edge_position(a, b);
    uint at = 7u * id;
    shared_vertices[at] = p.x;
    shared_vertices[at + 1u] = p.y;
    shared_vertices[at + 2u] = p.z;
#if NORMALS == 1
    vec3 n = gradient_normal(p);
    shared_vertices[at + 3u] = n.x;
    shared_vertices[at + 4u] = n.y;
    shared_vertices[at + 5u] = n.z;
    shared_vertices[at + 6u] = occlusion(p, n);
#endif
}
