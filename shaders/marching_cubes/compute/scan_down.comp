#version 430
// Pass 3b (compact): with the run sums scanned (each run's offset), each invocation rewrites
// its run of values as their exclusive prefix sum: value i becomes the sum of values 0 .. i-1.
layout(local_size_x = LOCAL_SIZE) in;
#include "marching_cubes/compute/flat_index.glsl"
layout(std430, binding = 1) restrict buffer Values { uint values[]; };
layout(std430, binding = 5) restrict readonly buffer RunOffsets { uint run_offsets[]; };
uniform uint count;
uniform uint runs;

void main() {
    uint run = flat_index();
    if (run >= runs) return;
    uint first = run * uint(SCAN_RUN), last = min(first + uint(SCAN_RUN), count);
    uint running = run_offsets[run];
    for (uint i = first; i < last; ++i) {
        uint v = values[i];
        values[i] = running;
        running += v;
    }
}
