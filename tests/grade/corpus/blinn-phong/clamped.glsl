  float cosphi = clamp(dot(n, h), -1.0, 1.0);
