  float c = dot(h, n);
  return c;
