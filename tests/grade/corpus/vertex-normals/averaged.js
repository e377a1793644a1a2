  const fn = faceNormals(positions, cells);
  const sum = new Float64Array(positions.length);
  const count = new Float64Array(positions.length / 3);
  for (let c = 0; c < cells.length; c += 3) {
    for (let k = 0; k < 3; k++) {
      const v = cells[c + k];
      sum[3 * v] += fn[c]; sum[3 * v + 1] += fn[c + 1]; sum[3 * v + 2] += fn[c + 2];
      count[v]++;
    }
  }
  for (let v = 0; v < count.length; v++) {
    const s = count[v] ? 1 / count[v] : 0;
    out[3 * v] = sum[3 * v] * s; out[3 * v + 1] = sum[3 * v + 1] * s; out[3 * v + 2] = sum[3 * v + 2] * s;
  }
