// Every light type in every shading mode, on the single triangle of tests/scenes/triangle.json
// where each mode can be worked out exactly: the GPU's pixels against the JS twin of the
// equation (src/lighting.js) evaluated in world space at ray-cast surface points.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { vec3 } from 'gl-matrix';
import { createHeadlessContext, resizeHeadless, destroyHeadless } from '../../src/node/headless.js';
import { readSceneFile, renderScene, loadSceneMesh } from '../../src/node/render.js';
import { lighting, incidence, halfway, phongReflection, clamp01 } from '../../src/lighting.js';
import { readScene } from '../../src/scene.js';
import { pixel } from '../helpers/baseline.js';
import { pixelRay, hitPlaneZ0, barycentric2 } from '../helpers/rays.js';
import { LIGHTS } from '../helpers/lights.js';

const here = path.dirname(fileURLToPath(import.meta.url));
const SCENES = path.join(here, '..', 'scenes');
const SIZE = 128;
const TOL = 1 / 255;
const N = [0, 0, 1];
let gl, base, verts, mesh;

beforeAll(async () => {
  gl = createHeadlessContext(SIZE, SIZE);
  base = await readSceneFile(path.join(SCENES, 'triangle.json'));
  mesh = await loadSceneMesh(base, SCENES);
  verts = [0, 1, 2].map((k) => [...mesh.positions.subarray(k * 3, k * 3 + 3)]);
});
afterAll(() => { if (gl) destroyHeadless(gl); });

function sceneWith(lights, material = {}) {
  return readScene({ ...base, mesh: { ...base.mesh }, lights, material: { ...base.material, ...material } });
}

// The equation at world point p, seen from the camera, with an optional h per light.
function colorAt(scene, p, hFor) {
  const v = vec3.normalize([], vec3.sub([], scene.camera.eye, p));
  if (!hFor) return clamp01([], lighting([], scene.lights, scene.material, p, N, v));
  const R = [0, 0, 0];
  const one = [0, 0, 0];
  scene.lights.forEach((L, k) => {
    if (L.type === 'ambient') { for (let c = 0; c < 3; c++) R[c] += scene.material.ka[c] * L.Ia[c]; return; }
    const { i, f } = incidence(L, p);
    const Ia = L.type === 'directional' ? [0, 0, 0] : L.Ia.map((x) => f * x);
    phongReflection(one, N, i, v, hFor(k, i, v), Ia, L.Id.map((x) => f * x), L.Is.map((x) => f * x), scene.material);
    for (let c = 0; c < 3; c++) R[c] += one[c];
  });
  return clamp01([], R);
}

function samples(scene) {
  const out = [];
  for (let py = 3; py < SIZE; py += 7) {
    for (let px = 3; px < SIZE; px += 7) {
      const p = hitPlaneZ0(pixelRay(scene, SIZE, SIZE, px, py));
      const l = barycentric2(p, ...verts);
      if (Math.min(...l) <= 0.02) continue;
      // Skip points right on a spot's cutoff, where float rounding may fall either side.
      const nearCut = scene.lights.some((L) => {
        if (L.type !== 'spot') return false;
        const d = vec3.normalize([], vec3.sub([], p, L.position));
        const cosS = vec3.dot(d, vec3.normalize([], L.direction));
        return Math.abs(cosS - Math.cos((L.cutoff * Math.PI) / 180)) < 2e-3;
      });
      if (!nearCut) out.push({ px, py, p, l });
    }
  }
  return out;
}

function expected(scene, mode, s) {
  const blinnInterpolated = mode === 'phong' && scene.material.specular === 'blinn-phong';
  if (mode === 'phong' && !blinnInterpolated) return colorAt(scene, s.p);
  if (mode === 'phong') {
    // Blinn-Phong in Phong shading interpolates each light's h from the vertices, then
    // renormalizes (shaders/phong.vert): emulate exactly that. Orthographic: linear weights.
    const lit = scene.lights.filter((L) => L.type !== 'ambient');
    const hv = verts.map((q) => {
      const v = vec3.normalize([], vec3.sub([], scene.camera.eye, q));
      return lit.map((L) => halfway([], incidence(L, q).i, v));
    });
    const litIndex = new Map(lit.map((L, j) => [L, j]));
    return colorAt(scene, s.p, (k) => {
      const j = litIndex.get(scene.lights[k]);
      return vec3.normalize([], [0, 1, 2].map((c) => s.l[0] * hv[0][j][c] + s.l[1] * hv[1][j][c] + s.l[2] * hv[2][j][c]));
    });
  }
  if (mode === 'gouraud') {
    const C = verts.map((q) => colorAt(scene, q));
    return [0, 1, 2].map((c) => s.l[0] * C[0][c] + s.l[1] * C[1][c] + s.l[2] * C[2][c]);
  }
  const centroid = [0, 1, 2].map((c) => (verts[0][c] + verts[1][c] + verts[2][c]) / 3);
  return colorAt(scene, centroid);
}

async function check(scene, mode) {
  resizeHeadless(gl, SIZE, SIZE);
  const image = await renderScene(scene, { width: SIZE, height: SIZE, mode, gl, mesh });
  const pts = samples(scene);
  let worst = { err: 0 };
  let lit = 0;
  for (const s of pts) {
    const want = expected(scene, mode, s);
    const got = pixel(image, s.px, s.py);
    if (want[0] + want[1] + want[2] > 0.05) lit++;
    for (let c = 0; c < 3; c++) {
      const err = Math.abs(got[c] - want[c]);
      if (err > worst.err) worst = { err, s, got, want };
    }
  }
  return { pts: pts.length, lit, worst };
}

describe.each(['flat', 'gouraud', 'phong'])('%s shading', (mode) => {
  for (const [name, lights] of Object.entries(LIGHTS)) {
    for (const specular of name === 'ambient' ? ['phong'] : ['phong', 'blinn-phong']) {
      it(`${name} light${lights.length > 1 ? 's' : ''}, ${specular} specular: sampled pixels within 1/255 of the JS twin`, async () => {
        const r = await check(sceneWith(lights, { specular }), mode);
        expect(r.pts).toBeGreaterThan(100);
        // Gouraud lights the vertices only, and the spot's cone holds none of them: see below.
        if (!(mode === 'gouraud' && name === 'spot')) expect(r.lit).toBeGreaterThan(10);
        const w = r.worst;
        expect(w.err, `worst at (${w.s?.px}, ${w.s?.py}): got ${w.got?.map((x) => x.toFixed(4))} want ${w.want?.map((x) => x.toFixed(4))}`).toBeLessThanOrEqual(TOL);
      });
    }
  }
});

describe('the spot light\'s cone', () => {
  it('lights the inside of its cutoff and leaves the outside dark (Phong)', async () => {
    const scene = sceneWith(LIGHTS.spot);
    const image = await renderScene(scene, { width: SIZE, height: SIZE, mode: 'phong', gl, mesh });
    const L = scene.lights[0];
    let inside = 0, outside = 0;
    for (const s of samples(scene)) {
      const d = vec3.normalize([], vec3.sub([], s.p, L.position));
      const cosS = vec3.dot(d, vec3.normalize([], L.direction));
      const ambientOnly = scene.material.ka[0] * L.Ia[0] * (1 / (1 + 0.3 * vec3.squaredDistance(s.p, L.position)));
      const got = pixel(image, s.px, s.py)[0];
      if (cosS > Math.cos((L.cutoff * Math.PI) / 180)) { inside++; expect(got).toBeGreaterThan(0.1); } else { outside++; expect(got).toBeLessThanOrEqual(ambientOnly + 1 / 255); }
    }
    expect(inside).toBeGreaterThan(20);
    expect(outside).toBeGreaterThan(20);
  });
});

describe('Gouraud and a spot between the vertices', () => {
  it('misses the spot entirely when its cone holds no vertex, where Phong shows it', async () => {
    const scene = sceneWith(LIGHTS.spot);
    const gouraud = await renderScene(scene, { width: SIZE, height: SIZE, mode: 'gouraud', gl, mesh });
    const phong = await renderScene(scene, { width: SIZE, height: SIZE, mode: 'phong', gl, mesh });
    const peak = (img) => Math.max(...samples(scene).map((s) => pixel(img, s.px, s.py)[0]));
    expect(peak(gouraud)).toBeLessThan(0.05);
    expect(peak(phong)).toBeGreaterThan(0.3);
  });
});
