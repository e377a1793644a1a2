  float cosphi = dot(n, v);
