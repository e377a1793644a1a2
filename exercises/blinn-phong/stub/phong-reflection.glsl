  float cosphi = 0.0;  // TODO: cos phi from the halfway vector h
