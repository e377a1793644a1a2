// The torus generator: welded, closed, outward, and on its surface.
import { describe, it, expect } from 'vitest';
import { torus, faceNormals } from '../../src/index.js';
import { edgeReport } from '../helpers/mesh.js';

const centroid = (P, cells, c) => [0, 1, 2].map((k) => (P[cells[c] * 3 + k] + P[cells[c + 1] * 3 + k] + P[cells[c + 2] * 3 + k]) / 3);

describe('torus', () => {
  it.each([[3, 3], [48, 24], [7, 5]])('%ix%i is welded, closed, outward and on the surface', (segments, sides) => {
    const R = 2, r = 0.5;
    const { positions: P, cells } = torus({ radius: R, tube: r, segments, sides });
    expect(P.length / 3).toBe(segments * sides);
    expect(cells.length / 3).toBe(2 * segments * sides);
    expect(edgeReport(cells)).toEqual({ unmatched: 0, repeated: 0 });
    for (let v = 0; v < P.length; v += 3) {
      // Distance from the centre circle is the tube radius.
      expect(Math.hypot(Math.hypot(P[v], P[v + 2]) - R, P[v + 1])).toBeCloseTo(r, 5);
    }
    // Outward: the signed volume is the torus's (about 2 pi^2 R r^2 when fine), and on the
    // finer ones every face also faces away from the centre circle (on a 3 x 3 torus a
    // centroid is too far inside the tube for that to mean anything).
    let volume = 0;
    for (let c = 0; c < cells.length; c += 3) {
      const [a, b, d] = [0, 1, 2].map((k) => cells[c + k] * 3);
      volume += (P[a] * (P[b + 1] * P[d + 2] - P[b + 2] * P[d + 1]) - P[a + 1] * (P[b] * P[d + 2] - P[b + 2] * P[d]) + P[a + 2] * (P[b] * P[d + 1] - P[b + 1] * P[d])) / 6;
    }
    expect(volume).toBeGreaterThan(0);
    if (segments < 7) return;
    expect(volume).toBeGreaterThan(0.5 * 2 * Math.PI ** 2 * R * r * r);
    const fn = faceNormals(P, cells);
    for (let c = 0; c < cells.length; c += 3) {
      const p = centroid(P, cells, c);
      const rho = Math.hypot(p[0], p[2]);
      const away = [p[0] - (R * p[0]) / rho, p[1], p[2] - (R * p[2]) / rho]; // from the centre circle
      expect(away[0] * fn[c] + away[1] * fn[c + 1] + away[2] * fn[c + 2]).toBeGreaterThan(0);
    }
  });

  it('rejects impossible tori by name', () => {
    expect(() => torus({ segments: 2 })).toThrow(/segments/);
    expect(() => torus({ sides: 2.5 })).toThrow(/sides/);
    expect(() => torus({ radius: 1, tube: 1 })).toThrow(/ring torus/);
    expect(() => torus({ tube: 0 })).toThrow(/ring torus/);
  });
});
