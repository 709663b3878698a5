#version 430
// Pass 2, first step (list_triangles): one point per group of GROUP cells; gl_VertexID -> group.
uniform ivec3 groups;  // groups along x, y, z
flat out ivec3 v_group;

void main() {
    int id = gl_VertexID;
    v_group = ivec3(id % groups.x, (id / groups.x) % groups.y, id / (groups.x * groups.y));
    gl_Position = vec4(0.0);
}
