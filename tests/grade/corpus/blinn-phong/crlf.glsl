  float c = dot(h, n);
  float cosphi = c;
