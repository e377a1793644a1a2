// The speed/accuracy lab's measurements against the GPU (headless-gl): the JS reference
// against GPU Phong on a finely tessellated sphere, Gouraud's measured highlight against the
// analytic bound cos(Δθ/2)^α, the JS rasterizer's emulation of every mode against the GPU's
// own images, and the heat map of a mode against itself.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { createHeadlessContext, resizeHeadless, destroyHeadless } from '../../src/node/headless.js';
import { readSceneFile, renderScene, loadSceneMesh } from '../../src/node/render.js';
import { readScene, DEFAULT_SCENE } from '../../src/scene.js';
import { sphere } from '../../src/mesh/sphere.js';
import { referenceImage, errorMeasures, pixelDelta, silhouetteMask, heatMap, gouraudBoundScene, gouraudPeakBound } from '../../src/reference/index.js';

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
