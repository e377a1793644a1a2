// The analytic normals of the shapes that have them in closed form.
import { describe, it, expect } from 'vitest';
import { analyticNormal, sphereNormal, torusNormal, ellipsoidNormal } from '../../src/index.js';

describe('analytic normals', () => {
  it('are unit vectors along the known directions', () => {
    const out = [0, 0, 0];
    expect(sphereNormal(0, 3, 4, out)).toEqual([0, 0.6, 0.8]);
    // The torus of major radius 2: at (3, 0, 0) (outside) +x, at (1, 0, 0) (inside) -x, on top +y.
    expect(torusNormal(3, 0, 0, 2, out)).toEqual([1, 0, 0]);
    expect(torusNormal(1, 0, 0, 2, out)).toEqual([-1, 0, 0]);
    expect(torusNormal(0, 0.5, -2, 2, out)).toEqual([0, 1, 0]);
    // The ellipsoid (2, 1, 1) at its x tip points along x; at 45 deg in xy it tilts towards y.
    expect(ellipsoidNormal(2, 0, 0, [2, 1, 1], out)).toEqual([1, 0, 0]);
    const n = ellipsoidNormal(Math.SQRT2, Math.SQRT1_2, 0, [2, 1, 1], out);
    expect(n[1] / n[0]).toBeCloseTo(2, 12); // (x/4, y/1) = (0.354, 0.707)
    expect(analyticNormal({ shape: 'cube' })).toBeNull();
    expect(analyticNormal({ shape: 'teapot' })).toBeNull();
  });
});
