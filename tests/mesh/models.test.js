import { describe, it, expect } from 'vitest';
import { teapot, bunny } from '../../src/index.js';

describe('models', () => {
  it.each([['teapot', teapot, 992], ['bunny', bunny, 3674]])('%s loads with positive volume (outward winding)', async (_, load, triangles) => {
    const { positions, cells } = await load();
    expect(cells.length / 3).toBe(triangles);
    let volume = 0;
    for (let c = 0; c < cells.length; c += 3) {
      const [a, b, d] = [0, 1, 2].map((k) => cells[c + k] * 3);
      const P = positions;
      volume += (P[a] * (P[b + 1] * P[d + 2] - P[b + 2] * P[d + 1]) - P[a + 1] * (P[b] * P[d + 2] - P[b + 2] * P[d]) + P[a + 2] * (P[b] * P[d + 1] - P[b + 1] * P[d])) / 6;
    }
    expect(volume).toBeGreaterThan(0);
  });

  // The packages' own data, read here apart from src/mesh/models.js: the teapot package repeats
  // the vertices along its patch seams (792 listed, 529 distinct places), the bunny's are all
  // distinct (1839).
  it.each([['teapot', teapot, 792, 529], ['bunny', bunny, 1839, 1839]])('%s loads welded: one vertex per place, every triangle where the package puts it', async (name, load, listed, distinct) => {
    const raw = (await import(name)).default;
    expect(raw.positions).toHaveLength(listed);
    const { positions: P, cells } = await load();
    const n = P.length / 3;
    expect(n).toBe(distinct);
    expect(new Set(raw.positions.map((p) => p.map(Math.fround).join(','))).size).toBe(distinct);
    // No two vertices within the documented weld tolerance (1e-6 of the diagonal), by brute force.
    let lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (let v = 0; v < n; v++) for (let k = 0; k < 3; k++) { lo[k] = Math.min(lo[k], P[v * 3 + k]); hi[k] = Math.max(hi[k], P[v * 3 + k]); }
    const h = 1e-6 * Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
    let closest = Infinity;
    for (let a = 0; a < n; a++) {
      for (let b = a + 1; b < n; b++) closest = Math.min(closest, Math.hypot(P[a * 3] - P[b * 3], P[a * 3 + 1] - P[b * 3 + 1], P[a * 3 + 2] - P[b * 3 + 2]));
    }
    expect(closest).toBeGreaterThan(h);
    // The faces are the package's, corner for corner, on the merged vertices.
    expect(cells.length).toBe(raw.cells.length * 3);
    for (let c = 0; c < raw.cells.length; c++) {
      for (let k = 0; k < 3; k++) {
        const want = raw.positions[raw.cells[c][k]].map(Math.fround);
        expect([P[cells[c * 3 + k] * 3], P[cells[c * 3 + k] * 3 + 1], P[cells[c * 3 + k] * 3 + 2]]).toEqual(want);
      }
    }
  });
});
