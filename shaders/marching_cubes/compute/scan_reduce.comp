#version 430
// Pass 3a (compact): the sum of each run of SCAN_RUN consecutive values, one invocation per
// run, added up serially.  No shared memory and no barrier (both are slow on llvmpipe, where
// one work group's invocations run as coroutines on one core).
layout(local_size_x = LOCAL_SIZE) in;
#include "marching_cubes/compute/flat_index.glsl"
layout(std430, binding = 1) restrict readonly buffer Values { uint values[]; };
layout(std430, binding = 5) restrict writeonly buffer RunSums { uint run_sums[]; };
uniform uint count;  // values
uniform uint runs;   // ceil(count / SCAN_RUN)

void main() {
    uint run = flat_index();
    if (run >= runs) return;
    uint first = run * uint(SCAN_RUN), last = min(first + uint(SCAN_RUN), count);
    uint sum = 0u;
    for (uint i = first; i < last; ++i) sum += values[i];
    run_sums[run] = sum;
}
