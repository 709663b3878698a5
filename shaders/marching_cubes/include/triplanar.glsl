// The triplanar weights of Q12 (render.frag draws them as colours, TEXTURING 3): the weights
// of the yz, xz and xy projections, with an exponent k ("sharpness", 1 for the lab's).
vec3 triplanar_weights(vec3 n, float k) {
#begin snippet triplanar_weights
    // Q12's answer (the student writes the weights in the blend): the lines are in the key
#end snippet
}
