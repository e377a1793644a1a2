// The analytic bound on Gouraud's highlight, cos(Δθ/2)^α of the per-fragment peak for vertices
// Δθ apart (no pixel of a triangle is brighter than its brightest vertex), and the scene that
// meets it exactly: an orthographic camera far away, a directional light whose h bisects two
// equator vertices, only the specular term lit. The derivation is docs/accuracy.md, §4.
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
