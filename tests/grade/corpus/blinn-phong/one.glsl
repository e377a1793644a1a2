  float cosphi = 1.0;
