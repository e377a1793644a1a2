// Vertex normals against the true normals of the shapes that have them in closed form: the
// UV sphere (p / |p|), the torus (away from the centre circle) and the ellipsoid (the gradient
// (x/a^2, y/b^2, z/c^2)), for each weighting, at two resolutions.
import { describe, it, expect } from 'vitest';
import { sphere, torus, ellipsoid, vertexNormals, normalError, analyticNormal, sphereNormal, torusNormal, ellipsoidNormal, WEIGHTINGS } from '../../src/index.js';

// k sets the resolution: the sphere and ellipsoid have k rings and 2k segments (latitude and
// longitude steps of 180/k deg), the torus 2k segments around y and k sides around the tube
// (steps of 180/k and 360/k deg).
const SHAPES = {
  sphere: (k) => ({ mesh: sphere({ segments: 2 * k, rings: k }), spec: { shape: 'sphere' } }),
  torus: (k) => ({ mesh: torus({ radius: 1, tube: 0.25, segments: 2 * k, sides: k }), spec: { shape: 'torus', radius: 1 } }),
  ellipsoid: (k) => ({ mesh: ellipsoid({ radii: [1, 0.75, 0.5], segments: 2 * k, rings: k }), spec: { shape: 'ellipsoid', radii: [1, 0.75, 0.5] } }),
};
const errorOf = (shape, k, weighting) => {
  const { mesh, spec } = SHAPES[shape](k);
  return normalError(vertexNormals(mesh.positions, mesh.cells, { weighting }), mesh.positions, analyticNormal(spec));
};

describe('analytic normals', () => {
  it('are unit vectors along the known directions', () => {
    const out = [0, 0, 0];
    expect(sphereNormal(out, 0, 3, 4)).toEqual([0, 0.6, 0.8]);
    // The torus of major radius 2: at (3, 0, 0) (outside) +x, at (1, 0, 0) (inside) -x, on top +y.
    expect(torusNormal(out, 3, 0, 0, 2)).toEqual([1, 0, 0]);
    expect(torusNormal(out, 1, 0, 0, 2)).toEqual([-1, 0, 0]);
    expect(torusNormal(out, 0, 0.5, -2, 2)).toEqual([0, 1, 0]);
    // The ellipsoid (2, 1, 1) at its x tip points along x; at 45 deg in xy it tilts towards y.
    expect(ellipsoidNormal(out, 2, 0, 0, [2, 1, 1])).toEqual([1, 0, 0]);
    const n = ellipsoidNormal(out, Math.SQRT2, Math.SQRT1_2, 0, [2, 1, 1]);
    expect(n[1] / n[0]).toBeCloseTo(2, 12); // (x/4, y/1) = (0.354, 0.707)
    expect(analyticNormal({ shape: 'cube' })).toBeNull();
    expect(analyticNormal({ shape: 'teapot' })).toBeNull();
  });

  // Max's weights are exact for a vertex whose neighbours lie on a sphere through it (Max 1999),
  // which every UV-sphere vertex's do; on these regular torus grids they measure exact too
  // (to 1e-13 deg with float64 positions). What is left is the float32 rounding of positions
  // and normals: 1e-3 deg is ten times the worst seen (1.1e-4 deg at k = 64).
  it.each([['sphere'], ['torus']])('max is exact on the %s at every resolution', (shape) => {
    for (const k of [8, 16, 32, 64]) {
      const e = errorOf(shape, k, 'max');
      expect(e.missing).toBe(0);
      expect(e.max).toBeLessThan(1e-3);
    }
  });

  // The other weightings are first order at their worst vertex (the sphere's and ellipsoid's
  // near the poles, where the triangles are thinnest and the fan is most uneven) and second
  // order on average. Bounds: the worst vertex within a quarter of the latitude step, 45/k deg
  // (the bound the lecture's average is held to in normals.test.js), and twice that on the
  // ellipsoid, whose triangles are stretched by up to the ratio of its radii, 2; and the mean
  // falling at least 3x when the step halves (second order would be 4x; area weights on the
  // sphere, the slowest, measure 3.3x from k = 16 to 32).
  const cases = [];
  for (const shape of Object.keys(SHAPES)) for (const weighting of WEIGHTINGS) if (!(weighting === 'max' && shape !== 'ellipsoid')) cases.push([shape, weighting]);
  it.each(cases)('%s, %s weights: worst vertex within 45/k deg (90/k on the ellipsoid), mean second order', (shape, weighting) => {
    const coarse = errorOf(shape, 16, weighting), fine = errorOf(shape, 32, weighting);
    const bound = shape === 'ellipsoid' ? 90 : 45;
    for (const [k, e] of [[16, coarse], [32, fine]]) {
      expect(e.missing).toBe(0);
      expect(e.count).toBeGreaterThan(0);
      expect(e.max).toBeLessThan(bound / k);
    }
    expect(fine.mean).toBeLessThan(coarse.mean / 3);
  });

  it('reports the worst vertex and skips zero normals as missing', () => {
    const positions = new Float32Array([0, 0, 1, 1, 0, 0, 0, 2, 0]);
    const normals = new Float32Array([0, 0, 1, 0, 1, 0, 0, 0, 0]); // exact, 90 deg off, missing
    const e = normalError(normals, positions, sphereNormal);
    expect(e).toMatchObject({ max: 90, worst: 1, count: 2, missing: 1 });
    expect(e.mean).toBeCloseTo(45, 12);
  });
});
