#version 430
// The lab's quad (Q2, Q3): per-vertex tangent frame in, the varyings of Q3 out.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 text_coords;
layout(location = 3) in vec3 tangent;    // T of the vertex's triangle (Q2's formula, numpy)
layout(location = 4) in vec3 bitangent;  // B

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform vec3 light_pos;  // world space
uniform vec3 view_pos;   // the camera, world space

out vec2 vf_text_coords;        // Q3 (notebook 01's exercise): which space is each of
out vec3 vf_frag_pos;           // these five in, and which matrix put it there?
out vec3 vf_tangent_light_pos;
out vec3 vf_tangent_view_pos;
out vec3 vf_tangent_frag_pos;
out vec3 vf_T;                  // the frame itself, world space (shown by show="tangent", ...)
out vec3 vf_B;
out vec3 vf_N;

void main() {
    vf_frag_pos = vec3(model * vec4(position, 1.0));
    vf_text_coords = text_coords;

    mat3 normal_matrix = transpose(inverse(mat3(model)));
    vf_T = normalize(mat3(model) * tangent);     // T and B lie in the surface: they move with it
    vf_B = normalize(mat3(model) * bitangent);
    vf_N = normalize(normal_matrix * normal);    // N stays perpendicular to it
    mat3 TBN = transpose(mat3(vf_T, vf_B, vf_N));  // rows T, B, N (an orthonormal frame)

    vf_tangent_light_pos = TBN * light_pos;
    vf_tangent_view_pos = TBN * view_pos;
    vf_tangent_frag_pos = TBN * vf_frag_pos;

    gl_Position = projection * view * model * vec4(position, 1.0);
}
