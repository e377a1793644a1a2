// The speed/accuracy lab's measurements against the GPU (headless-gl): the JS reference
// against GPU Phong on a finely tessellated sphere, Gouraud's measured highlight against the
// analytic bound cos(Δθ/2)^α, the JS rasterizer's emulation of every mode against the GPU's
// own images, and the heat map of a mode against itself.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { createHeadlessContext, resizeHeadless, destroyHeadless } from '../../src/headless/headless-gl.js';
import { readSceneFile, renderScene, loadSceneMesh } from '../../src/headless/render-figure.js';
import { readScene, DEFAULT_SCENE } from '../../src/scene/scene.js';
import { sphere } from '../../src/mesh/sphere.js';
import { referenceImage } from '../../src/reference/reference.js';
import { errorMeasures, pixelDelta, silhouetteMask, heatMap } from '../../src/reference/errors.js';
import { gouraudBoundScene, gouraudPeakBound } from '../../src/reference/gouraud-bound.js';
import { pixelRay, hitSphere } from '../helpers/rays.js';

const here = path.dirname(fileURLToPath(import.meta.url));
const SCENES = path.join(here, '..', 'scenes');
let gl;

beforeAll(() => { gl = createHeadlessContext(256, 256); });
afterAll(() => { if (gl) destroyHeadless(gl); });

async function gpu(scene, mesh, mode, size) {
  resizeHeadless(gl, size, size);
  return renderScene(scene, { width: size, height: size, mode, gl, mesh });
}

describe('the reference against GPU Phong', () => {
  it('ray-cast sphere vs a 256 x 128 sphere in Phong: within 1/255 on 99.9% of interior pixels', async () => {
    // The mesh's vertices lie on the sphere and its averaged normals are within about 0.1
    // degree of the true ones; with Phong interpolating position and normal, the image differs
    // from the exact one by less than the 8-bit rounding almost everywhere. 1/255 allows the
    // GPU's and the reference's roundings to fall on opposite sides of a level.
    const scene = await readSceneFile(path.join(SCENES, 'sphere-fine.json'));
    const mesh = await loadSceneMesh(scene, SCENES);
    const SIZE = 256;
    const image = await gpu(scene, mesh, 'phong', SIZE);
    const ref = referenceImage(scene, mesh, { width: SIZE, height: SIZE });
    expect(ref.method).toBe('raycast');
    const delta = pixelDelta(image, ref);
    const e = errorMeasures(image, ref);
    const edge = silhouetteMask(ref.coverage, SIZE, SIZE);
    let within = 0;
    for (let k = 0; k < delta.length; k++) if (ref.coverage[k] && !edge[k] && delta[k] <= 1) within++;
    console.log(`reference vs GPU Phong, sphere 256x128 at ${SIZE}^2: interior ${e.interior.pixels} px, max ${e.interior.max}, mean ${e.interior.mean.toFixed(4)}, p99 ${e.interior.p99}, ` +
      `within 1/255: ${((100 * within) / e.interior.pixels).toFixed(3)}%; silhouette ${e.silhouette.pixels} px, max ${e.silhouette.max}`);
    expect(e.interior.pixels).toBeGreaterThan(30000);
    expect(within / e.interior.pixels).toBeGreaterThanOrEqual(0.999);
    expect(e.peak.ratio).toBeGreaterThan(0.99);

    // A bound for each pixel from the geometry alone (not from either image), where the surface
    // faces the eye within 60 degrees (cos gamma >= 1/2, gamma between the ray and the normal):
    //  - the GPU shades the flat triangle at p' with the renormalized interpolation of vertex
    //    normals; the reference, the sphere at p on the same ray, with p / |p|. Were the vertex
    //    normals radial, the interpolation at p' would be p' / |p'| exactly (barycentrics of
    //    points on the unit sphere); they are off by eps_v at most, measured here per band of
    //    latitude against p / |p|. p' lies within the sagitta s = r (1 - cos(delta / sqrt 3))
    //    of the sphere (delta: the longest edge's angle; every point of a triangle is within
    //    delta / sqrt 3 of a vertex), so |p - p'| <= s / cos gamma and the two normals differ by
    //    dn <= eps_v + s tan gamma / r;
    //  - moving p by t turns i and v by t / d_light and t / d_eye at most, and changes f by
    //    |df/dd| t; so cos theta moves by dn + t / d_light and r . v (r turns twice as fast as n
    //    and i) by 2 dn + 2 t / d_light + t / d_eye, and the colour by kd Id f dcos + ks Is f
    //    alpha (r . v + drv)^(alpha - 1) drv + |df/dd| t (ka Ia + kd Id + ks Is);
    //  - each image rounds once to 8 bits: one level between them at most on top.
    const R = 1, L = scene.lights[0], m = scene.material;
    const P = mesh.positions, C = mesh.cells, N = mesh.normals;
    let edgeAngle = 0;
    for (let c = 0; c < C.length; c += 3) {
      for (let k = 0; k < 3; k++) {
        const a = C[c + k] * 3, b = C[c + ((k + 1) % 3)] * 3;
        const cos = (P[a] * P[b] + P[a + 1] * P[b + 1] + P[a + 2] * P[b + 2]) / (Math.hypot(P[a], P[a + 1], P[a + 2]) * Math.hypot(P[b], P[b + 1], P[b + 2]));
        edgeAngle = Math.max(edgeAngle, Math.acos(Math.min(1, cos)));
      }
    }
    const sag = R * (1 - Math.cos(edgeAngle / Math.sqrt(3)));
    // The vertex normals' error, the worst in each band of latitude 1 degree wide.
    const bands = new Float64Array(181);
    for (let v = 0; v < P.length; v += 3) {
      const l = Math.hypot(P[v], P[v + 1], P[v + 2]), ln = Math.hypot(N[v], N[v + 1], N[v + 2]);
      const err = Math.acos(Math.min(1, (P[v] * N[v] + P[v + 1] * N[v + 1] + P[v + 2] * N[v + 2]) / (l * ln)));
      const band = Math.round((Math.acos(P[v + 1] / l) * 180) / Math.PI);
      bands[band] = Math.max(bands[band], err);
    }
    // A point's nearest vertices are within delta of it: look 3 bands either side.
    const epsV = (lat) => { const b = Math.round((lat * 180) / Math.PI); let e = 0; for (let k = Math.max(0, b - 3); k <= Math.min(180, b + 3); k++) e = Math.max(e, bands[k]); return e; };
    const [a, b, cq] = L.attenuation;
    const dL = Math.hypot(...L.position) - R, dE = Math.hypot(...scene.camera.eye) - R; // the nearest either gets
    const fMax = 1 / (a + b * dL + cq * dL * dL);
    const dfMax = (b + 2 * cq * (dL + 2 * R)) * fMax * fMax; // |f'| = (b + 2 c d) f^2, d <= dL + 2R
    const cosG = 0.5;
    let worst = 0, worstBound = 0, counted = 0, tight = 0;
    for (let py = 0; py < SIZE; py++) {
      for (let px = 0; px < SIZE; px++) {
        const ray = pixelRay(scene, SIZE, SIZE, px, py);
        const p = hitSphere(ray, [0, 0, 0], R);
        if (!p) continue;
        const n = p.map((x) => x / R);
        const cosGamma = -(ray.dir[0] * n[0] + ray.dir[1] * n[1] + ray.dir[2] * n[2]);
        if (cosGamma < cosG) continue;
        const dn = epsV(Math.acos(n[1])) + (sag * Math.sqrt(1 - cosGamma * cosGamma)) / cosGamma / R;
        const toL = L.position.map((x, k) => x - p[k]), d = Math.hypot(...toL), i = toL.map((x) => x / d);
        const toE = scene.camera.eye.map((x, k) => x - p[k]), v = toE.map((x) => x / Math.hypot(...toE));
        const ct = i[0] * n[0] + i[1] * n[1] + i[2] * n[2];
        const rv = (2 * ct * n[0] - i[0]) * v[0] + (2 * ct * n[1] - i[1]) * v[1] + (2 * ct * n[2] - i[2]) * v[2];
        const f = 1 / (a + b * d + cq * d * d);
        // p' is within t of p: i and v turn by at most t / d_light and t / d_eye.
        const t = sag / cosGamma;
        const dcos = dn + t / dL, drv = 2 * dn + 2 * t / dL + t / dE;
        const fNear = f + dfMax * t;
        let bound = 0;
        for (let c = 0; c < 3; c++) {
          // (x + y)^alpha - x^alpha <= alpha (x + y)^(alpha - 1) y for x, y >= 0.
          const spec = m.alpha * Math.min(1, Math.max(rv + drv, 0)) ** (m.alpha - 1) * drv;
          const dC = fNear * (m.kd[c] * L.Id[c] * dcos + m.ks[c] * L.Is[c] * spec) + dfMax * t * (m.ka[c] * L.Ia[c] + m.kd[c] * L.Id[c] + m.ks[c] * L.Is[c]);
          bound = Math.max(bound, 255 * dC + 1);
        }
        counted++;
        if (bound < 2) tight++;
        const got = delta[py * SIZE + px];
        worst = Math.max(worst, got);
        worstBound = Math.max(worstBound, bound);
        expect(got, `pixel (${px}, ${py}): ${got} levels against a bound of ${bound.toFixed(2)}`).toBeLessThanOrEqual(Math.floor(bound));
      }
    }
    console.log(`  geometric bound (cos gamma >= ${cosG}, ${counted} px): under 2 levels on ${((100 * tight) / counted).toFixed(1)}%, ${worstBound.toFixed(2)} at most (longest edge ${edgeAngle.toFixed(4)} rad, sagitta ${sag.toExponential(2)}); measured max ${worst}`);
    expect(counted).toBeGreaterThan(0.6 * e.interior.pixels);
    // A bound worth having: below 2 levels (so 1 at most) on nearly all of the disc (measured:
    // 97% of it; 3 levels at most, in the highlight, where the slope is steepest).
    expect(tight / counted).toBeGreaterThan(0.9);
  });
});

describe('Gouraud against the analytic bound cos(Δθ/2)^α', () => {
  // gouraudBoundScene puts a Blinn-Phong highlight midway between two equator vertices of a
  // UV sphere, Δθ = 2π/segments apart, lit by the specular term alone. The GPU's Gouraud peak
  // over the exact (ray-cast) peak must be the bound: the brightest vertex, cos(π/s)^α. Allowed
  // ±0.02: the 8-bit rounding of both peaks (±0.5/255 each) and the reference's peak pixel
  // falling up to half a pixel from the true peak (at α = 512 and 257^2, cos(0.006)^512 = 0.99)
  // come to under 0.01.
  const SIZE = 257; // odd: vertex 0 of the equator lies exactly on the centre pixel
  const pairs = [[8, 8], [16, 32], [16, 128], [32, 128], [32, 512], [64, 512]];
  for (const [segments, alpha] of pairs) {
    it(`${segments} segments, α = ${alpha}: measured peak ratio within 0.02 of ${gouraudPeakBound(segments, alpha).toFixed(3)}`, async () => {
      const scene = gouraudBoundScene(segments, alpha);
      const mesh = sphere({ segments, rings: segments / 2 });
      const image = await gpu(scene, mesh, 'gouraud', SIZE);
      const ref = referenceImage(scene, mesh, { width: SIZE, height: SIZE });
      const { peak } = errorMeasures(image, ref);
      const predicted = gouraudPeakBound(segments, alpha);
      console.log(`gouraud bound: ${segments} segments, alpha ${alpha}: measured ${peak.ratio.toFixed(4)}, predicted ${predicted.toFixed(4)}`);
      expect(peak.reference).toBeGreaterThanOrEqual(250); // the exact highlight is there
      expect(Math.abs(peak.ratio - predicted)).toBeLessThanOrEqual(0.02);
    });
  }

  it('is a bound Phong shading does not have: the same scenes in Phong keep the highlight', async () => {
    const scene = gouraudBoundScene(16, 128);
    const mesh = sphere({ segments: 16, rings: 8 });
    const ref = referenceImage(scene, mesh, { width: SIZE, height: SIZE });
    // Phong (h interpolated, then renormalized) finds the peak between the vertices.
    const { peak } = errorMeasures(await gpu(scene, mesh, 'phong', SIZE), ref);
    expect(peak.ratio).toBeGreaterThan(0.9);
  });
});

describe('the JS rasterizer draws what the GPU draws', () => {
  // The emulation of each mode's pipeline (rasterize.js) against headless-gl on the same mesh:
  // float64 against the GPU's float32 can put a value on the other side of an 8-bit level
  // (Δ = 1), and a pixel centre within float32 rounding of an edge can fall to the other
  // triangle; so: at most 1 level on 99.9% of the covered pixels, the silhouettes included.
  const SIZE = 256;
  const cases = [
    ['teapot', async () => { const s = readScene(DEFAULT_SCENE); return { scene: s, mesh: await loadSceneMesh(s) }; }],
    ['sphere-coarse', async () => { const s = await readSceneFile(path.join(SCENES, 'sphere-coarse.json')); return { scene: s, mesh: await loadSceneMesh(s, SCENES) }; }],
    ['cube', async () => { const s = await readSceneFile(path.join(SCENES, 'cube.json')); return { scene: s, mesh: await loadSceneMesh(s, SCENES) }; }],
  ];
  for (const [name, load] of cases) {
    it(`${name}: flat, Gouraud, Phong and Blinn-Phong`, async () => {
      const { scene, mesh } = await load();
      for (const mode of ['flat', 'gouraud', 'phong', 'blinn-phong']) {
        const s = mode === 'blinn-phong' ? { ...scene, material: { ...scene.material, specular: 'blinn-phong' } } : scene;
        const image = await gpu(s, mesh, mode === 'blinn-phong' ? 'phong' : mode, SIZE);
        const js = referenceImage(scene, mesh, { width: SIZE, height: SIZE, mode });
        const delta = pixelDelta(image, js);
        let covered = 0, off = 0;
        for (let k = 0; k < delta.length; k++) {
          if (!js.coverage[k] && delta[k] === 0) continue;
          covered++;
          if (delta[k] > 1) off++;
        }
        expect(covered, mode).toBeGreaterThan(10000);
        expect(off / covered, `${name} ${mode}: ${off} of ${covered} pixels differ by more than 1/255`).toBeLessThanOrEqual(0.001);
      }
    });
  }
});

describe('heat maps', () => {
  it('of a mode against itself (two renders) are all zero; against another mode, not', async () => {
    const scene = await readSceneFile(path.join(SCENES, 'sphere-coarse.json'));
    const mesh = await loadSceneMesh(scene, SCENES);
    for (const mode of ['flat', 'gouraud', 'phong']) {
      const h = heatMap(await gpu(scene, mesh, mode, 128), await gpu(scene, mesh, mode, 128));
      expect(h.delta.every((d) => d === 0), mode).toBe(true);
      for (let k = 0; k < h.delta.length; k++) if (h.data[k * 4] || h.data[k * 4 + 1] || h.data[k * 4 + 2]) throw new Error(`${mode}: heat at pixel ${k}`);
    }
    const h = heatMap(await gpu(scene, mesh, 'gouraud', 128), await gpu(scene, mesh, 'phong', 128));
    expect(h.scale).toBeGreaterThan(10);
  });
});
