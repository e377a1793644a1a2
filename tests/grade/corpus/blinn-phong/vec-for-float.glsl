  float cosphi = n * h;
