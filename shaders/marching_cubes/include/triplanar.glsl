// The triplanar weights of Q12 (render.frag): the weights of the yz, xz and xy projections,
// |n|^k / (|n.x|^k + |n.y|^k + |n.z|^k), with an exponent k ("sharpness", 1 for the lab's).
vec3 triplanar_weights(vec3 n, float k) {
    vec3 a = abs(n) / max(max(abs(n.x), abs(n.y)), abs(n.z));  // largest = 1: no underflow
    vec3 w = pow(a, vec3(k));
    return w / (w.x + w.y + w.z);
}
