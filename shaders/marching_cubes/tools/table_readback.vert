#version 430
// Q8: read the triangle table back through the GPU, one vertex per entry (16 x 256), captured
// by transform feedback.  FILTERED 0: texelFetch on the isampler2D (exact integers).
// FILTERED 1: the same numbers in a float texture with LINEAR filtering, read with texture()
// at ((column, case) + HALF_TEXEL) / (16, 256): HALF_TEXEL 0.0 lands on texel corners, as a
// careless lookup would; 0.5 on texel centres.
#if FILTERED == 0
uniform isampler2D triangle_table;
#else
uniform sampler2D triangle_table;
#endif
out float entry;

void main() {
    ivec2 texel = ivec2(gl_VertexID % 16, gl_VertexID / 16);
#if FILTERED == 0
    entry = float(texelFetch(triangle_table, texel, 0).r);
#else
    entry = texture(triangle_table, (vec2(texel) + HALF_TEXEL) / vec2(16.0, 256.0)).r;
#endif
    gl_Position = vec4(0.0);
}
