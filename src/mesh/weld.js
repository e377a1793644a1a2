// Welding: merge vertices that are at the same place, so faces that meet at a seam share
// vertices and their vertex normals are averaged across it. "The same place" is within
// `tolerance` times the bounding-box diagonal (default 1e-6), never an absolute distance.
// O(V) expected with typed arrays: a hash of float32 bit patterns when exact, a grid of cells
// 2h wide with a tolerance h. Why these choices: docs/meshes.md ("Welding").
import { boundingDiagonal } from './bounds.js';

export const WELD_TOLERANCE = 1e-6;

export function weld({ positions, cells }, { tolerance = WELD_TOLERANCE, dropCollapsed = false } = {}) {
  const P = positions instanceof Float32Array ? positions : Float32Array.from(positions);
  const { remap, source, count } = weldMap(P, tolerance);
  const out = new Float32Array(count * 3);
  for (let w = 0; w < count; w++) {
    const s = source[w] * 3;
    out[w * 3] = P[s]; out[w * 3 + 1] = P[s + 1]; out[w * 3 + 2] = P[s + 2];
  }
  let collapsed = 0;
  let newCells = new Uint32Array(cells.length - (cells.length % 3));
  let m = 0;
  for (let c = 0; c + 2 < cells.length; c += 3) {
    const a = remap[cells[c]], b = remap[cells[c + 1]], d = remap[cells[c + 2]];
    if (a === b || b === d || a === d) {
      collapsed++;
      if (dropCollapsed) continue;
    }
    newCells[m++] = a; newCells[m++] = b; newCells[m++] = d;
  }
  if (m < newCells.length) newCells = newCells.slice(0, m);
  return { positions: out, cells: newCells, welded: P.length / 3 - count, collapsed };
}

/**
 * The welding map alone, for callers that build their own arrays: remap[v] is input vertex v's
 * output index, source[w] the input vertex output w copies, `count` the output vertices. When
 * nothing merges, remap is the identity (count equals the input count).
 */
export function weldMap(P, tolerance = WELD_TOLERANCE) {
  if (!(tolerance >= 0) || !Number.isFinite(tolerance)) throw new RangeError(`weld: tolerance must be a finite number >= 0, got ${tolerance}`);
  const n = (P.length / 3) | 0;
  const remap = new Uint32Array(n);
  const source = new Uint32Array(n);
  const h = tolerance * boundingDiagonal(P);
  const count = h > 0 && Number.isFinite(h) ? weldNear(P, n, h, remap, source) : weldExact(P, n, remap, source);
  return { remap, source, count };
}

// Vertex v becomes output vertex `count`, its own representative; returns the new count.
function keep(v, count, remap, source) {
  source[count] = v; remap[v] = count;
  return count + 1;
}

// A vertex with a NaN or infinite coordinate welds with nothing, in both welds alike: the
// grid has no cell for it, and two infinities are not "the same place".
function finite(x, y, z) {
  return Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z);
}

function tableSize(n) {
  let cap = 16;
  while (cap < n * 2) cap *= 2;
  return cap;
}

// A 32-bit mix of three 32-bit integers (constants from xxHash / murmur3's finalizer).
function mix(a, b, c) {
  let h = Math.imul(a, 0x9e3779b1) ^ Math.imul(b, 0x85ebca77) ^ Math.imul(c, 0xc2b2ae3d);
  h ^= h >>> 15;
  h = Math.imul(h, 0x2c1b3c6d);
  h ^= h >>> 12;
  return h;
}

function weldExact(P, n, remap, source) {
  const bits = new Uint32Array(P.buffer, P.byteOffset, n * 3);
  const cap = tableSize(n);
  const mask = cap - 1;
  const table = new Int32Array(cap).fill(-1);
  let count = 0;
  for (let v = 0; v < n; v++) {
    const o = v * 3;
    const x = P[o], y = P[o + 1], z = P[o + 2];
    if (!finite(x, y, z)) { count = keep(v, count, remap, source); continue; }
    // -0 and 0 compare equal, so they must hash alike: hash 0 for both.
    const bx = x === 0 ? 0 : bits[o], by = y === 0 ? 0 : bits[o + 1], bz = z === 0 ? 0 : bits[o + 2];
    let slot = mix(bx, by, bz) & mask;
    for (;;) {
      const w = table[slot];
      if (w < 0) {
        table[slot] = count;
        count = keep(v, count, remap, source);
        break;
      }
      const s = source[w] * 3;
      if (P[s] === x && P[s + 1] === y && P[s + 2] === z) { remap[v] = w; break; }
      slot = (slot + 1) & mask;
    }
  }
  return count;
}

function weldNear(P, n, h, remap, source) {
  let x0 = Infinity, y0 = Infinity, z0 = Infinity;
  for (let o = 0; o < n * 3; o += 3) {
    if (P[o] < x0) x0 = P[o];
    if (P[o + 1] < y0) y0 = P[o + 1];
    if (P[o + 2] < z0) z0 = P[o + 2];
  }
  const inv = 1 / (2 * h);
  const h2 = h * h;
  const cap = tableSize(n);
  const mask = cap - 1;
  // Cell table: integer cell coordinates (as doubles: a tiny tolerance makes them exceed
  // int32), the first representative in the cell, and a linked list through `next`.
  const kx = new Float64Array(cap), ky = new Float64Array(cap), kz = new Float64Array(cap);
  const head = new Int32Array(cap).fill(-1);
  const next = new Int32Array(n);
  let count = 0;

  // The slot of cell (ix, iy, iz): where it is, or the empty slot where it would go.
  const find = (ix, iy, iz) => {
    let slot = mix(ix | 0, iy | 0, iz | 0) & mask;
    while (head[slot] >= 0 && (kx[slot] !== ix || ky[slot] !== iy || kz[slot] !== iz)) slot = (slot + 1) & mask;
    return slot;
  };

  for (let v = 0; v < n; v++) {
    const o = v * 3;
    const x = P[o], y = P[o + 1], z = P[o + 2];
    if (!finite(x, y, z)) { count = keep(v, count, remap, source); continue; }
    const gx = (x - x0) * inv, gy = (y - y0) * inv, gz = (z - z0) * inv;
    const ix = Math.floor(gx), iy = Math.floor(gy), iz = Math.floor(gz);
    const sx = gx - ix < 0.5 ? -1 : 1, sy = gy - iy < 0.5 ? -1 : 1, sz = gz - iz < 0.5 ? -1 : 1;
    let best = -1, bestD = h2;
    for (let k = 0; k < 8; k++) {
      const slot = find(ix + (k & 1 ? sx : 0), iy + (k & 2 ? sy : 0), iz + (k & 4 ? sz : 0));
      for (let w = head[slot]; w >= 0; w = next[w]) {
        const s = source[w] * 3;
        const dx = P[s] - x, dy = P[s + 1] - y, dz = P[s + 2] - z;
        const d = dx * dx + dy * dy + dz * dz;
        if (d <= bestD && (best < 0 || d < bestD)) { best = w; bestD = d; }
      }
    }
    if (best >= 0) { remap[v] = best; continue; }
    const slot = find(ix, iy, iz);
    if (head[slot] < 0) { kx[slot] = ix; ky[slot] = iy; kz[slot] = iz; }
    next[count] = head[slot];
    head[slot] = count;
    count = keep(v, count, remap, source);
  }
  return count;
}
