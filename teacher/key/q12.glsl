    // the weights |n|^k / (|n.x|^k + |n.y|^k + |n.z|^k), k = sharpness (1 in the lab)
    vec3 a = abs(n) / max(max(abs(n.x), abs(n.y)), abs(n.z));  // largest = 1: no underflow
    vec3 w = pow(a, vec3(sharpness));
    w = w / (w.x + w.y + w.z);
    return w.x * texture(surface_texture, p.yz).rgb
         + w.y * texture(surface_texture, p.xz).rgb
         + w.z * texture(surface_texture, p.xy).rgb;
