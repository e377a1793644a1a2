  const deeper = (k) => deeper(k + 1) + 1;
  return [deeper(0)];
