    vec3 a = abs(n) / max(max(abs(n.x), abs(n.y)), abs(n.z));  // largest = 1: no underflow
    vec3 w = pow(a, vec3(k));
    return w / (w.x + w.y + w.z);
