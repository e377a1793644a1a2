  return n * h;
