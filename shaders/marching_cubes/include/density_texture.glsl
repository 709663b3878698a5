// The density's samples as build_density wrote them: the 3D texture, one texel per corner.
uniform sampler3D density;        // texelFetch for the samples, trilinear for gradients and rays
uniform vec3 origin;              // world position of sample (0, 0, 0)
uniform vec3 spacing;             // world size of one cell
uniform vec3 corners;             // texture size, (nx + 1, ny + 1, nz + 1)

float corner_density(ivec3 corner) {
    return texelFetch(density, corner, 0).r;
}

float sample_density(vec3 ws) {
    vec3 texel = (ws - origin) / spacing;  // in corner units
    return texture(density, (texel + 0.5) / corners).r;
}
