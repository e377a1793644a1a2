  float cosphi = max(dot(n, h), 0.0);
