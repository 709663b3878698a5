        int cube_case = 0;
        for (int c = 0; c < 8; ++c) {
            if (texelFetch(density, cell + CORNER[c], 0).r >= 0.0) cube_case |= 1 << c;
        }
