  return dot(n, h);
