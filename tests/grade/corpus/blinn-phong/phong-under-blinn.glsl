  return dot(reflect(-i, n), v);
