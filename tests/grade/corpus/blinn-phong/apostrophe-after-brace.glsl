  {// n·h, that's all it's asked for
    return dot(n, h);
  }
