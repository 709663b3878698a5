    t = clamp(da / (da - db), 0.0, 1.0);  // from a (lower index) to b: welding is exact
