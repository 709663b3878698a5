// Whether a sample of density v is inside the solid, by Q5's rule: the case_index block of
// list_triangles.geom (the same lines), run on a cell whose 8 corners all hold v, so that its
// case is 0 (all outside) or 255 (all inside).  For the passes that classify samples one by
// one (compute/signs.comp, skip_empty/active_groups.geom).
#define texelFetch(texture, corner, lod) vec4(v)
bool sample_inside(float v) {
    ivec3 cell = ivec3(0);
#begin snippet case_index
    // Q5's code goes here
#end snippet
    return (cube_case & 1) != 0;
}
#undef texelFetch
