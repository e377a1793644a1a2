import { describe, it, expect } from 'vitest';
import { sphere, faceNormals } from '../../src/index.js';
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
