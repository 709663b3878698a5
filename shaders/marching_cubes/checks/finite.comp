#version 430
// After pass 1: count the samples of the density texture that are NaN or infinite, and keep
// the flat index (x fastest) of the first, so that a density such as sqrt(1.0 - dot(ws, ws))
// is refused with a place to look at instead of drawing NaN normals.  One invocation per row
// of samples along x; one atomic per row that holds a bad sample.
layout(local_size_x = 64) in;
layout(r32f, binding = 0) readonly uniform image3D density_image;
layout(std430, binding = 0) buffer NonFinite { uint bad_count; uint first_bad; };
uniform ivec3 corners;  // samples per axis

void main() {
    uint row = gl_GlobalInvocationID.x + gl_GlobalInvocationID.y * gl_NumWorkGroups.x * 64u;
    if (row >= uint(corners.y * corners.z)) return;
    int y = int(row % uint(corners.y)), z = int(row / uint(corners.y));
    uint bad = 0u, first = 0xFFFFFFFFu;
    for (int x = 0; x < corners.x; ++x) {
        float v = imageLoad(density_image, ivec3(x, y, z)).r;
        if (isnan(v) || isinf(v)) {
            first = min(first, row * uint(corners.x) + uint(x));
            bad += 1u;
        }
    }
    if (bad > 0u) {
        atomicAdd(bad_count, bad);
        atomicMin(first_bad, first);
    }
}
