#version 430
// Q8: read a table back through the GPU, one vertex per entry (COLUMNS x ROWS; the triangle
// table is 16 x 256), captured by transform feedback.  FILTERED 0: texelFetch on the
// isampler2D (exact integers).  FILTERED 1: the same numbers in a float texture with LINEAR
// filtering, read with texture() at ((column, row) + HALF_TEXEL) / (COLUMNS, ROWS):
// HALF_TEXEL 0.0 lands on texel corners, as a careless lookup would; 0.5 on texel centres.
#if FILTERED == 0
uniform isampler2D triangle_table;
#else
uniform sampler2D triangle_table;
#endif
out float entry;

void main() {
    ivec2 texel = ivec2(gl_VertexID % COLUMNS, gl_VertexID / COLUMNS);
#if FILTERED == 0
    entry = float(texelFetch(triangle_table, texel, 0).r);
#else
    entry = texture(triangle_table, (vec2(texel) + HALF_TEXEL) / vec2(COLUMNS, ROWS)).r;
#endif
    gl_Position = vec4(0.0);
}
