  float cosphi = dot(reflect(-i, n), v);
