  float cosphi = dot(n, normalize(h));
