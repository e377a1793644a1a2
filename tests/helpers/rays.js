// Rays for the render tests: they locate surface points with gl-matrix geometry, independently
// of the renderer's own matrices and shaders.
import { vec3 } from 'gl-matrix';

// Pixel -> world ray (gl-matrix only): shared with the app's pixel probe.
export { pixelRay } from '../../src/rays.js';

/** The nearest hit of a ray with the sphere |p - c| = r, or null. */
export function hitSphere({ origin, dir }, c, r) {
  const oc = vec3.sub([], origin, c);
  const b = vec3.dot(oc, dir);
  const disc = b * b - (vec3.dot(oc, oc) - r * r);
  if (disc < 0) return null;
  const t = -b - Math.sqrt(disc);
  return t > 0 ? vec3.scaleAndAdd([], origin, dir, t) : null;
}

/** The hit with the plane z = 0, or null. */
export function hitPlaneZ0({ origin, dir }) {
  if (Math.abs(dir[2]) < 1e-12) return null;
  const t = -origin[2] / dir[2];
  return t > 0 ? vec3.scaleAndAdd([], origin, dir, t) : null;
}

/** Barycentric coordinates of the 2D point p (x, y) in triangle a, b, c. */
export function barycentric2(p, a, b, c) {
  const d = (b[1] - c[1]) * (a[0] - c[0]) + (c[0] - b[0]) * (a[1] - c[1]);
  const l0 = ((b[1] - c[1]) * (p[0] - c[0]) + (c[0] - b[0]) * (p[1] - c[1])) / d;
  const l1 = ((c[1] - a[1]) * (p[0] - c[0]) + (a[0] - c[0]) * (p[1] - c[1])) / d;
  return [l0, l1, 1 - l0 - l1];
}
