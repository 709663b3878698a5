#version 430
// Pass 1 (classify, part 1): one invocation per 32 samples of a row; each writes one uint of
// sign bits (bit set = inside).  Every sample is read (or, with DENSITY_FORMULA,
// evaluated) exactly once.
// Invocations run along the flat word index, so neighbouring SIMD lanes read neighbouring
// stretches of the row (the row passes' 16 x 4 layout would make each lane read its own row).
layout(local_size_x = LOCAL_SIZE) in;
#include "marching_cubes/compute/flat_index.glsl"
#define SIGNS_ACCESS restrict
#include "marching_cubes/compute/grid.glsl"
#include "marching_cubes/compute/density.glsl"
uniform uint invocations;  // the dispatch is rounded up to whole work groups

#ifdef DENSITY_FORMULA
// The formula is evaluated here and nowhere before: count the samples that are NaN or
// infinite and keep the flat index of the first (as checks/finite.comp does after pass 1).
layout(std430, binding = 1) buffer NonFinite { uint bad_count; uint first_bad; };
float corner_value(ivec3 corner) {
    float v = corner_density(corner);
    if (isnan(v) || isinf(v)) {
        atomicAdd(bad_count, 1u);
        atomicMin(first_bad, uint((corner.z * (cells.y + 1) + corner.y) * (cells.x + 1) + corner.x));
    }
    return v;
}
#else
// the texture read as an image: on llvmpipe imageLoad takes a third of texelFetch's time here
layout(r32f, binding = 0) readonly uniform image3D density_image;
float corner_value(ivec3 corner) { return imageLoad(density_image, corner).r; }
#endif

#include "marching_cubes/include/inside.glsl"

void main() {
    uint id = flat_index();
    if (id >= invocations) return;
    int w = int(id % uint(words));
    uint yz = id / uint(words);
    int y = int(yz % uint(cells.y + 1));
    int z = int(yz / uint(cells.y + 1));
    int x0 = 32 * w;
    int n = min(32, cells.x + 1 - x0);
    uint bits = 0u;
    for (int i = 0; i < n; ++i)
        if (sample_inside(corner_value(ivec3(x0 + i, y, z)))) bits |= 1u << uint(i);
    signs[id] = bits;
}
