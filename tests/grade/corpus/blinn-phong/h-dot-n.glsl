  float cosphi = dot(h, n);
