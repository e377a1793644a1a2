// referenceImage: the image a renderer should produce for a scene ('exact': ray-cast where the
// mesh entry is an analytic shape, else the mesh rasterized with per-fragment lighting and h
// formed per fragment, nothing interpolated but what a mesh defines no better: position and
// normal), and the images the GPU's modes produce ('flat', 'gouraud', 'phong', 'blinn-phong':
// Phong interpolating h, as phong.vert does), computed in JavaScript (docs/accuracy.md, §1).
import { sphere } from '../mesh/sphere.js';
import { ellipsoid } from '../mesh/ellipsoid.js';
import { torus } from '../mesh/torus.js';
import { fitUnitSphere } from '../mesh/fit.js';
import { analyticShape, raycast } from './raycast.js';
import { rasterize } from './rasterize.js';
import { NO_PITFALLS } from '../shading/program-features.js';

const REFERENCE_MODES = Object.freeze(['exact', 'flat', 'gouraud', 'phong', 'blinn-phong']);

// The tessellated mesh of an analytic shape, made from its mesh entry with the generators'
// own defaults (synchronously; loadMesh is async).
const GENERATORS = {
  sphere: (s) => sphere({ segments: s.segments ?? 32, rings: s.rings ?? 16, radius: s.radius ?? 1 }),
  ellipsoid: (s) => ellipsoid({ radii: s.radii, segments: s.segments, rings: s.rings }),
  torus: (s) => torus({ radius: s.radius, tube: s.tube, segments: s.segments, sides: s.sides }),
};
function meshOf(spec) {
  const make = spec && GENERATORS[spec.shape];
  if (!make) throw new Error(`referenceImage: the mesh entry ${JSON.stringify(spec)} needs its mesh passed in`);
  const m = make(spec);
  return spec.fit ? fitUnitSphere(m) : m;
}

/**
 * The reference image of `scene` at width x height (see above), with `mesh` the scene's mesh
 * ({ positions, cells }, as loadMesh gives it; may be null for an analytic shape). Returns an
 * image { width, height, data, color, coverage } (reference-image.js) and `method`: 'raycast' or
 * 'rasterize'. `pitfalls` (program-features.js) are honoured as the GPU's program has them.
 */
export function referenceImage(scene, mesh, { width, height, mode = 'exact', precision = 'float64', subpixelBits, pitfalls = scene.pitfalls ?? NO_PITFALLS } = {}) {
  if (!REFERENCE_MODES.includes(mode)) throw new RangeError(`referenceImage: mode must be one of ${REFERENCE_MODES.join(', ')}, got "${mode}"`);
  if (!(width > 0 && height > 0)) throw new RangeError('referenceImage: width and height are required');
  if (mode === 'exact') {
    const shape = analyticShape(scene.mesh);
    if (shape) return { ...raycast(scene, { width, height, precision, shape, pitfalls }), method: 'raycast' };
    if (!mesh) throw new Error('referenceImage: a mesh without an analytic surface must be passed in');
    return { ...rasterize(scene, mesh, { width, height, mode: 'phong', precision, halfway: 'fragment', subpixelBits, pitfalls }), method: 'rasterize' };
  }
  let s = scene;
  let m = mode;
  if (mode === 'blinn-phong') {
    s = { ...scene, material: { ...scene.material, specular: 'blinn-phong' } };
    m = 'phong';
  }
  return { ...rasterize(s, mesh ?? meshOf(scene.mesh), { width, height, mode: m, precision, subpixelBits, pitfalls }), method: 'rasterize' };
}
