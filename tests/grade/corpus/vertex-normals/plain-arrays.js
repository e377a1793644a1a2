  const fn = faceNormals(positions, cells);
  const n = positions.length / 3;
  const sums = Array.from({ length: n }, () => [0, 0, 0]);
  for (let f = 0; f < cells.length / 3; f++) {
    for (let j = 0; j < 3; j++) {
      const s = sums[cells[3 * f + j]];
      s[0] += fn[3 * f]; s[1] += fn[3 * f + 1]; s[2] += fn[3 * f + 2];
    }
  }
  sums.forEach(([x, y, z], v) => {
    const len = Math.sqrt(x * x + y * y + z * z);
    out[3 * v] = len > 1e-12 ? x / len : 0;
    out[3 * v + 1] = len > 1e-12 ? y / len : 0;
    out[3 * v + 2] = len > 1e-12 ? z / len : 0;
  });
