  float cosphi = 0.0;
