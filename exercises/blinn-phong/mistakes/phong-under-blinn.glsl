  return dot(2.0 * dot(i, n) * n - i, v);
