  const fn = faceNormals(positions, cells);
  const acc = new Float64Array(positions.length);
  const addTo = (v, f) => { for (let j = 0; j < 3; j++) acc[3 * v + j] += fn[3 * f + j]; };
  const unit = (v) => {
    const x = acc[3 * v], y = acc[3 * v + 1], z = acc[3 * v + 2];
    const len = Math.hypot(x, y, z);
    return len > 1e-12 ? [x / len, y / len, z / len] : [0, 0, 0];
  };
  for (let f = 0; f < cells.length / 3; f++) for (let j = 0; j < 3; j++) addTo(cells[3 * f + j], f);
  for (let v = 0; v < positions.length / 3; v++) out.set(unit(v), 3 * v);
