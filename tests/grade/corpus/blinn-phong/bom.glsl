  float cosphi = dot(n, h);
