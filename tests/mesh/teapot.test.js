// The teapot from Newell's Bézier patches (models/teapot-patches.json) at several
// tessellations: welded into one shape, outward, y up, and no NaN or zero normal anywhere,
// including the degenerate patches at the lid's apex and the bottom's centre.
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { teapotFromPatches, teapotPart, teapot, vertexNormals, boundingBox, WEIGHTINGS } from '../../src/index.js';
import { edgeReport } from '../helpers/mesh.js';

const TESSELLATIONS = [1, 2, 4, 8, 16];


function signedVolume(P, cells) {
  let volume = 0;
  for (let c = 0; c < cells.length; c += 3) {
    const [a, b, d] = [0, 1, 2].map((k) => cells[c + k] * 3);
    volume += (P[a] * (P[b + 1] * P[d + 2] - P[b + 2] * P[d + 1]) - P[a + 1] * (P[b] * P[d + 2] - P[b + 2] * P[d]) + P[a + 2] * (P[b] * P[d + 1] - P[b + 1] * P[d])) / 6;
  }
  return volume;
}

describe('the patch data', () => {
  it('has 306 control points and 32 patches of 16, with provenance', () => {
    const data = JSON.parse(readFileSync(new URL('../../models/teapot-patches.json', import.meta.url), 'utf8'));
    expect(data.points).toHaveLength(306);
    expect(data.patches).toHaveLength(32);
    expect(data.patches.every((p) => p.length === 16 && p.every((i) => Number.isInteger(i) && i >= 1 && i <= 306))).toBe(true);
    expect(data.provenance).toMatch(/public-domain/i);
  });
});

describe('teapotFromPatches', () => {
  it.each(TESSELLATIONS)('at tessellation %i has no NaN and no zero vertex normal, for every weighting', (n) => {
    const m = teapotFromPatches({ tessellation: n });
    expect(m.positions.every(Number.isFinite)).toBe(true);
    for (const weighting of WEIGHTINGS) {
      const normals = vertexNormals(m.positions, m.cells, { weighting });
      for (let v = 0; v < normals.length; v += 3) {
        const len = Math.hypot(normals[v], normals[v + 1], normals[v + 2]);
        expect(Number.isFinite(len)).toBe(true);
        expect(len).toBeCloseTo(1, 5);
      }
    }
    // Every vertex is used: the degenerate rows were welded into single vertices and their
    // collapsed triangles dropped (8 patches x n triangles at the apex and the bottom centre).
    const used = new Uint8Array(m.positions.length / 3);
    for (const v of m.cells) used[v] = 1;
    expect(used.every((u) => u === 1)).toBe(true);
    expect(m.dropped).toBeGreaterThanOrEqual(8 * n);
  });

  it.each(TESSELLATIONS)('at tessellation %i points the degenerate corners along the axis: the knob\'s apex up, the bottom\'s centre down', (n) => {
    // Where a patch row collapses to a point, the welded apex is the tip of a fan of ordinary
    // triangles around the axis; by the fan's fourfold symmetry its normal is the axis itself.
    const m = teapotFromPatches({ tessellation: n });
    const P = m.positions;
    const onAxisAt = (y) => [...Array(P.length / 3).keys()].filter((v) => Math.hypot(P[v * 3], P[v * 3 + 2]) < 1e-6 && Math.abs(P[v * 3 + 1] - y) < 1e-6);
    const [apex] = onAxisAt(3.15), [bottom] = onAxisAt(0);
    expect(onAxisAt(3.15)).toHaveLength(1); // the row of n + 1 samples welded into one vertex
    expect(onAxisAt(0)).toHaveLength(1);
    for (const weighting of WEIGHTINGS) {
      const normals = vertexNormals(P, m.cells, { weighting });
      expect(normals[apex * 3 + 1]).toBeCloseTo(1, 6);
      expect(normals[bottom * 3 + 1]).toBeCloseTo(-1, 6);
    }
  });

  it.each(TESSELLATIONS.filter((n) => n >= 2))('at tessellation %i is one consistently oriented shape, open only at its 6 known rims', (n) => {
    // Boundary edges: the lid's lower edge and the rim's inner edge (4 patches x n each, the lid
    // sits on the pot without sharing vertices), the spout's tip and where it meets the body,
    // and the handle's two ends (2 patches x n each): 16 n in all. Everything else is welded
    // shut, and no directed edge appears twice (the orientation agrees across every seam).
    const m = teapotFromPatches({ tessellation: n });
    expect(edgeReport(m.cells)).toEqual({ unmatched: 16 * n, repeated: 0 });
    expect(signedVolume(m.positions, m.cells)).toBeGreaterThan(0); // outward
  });

  it('is y up, in the data\'s units: the bottom at y = 0, the knob at 3.15, the body 2 in radius', () => {
    const b = boundingBox(teapotFromPatches({ tessellation: 8 }).positions);
    expect(b[1]).toBeCloseTo(0, 6);
    expect(b[4]).toBeCloseTo(3.15, 6);
    expect(b[2]).toBeCloseTo(-2, 6); // the body's widest circle, radius 2, in z
    expect(b[5]).toBeCloseTo(2, 6);
    expect(b[0]).toBeCloseTo(-3, 2); // the handle's far end; the spout's tip is past +3.4
    expect(b[3]).toBeGreaterThan(3.4);
  });

  it.each([4, 8, 16])('points the body\'s normals away from the y axis at tessellation %i', (n) => {
    const m = teapotFromPatches({ tessellation: n });
    const normals = vertexNormals(m.positions, m.cells, { weighting: 'angle' });
    const [first, last] = teapotPart('body');
    const onBody = new Uint8Array(m.positions.length / 3), elsewhere = new Uint8Array(m.positions.length / 3);
    for (let t = 0; t < m.patch.length; t++) {
      const mark = m.patch[t] >= first && m.patch[t] <= last ? onBody : elsewhere;
      for (let k = 0; k < 3; k++) mark[m.cells[t * 3 + k]] = 1;
    }
    let checked = 0;
    for (let v = 0; v < onBody.length; v++) {
      // Only the body's own vertices: the seams with the rim and the bottom, and the one point
      // the handle shares with the body (Newell's control point 69), average other patches in.
      if (!onBody[v] || elsewhere[v]) continue;
      const x = m.positions[v * 3], z = m.positions[v * 3 + 2];
      const radial = (normals[v * 3] * x + normals[v * 3 + 2] * z) / Math.hypot(x, z);
      expect(radial).toBeGreaterThan(0.3); // the body's profile leans at most ~70 deg from vertical
      checked++;
    }
    expect(checked).toBeGreaterThan(8 * n * (n - 1) * 0.9);
  });

  it('at tessellation 4 has the vertex and triangle counts of the npm teapot package', async () => {
    // Lysenko's `teapot` is the same 32 patches at 4 x 4: 529 welded vertices, 992 triangles.
    const ours = teapotFromPatches({ tessellation: 4 }), theirs = await teapot();
    expect(ours.positions.length / 3).toBe(theirs.positions.length / 3);
    expect(ours.cells.length).toBe(theirs.cells.length);
  });

  it('rejects tessellations it cannot make, and parts it does not have', () => {
    expect(() => teapotFromPatches({ tessellation: 0 })).toThrow(/tessellation/);
    expect(() => teapotFromPatches({ tessellation: 2.5 })).toThrow(/tessellation/);
    expect(() => teapotPart('saucer')).toThrow(/no part "saucer"/);
  });
});
