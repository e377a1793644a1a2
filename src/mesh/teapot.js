// The Utah teapot at any tessellation, from Newell's 32 bicubic Bézier patches
// (models/teapot-patches.json: public-domain data, its provenance in the file). Each patch is
// sampled on an (n+1) x (n+1) grid of its Bernstein form, two outward triangles per square,
// turned y up and welded; the degenerate rows at the knob's apex and the bottom's centre leave
// zero-area triangles, which are dropped. Why, and what is tested: docs/meshes.md ("The teapot").
import TEAPOT from '../../models/teapot-patches.json' with { type: 'json' };
import { weldMap, WELD_TOLERANCE } from './weld.js';

export const TEAPOT_PARTS = Object.freeze(Object.keys(TEAPOT.parts));

/**
 * The teapot as a welded mesh { positions, cells, patch, welded, dropped }.
 * opts.tessellation: grid squares along each patch side (1..128, default 8): 2 n^2 triangles a
 *   patch before the degenerate ones are dropped.
 * opts.tolerance: welding tolerance, relative to the bounding-box diagonal.
 * `patch[t]` is the 0-based patch triangle t came from (TEAPOT.parts names the ranges).
 */
export function teapotFromPatches({ tessellation = 8, tolerance = WELD_TOLERANCE, data = TEAPOT } = {}) {
  const n = tessellation;
  if (!Number.isInteger(n) || n < 1 || n > 128) throw new RangeError(`teapotFromPatches: tessellation must be an integer from 1 to 128, got ${n}`);
  const { points, patches } = data;
  const side = n + 1;
  const perPatch = side * side;
  const raw = new Float32Array(patches.length * perPatch * 3);

  // Bernstein weights for every sample parameter t = i / n, 4 per sample.
  const B = new Float64Array(side * 4);
  for (let i = 0; i <= n; i++) {
    const t = i / n, s = 1 - t;
    B[i * 4] = s * s * s; B[i * 4 + 1] = 3 * t * s * s; B[i * 4 + 2] = 3 * t * t * s; B[i * 4 + 3] = t * t * t;
  }
  const K = new Float64Array(48); // one patch's control points, y up
  for (let p = 0; p < patches.length; p++) {
    for (let k = 0; k < 16; k++) {
      const [x, y, z] = points[patches[p][k] - 1];
      K[k * 3] = x; K[k * 3 + 1] = z; K[k * 3 + 2] = -y;
    }
    for (let b = 0; b <= n; b++) {
      for (let a = 0; a <= n; a++) {
        let x = 0, y = 0, z = 0;
        for (let r = 0; r < 4; r++) {
          const wr = B[b * 4 + r];
          for (let c = 0; c < 4; c++) {
            const w = wr * B[a * 4 + c];
            const o = (r * 4 + c) * 3;
            x += w * K[o]; y += w * K[o + 1]; z += w * K[o + 2];
          }
        }
        const o = (p * perPatch + b * side + a) * 3;
        raw[o] = x; raw[o + 1] = y; raw[o + 2] = z;
      }
    }
  }

  const { remap, source, count } = weldMap(raw, tolerance);
  const positions = new Float32Array(count * 3);
  for (let w = 0; w < count; w++) {
    const s = source[w] * 3;
    positions[w * 3] = raw[s]; positions[w * 3 + 1] = raw[s + 1]; positions[w * 3 + 2] = raw[s + 2];
  }
  const maxTriangles = patches.length * 2 * n * n;
  const cells = new Uint32Array(maxTriangles * 3);
  const patch = new Uint8Array(maxTriangles);
  let t = 0, dropped = 0;
  const emit = (p, i, j, k) => {
    if (i === j || j === k || i === k || zeroArea(positions, i, j, k)) { dropped++; return; }
    cells[t * 3] = i; cells[t * 3 + 1] = j; cells[t * 3 + 2] = k;
    patch[t++] = p;
  };
  for (let p = 0; p < patches.length; p++) {
    const base = p * perPatch;
    for (let b = 0; b < n; b++) {
      for (let a = 0; a < n; a++) {
        const v00 = remap[base + b * side + a], v10 = remap[base + b * side + a + 1];
        const v01 = remap[base + (b + 1) * side + a], v11 = remap[base + (b + 1) * side + a + 1];
        emit(p, v00, v10, v11);
        emit(p, v00, v11, v01);
      }
    }
  }
  // At tessellation 1 the spout's tip patches have four collinear corners: their triangles have
  // no area and are dropped too, which leaves two vertices that no triangle uses. Keep only
  // used vertices, so that every vertex has a face to take its normal from.
  const used = new Int32Array(count).fill(-1);
  let kept = 0;
  for (let c = 0; c < t * 3; c++) {
    const v = cells[c];
    if (used[v] < 0) used[v] = kept++;
  }
  const out = new Float32Array(kept * 3);
  for (let v = 0; v < count; v++) {
    const w = used[v];
    if (w >= 0) { out[w * 3] = positions[v * 3]; out[w * 3 + 1] = positions[v * 3 + 1]; out[w * 3 + 2] = positions[v * 3 + 2]; }
  }
  for (let c = 0; c < t * 3; c++) cells[c] = used[cells[c]];
  return {
    positions: out,
    cells: cells.slice(0, t * 3),
    patch: patch.slice(0, t),
    welded: raw.length / 3 - count,
    dropped,
  };
}

// Exactly zero cross product (in float64, from the float32 positions): no area, no direction.
function zeroArea(P, i, j, k) {
  const a = i * 3, b = j * 3, c = k * 3;
  const ux = P[b] - P[a], uy = P[b + 1] - P[a + 1], uz = P[b + 2] - P[a + 2];
  const vx = P[c] - P[a], vy = P[c + 1] - P[a + 1], vz = P[c + 2] - P[a + 2];
  return uy * vz - uz * vy === 0 && uz * vx - ux * vz === 0 && ux * vy - uy * vx === 0;
}

/** The 0-based patch range [first, last] of a part: "rim", "body", "handle", "spout", "lid", "bottom". */
export function teapotPart(name) {
  const range = TEAPOT.parts[name];
  if (!range) throw new RangeError(`teapotPart: no part "${name}" (one of ${TEAPOT_PARTS.join(', ')})`);
  return [range[0] - 1, range[1] - 1];
}
