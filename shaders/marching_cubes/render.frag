#version 430
// Pass 4 (render), with the report's shading of Q12.  TEXTURING 0 none (plain colour),
// 1 naive (the texture projected along z: x, y coordinates), 2 triplanar (three projections
// blended by the normal), 3 the triplanar weights shown as RGB.
// Colour, as in the report: occ² · (texture · 0.8 + 0.6 · diffuse + 0.3 · specular);
// wireframe draws the triangle edges over it.
in vec3 ws;
in vec3 normal;
in float occ;
noperspective in vec3 bary;
uniform vec3 eye;
uniform vec3 light_dir;        // towards the light
uniform vec3 base_colour;      // TEXTURING 0
uniform float texture_scale;   // world units per texture tile
uniform float sharpness;       // an exponent on the weights (1: the lab's weights)
uniform bool use_occlusion;
uniform bool wireframe;
uniform sampler2D surface_texture;
out vec4 colour;

// vec3 triplanar_weights(vec3 n, float k): the blend weights, for TEXTURING 3 (Q12's
// answer: their lines are in the teacher's key, like the blend's)
#include "marching_cubes/include/triplanar.glsl"

vec3 surface_colour(vec3 n) {
    vec3 p = ws / texture_scale;
#if TEXTURING == 1
    return texture(surface_texture, p.xy).rgb;
#elif TEXTURING == 2
    // Q12: the triplanar blend
#begin snippet triplanar_blend
    // Q12's code goes here (the exercise cell of notebook 06): it returns the colour
#end snippet
#else
    return base_colour;
#endif
}

vec3 lit(vec3 n) {
#if TEXTURING == 3
    return triplanar_weights(n, sharpness);
#else
    vec3 l = normalize(light_dir);
    vec3 v = normalize(eye - ws);
    float diffuse = max(dot(n, l), 0.0);
    float specular = diffuse > 0.0 ? pow(max(dot(reflect(-l, n), v), 0.0), 32.0) : 0.0;
    float o = use_occlusion ? occ : 1.0;
    return o * o * (surface_colour(n) * 0.8 + 0.6 * diffuse + 0.3 * specular);
#endif
}

void main() {
    vec3 n = normalize(normal);
    if (!gl_FrontFacing) n = -n;
    vec3 c = lit(n);
    if (wireframe) {
        vec3 d = fwidth(bary);
        vec3 a = smoothstep(vec3(0.0), 1.5 * d, bary);
        c = mix(vec3(0.05), c, min(min(a.x, a.y), a.z));
    }
    colour = vec4(c, 1.0);
}
