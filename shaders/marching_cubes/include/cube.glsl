// The cell numbering shared by list_triangles and gen_vertices: tplib/marching_cubes/tables.py's
// CORNERS and EDGE_CORNERS, the one source, given by the passes as defines (tables.cube_defines).
const ivec3 CORNER[8] = CUBE_CORNERS;
// edge e runs from corner EDGE_A[e] to corner EDGE_B[e], one step up along its axis
const int EDGE_A[12] = CUBE_EDGE_A;
const int EDGE_B[12] = CUBE_EDGE_B;
