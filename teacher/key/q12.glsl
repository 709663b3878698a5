    vec3 w = triplanar_weights(n, sharpness);
    return w.x * texture(surface_texture, p.yz).rgb
         + w.y * texture(surface_texture, p.xz).rgb
         + w.z * texture(surface_texture, p.xy).rgb;
