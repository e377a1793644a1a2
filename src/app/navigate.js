// The camera moves the app makes, as pure functions of the camera and the mesh's bounding
// sphere: framing a new mesh, zooming within limits, panning, keyboard orbit. Each returns a
// new camera object (the store's state is never edited in place).
import { vec3 } from 'gl-matrix';
import { boundingSphere } from '../mesh/bounds.js';
import { modelOf, orbitEye } from './engine.js';

// Zoom stops with the eye this far outside the bounding sphere (a fraction of its radius), and
// at this many radii from its centre.
export const ZOOM_MIN_MARGIN = 0.05;
export const ZOOM_MAX_RADII = 20;
// Framing: the bounding sphere fills this fraction of the vertical field of view.
const FRAME_FILL = 0.9;

/** The object-space bounding sphere { center, radius } of a position array; radius 1 when empty. */
export function boundsOf(positions) {
  const { center, radius } = boundingSphere(positions);
  return positions.length ? { center, radius: radius || 1 } : { center: [0, 0, 0], radius: 1 };
}

/** The bounding sphere in world space under the scene's model transform (radius by the largest scale). */
export function worldBounds(bounds, transform) {
  const M = modelOf(transform);
  const center = vec3.transformMat4([0, 0, 0], bounds.center, M);
  const s = Math.max(...transform.scale.map(Math.abs));
  return { center, radius: bounds.radius * s };
}

const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const len = (a) => Math.hypot(a[0], a[1], a[2]);

/** The camera looking at the bounding sphere from its present direction, the sphere filling the view. */
export function frameCamera(camera, wb) {
  let dir = sub(camera.eye, camera.at);
  const l = len(dir);
  dir = l > 0 ? dir.map((x) => x / l) : [0, 0, 1];
  const p = camera.projection;
  if (p.type === 'orthographic') {
    const half = (wb.radius / FRAME_FILL);
    const aspect = (p.right - p.left) / (p.top - p.bottom);
    const d = 3 * wb.radius;
    return {
      ...camera,
      at: [...wb.center], eye: wb.center.map((c, k) => c + d * dir[k]),
      projection: { ...p, left: -half * aspect, right: half * aspect, bottom: -half, top: half, near: Math.min(p.near, d - 2 * wb.radius), far: Math.max(p.far, d + 2 * wb.radius) },
    };
  }
  const halfFov = (p.fovy * Math.PI) / 360;
  const d = Math.max(wb.radius / Math.sin(halfFov * FRAME_FILL), wb.radius * (1 + 2 * ZOOM_MIN_MARGIN) + p.near);
  return { ...camera, at: [...wb.center], eye: wb.center.map((c, k) => c + d * dir[k]) };
}

/** The distances from the bounding sphere's centre the eye may take: { min, max }. */
export function zoomLimits(wb, camera) {
  return { min: wb.radius * (1 + ZOOM_MIN_MARGIN) + camera.projection.near, max: wb.radius * ZOOM_MAX_RADII };
}

/**
 * The camera moved along its view line by `factor` (< 1: closer), the eye kept between the
 * limits of zoomLimits (measured from the bounding sphere's centre, so a panned camera stops
 * too). Returns { camera, limit: null | 'near' | 'far' }.
 */
export function zoomCamera(camera, factor, wb) {
  const { min, max } = zoomLimits(wb, camera);
  const off = sub(camera.eye, camera.at);
  const d = len(off);
  const u = off.map((x) => x / d);
  const w = sub(camera.at, wb.center);
  // |w + u t| = r  <=>  t^2 + 2 (u.w) t + |w|^2 - r^2 = 0: the larger root is the eye's side.
  const b = vec3.dot(u, w), c0 = vec3.dot(w, w);
  const root = (r) => { const disc = b * b - c0 + r * r; return disc >= 0 ? -b + Math.sqrt(disc) : null; };
  const tMax = root(max) ?? d;
  const tMin = Math.max(root(min) ?? 0, 1e-3 * wb.radius);
  let t = d * factor, limit = null;
  if (t >= tMax) { t = tMax; limit = 'far'; }
  if (t <= tMin) { t = tMin; limit = 'near'; }
  return { camera: { ...camera, eye: camera.at.map((a, k) => a + u[k] * t) }, limit };
}

/** The camera orbited about `at`. */
export function orbitCamera(camera, azimuth, elevation) {
  return { ...camera, eye: orbitEye(camera, azimuth, elevation) };
}

/**
 * The camera panned by (dx, dy) pixels of a view `height` pixels tall: eye and `at` move together
 * in the view plane, so the point under the fingers stays under them (at the depth of `at`).
 */
export function panCamera(camera, dx, dy, height) {
  const back = sub(camera.eye, camera.at);
  const d = len(back);
  const n = back.map((x) => x / d);
  const right = vec3.normalize([0, 0, 0], vec3.cross([0, 0, 0], camera.up, n));
  const up = vec3.cross([0, 0, 0], n, right);
  const p = camera.projection;
  const worldPerPixel = p.type === 'orthographic' ? (p.top - p.bottom) / height : (2 * d * Math.tan((p.fovy * Math.PI) / 360)) / height;
  const move = [0, 1, 2].map((k) => (-dx * right[k] + dy * up[k]) * worldPerPixel);
  return { ...camera, eye: camera.eye.map((x, k) => x + move[k]), at: camera.at.map((x, k) => x + move[k]) };
}
