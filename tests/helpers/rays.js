// Rays for the tests: they locate surface points with gl-matrix geometry (its own lookAt,
// perspective and ortho, inverted in float64), independently of the lab's own matrices
// (src/camera/camera.js, src/shading/frame.js) and shaders.
import { mat4, vec3, vec4 } from 'gl-matrix';

/**
 * Pixel -> world-space ray for a scene's camera, from gl-matrix alone. (px, py) in pixels with
 * row 0 at the top; the ray passes through the pixel's centre. { origin (on the near plane),
 * dir (unit), far }.
 */
export function pixelRay(scene, width, height, px, py) {
  const { eye, at, up, projection: p } = scene.camera;
  const M = () => new Float64Array(16);
  const view = mat4.lookAt(M(), eye, at, up);
  const proj = p.type === 'orthographic'
    ? mat4.ortho(M(), p.left, p.right, p.bottom, p.top, p.near, p.far)
    : mat4.perspective(M(), (p.fovy * Math.PI) / 180, width / height, p.near, p.far);
  const inv = mat4.invert(M(), mat4.multiply(M(), proj, view));
  const x = ((px + 0.5) / width) * 2 - 1;
  const y = 1 - ((py + 0.5) / height) * 2;
  const unproject = (z) => {
    const q = vec4.transformMat4([], [x, y, z, 1], inv);
    return [q[0] / q[3], q[1] / q[3], q[2] / q[3]];
  };
  const origin = unproject(-1);
  const far = unproject(1);
  const dir = vec3.normalize([], vec3.sub([], far, origin));
  return { origin, dir, far };
}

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
