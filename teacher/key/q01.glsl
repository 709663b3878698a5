        vec3 rgb = floor(texture(normal_tex, uv).rgb * 255.0 + 0.5);  // the bytes, 0..255
        vec3 n = normalize((rgb - 128.0) / 127.0);                      // 128 is exactly zero
        colour = phong(base, n, light_dir, view_dir, 32.0);
