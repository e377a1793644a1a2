// An ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1: the UV sphere (sphere.js: poles on y, welded,
// counter-clockwise from outside) scaled by the radii [a, b, c]. A positive scale keeps the
// winding, and the scaled vertices lie exactly on the ellipsoid (up to float32).
//
// Its analytic normal is the gradient of the implicit function, (x/a^2, y/b^2, z/c^2),
// normalized. Unlike the sphere's, it is not p/|p|: the error against it shows how the
// weightings cope with triangles that are stretched, which a sphere never has.
import { sphere } from './sphere.js';

/** The default radii (x, y, z): the lab's squashed sphere. */
export const ELLIPSOID_RADII = Object.freeze([1, 0.75, 0.5]);

export function ellipsoid({ radii = ELLIPSOID_RADII, segments = 32, rings = 16 } = {}) {
  if (!Array.isArray(radii) || radii.length !== 3 || !radii.every((r) => r > 0 && Number.isFinite(r))) {
    throw new RangeError(`ellipsoid: radii must be three positive numbers, got ${JSON.stringify(radii)}`);
  }
  const m = sphere({ segments, rings });
  const P = m.positions;
  for (let i = 0; i < P.length; i += 3) {
    P[i] *= radii[0]; P[i + 1] *= radii[1]; P[i + 2] *= radii[2];
  }
  return m;
}

/** The unit normal of the ellipsoid with these radii at the point (x, y, z). */
export function ellipsoidNormal(x, y, z, radii = [1, 1, 1], out = [0, 0, 0]) {
  const nx = x / (radii[0] * radii[0]), ny = y / (radii[1] * radii[1]), nz = z / (radii[2] * radii[2]);
  const len = Math.hypot(nx, ny, nz);
  out[0] = nx / len; out[1] = ny / len; out[2] = nz / len;
  return out;
}
