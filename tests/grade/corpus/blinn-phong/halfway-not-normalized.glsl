  return dot(n, i + v);
