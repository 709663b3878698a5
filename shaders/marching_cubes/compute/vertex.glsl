// The compute passes' vertex formulas: those of the lab's gen_vertices pass, from one file,
// over the samples compute/density.glsl gives.
#include "marching_cubes/compute/density.glsl"
#include "marching_cubes/vertex.glsl"

uint flat_index() {
    return gl_GlobalInvocationID.x + gl_GlobalInvocationID.y * gl_NumWorkGroups.x * gl_WorkGroupSize.x;
}
