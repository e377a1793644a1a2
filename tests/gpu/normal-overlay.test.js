// src/gpu/normal-overlay.js normalLines: the normal hairs drawn over the mesh, in world space. Each
// face hair starts at the face's centroid moved by the model matrix and stands perpendicular to
// the moved face (M^-T, not M, under a non-uniform scale), 3% of the diagonal long, scaled like
// the mesh; vertex hairs start at the moved vertices.
import { describe, it, expect } from 'vitest';
import { normalLines } from '../../src/gpu/normal-overlay.js';
import { cube } from '../../src/index.js';

const IDENTITY = { scale: [1, 1, 1], rotate: [0, 0, 0], translate: [0, 0, 0] };
const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const len = (a) => Math.hypot(a[0], a[1], a[2]);
const close = (a, b, digits = 5) => { for (let k = 0; k < 3; k++) expect(a[k], `${a} vs ${b}`).toBeCloseTo(b[k], digits); };
function hairs({ positions, colors, count }) {
  expect(positions).toHaveLength(count * 3);
  expect(colors).toHaveLength(count * 3);
  const at = (arr, v) => [arr[v * 3], arr[v * 3 + 1], arr[v * 3 + 2]];
  const out = [];
  for (let v = 0; v < count; v += 2) out.push({ a: at(positions, v), b: at(positions, v + 1), color: at(colors, v), colorB: at(colors, v + 1) });
  return out;
}

// One slanted triangle in the plane x + y = 1 (normal (1, 1, 0) / sqrt 2), with its vertex
// normals given; its bounding box is [0, 1] x [0, 1] x [0, 1]: diagonal sqrt 3.
const SLANT = {
  positions: new Float32Array([1, 0, 0, 0, 1, 0, 1, 0, 1]),
  cells: new Uint32Array([0, 1, 2]),
  normals: new Float32Array([Math.SQRT1_2, Math.SQRT1_2, 0, Math.SQRT1_2, Math.SQRT1_2, 0, Math.SQRT1_2, Math.SQRT1_2, 0]),
};
const LENGTH = 0.03 * Math.sqrt(3);

describe('normalLines', () => {
  it('with no transform: a face hair from the centroid along the face normal, 3% of the diagonal long', () => {
    const [h] = hairs(normalLines(SLANT, IDENTITY, 'face'));
    close(h.a, [2 / 3, 1 / 3, 1 / 3]);
    const d = sub(h.b, h.a);
    expect(len(d)).toBeCloseTo(LENGTH, 5);
    close(d.map((x) => x / len(d)), [Math.SQRT1_2, Math.SQRT1_2, 0]);
  });

  it('under a non-uniform scale, stays perpendicular to the scaled face (M^-T) and at its base point (M)', () => {
    const transform = { scale: [2, 1, 1], rotate: [0, 0, 0], translate: [0, 0, 0] };
    const [h] = hairs(normalLines(SLANT, transform, 'face'));
    close(h.a, [4 / 3, 1 / 3, 1 / 3]);
    const d = sub(h.b, h.a);
    // The scaled triangle: (2, 0, 0), (0, 1, 0), (2, 0, 1). Its edges, by hand.
    // (M d, the wrong transform, would be along (2, 1, 0): not perpendicular to (-2, 1, 0).)
    for (const e of [[-2, 1, 0], [0, 0, 1]]) expect(dot(d, e)).toBeCloseTo(0, 6);
    expect(dot(d, [1, 2, 0])).toBeGreaterThan(0); // outward: along (1/2, 1, 0)
    // Scaled like the mesh: by the cube root of |det M| = 2.
    expect(len(d)).toBeCloseTo(LENGTH * Math.cbrt(2), 5);
  });

  it('turns and moves with the model: 90 deg about z, then a translation', () => {
    const transform = { scale: [1, 1, 1], rotate: [0, 0, 90], translate: [10, 20, 30] };
    const [h] = hairs(normalLines(SLANT, transform, 'face'));
    // About z by +90 deg, (x, y, z) goes to (-y, x, z).
    close(h.a, [10 - 1 / 3, 20 + 2 / 3, 30 + 1 / 3]);
    // (float32 positions near 30: the hair's 5 cm are known to about 1e-6 absolute.)
    const d = sub(h.b, h.a);
    close(d.map((x) => x / len(d)), [-Math.SQRT1_2, Math.SQRT1_2, 0], 4);
    expect(len(d)).toBeCloseTo(LENGTH, 4);
  });

  it('draws vertex hairs from every vertex along its normal, and both kinds in two colours', () => {
    const v = hairs(normalLines(SLANT, IDENTITY, 'vertex'));
    expect(v).toHaveLength(3);
    v.forEach((h, k) => {
      close(h.a, [...SLANT.positions.subarray(k * 3, k * 3 + 3)]);
      const d = sub(h.b, h.a);
      expect(len(d)).toBeCloseTo(LENGTH, 5);
      close(d.map((x) => x / len(d)), [Math.SQRT1_2, Math.SQRT1_2, 0]);
    });
    const both = hairs(normalLines(SLANT, IDENTITY, 'both'));
    expect(both).toHaveLength(4);
    const face = both[0].color, vertex = both[1].color;
    expect(face).not.toEqual(vertex);
    for (const h of both) close(h.colorB, h.color);
    for (const h of both.slice(1)) close(h.color, vertex);
  });

  it('draws one hair per cube face triangle, each outward from the centre, and no vertex hairs without normals', () => {
    const m = cube(); // no normals attached
    expect(normalLines(m, IDENTITY, 'vertex').count).toBe(0);
    const f = hairs(normalLines(m, IDENTITY, 'face'));
    expect(f).toHaveLength(12);
    for (const h of f) {
      const d = sub(h.b, h.a);
      expect(len(d)).toBeCloseTo(0.03 * 2 * Math.sqrt(3), 5);
      expect(dot(d, h.a)).toBeGreaterThan(0); // from a point on the face, away from the centre
      expect(Math.max(...h.a.map(Math.abs))).toBeCloseTo(1, 5); // the base on the cube's surface
    }
  });
});
