  return dot(h, n);
