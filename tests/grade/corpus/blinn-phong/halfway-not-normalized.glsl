  float cosphi = dot(n, i + v);
