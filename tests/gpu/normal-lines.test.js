// Normals as line segments for drawing: where they start, where they end, how many.
import { describe, it, expect } from 'vitest';
import { cube, faceNormalLines, vertexNormalLines, vertexNormals, faceNormals } from '../../src/index.js';

describe('normal lines', () => {
  it('draws one segment per face, from its centroid, along its normal, at the given length', () => {
    const { positions, cells } = cube();
    const lines = faceNormalLines(positions, cells, { length: 0.5 });
    expect(lines).toBeInstanceOf(Float32Array);
    expect(lines.length).toBe(12 * 6);
    const fn = faceNormals(positions, cells);
    for (let f = 0; f < 12; f++) {
      const c = [0, 1, 2].map((k) => (positions[cells[f * 3] * 3 + k] + positions[cells[f * 3 + 1] * 3 + k] + positions[cells[f * 3 + 2] * 3 + k]) / 3);
      for (let k = 0; k < 3; k++) {
        expect(lines[f * 6 + k]).toBeCloseTo(c[k], 6);
        expect(lines[f * 6 + 3 + k]).toBeCloseTo(c[k] + 0.5 * fn[f * 3 + k], 6);
      }
    }
  });

  it('draws one segment per vertex along its vertex normal, 2% of the diagonal by default', () => {
    const { positions, cells } = cube();
    const normals = vertexNormals(positions, cells, { weighting: 'angle' });
    const out = new Float32Array(8 * 6);
    expect(vertexNormalLines(positions, normals, { out })).toBe(out);
    const L = 0.02 * Math.hypot(2, 2, 2);
    for (let v = 0; v < 8; v++) {
      const seg = out.subarray(v * 6, v * 6 + 6);
      expect([...seg.subarray(0, 3)]).toEqual([...positions.subarray(v * 3, v * 3 + 3)]);
      expect(Math.hypot(seg[3] - seg[0], seg[4] - seg[1], seg[5] - seg[2])).toBeCloseTo(L, 6);
      // The corner's normal is its diagonal, outward: the tip is farther from the centre.
      expect(Math.hypot(seg[3], seg[4], seg[5])).toBeGreaterThan(Math.hypot(seg[0], seg[1], seg[2]));
    }
  });

  it('gives a degenerate face a zero-length segment, keeping one segment per face', () => {
    const positions = new Float32Array([0, 0, 0, 1, 0, 0, 2, 0, 0]);
    const lines = faceNormalLines(positions, new Uint32Array([0, 1, 2]), { length: 1 });
    expect([...lines]).toEqual([1, 0, 0, 1, 0, 0]);
  });
});
