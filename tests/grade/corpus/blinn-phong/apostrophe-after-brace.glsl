  float cosphi = 0.0;
  {// n·h, that's all it's asked for
    cosphi = dot(n, h);
  }
