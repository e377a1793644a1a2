// A torus around the y axis (the sphere's axis): a tube of radius `tube` swept around the
// circle of radius `radius` in the xz plane. `segments` steps around the y axis, `sides`
// around the tube. Welded: no seam, (segments * sides) vertices, every one shared by six
// triangles, counter-clockwise seen from outside.
//
// Its analytic normal needs only the major radius: the nearest point of the centre circle to
// p is c = radius * (px, 0, pz) / |(px, 0, pz)|, and n = (p - c) / |p - c|.

export function torus({ radius = 1, tube = 0.25, segments = 48, sides = 24 } = {}) {
  if (!Number.isInteger(segments) || segments < 3) throw new RangeError(`torus: segments must be an integer >= 3, got ${segments}`);
  if (!Number.isInteger(sides) || sides < 3) throw new RangeError(`torus: sides must be an integer >= 3, got ${sides}`);
  if (!(tube > 0) || !(radius > tube) || !Number.isFinite(radius)) {
    throw new RangeError(`torus: need 0 < tube < radius (a ring torus), got radius ${radius}, tube ${tube}`);
  }
  const positions = new Float32Array(segments * sides * 3);
  for (let i = 0; i < segments; i++) {
    const phi = (2 * Math.PI * i) / segments; // azimuth, from +z towards +x as in sphere.js
    const rx = Math.sin(phi), rz = Math.cos(phi);
    for (let j = 0; j < sides; j++) {
      const theta = (2 * Math.PI * j) / sides; // around the tube, from the outside towards +y
      const r = radius + tube * Math.cos(theta);
      const o = (i * sides + j) * 3;
      positions[o] = r * rx;
      positions[o + 1] = tube * Math.sin(theta);
      positions[o + 2] = r * rz;
    }
  }
  const cells = new Uint32Array(segments * sides * 6);
  const id = (i, j) => (i % segments) * sides + (j % sides);
  let c = 0;
  for (let i = 0; i < segments; i++) {
    for (let j = 0; j < sides; j++) {
      // Going +i turns around y (at +z, towards +x), going +j turns around the tube (on the
      // outside, upwards): (+x) x (+y) = +z, out of the tube there, so a b d and a d e run
      // counter-clockwise seen from outside.
      const a = id(i, j), b = id(i + 1, j), d = id(i + 1, j + 1), e = id(i, j + 1);
      cells[c++] = a; cells[c++] = b; cells[c++] = d;
      cells[c++] = a; cells[c++] = d; cells[c++] = e;
    }
  }
  return { positions, cells };
}

/** The unit normal of the torus of major radius `radius` (about y) at the point (x, y, z). */
export function torusNormal(x, y, z, radius = 1, out = [0, 0, 0]) {
  const rho = Math.hypot(x, z);
  const cx = rho > 0 ? (radius * x) / rho : 0, cz = rho > 0 ? (radius * z) / rho : 0;
  const dx = x - cx, dz = z - cz;
  const len = Math.hypot(dx, y, dz);
  out[0] = dx / len; out[1] = y / len; out[2] = dz / len;
  return out;
}
