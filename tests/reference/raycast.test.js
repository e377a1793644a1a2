// The ray caster (src/reference/raycast.js) against geometry worked out independently: rays
// from tests/helpers/rays.js (gl-matrix alone, world space), spheres hit in closed form there,
// normals from finite differences of the implicit surface, and hits read off the axes.
import { describe, it, expect } from 'vitest';
import { mat4, vec3, vec4 } from 'gl-matrix';
import { readScene } from '../../src/scene/scene.js';
import { rayCaster, surfaceAt, analyticShape, sphereShape, ellipsoidShape, torusShape, raycast } from '../../src/reference/raycast.js';
import { referenceImage } from '../../src/reference/reference.js';
import { errorMeasures } from '../../src/reference/errors.js';
import { ellipsoidNormal } from '../../src/mesh/ellipsoid.js';
import { torusNormal } from '../../src/mesh/torus.js';
import { hitSphere, pixelRay } from '../helpers/rays.js';
import { frameOf, createFrame } from '../../src/shading/frame.js';

const SIZE = 64;
const M = () => new Float64Array(16);

// The float64 world ray through a pixel's centre (tests/helpers/rays.js, gl-matrix alone).
// The ray caster reads a float64 frame (src/shading/frame.js createFrame(Float64Array)), as the exact
// reference does.
const worldRay = pixelRay;
// World-space point and direction of eye-space ones (the view matrix's inverse, float64).
function toWorld(scene, p, w = 1) {
  const view = mat4.lookAt(new Float64Array(16), scene.camera.eye, scene.camera.at, scene.camera.up);
  const inv = mat4.invert(new Float64Array(16), view);
  const q = vec4.transformMat4([], [p[0], p[1], p[2], w], inv);
  return [q[0], q[1], q[2]];
}

describe('a sphere under a uniform scale and a translation, seen in perspective', () => {
  const scene = readScene({
    mesh: { shape: 'sphere', radius: 0.8 },
    transform: { scale: [1.5, 1.5, 1.5], rotate: [10, 20, 30], translate: [0.3, -0.2, -0.5] },
    camera: { eye: [0.5, 1, 4], at: [0, 0, 0], up: [0, 1, 0] },
  });
  const T = rayCaster(frameOf(scene, { width: SIZE, height: SIZE }, createFrame(Float64Array)));
  const shape = analyticShape(scene.mesh);
  const centre = [0.3, -0.2, -0.5], radius = 0.8 * 1.5;

  it('hits every pixel where the closed-form world-space sphere is hit, at the same point', () => {
    let hits = 0;
    for (let py = 0; py < SIZE; py += 3) {
      for (let px = 0; px < SIZE; px += 3) {
        const want = hitSphere(worldRay(scene, SIZE, SIZE, px, py), centre, radius);
        const got = surfaceAt(T, shape, px, py);
        expect(!!got, `pixel ${px}, ${py}`).toBe(!!want);
        if (!got) continue;
        hits++;
        const p = toWorld(scene, got.p);
        expect(vec3.distance(p, want)).toBeLessThan(1e-9);
        // On a sphere the normal is the radius: (p - c) / r. (Near the silhouette a hit is
        // ill-conditioned: an error e along the ray moves the normal by e / sqrt(grazing).)
        const n = vec3.normalize([], toWorld(scene, got.n, 0));
        expect(vec3.distance(n, vec3.scale([], vec3.sub([], want, centre), 1 / radius))).toBeLessThan(1e-7);
      }
    }
    expect(hits).toBeGreaterThan(100);
  });
});

describe('a sphere under a non-uniform scale (an ellipsoid in world space)', () => {
  it('gives the normal of the squashed surface (M^-T), not the scaled radius', () => {
    const scene = readScene({
      mesh: { shape: 'sphere' },
      transform: { scale: [1.6, 0.5, 1], rotate: [0, 0, 25], translate: [0, 0, 0] },
      camera: { eye: [0, 0, 4], at: [0, 0, 0], up: [0, 1, 0] },
    });
    const T = rayCaster(frameOf(scene, { width: SIZE, height: SIZE }, createFrame(Float64Array)));
    const shape = analyticShape(scene.mesh);
    // The world-space surface: F(x) = |S^-1 R^-1 x|^2 - 1 = 0; its gradient is the normal.
    const model = mat4.invert(M(), T.frame.model);
    const F = (x) => { const q = vec4.transformMat4([], [...x, 1], model); return q[0] ** 2 + q[1] ** 2 + q[2] ** 2 - 1; };
    let checked = 0;
    for (let py = 4; py < SIZE; py += 7) {
      for (let px = 4; px < SIZE; px += 7) {
        const got = surfaceAt(T, shape, px, py);
        if (!got) continue;
        const p = toWorld(scene, got.p);
        expect(Math.abs(F(p))).toBeLessThan(1e-9); // on the surface
        const e = 1e-6;
        const grad = [0, 1, 2].map((k) => { const a = [...p], b = [...p]; a[k] += e; b[k] -= e; return (F(a) - F(b)) / (2 * e); });
        const n = vec3.normalize([], toWorld(scene, got.n, 0));
        expect(vec3.distance(n, vec3.normalize([], grad))).toBeLessThan(1e-6);
        checked++;
      }
    }
    expect(checked).toBeGreaterThan(20);
  });
});

describe('clipping', () => {
  it('shows background where the near plane cuts into the sphere (its back faces are culled)', () => {
    // The eye 1.5 from the centre of a unit sphere, whose nearest point is then 0.5 away, and
    // the near plane at 0.52: it cuts off the cap within atan(0.199 / 0.52) = 21 degrees of the
    // view axis. Pixel column 4 of 33 at fovy 90 looks 36 degrees off axis, where the sphere
    // lies 0.6 deep: drawn.
    const scene = readScene({ mesh: { shape: 'sphere' }, camera: { eye: [0, 0, 1.5], projection: { type: 'perspective', fovy: 90, near: 0.52, far: 10 } } });
    const image = raycast(scene, { width: 33, height: 33 });
    expect(image.coverage[16 * 33 + 16]).toBe(0); // the centre: cut open, nothing drawn
    expect(image.coverage[16 * 33 + 4]).toBe(1);
  });

  it('draws nothing beyond the far plane', () => {
    const scene = readScene({ mesh: { shape: 'sphere' }, camera: { eye: [0, 0, 3], projection: { type: 'perspective', fovy: 45, near: 0.1, far: 1.5 } } });
    expect(raycast(scene, { width: 16, height: 16 }).coverage.every((c) => c === 0)).toBe(true);
  });
});

describe('the other analytic shapes, in object space', () => {
  it('ellipsoid: hits the axes at its radii, with the normal along the axis', () => {
    const e = ellipsoidShape([2, 1, 0.5]);
    const t = e.intersect([5, 0, 0], [-1, 0, 0]);
    expect(5 - t).toBeCloseTo(2, 12);
    expect(3 - e.intersect([0, 0, 3], [0, 0, -1])).toBeCloseTo(0.5, 12);
    expect(e.intersect([0, 1.01, 3], [0, 0, -1])).toBeNaN(); // above the y radius: a miss
    expect(vec3.normalize([], e.normal([0, 1, 0], []))).toEqual([0, 1, 0]);
    // At (a cos s, b sin s, 0) the gradient is (cos s / a, sin s / b, 0).
    const s = 0.7, n = vec3.normalize([], e.normal([2 * Math.cos(s), Math.sin(s), 0], []));
    const want = vec3.normalize([], [Math.cos(s) / 2, Math.sin(s), 0]);
    expect(vec3.distance(n, want)).toBeLessThan(1e-12);
  });

  it('torus (about y): enters the outer rim, or the tube through its centre circle', () => {
    const T = torusShape(1, 0.25);
    // Down the z axis at x = 0: the outer rim at z = 1.25.
    expect(5 - T.intersect([0, 0, 5], [0, 0, -1])).toBeCloseTo(1.25, 10);
    // At x = 1, tangent to the tube's centre circle: inside the tube where
    // sqrt(1 + z^2) < 1.25, so it enters at z = 0.75.
    expect(5 - T.intersect([1, 0, 5], [0, 0, -1])).toBeCloseTo(0.75, 10);
    // At x = 1.1, y = 0.1: enters where (sqrt(1.21 + z^2) - 1)^2 + 0.01 = 0.0625.
    const z = Math.sqrt((1 + Math.sqrt(0.0525)) ** 2 - 1.21);
    expect(5 - T.intersect([1.1, 0.1, 5], [0, 0, -1])).toBeCloseTo(z, 10);
    // Through the hole, straight down y at the centre: no hit.
    expect(T.intersect([0, 5, 0], [0, -1, 0])).toBeNaN();
    // From above at x = 1: the top of the tube, y = 0.25, normal +y.
    const t = T.intersect([1, 5, 0], [0, -1, 0]);
    expect(5 - t).toBeCloseTo(0.25, 10);
    expect(vec3.distance(vec3.normalize([], T.normal([1, 0.25, 0], [])), [0, 1, 0])).toBeLessThan(1e-12);
  });

  it('sphere: a ray starting inside has no entering hit ahead of it', () => {
    expect(sphereShape(1).intersect([0, 0, 0], [0, 0, 1])).toBeLessThan(0);
  });

  it('knows which mesh entries are analytic', () => {
    expect(analyticShape({ shape: 'sphere', radius: 2 })).not.toBeNull();
    expect(analyticShape({ shape: 'teapot' })).toBeNull();
    expect(analyticShape({ obj: 'x.obj' })).toBeNull();
  });
});

describe('the ellipsoid and the torus of src/mesh, seen through a camera', () => {
  // Scenes as readScene makes them, with the mesh entry swapped for the shapes it does not list
  // (yet): everything the reference reads is there.
  const base = readScene({
    camera: { eye: [0.5, 2, 3], at: [0, 0, 0], up: [0, 1, 0] },
    transform: { rotate: [15, 30, 0] },
    material: { ka: [0.2, 0.2, 0.2], kd: [0.6, 0.6, 0.6], ks: [0.5, 0.5, 0.5], alpha: 24 },
    lights: [{ type: 'point', position: [2, 3, 3], Ia: [0.1, 0.1, 0.1], Id: [0.8, 0.8, 0.8], Is: [0.6, 0.6, 0.6] }],
  });
  const shapes = {
    ellipsoid: { spec: { shape: 'ellipsoid', radii: [1.2, 0.8, 0.5] }, normal: (out, q) => ellipsoidNormal(q[0], q[1], q[2], [1.2, 0.8, 0.5], out) },
    torus: { spec: { shape: 'torus', radius: 1, tube: 0.35 }, normal: (out, q) => torusNormal(q[0], q[1], q[2], 1, out) },
  };
  for (const [name, { spec, normal }] of Object.entries(shapes)) {
    it(`${name}: the ray caster's normals are the generator's analytic ones`, () => {
      const scene = { ...base, mesh: spec };
      const T = rayCaster(frameOf(scene, { width: SIZE, height: SIZE }, createFrame(Float64Array)));
      const shape = analyticShape(spec);
      let checked = 0;
      for (let py = 0; py < SIZE; py += 3) {
        for (let px = 0; px < SIZE; px += 3) {
          const hit = surfaceAt(T, shape, px, py);
          if (!hit) continue;
          // Back to object space: the eye point by M^-1, the eye normal by M^T (the inverse of M^-T).
          const q = vec4.transformMat4([], [...hit.p, 1], T.inverseModelView);
          const mv = T.frame.modelView;
          const n = [0, 1, 2].map((r) => mv[r * 4] * hit.n[0] + mv[r * 4 + 1] * hit.n[1] + mv[r * 4 + 2] * hit.n[2]);
          expect(vec3.distance(vec3.normalize([], n), normal([], q))).toBeLessThan(1e-9);
          checked++;
        }
      }
      expect(checked).toBeGreaterThan(60);
    });

    it(`${name}: a fine tessellation in Phong, rasterized, draws almost the exact image`, () => {
      const scene = { ...base, mesh: { ...spec, segments: 192, rings: 96, sides: 96 } };
      const size = { width: 96, height: 96 };
      const exact = referenceImage(scene, null, size);
      const phong = referenceImage(scene, null, { ...size, mode: 'phong' });
      expect(exact.method).toBe('raycast');
      const e = errorMeasures(phong, exact);
      // Vertices on the surface, normals averaged to within a fraction of a degree: the
      // difference stays at the 8-bit rounding inside the silhouette.
      expect(e.interior.pixels).toBeGreaterThan(1500);
      expect(e.interior.p99).toBeLessThanOrEqual(1);
      expect(e.interior.max).toBeLessThanOrEqual(3);
    });
  }
});
