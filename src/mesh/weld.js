// Welding: merge vertices at exactly the same position, so faces that meet at a seam share
// vertices and their vertex normals are averaged across it. (Tolerance-based welding, relative
// to the mesh size, belongs to the mesh issue; exact welding is enough for the shipped models.)

export function weld({ positions, cells }) {
  const index = new Map();
  const remap = new Uint32Array(positions.length / 3);
  const out = [];
  for (let v = 0; v < remap.length; v++) {
    const x = positions[v * 3], y = positions[v * 3 + 1], z = positions[v * 3 + 2];
    const key = `${x},${y},${z}`;
    let w = index.get(key);
    if (w === undefined) {
      w = out.length / 3;
      index.set(key, w);
      out.push(x, y, z);
    }
    remap[v] = w;
  }
  const newCells = new Uint32Array(cells.length);
  for (let c = 0; c < cells.length; c++) newCells[c] = remap[cells[c]];
  return { positions: new Float32Array(out), cells: newCells };
}
