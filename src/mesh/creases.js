// Crease splitting: give a welded mesh hard edges where its faces meet at a sharp angle (the
// cube's edges, the teapot's rim), and keep it smooth elsewhere. Each vertex becomes one copy
// per smooth fan of its faces (neighbours across an edge at most `angle` degrees apart), found
// by a union-find over corners in O(F) expected time with typed arrays. Returns { positions,
// cells, split, creases, origin }; the steps and the counts are in docs/meshes.md.
import { faceNormals } from './normals.js';

export const CREASE_ANGLE = 30;

export function splitCreases({ positions, cells }, { angle = CREASE_ANGLE } = {}) {
  if (!(angle >= 0 && angle <= 180)) throw new RangeError(`splitCreases: angle must be from 0 to 180 degrees, got ${angle}`);
  const V = (positions.length / 3) | 0;
  const E = cells.length - (cells.length % 3); // corners
  const fn = faceNormals(positions, cells, new Float64Array(cells.length)); // a trailing partial triangle is ignored below
  // A hair below cos(angle), so that coplanar faces stay smooth at angle 0 despite rounding.
  const cosAngle = Math.cos((angle * Math.PI) / 180) - 1e-12;

  const parent = new Int32Array(E);
  for (let c = 0; c < E; c++) parent[c] = c;
  const find = (c) => {
    while (parent[c] !== c) { parent[c] = parent[parent[c]]; c = parent[c]; }
    return c;
  };
  const union = (a, b) => {
    const ra = find(a), rb = find(b);
    if (ra !== rb) parent[ra < rb ? rb : ra] = ra < rb ? ra : rb; // the smaller root wins: deterministic
  };
  const next = (c) => (c % 3 === 2 ? c - 2 : c + 1);
  const degenerate = (f) => fn[f] === 0 && fn[f + 1] === 0 && fn[f + 2] === 0;

  let cap = 16;
  while (cap < E) cap *= 2;
  const mask = cap - 1;
  const first = new Int32Array(cap).fill(-1); // the first corner that starts each edge
  const sharp = new Uint8Array(cap); // the edge was found sharp at least once
  let creases = 0;
  for (let c = 0; c < E; c++) {
    const a = cells[c], b = cells[next(c)];
    if (a === b) continue;
    const lo = a < b ? a : b, hi = a < b ? b : a;
    let slot = (Math.imul(lo, 0x9e3779b1) ^ Math.imul(hi, 0x85ebca77)) & mask;
    for (;;) {
      const d = first[slot];
      if (d < 0) { first[slot] = c; break; }
      const x = cells[d], y = cells[next(d)];
      if ((x === lo && y === hi) || (x === hi && y === lo)) {
        const f = c - (c % 3), g = d - (d % 3);
        const smooth = !degenerate(f) && !degenerate(g) &&
          fn[f] * fn[g] + fn[f + 1] * fn[g + 1] + fn[f + 2] * fn[g + 2] >= cosAngle;
        if (smooth) {
          // In face f the edge runs a -> b from corner c; in face g it runs x -> y from corner d.
          union(c, x === a ? d : next(d));
          union(next(c), x === a ? next(d) : d);
        } else if (!sharp[slot]) {
          sharp[slot] = 1;
          creases++;
        }
        break;
      }
      slot = (slot + 1) & mask;
    }
  }

  // One output vertex per corner group: the first group of each vertex keeps its index.
  const idOfRoot = new Int32Array(E).fill(-1);
  const claimed = new Uint8Array(V);
  const extra = [];
  const newCells = new Uint32Array(E);
  for (let c = 0; c < E; c++) {
    const v = cells[c];
    if (degenerate(c - (c % 3))) { newCells[c] = v; continue; }
    const r = find(c);
    let id = idOfRoot[r];
    if (id < 0) {
      if (!claimed[v]) { claimed[v] = 1; id = v; } else { id = V + extra.length; extra.push(v); }
      idOfRoot[r] = id;
    }
    newCells[c] = id;
  }
  const out = new Float32Array((V + extra.length) * 3);
  for (let i = 0; i < V * 3; i++) out[i] = positions[i];
  const origin = new Uint32Array(V + extra.length);
  for (let v = 0; v < V; v++) origin[v] = v;
  for (let k = 0; k < extra.length; k++) {
    const v = extra[k], w = V + k;
    origin[w] = v;
    out[w * 3] = positions[v * 3]; out[w * 3 + 1] = positions[v * 3 + 1]; out[w * 3 + 2] = positions[v * 3 + 2];
  }
  return { positions: out, cells: newCells, split: extra.length, creases, origin };
}
