  return dot(n, v);
