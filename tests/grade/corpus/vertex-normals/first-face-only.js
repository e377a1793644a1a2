  const fn = faceNormals(positions, cells);
  const seen = new Uint8Array(positions.length / 3);
  for (let c = 0; c < cells.length; c += 3) {
    for (let k = 0; k < 3; k++) {
      const v = cells[c + k];
      if (seen[v]) continue;
      seen[v] = 1;
      out[3 * v] = fn[c]; out[3 * v + 1] = fn[c + 1]; out[3 * v + 2] = fn[c + 2];
    }
  }
