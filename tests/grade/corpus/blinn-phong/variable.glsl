  float cosPhi = dot(n, h);
  return cosPhi;
