#version 430
// The lab's fragment shader: colour map + normal map lit with Phong (Q1), parallax (Q4),
// and the modes beyond the lab.  show != 0 paints one varying of Q3 instead.
#include "common/phong.glsl"

in vec2 vf_text_coords;
in vec3 vf_frag_pos;
in vec3 vf_tangent_light_pos;
in vec3 vf_tangent_view_pos;
in vec3 vf_tangent_frag_pos;
in vec3 vf_T;
in vec3 vf_B;
in vec3 vf_N;

uniform vec3 light_pos;        // world space (quad.vert moves it into tangent space)
uniform sampler2D colour_tex;  // texture unit 0
uniform sampler2D normal_tex;  // texture unit 1
uniform sampler2D height_tex;  // texture unit 2
uniform int mode;              // 0 flat, 1 normal, 2 parallax, 3 offset_limited, 4 steep, 5 pom
uniform float height_scale;
uniform bool self_shadow;
uniform int min_layers;
uniform int max_layers;
uniform int show;              // 0: the picture; 1..8: a varying (see tplib/parallax/render.py)
uniform bool raw;              // show the varying's value itself (float readback), not 0.5 v + 0.5
uniform bool shifted_uv;       // paint the texture coordinates the mode reads (float readback)

out vec4 frag_colour;

#include "parallax/parallax.glsl"

vec3 varying_value(int which, vec3 light_dir, vec3 view_dir) {
    if (which == 1) return vec3(vf_text_coords, 0.0);
    if (which == 2) return vf_frag_pos;
    if (which == 3) return light_dir;
    if (which == 4) return view_dir;
    if (which == 5) return vf_tangent_frag_pos;
    if (which == 6) return vf_T;
    if (which == 7) return vf_B;
    return vf_N;
}

void main() {
    vec3 view_dir = normalize(vf_tangent_view_pos - vf_tangent_frag_pos);
    vec3 light_dir = normalize(vf_tangent_light_pos - vf_tangent_frag_pos);
    if (show != 0) {
        vec3 v = varying_value(show, light_dir, view_dir);
        frag_colour = vec4(raw || show == 1 ? v : 0.5 * v + 0.5, 1.0);
        return;
    }

    vec2 uv = vf_text_coords;
    float depth = 0.0;
    if (mode == 2) uv = parallax_mapping(uv, view_dir);
    else if (mode == 3) uv = offset_limited_mapping(uv, view_dir);
    else if (mode >= 4) uv = steep_parallax_mapping(uv, view_dir, mode == 5, depth);
    // discard what the offset pushed off the texture (the edge pixels whose interpolated
    // coordinates are a hair outside [0, 1] were outside before the offset: they are kept)
    vec2 lo = min(vf_text_coords, vec2(0.0)), hi = max(vf_text_coords, vec2(1.0));
    if (mode >= 2 && (any(lessThan(uv, lo)) || any(greaterThan(uv, hi)))) discard;
    if (shifted_uv) {
        frag_colour = vec4(uv, 0.0, 1.0);
        return;
    }

    vec3 base = texture(colour_tex, uv).rgb;
    // "flat": the quad's own normal, in tangent space
    vec3 colour = phong(base, vec3(0.0, 0.0, 1.0), light_dir, view_dir, 32.0);
    if (mode >= 1) {
        // Q1: decode the normal map and light the fragment
#begin snippet normal_lighting
        // Q1's code goes here (the exercise cell of notebook 01): it sets colour
#end snippet
    }
    if (self_shadow && mode >= 4) {
        colour = mix(base * 0.15, colour, parallax_shadow(uv, depth, light_dir));
    }
    frag_colour = vec4(colour, 1.0);
}
