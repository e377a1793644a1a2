// The ellipsoid generator: welded, closed, outward, and on its surface.
import { describe, it, expect } from 'vitest';
import { ellipsoid, faceNormals } from '../../src/index.js';
import { edgeReport } from '../helpers/mesh.js';

const centroid = (P, cells, c) => [0, 1, 2].map((k) => (P[cells[c] * 3 + k] + P[cells[c + 1] * 3 + k] + P[cells[c + 2] * 3 + k]) / 3);

describe('ellipsoid', () => {
  it('is the welded UV sphere scaled onto x^2/a^2 + y^2/b^2 + z^2/c^2 = 1, outward', () => {
    const radii = [3, 2, 0.5];
    const { positions: P, cells } = ellipsoid({ radii, segments: 24, rings: 12 });
    expect(P.length / 3).toBe(2 + 11 * 24);
    expect(edgeReport(cells)).toEqual({ unmatched: 0, repeated: 0 });
    for (let v = 0; v < P.length; v += 3) {
      expect((P[v] / 3) ** 2 + (P[v + 1] / 2) ** 2 + (P[v + 2] / 0.5) ** 2).toBeCloseTo(1, 5);
    }
    const fn = faceNormals(P, cells);
    for (let c = 0; c < cells.length; c += 3) {
      const p = centroid(P, cells, c);
      expect(p[0] * fn[c] + p[1] * fn[c + 1] + p[2] * fn[c + 2]).toBeGreaterThan(0);
    }
  });

  it('rejects radii that are not three positive numbers', () => {
    expect(() => ellipsoid({ radii: [1, 2] })).toThrow(/radii/);
    expect(() => ellipsoid({ radii: [1, 0, 1] })).toThrow(/radii/);
    expect(() => ellipsoid({ rings: 1 })).toThrow(/rings/);
  });
});
