// The compute passes' vertex formulas: those of the lab's gen_vertices pass, from one file,
// over the samples compute/density.glsl gives.
#include "marching_cubes/compute/density.glsl"
#include "marching_cubes/include/vertex.glsl"
#include "marching_cubes/compute/flat_index.glsl"
