// The analytic bound on Gouraud's highlight, and the scene that reproduces it.
//
// Gouraud interpolates colours linearly, so no pixel of a triangle is brighter than its
// brightest vertex. Put a Blinn-Phong highlight midway between two vertices Δθ apart on a
// sphere: the normal at either vertex is Δθ/2 from h, so the brightest vertex has
// n . h = cos(Δθ/2), and Gouraud's peak is cos(Δθ/2)^α of the per-fragment peak (1, where n = h
// on the true sphere). On a UV sphere of s segments, adjacent vertices on the equator are
// Δθ = 2π/s apart: s = 16 gives cos(π/16)^32 = 0.54 and cos(π/16)^128 = 0.08. Near the peak,
// cos(x)^α ≈ exp(-α x²/2): the bound depends on α/s² only, so doubling the segments buys four
// times the shininess.
//
// The scene makes the assumptions hold: v is the same everywhere (an orthographic camera far
// away: the shaders' v = normalize(-p) then turns by at most 1/100 rad over the sphere), h is
// fixed (a directional light), and only the specular term lights (ka = kd = 0, ks = Is = 1),
// so a pixel's brightness is the specular term itself. The camera looks down -z at vertex 0 of
// the equator, at (0, 0, 1), and the light comes from the direction of the next equator vertex,
// at azimuth 2π/s: h bisects v and i, so it points at azimuth π/s, midway. The equator
// vertices' averaged normals are exactly radial (the grid around each is symmetric under the
// half turn about it), so the bound is met there, not approximated.
import { readScene } from '../scene/scene.js';

/** cos(Δθ/2)^α with Δθ = 2π / segments: Gouraud's peak over the per-fragment peak. */
export function gouraudPeakBound(segments, alpha) {
  return Math.cos(Math.PI / segments) ** alpha;
}

/**
 * The bound's scene for a sphere of `segments` (a multiple of 4, so that rings = segments / 2
 * is even and the equator is a ring of vertices) and shininess `alpha`. Render it at an odd
 * size (257 x 257, say): vertex 0 then sits exactly on the centre pixel.
 */
export function gouraudBoundScene(segments, alpha, { distance = 100 } = {}) {
  if (!(Number.isInteger(segments) && segments >= 8 && segments % 4 === 0)) throw new RangeError(`gouraudBoundScene: segments must be a multiple of 4, at least 8; got ${segments}`);
  const a = (2 * Math.PI) / segments;
  return readScene({
    mesh: { shape: 'sphere', segments, rings: segments / 2 },
    camera: {
      eye: [0, 0, distance], at: [0, 0, 0], up: [0, 1, 0],
      projection: { type: 'orthographic', left: -1.05, right: 1.05, bottom: -1.05, top: 1.05, near: distance - 2, far: distance + 2 },
    },
    material: { ka: [0, 0, 0], kd: [0, 0, 0], ks: [1, 1, 1], alpha, specular: 'blinn-phong' },
    lights: [{ type: 'directional', direction: [-Math.sin(a), 0, -Math.cos(a)], Id: [0, 0, 0], Is: [1, 1, 1] }],
    background: [0, 0, 0],
  });
}
