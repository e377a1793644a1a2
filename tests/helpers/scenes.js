// Seeded random scenes for the tests that hold one part of the pipeline against another on
// scenes nobody chose: every light type (up to the limit), non-uniform and mirroring scales,
// both specular models, a matte material now and then, perspective and orthographic cameras.
import { readScene } from '../../src/scene/scene.js';

/** A random scene from `rand` (tests/helpers/rng.js): the same seed, the same scene. */
export function randomScene(rand) {
  const r = (a, b) => a + (b - a) * rand();
  const v3 = (a, b) => [r(a, b), r(a, b), r(a, b)];
  const types = ['ambient', 'point', 'spot', 'directional'];
  const lights = Array.from({ length: 1 + Math.floor(rand() * 8) }, () => {
    const type = types[Math.floor(rand() * 4)];
    if (type === 'ambient') return { type, Ia: v3(0, 0.3) };
    const L = { type, Id: v3(0, 1), Is: v3(0, 1) };
    if (type !== 'directional') { L.Ia = v3(0, 0.2); L.position = v3(-4, 4); L.attenuation = rand() < 0.3 ? [1, 0, 0] : [r(0.5, 1), r(0, 0.5), r(0, 0.5)]; }
    if (type !== 'point') L.direction = v3(-1, 1);
    if (type === 'spot') { L.exponent = r(0, 40); L.cutoff = r(5, 90); }
    return L;
  });
  return readScene({
    transform: { scale: [r(0.3, 2), r(0.3, 2), rand() < 0.2 ? -1 : r(0.3, 2)], rotate: v3(-180, 180), translate: v3(-1, 1) },
    camera: {
      eye: [r(-5, 5), r(-5, 5), r(3, 6)], at: v3(-0.5, 0.5), up: [r(-0.3, 0.3), 1, r(-0.3, 0.3)],
      projection: rand() < 0.3 ? { type: 'orthographic', left: -2, right: 2, bottom: -1.5, top: 1.5, near: 0.1, far: 50 } : { type: 'perspective', fovy: r(20, 70), near: 0.1, far: 50 },
    },
    material: { specular: rand() < 0.5 ? 'phong' : 'blinn-phong', alpha: r(1, 100), ks: rand() < 0.15 ? [0, 0, 0] : v3(0, 1) },
    lights,
  });
}
