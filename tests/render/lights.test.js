// Every light type in every shading mode, on the single triangle of tests/scenes/triangle.json
// where each mode can be worked out exactly: the GPU's pixels against the JS twin of the
// equation (src/shading/lighting.js) evaluated in world space at ray-cast surface points.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { vec3, mat4 } from 'gl-matrix';
import { createHeadlessContext, resizeHeadless, destroyHeadless } from '../../src/headless/headless-gl.js';
import { readSceneFile, renderScene, loadSceneMesh } from '../../src/headless/render-figure.js';
import { readImage } from '../../src/headless/headless-gl.js';
import { createRenderer } from '../../src/gpu/renderer.js';
import { lighting, incidence, halfway, phongReflection, clamp01 } from '../../src/shading/lighting.js';
import { readScene } from '../../src/scene/scene.js';
import { pixel } from '../helpers/baseline.js';
import { pixelRay, hitPlaneZ0, barycentric2 } from '../helpers/rays.js';
import { LIGHTS } from '../helpers/lights.js';
import { NO_PITFALLS } from '../../src/shading/program-features.js';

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

function sceneWith(lights, material = {}, camera = base.camera) {
  return readScene({ ...base, mesh: { ...base.mesh }, camera, lights, material: { ...base.material, ...material } });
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

function samples(scene, step = 7) {
  const out = [];
  for (let py = 3; py < SIZE; py += step) {
    for (let px = 3; px < SIZE; px += step) {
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

function expected(scene, mode, s, generic = false) {
  // The generic program has no halfway varyings: it works h out per fragment.
  const blinnInterpolated = mode === 'phong' && scene.material.specular === 'blinn-phong' && !generic;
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

// The generic program (one loop over u_lights, branching on the type) through the renderer itself.
function renderGeneric(scene, mode) {
  const renderer = createRenderer(gl);
  const gpu = renderer.upload(mesh);
  renderer.draw(gpu, scene, { width: SIZE, height: SIZE, mode, generic: true });
  const image = readImage(gl, SIZE, SIZE);
  renderer.release(gpu);
  renderer.dispose();
  return image;
}

async function check(scene, mode, { step, pitfalls, generic = false } = {}) {
  resizeHeadless(gl, SIZE, SIZE);
  const image = generic ? renderGeneric(scene, mode) : await renderScene(scene, { width: SIZE, height: SIZE, mode, gl, mesh, pitfalls });
  const pts = samples(scene, step);
  let worst = { err: 0 };
  let lit = 0;
  for (const s of pts) {
    const want = expected(scene, mode, s, generic);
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

// The cameras above look down -z with y up: their view rotation is the identity, so a direction
// left in world space would be right there by accident. These cameras roll, tilt and turn; the
// twin stays in world space (angles and lengths do not change under the rigid view), so it checks
// the renderer's eye-space upload independently.
const ROTATED = {
  'rolled 120 deg about its view axis': { eye: [0, 0, 2], at: [0, 0.05, 0], up: [-Math.sqrt(3), -1, 0], projection: base0().projection },
  'oblique from +x -y': { eye: [1.2, -0.9, 1.3], at: [0, 0, 0], up: [0, 1, 0], projection: base0().projection },
  'oblique from -x +y, up tipped towards -x': { eye: [-0.8, 1.1, 1.2], at: [0, 0.1, 0], up: [-1, 0.2, 0.3], projection: base0().projection },
  'perspective, turned': { eye: [0.9, 0.7, 2.2], at: [0, 0, 0], up: [0.3, 1, 0], projection: { type: 'perspective', fovy: 60, near: 0.1, far: 10 } },
};
function base0() {
  return { projection: { type: 'orthographic', left: -1.1, right: 1.1, bottom: -1.1, top: 1.1, near: 0.1, far: 10 } };
}
// The angle (degrees) by which the view matrix (gl-matrix's own lookAt) turns a world direction.
function turnOf(camera, d) {
  const V = mat4.lookAt([], camera.eye, camera.at, camera.up);
  const u = vec3.normalize([], d);
  const e = [0, 1, 2].map((r) => V[r] * u[0] + V[4 + r] * u[1] + V[8 + r] * u[2]);
  return (Math.acos(Math.min(1, vec3.dot(u, e))) * 180) / Math.PI;
}

describe.each(Object.keys(ROTATED))('a camera %s', (cam) => {
  const camera = ROTATED[cam];
  it('turns the lights\' directions: world and eye space really differ', () => {
    for (const name of ['spot', 'directional']) expect(turnOf(camera, LIGHTS[name][0].direction)).toBeGreaterThan(15);
  });
  for (const mode of ['flat', 'gouraud', 'phong']) {
    for (const [name, lights] of Object.entries(LIGHTS)) {
      for (const specular of name === 'ambient' ? ['phong'] : ['phong', 'blinn-phong']) {
        it(`${mode}, ${name} light${lights.length > 1 ? 's' : ''}, ${specular} specular: within 1/255 of the world-space twin`, async () => {
          const r = await check(sceneWith(lights, { specular }, camera), mode, { step: 5 });
          expect(r.pts).toBeGreaterThan(80);
          if (!(mode === 'gouraud' && name === 'spot')) expect(r.lit).toBeGreaterThan(10);
          const w = r.worst;
          expect(w.err, `worst at (${w.s?.px}, ${w.s?.py}): got ${w.got?.map((x) => x.toFixed(4))} want ${w.want?.map((x) => x.toFixed(4))}`).toBeLessThanOrEqual(TOL);
        });
      }
    }
    for (const specular of ['phong', 'blinn-phong']) {
      it(`${mode}, every light type at once, ${specular} specular, the generic program: within 1/255 of the world-space twin`, async () => {
        const r = await check(sceneWith(LIGHTS.multi, { specular }, camera), mode, { step: 5, generic: true });
        expect(r.pts).toBeGreaterThan(80);
        expect(r.lit).toBeGreaterThan(10);
        const w = r.worst;
        expect(w.err, `worst at (${w.s?.px}, ${w.s?.py}): got ${w.got?.map((x) => x.toFixed(4))} want ${w.want?.map((x) => x.toFixed(4))}`).toBeLessThanOrEqual(TOL);
      });
    }
  }
});

// Lights behind the surface (the triangle faces +z; these sit at z < 0 or shine towards +z),
// seen from the side the mirror direction points to: r . v > 0 and n . h > 0 at every sample,
// so only the cos theta > 0 guard keeps the highlight off. With it, each pixel is the ambient
// part alone, exactly what the twin gives; with the noSpecularGuard pitfall the GPU shows it.
const BEHIND = {
  point: [{ type: 'point', position: [2.5, 0.3, -0.15], Ia: [0.1, 0.1, 0.1], Id: [0.9, 0.9, 0.9], Is: [1, 1, 1], attenuation: [1, 0, 0] }],
  spot: [{ type: 'spot', position: [2.5, 0.3, -0.15], direction: [-1, -0.1, 0.05], exponent: 1, cutoff: 45, Ia: [0.1, 0.1, 0.1], Id: [0.9, 0.9, 0.9], Is: [1, 1, 1], attenuation: [1, 0, 0] }],
  directional: [{ type: 'directional', direction: [-1, -0.1, 0.06], Id: [0.9, 0.9, 0.9], Is: [1, 1, 1] }],
};
const BEHIND_CAMERA = { eye: [-2, 0, 1.5], at: [0, 0, 0], up: [0, 1, 0], projection: base0().projection };

describe('a light behind the surface (the cos theta > 0 guard)', () => {
  for (const mode of ['flat', 'gouraud', 'phong']) {
    for (const [name, lights] of Object.entries(BEHIND)) {
      for (const specular of ['phong', 'blinn-phong']) {
        it(`${mode}, ${name}, ${specular}: only the ambient part, as the twin says; the pitfall lights it`, async () => {
          const scene = sceneWith(lights, { specular, ks: [1, 1, 1], alpha: 2 }, BEHIND_CAMERA);
          const L = scene.lights[0];
          const centroid = [0, 1, 2].map((c) => (verts[0][c] + verts[1][c] + verts[2][c]) / 3);
          for (const p of [...samples(scene, 5).map((s) => s.p), ...verts, centroid]) {
            // The premise, from the geometry alone: the light is behind, the mirror direction
            // (and h) towards the eye, so an unguarded specular term would be positive.
            const { i, f } = incidence(L, p);
            const v = vec3.normalize([], vec3.sub([], scene.camera.eye, p));
            expect(i[2]).toBeLessThan(0);
            expect(specular === 'phong' ? -i[0] * v[0] - i[1] * v[1] + i[2] * v[2] : halfway([], i, v)[2]).toBeGreaterThan(0.1);
            // ... and the twin gives the ambient part alone there: ka Ia f (a directional light has none).
            const want = colorAt(scene, p);
            for (let c = 0; c < 3; c++) expect(want[c]).toBeCloseTo(L.type === 'directional' ? 0 : scene.material.ka[c] * L.Ia[c] * f, 12);
          }
          const guarded = await check(scene, mode, { step: 5 });
          expect(guarded.pts).toBeGreaterThan(80);
          expect(guarded.worst.err).toBeLessThanOrEqual(TOL);
          const unguarded = await check(scene, mode, { step: 5, pitfalls: { ...NO_PITFALLS, noSpecularGuard: true } });
          expect(unguarded.worst.err).toBeGreaterThan(0.02);
        });
      }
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
