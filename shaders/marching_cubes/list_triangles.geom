#version 430
// Pass 2 (list_triangles): for each cell of the run, read its 8 corners with texelFetch, form
// its case (one bit per corner, set when the corner is inside) and emit one point -- one record --
// per triangle of the case.  Captured by transform feedback: the cell (outtripos) and the
// triangle's 3 edge numbers (outtriedge).
#include "marching_cubes/include/cube.glsl"
layout(points) in;
layout(points, max_vertices = MAX_RECORDS) out;  // 5 triangles per cell at most

uniform ivec3 cells;
uniform sampler3D density;         // corner samples, read exactly with texelFetch
uniform isampler2D case_triangles; // 256 x 1: number of triangles of each case
uniform isampler2D triangle_table; // 16 x 256: edge numbers, 3 per triangle, -1 after the last

flat in ivec3 v_cell[];
flat out ivec3 outtripos;
flat out ivec3 outtriedge;

void main() {
    if (v_cell[0].y >= cells.y || v_cell[0].z >= cells.z) return;  // past a partial group
    for (int r = 0; r < CELLS_PER_POINT; ++r) {
        ivec3 cell = v_cell[0] + ivec3(r, 0, 0);
        if (cell.x >= cells.x) break;
        // Q5: the cell's case from its 8 corners
#begin snippet case_index
        // Q5's code goes here (the exercise cell of notebook 03): it declares and sets cube_case
#end snippet
        int count = texelFetch(case_triangles, ivec2(cube_case, 0), 0).r;
        for (int t = 0; t < count; ++t) {
            outtripos = cell;
            outtriedge = ivec3(texelFetch(triangle_table, ivec2(3 * t, cube_case), 0).r,
                               texelFetch(triangle_table, ivec2(3 * t + 1, cube_case), 0).r,
                               texelFetch(triangle_table, ivec2(3 * t + 2, cube_case), 0).r);
            EmitVertex();
            EndPrimitive();
        }
    }
}
