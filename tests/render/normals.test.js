// The scene's "normals" entry reaches the GPU: a crease angle makes the cube's faces flat in
// Phong shading (checked against the JS twin with the true face normal at each ray-cast point),
// and the weighting changes what the welded cube's corners look like.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { vec3 } from 'gl-matrix';
import { createHeadlessContext, resizeHeadless, destroyHeadless } from '../../src/headless/headless-gl.js';
import { renderScene } from '../../src/headless/render-figure.js';
import { lighting, clamp01 } from '../../src/shading/lighting.js';
import { readScene } from '../../src/scene/scene.js';
import { pixel } from '../helpers/baseline.js';
import { pixelRay } from '../helpers/rays.js';

const SIZE = 128;
let gl;
beforeAll(() => { gl = createHeadlessContext(SIZE, SIZE); });
afterAll(() => { if (gl) destroyHeadless(gl); });

// Ray against the box [-1, 1]^3 (slab method): the entry point and the face's normal.
function hitBox({ origin: o, dir: d }) {
  let tmin = -Infinity, tmax = Infinity, axis = -1, sign = 0;
  for (let k = 0; k < 3; k++) {
    const t1 = (-1 - o[k]) / d[k], t2 = (1 - o[k]) / d[k];
    const lo = Math.min(t1, t2), hi = Math.max(t1, t2);
    if (lo > tmin) { tmin = lo; axis = k; sign = t1 < t2 ? -1 : 1; }
    tmax = Math.min(tmax, hi);
  }
  if (tmin > tmax || tmin < 0) return null;
  const p = vec3.scaleAndAdd([], o, d, tmin);
  const n = [0, 0, 0];
  n[axis] = sign;
  // Keep off the edges, where coverage and the crease meet.
  const edge = p.filter((x, k) => k !== axis).some((x) => Math.abs(x) > 0.96);
  return edge ? null : { p, n };
}

const cubeScene = (normals) => readScene({
  mesh: { shape: 'cube' },
  normals,
  camera: { eye: [2.5, 2, 3.5], at: [0, 0, 0], up: [0, 1, 0] },
  material: { ka: [0.3, 0.3, 0.3], kd: [0.6, 0.6, 0.6], ks: [0.5, 0.5, 0.5], alpha: 20 },
  lights: [{ type: 'point', position: [2, 3, 4], Ia: [0.1, 0.1, 0.1], Id: [0.8, 0.8, 0.8], Is: [0.6, 0.6, 0.6], attenuation: [1, 0, 0] }],
});

describe('the normals entry of a scene', () => {
  it('with a crease angle, shades every cube face with its own flat normal (Phong, within 1/255)', async () => {
    const scene = cubeScene({ creaseAngle: 30 });
    const image = await renderScene(scene, { width: SIZE, height: SIZE, mode: 'phong', gl });
    let count = 0, worst = 0;
    for (let py = 0; py < SIZE; py += 3) {
      for (let px = 0; px < SIZE; px += 3) {
        const hit = hitBox(pixelRay(scene, SIZE, SIZE, px, py));
        if (!hit) continue;
        const v = vec3.normalize([], vec3.sub([], scene.camera.eye, hit.p));
        const want = clamp01([], lighting([], scene.lights, scene.material, hit.p, hit.n, v));
        const got = pixel(image, px, py);
        worst = Math.max(worst, ...[0, 1, 2].map((k) => Math.abs(got[k] - want[k])));
        count++;
      }
    }
    expect(count).toBeGreaterThan(300);
    expect(worst).toBeLessThanOrEqual(1 / 255);
  });

  it('without one, the welded cube is shaded smooth across its edges: far from the flat faces', async () => {
    const creased = await renderScene(cubeScene({ creaseAngle: 30 }), { width: SIZE, height: SIZE, mode: 'phong', gl });
    const welded = await renderScene(cubeScene({}), { width: SIZE, height: SIZE, mode: 'phong', gl });
    let differ = 0;
    for (let i = 0; i < creased.data.length; i += 4) if (Math.abs(creased.data[i] - welded.data[i]) > 10) differ++;
    expect(differ).toBeGreaterThan(1000);
  });

  it("with angle weights, the welded cube's corner normal is its diagonal: the corner facing the light gets the full kd Id", async () => {
    // Eye and light on the (1, 1, 1) diagonal: the corner (1, 1, 1) projects to the centre of
    // the image and, with its normal along the diagonal, is lit at cos theta = 1: kd Id = 0.7.
    // Unweighted, the corner's normal is 19.47 or 15.79 degrees off (2,1,1 or 2,2,1 triangles
    // per face), so cos theta <= cos(15.79 deg) and the corner is at most 0.7 * 0.962.
    const diag = (weighting) => readScene({
      mesh: { shape: 'cube' }, normals: { weighting },
      camera: { eye: [3, 3, 3], at: [0, 0, 0], up: [0, 1, 0] },
      material: { ka: [0, 0, 0], kd: [0.7, 0.7, 0.7], ks: [0, 0, 0], alpha: 1 },
      lights: [{ type: 'directional', direction: [-1, -1, -1], Id: [1, 1, 1], Is: [0, 0, 0] }],
    });
    const S = 129; // odd: one pixel centre sits exactly on the projected corner
    resizeHeadless(gl, S, S);
    const centre = async (weighting) => pixel(await renderScene(diag(weighting), { width: S, height: S, mode: 'gouraud', gl }), 64, 64)[0];
    expect(Math.abs((await centre('angle')) - 0.7)).toBeLessThanOrEqual(1.5 / 255);
    expect(Math.abs((await centre('max')) - 0.7)).toBeLessThanOrEqual(1.5 / 255);
    expect(await centre('unweighted')).toBeLessThanOrEqual(0.7 * Math.cos((15.79 * Math.PI) / 180) + 1 / 255);
  });
});
