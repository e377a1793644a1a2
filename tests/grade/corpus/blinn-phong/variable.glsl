  float nDotH = dot(n, h);
  float cosphi = nDotH;
