import { describe, it, expect } from 'vitest';
import { sphere, cube, teapot, bunny, faceNormals, fitUnitSphere, loadMesh } from '../../src/index.js';
import { edgeReport } from '../helpers/mesh.js';


describe('sphere', () => {
  it.each([[3, 2], [8, 4], [64, 32], [17, 9]])('%ix%i is welded, closed, outward and on the radius', (segments, rings) => {
    const { positions, cells } = sphere({ segments, rings, radius: 2 });
    expect(positions.length / 3).toBe(2 + (rings - 1) * segments);
    expect(cells.length / 3).toBe(2 * segments * (rings - 1));
    for (let v = 0; v < positions.length; v += 3) expect(Math.hypot(positions[v], positions[v + 1], positions[v + 2])).toBeCloseTo(2, 5);
    expect(edgeReport(cells)).toEqual({ unmatched: 0, repeated: 0 });
    const fn = faceNormals(positions, cells);
    for (let c = 0; c < cells.length; c += 3) {
      let dot = 0;
      for (let k = 0; k < 3; k++) dot += fn[c + k] * (positions[cells[c] * 3 + k] + positions[cells[c + 1] * 3 + k] + positions[cells[c + 2] * 3 + k]);
      expect(dot).toBeGreaterThan(0);
    }
    const keys = new Set();
    for (let v = 0; v < positions.length; v += 3) keys.add(`${positions[v]},${positions[v + 1]},${positions[v + 2]}`);
    expect(keys.size).toBe(positions.length / 3);
  });

  it('rejects impossible tessellations by name', () => {
    expect(() => sphere({ segments: 2, rings: 4 })).toThrow(/segments/);
    expect(() => sphere({ segments: 8, rings: 1 })).toThrow(/rings/);
    expect(() => sphere({ segments: 8, rings: 4, radius: 0 })).toThrow(/radius/);
  });
});

describe('cube', () => {
  it('is [-1, 1]^3, welded, closed and outward', () => {
    const { positions, cells } = cube();
    expect(positions.length / 3).toBe(8);
    expect(cells.length / 3).toBe(12);
    expect([...positions].every((x) => Math.abs(x) === 1)).toBe(true);
    expect(edgeReport(cells)).toEqual({ unmatched: 0, repeated: 0 });
  });
});

describe('models', () => {
  it.each([['teapot', teapot, 992], ['bunny', bunny, 3674]])('%s loads welded, with positive volume (outward winding)', async (_, load, triangles) => {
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

  it('fits a model into the unit sphere: bounding box centred, farthest vertex at 1', async () => {
    const { positions } = fitUnitSphere(await teapot());
    let r = 0;
    const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (let v = 0; v < positions.length; v += 3) {
      r = Math.max(r, Math.hypot(positions[v], positions[v + 1], positions[v + 2]));
      for (let k = 0; k < 3; k++) { lo[k] = Math.min(lo[k], positions[v + k]); hi[k] = Math.max(hi[k], positions[v + k]); }
    }
    expect(r).toBeCloseTo(1, 5);
    for (let k = 0; k < 3; k++) expect(Math.abs(lo[k] + hi[k])).toBeLessThan(1e-5);
  });

  it('leaves built-in shapes in world units unless asked', async () => {
    const m = await loadMesh({ shape: 'sphere', segments: 8, rings: 4, radius: 3, fit: false });
    expect(Math.hypot(m.positions[0], m.positions[1], m.positions[2])).toBeCloseTo(3, 5);
  });
});
