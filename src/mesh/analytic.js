// The shapes whose true normal is known in closed form, and that normal as a function of the
// position: what the vertex normals of a tessellation are measured against (normal-error.js).
// The function is normalAt(x, y, z, out) -> out (out last, as everywhere in src/), so a caller
// can run it over a mesh without allocating.
import { torusNormal } from './torus.js';
import { ellipsoidNormal, ELLIPSOID_RADII } from './ellipsoid.js';

/** The unit sphere's (any radius, centred at the origin) normal: p / |p|. */
export function sphereNormal(x, y, z, out = [0, 0, 0]) {
  const len = Math.hypot(x, y, z);
  out[0] = x / len; out[1] = y / len; out[2] = z / len;
  return out;
}

/**
 * normalAt(x, y, z, out) for a shape spec with the generators' parameter names, or null for
 * a shape with no closed-form normal (cube edges, teapot, bunny, OBJ files):
 * { shape: 'sphere' } (and 'tetrasphere', the textbook's subdivided tetrahedron on the unit
 * sphere), { shape: 'torus', radius }, { shape: 'ellipsoid', radii }.
 */
export function analyticNormal(spec) {
  switch (spec?.shape) {
    case 'sphere': case 'tetrasphere': return sphereNormal;
    case 'torus': {
      const radius = spec.radius ?? 1;
      return (x, y, z, out) => torusNormal(x, y, z, radius, out);
    }
    case 'ellipsoid': {
      const radii = spec.radii ?? ELLIPSOID_RADII;
      return (x, y, z, out) => ellipsoidNormal(x, y, z, radii, out);
    }
    default: return null;
  }
}
