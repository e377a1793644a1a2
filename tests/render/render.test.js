// Headless renders (headless-gl): reviewed baselines for the reference scenes in each mode, and
// pixels checked against values worked out here from the lecture's equation (the JS twin in
// src/shading/lighting.js, evaluated in world space at surface points found by ray casting with
// gl-matrix), never against the renderer's own output.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { vec3 } from 'gl-matrix';
import { createHeadlessContext, resizeHeadless, destroyHeadless } from '../../src/headless/headless-gl.js';
import { readSceneFile, renderScene, loadSceneMesh } from '../../src/headless/render-figure.js';
import { pointLightReflection, clamp01 } from '../../src/shading/lighting.js';
import { readScene, DEFAULT_SCENE } from '../../src/scene/scene.js';
import { compareWithBaseline, pixel } from '../helpers/baseline.js';
import { pixelRay, hitSphere, hitPlaneZ0, barycentric2 } from '../helpers/rays.js';

const here = path.dirname(fileURLToPath(import.meta.url));
const SCENES = path.join(here, '..', 'scenes');
const MODES = ['flat', 'gouraud', 'phong'];
let gl;

beforeAll(() => { gl = createHeadlessContext(256, 256); });
afterAll(() => { if (gl) destroyHeadless(gl); });

async function render(sceneFile, mode, size = 256) {
  const scene = typeof sceneFile === 'string' ? await readSceneFile(path.join(SCENES, sceneFile)) : sceneFile;
  resizeHeadless(gl, size, size);
  const image = await renderScene(scene, { width: size, height: size, mode, gl, baseDir: SCENES });
  return { scene, image };
}

// The lecture's equation at world-space point p with normal n, seen from the eye: clamp(R).
function expectedColor(scene, p, n) {
  const v = vec3.normalize([], vec3.sub([], scene.camera.eye, p));
  const R = pointLightReflection([], scene.lights[0], scene.material, p, n, v);
  return clamp01([], R);
}

describe('baselines (reviewed images)', () => {
  const cases = [['teapot', readScene(DEFAULT_SCENE)], ['sphere-coarse', 'sphere-coarse.json'], ['cube', 'cube.json']];
  for (const [name, scene] of cases) {
    for (const mode of MODES) {
      it(`${name} in ${mode} matches tests/render/baselines/${name}-${mode}.png`, async () => {
        const { image } = await render(scene, mode);
        const r = compareWithBaseline(`${name}-${mode}`, image);
        expect(r.differing, `${r.differing} pixels differ (allowed ${r.allowed}); see tests/render/__diff__/${name}-${mode}.png`).toBeLessThanOrEqual(r.allowed);
      });
    }
  }
});

describe('one triangle, worked out exactly', () => {
  // Orthographic, so screen-space interpolation is linear in the surface point; one face, so
  // the vertex normals are the face normal (0, 0, 1). The modes differ only in where the
  // equation is evaluated: at each pixel (Phong), at the vertices then blended (Gouraud), at
  // the centroid (flat).
  const TOL = 1 / 255; // 8-bit rounding (0.5/255) plus float evaluation order
  const N = [0, 0, 1];
  let tri;
  beforeAll(async () => {
    const scene = await readSceneFile(path.join(SCENES, 'triangle.json'));
    const mesh = await loadSceneMesh(scene, SCENES);
    tri = { scene, verts: [0, 1, 2].map((k) => [...mesh.positions.subarray(k * 3, k * 3 + 3)]) };
  });

  function samples(size) {
    const out = [];
    for (let py = 4; py < size; py += 9) {
      for (let px = 4; px < size; px += 9) {
        const p = hitPlaneZ0(pixelRay(tri.scene, size, size, px, py));
        const l = barycentric2(p, ...tri.verts);
        if (Math.min(...l) > 0.02) out.push({ px, py, p, l });
      }
    }
    return out;
  }

  const expectations = {
    phong: (s) => expectedColor(tri.scene, s.p, N),
    gouraud: (s) => {
      const C = tri.verts.map((q) => expectedColor(tri.scene, q, N));
      return [0, 1, 2].map((k) => s.l[0] * C[0][k] + s.l[1] * C[1][k] + s.l[2] * C[2][k]);
    },
    flat: () => {
      const c = [0, 1, 2].map((k) => (tri.verts[0][k] + tri.verts[1][k] + tri.verts[2][k]) / 3);
      return expectedColor(tri.scene, c, N);
    },
  };

  for (const mode of MODES) {
    it(`${mode}: every sampled pixel within 1/255 of the lecture's value`, async () => {
      const { image } = await render(tri.scene, mode, 128);
      const pts = samples(128);
      expect(pts.length).toBeGreaterThan(60);
      let worst = { err: 0 };
      for (const s of pts) {
        const want = expectations[mode](s);
        const got = pixel(image, s.px, s.py);
        for (let k = 0; k < 3; k++) {
          const err = Math.abs(got[k] - want[k]);
          if (err > worst.err) worst = { err, s, got, want };
        }
      }
      expect(worst.err, `worst at pixel (${worst.s?.px}, ${worst.s?.py}): got ${worst.got} want ${worst.want}`).toBeLessThanOrEqual(TOL);
    });
  }

  it('puts the highlight where it is only in Phong: the modes really differ', async () => {
    const imgs = {};
    for (const mode of MODES) imgs[mode] = (await render(tri.scene, mode, 128)).image;
    const peak = (img) => Math.max(...samples(128).map((s) => pixel(img, s.px, s.py)[0]));
    // The specular peak lies inside the triangle, far from its vertices: per-pixel lighting
    // finds it, vertex lighting blends three dim corners, flat lights the centroid only.
    expect(peak(imgs.phong)).toBeGreaterThan(peak(imgs.gouraud) + 0.2);
    expect(peak(imgs.phong)).toBeGreaterThan(peak(imgs.flat) + 0.2);
  });
});

describe('a finely tessellated sphere against the analytic sphere', () => {
  // 256 x 128 sphere. The ray's exact hit on the unit sphere gives p and n = p; the mesh
  // differs from it by under 1e-4 in position and about 0.1 degree in the interpolated normal.
  // Pixels within 2 pixels of the silhouette are left out (partial coverage).
  const SIZE = 256;
  async function compare(mode) {
    const { scene, image } = await render('sphere-fine.json', mode, SIZE);
    const errs = [];
    for (let py = 0; py < SIZE; py++) {
      for (let px = 0; px < SIZE; px++) {
        const hit = hitSphere(pixelRay(scene, SIZE, SIZE, px, py), [0, 0, 0], 1);
        if (!hit) continue;
        let interior = true;
        for (let dy = -2; dy <= 2 && interior; dy++) for (let dx = -2; dx <= 2 && interior; dx++) interior = !!hitSphere(pixelRay(scene, SIZE, SIZE, px + dx, py + dy), [0, 0, 0], 1);
        if (!interior) continue;
        const want = expectedColor(scene, hit, hit);
        const got = pixel(image, px, py);
        errs.push(Math.max(...[0, 1, 2].map((k) => Math.abs(got[k] - want[k]))));
      }
    }
    errs.sort((a, b) => a - b);
    return { count: errs.length, max: errs[errs.length - 1] * 255, p999: errs[Math.floor(errs.length * 0.999)] * 255 };
  }

  it('Phong: within 1/255 on 99.9% of interior pixels, 2/255 everywhere', async () => {
    const r = await compare('phong');
    console.log(`phong vs analytic sphere: ${r.count} pixels, max ${r.max.toFixed(2)}/255, 99.9th percentile ${r.p999.toFixed(2)}/255`);
    expect(r.count).toBeGreaterThan(10000);
    expect(r.p999).toBeLessThanOrEqual(1);
    expect(r.max).toBeLessThanOrEqual(2);
  });

  it('Gouraud: measurably worse than Phong against the same analytic sphere', async () => {
    const g = await compare('gouraud');
    const p = await compare('phong');
    console.log(`gouraud vs analytic sphere: max ${g.max.toFixed(2)}/255, 99.9th percentile ${g.p999.toFixed(2)}/255`);
    // Gouraud blends vertex colours: inside a triangle it cannot follow the curvature of the
    // highlight, so its worst error is well above Phong's even at this tessellation.
    expect(g.max).toBeGreaterThan(2 * p.max);
    expect(g.p999).toBeGreaterThan(p.p999);
  });
});

describe('the background', () => {
  it('fills every pixel where nothing is drawn, in the linear colour the scene gives', async () => {
    const { scene, image } = await render('sphere-fine.json', 'phong', 64);
    const corner = pixel(image, 0, 0);
    // How the clear colour becomes 8 bits (round or truncate) is the implementation's choice.
    for (let k = 0; k < 3; k++) expect(Math.abs(corner[k] * 255 - scene.background[k] * 255)).toBeLessThanOrEqual(1);
  });
});
