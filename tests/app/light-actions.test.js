// New lights (src/app/light-actions.js newLight): placed in view and apart, in front of the eye,
// outside the mesh and not hidden by it, each in its own tint, aimed at the mesh — checked with
// gl-matrix's own projection, not the app's.
import { describe, it, expect } from 'vitest';
import { mat4, vec4 } from 'gl-matrix';
import { newLight } from '../../src/app/light-actions.js';
import { readScene } from '../../src/scene/scene.js';
import { MAX_LIGHTS } from '../../src/shading/program-features.js';

const rad = (d) => (d * Math.PI) / 180;
const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

/** Where world point p falls in the camera's view (gl-matrix): normalized device x, y, and the eye-space depth. */
function ndc(camera, p, aspect = 1) {
  const V = mat4.lookAt([], camera.eye, camera.at, camera.up);
  const pr = camera.projection;
  const P = pr.type === 'perspective' ? mat4.perspective([], rad(pr.fovy), aspect, pr.near, pr.far) : mat4.ortho([], pr.left, pr.right, pr.bottom, pr.top, pr.near, pr.far);
  const e = vec4.transformMat4([], [...p, 1], V);
  const c = vec4.transformMat4([], e, P);
  return { x: c[0] / c[3], y: c[1] / c[3], depth: -e[2] };
}

/** Is p hidden from the eye behind the sphere wb? */
function hiddenBehind(eye, p, wb) {
  const d = dist(eye, p), u = p.map((x, k) => (x - eye[k]) / d);
  const w = eye.map((x, k) => x - wb.center[k]);
  const b = u[0] * w[0] + u[1] * w[1] + u[2] * w[2], c = w[0] * w[0] + w[1] * w[1] + w[2] * w[2] - wb.radius * wb.radius;
  const disc = b * b - c;
  return disc > 0 && -b - Math.sqrt(disc) < d;
}

describe('newLight', () => {
  const cameras = [
    { eye: [0, 0, 3], at: [0, 0, 0], up: [0, 1, 0] },
    { eye: [4, 3, -5], at: [0.5, 0, 0], up: [0, 1, 0] },
    { eye: [0, 0.35, 1.5], at: [0, 0, -1], up: [0, 1, 0] }, // the teapot's: close to the mesh
    { eye: [0, 0, 40], at: [0, 0, 0], up: [0, 1, 0], projection: { type: 'perspective', fovy: 10, near: 1, far: 100 } },
  ];

  it('places each new light in view, in front of the eye, outside the mesh and not hidden by it', () => {
    for (const camera of cameras) {
      for (const wb of [{ center: [0, 0, 0], radius: 1 }, { center: [0, 0, -1], radius: 1 }]) {
        let scene = readScene({ camera, lights: [] });
        if (dist(camera.eye, wb.center) < 1.2 * wb.radius) continue;
        for (let k = 0; k < MAX_LIGHTS; k++) {
          const type = ['point', 'spot', 'directional'][k % 3];
          const L = newLight(type, scene, wb);
          scene = readScene({ ...scene, lights: [...scene.lights, L] }); // a light the reader accepts
          const label = `${JSON.stringify(camera.eye)} light ${k} (${type})`;
          if (type === 'directional') continue;
          const q = ndc(scene.camera, L.position);
          expect(Math.abs(q.x), label).toBeLessThan(0.95);
          expect(Math.abs(q.y), label).toBeLessThan(0.95);
          expect(q.depth, label).toBeGreaterThan(scene.camera.projection.near);
          expect(dist(L.position, wb.center), label).toBeGreaterThan(wb.radius);
          expect(hiddenBehind(camera.eye, L.position, wb), label).toBe(false);
        }
      }
    }
  });

  it('keeps every new light apart from the lights already there, as the eye sees them, each in its own tint', () => {
    const angle = (eye, a, b) => {
      const u = a.map((x, k) => x - eye[k]), v = b.map((x, k) => x - eye[k]);
      return (Math.acos(Math.min(1, (u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) / (Math.hypot(...u) * Math.hypot(...v)))) * 180) / Math.PI;
    };
    for (const camera of cameras) {
      const wb = { center: camera.at, radius: 1 };
      let scene = readScene({ camera, lights: [{ type: 'ambient' }] });
      const tints = [];
      for (let k = 1; k < MAX_LIGHTS; k++) {
        const L = newLight('point', scene, wb);
        const others = scene.lights.filter((o) => o.position);
        // Half a radius apart while the ring around the view axis has room (the first two, with
        // the eye three radii away or more)...
        if (k <= 2 && dist(camera.eye, wb.center) >= 3 * wb.radius) for (const o of others) expect(dist(L.position, o.position), `light ${k}`).toBeGreaterThanOrEqual(0.5 * wb.radius);
        // ... and never on top of another: a tenth of the field of view apart seen from the eye.
        for (const o of others) expect(angle(camera.eye, L.position, o.position), `${JSON.stringify(camera.eye)} light ${k}`).toBeGreaterThan(0.1 * scene.camera.projection.fovy);
        tints.push(L.Id.join());
        scene = { ...scene, lights: [...scene.lights, L] };
      }
      expect(new Set(tints).size).toBe(MAX_LIGHTS - 1);
    }
    // A light already standing where the first new one would go: the new one goes elsewhere.
    const wb = { center: [0, 0, 0], radius: 1 };
    const first = newLight('point', readScene({ lights: [] }), wb);
    const moved = newLight('point', readScene({ lights: [{ type: 'directional', direction: [0, 0, -1] }, { type: 'point', position: first.position }] }), wb);
    expect(dist(moved.position, first.position)).toBeGreaterThanOrEqual(0.5);
  });

  it('aims spot and directional lights at the mesh, spots with a cone that reaches it', () => {
    const wb = { center: [0.5, -0.5, 0], radius: 1 };
    const scene = readScene({ camera: { eye: [1, 2, 5], at: [0.5, -0.5, 0], up: [0, 1, 0] }, lights: [] });
    const spot = newLight('spot', scene, wb);
    const toMesh = wb.center.map((c, k) => c - spot.position[k]);
    const cos = (a, b) => (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (Math.hypot(...a) * Math.hypot(...b));
    expect(cos(spot.direction, toMesh)).toBeCloseTo(1, 5);
    expect(Math.asin(wb.radius / Math.hypot(...toMesh))).toBeLessThan(rad(spot.cutoff) + rad(45)); // the cone meets the sphere
    expect(rad(spot.cutoff)).toBeGreaterThan(0);
    const dir = newLight('directional', scene, wb);
    expect(cos(dir.direction, wb.center.map((c, k) => c - spot.position[k]))).toBeGreaterThan(0.9);
    expect(newLight('ambient', scene, wb)).toEqual({ type: 'ambient', Ia: [0.1, 0.1, 0.1] });
  });
});