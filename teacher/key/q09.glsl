    vec3 lo = origin;
    vec3 hi = origin + (corners - 1.0) * spacing;
    vec3 g;
    for (int i = 0; i < 3; ++i) {
        vec3 up = ws, down = ws;
        up[i] = min(ws[i] + h[i], hi[i]);
        down[i] = max(ws[i] - h[i], lo[i]);
        g[i] = (sample_density(up) - sample_density(down)) / (up[i] - down[i]);
    }
    return -normalize(g);  // density grows into the solid: the outward normal points down it
