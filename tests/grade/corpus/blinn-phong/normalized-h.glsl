  return dot(n, normalize(h));
