// Is a mesh closed and consistently oriented (every directed edge a->b has exactly one twin
// b->a)? Then its back faces can never be seen from outside, and the renderer may cull them:
// half the triangles never reach the rasterizer. Open meshes (the teapot, whose lid and spout
// leave holes; a single triangle; a sheet) must draw both sides. (The welded bunny is closed.)
// O(F log F): the directed edges are encoded as a * V + b in a Float64Array and sorted.

export function isClosed({ positions, cells }) {
  const V = positions.length / 3;
  const E = cells.length;
  if (E === 0) return false;
  const keys = new Float64Array(E);
  for (let c = 0; c < E; c += 3) {
    for (let k = 0; k < 3; k++) keys[c + k] = cells[c + k] * V + cells[c + ((k + 1) % 3)];
  }
  keys.sort();
  const has = (key) => {
    let lo = 0, hi = E - 1;
    while (lo <= hi) {
      const mid = (lo + hi) >>> 1;
      if (keys[mid] === key) return true;
      if (keys[mid] < key) lo = mid + 1; else hi = mid - 1;
    }
    return false;
  };
  for (let e = 0; e < E; e++) {
    if (e > 0 && keys[e] === keys[e - 1]) return false; // the same directed edge twice: not a consistent 2-manifold
    const a = Math.floor(keys[e] / V), b = keys[e] - a * V;
    if (a === b || !has(b * V + a)) return false;
  }
  return true;
}
