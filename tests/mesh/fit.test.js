import { describe, it, expect } from 'vitest';
import { teapot, fitUnitSphere } from '../../src/index.js';

describe('fitUnitSphere', () => {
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
});
