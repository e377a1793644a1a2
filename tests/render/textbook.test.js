// The textbook presets (scenes/textbook: Angel & Shreiner's Chap6 demos, reproduced): each one
// rendered by headless-gl at its own 512 x 512 is held against a reviewed baseline, and the
// baseline is backed by the JS reference (src/reference, float32) of the same scene and mode:
// within 1/255 on at least 99.9% of the interior pixels (the silhouette's partly covered
// pixels are not compared). How close the presets come to the demos themselves, in Chromium,
// is measured by scripts/textbook-compare.mjs (numbers in docs/lecture.md): that needs a
// checkout of the companion code, which the tests do not have.
//
// Each preset sets switches away from the lab's defaults to match its demo. A switch the GPU
// ignored would still pass the baseline (reviewed once) and, if the reference ignored it too,
// the reference check: so each switch is also turned back to the lab's default in the
// reference, and the GPU's picture must then disagree with it.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { createHeadlessContext, destroyHeadless } from '../../src/headless/headless-gl.js';
import { readSceneFile, renderScene, loadSceneMesh } from '../../src/headless/render-figure.js';
import { readScene } from '../../src/scene/scene.js';
import { referenceImage } from '../../src/reference/reference.js';
import { pixelDelta, silhouetteMask } from '../../src/reference/errors.js';
import { compareWithBaseline } from '../helpers/baseline.js';

const here = path.dirname(fileURLToPath(import.meta.url));
const PRESETS = path.join(here, '..', '..', 'scenes', 'textbook');
const SIZE = 512; // the presets' (and the demos') size

// What each preset changes from the lab's defaults, as edits of its scene file that put the
// default back. Each must change the picture (more than 2/255 on at least 1% of the interior).
const SWITCHES = {
  shadedSphere1: {
    'vertex colours clamped (gouraud.clampVertexColor: true)': (s) => { delete s.gouraud; },
    "the plain average's normals instead of the true ones": (s) => { delete s.normals; },
  },
  shadedSphere2: {
    'n, l and v renormalized per fragment': (s) => { delete s.pitfalls; },
    "the plain average's normals instead of the true ones": (s) => { delete s.normals; },
  },
  shadedSphere3: {
    'vertex colours clamped (gouraud.clampVertexColor: true)': (s) => { delete s.gouraud; },
    'smooth normals (no edge split)': (s) => { delete s.normals; },
  },
  shadedSphere4: {
    'n, l and v renormalized per fragment': (s) => { delete s.pitfalls; },
    'smooth normals (no edge split)': (s) => { delete s.normals; },
  },
  shadedCube: {
    // The lab's cube cuts its +z face along the other diagonal: Gouraud shading shows the cut.
    "the lab's built-in cube instead of the demo's triangles": (s) => { s.mesh = { shape: 'cube' }; s.transform.scale = [0.5, 0.5, 0.5]; },
  },
};
const NAMES = Object.keys(SWITCHES);

let gl;
beforeAll(() => { gl = createHeadlessContext(SIZE, SIZE); });
afterAll(() => { if (gl) destroyHeadless(gl); });

async function preset(name) {
  const file = path.join(PRESETS, `${name}.json`);
  const scene = await readSceneFile(file);
  const mesh = await loadSceneMesh(scene, PRESETS);
  return { file, scene, mesh };
}

const gpuImage = (scene, mesh) => renderScene(scene, { width: SIZE, height: SIZE, mode: scene.shading, pitfalls: scene.pitfalls, mesh, gl });
const reference = (scene, mesh) => referenceImage(scene, mesh, { width: SIZE, height: SIZE, mode: scene.shading, precision: 'float32' });

// |delta| per interior pixel (largest channel, in 1/255): interior = covered in the reference
// and not on its silhouette.
function compare(image, ref, interiorOf = ref) {
  const delta = pixelDelta(image, ref);
  const edge = silhouetteMask(interiorOf.coverage, SIZE, SIZE);
  let interior = 0, within1 = 0, within2 = 0, max = 0;
  for (let k = 0; k < delta.length; k++) {
    if (!interiorOf.coverage[k] || edge[k]) continue;
    interior++;
    if (delta[k] <= 1) within1++;
    if (delta[k] <= 2) within2++;
    max = Math.max(max, delta[k]);
  }
  return { interior, within1, within2, max };
}

describe('textbook presets: reviewed baselines, backed by the JS reference', () => {
  for (const name of NAMES) {
    it(`${name} matches tests/render/baselines/textbook-${name}.png, and the reference within 1/255 on 99.9% of its interior`, async () => {
      const { scene, mesh } = await preset(name);
      expect(scene.description, `${name}.json says what differs from the lab's defaults`).toMatch(/\S/);
      const image = await gpuImage(scene, mesh);
      const r = compareWithBaseline(`textbook-${name}`, image);
      expect(r.differing, `${r.differing} pixels differ (allowed ${r.allowed}); see tests/render/__diff__/textbook-${name}.png`).toBeLessThanOrEqual(r.allowed);

      const ref = reference(scene, mesh);
      const { interior, within1, max } = compare(image, ref);
      console.log(`textbook ${name}: ${interior} interior px, ${((100 * within1) / interior).toFixed(3)}% within 1/255 of the reference, max ${max}`);
      expect(interior).toBeGreaterThan(15000);
      expect(within1 / interior, `${interior - within1} pixels off by more than 1/255 (max ${max})`).toBeGreaterThanOrEqual(0.999);
    });
  }
});

describe('textbook presets: every switch they set changes the picture', () => {
  for (const name of NAMES) {
    for (const [what, edit] of Object.entries(SWITCHES[name])) {
      it(`${name}: ${what} would not match it`, async () => {
        const { file, scene, mesh } = await preset(name);
        const image = await gpuImage(scene, mesh);
        const raw = JSON.parse(await readFile(file, 'utf8'));
        edit(raw);
        const other = readScene(raw, { source: `${name}.json, edited` });
        const otherRef = reference(other, await loadSceneMesh(other, PRESETS));
        // Compared on the preset's own interior (the same silhouette, but for the cube's cut).
        const { interior, within2, max } = compare(image, otherRef, reference(scene, mesh));
        const off = (interior - within2) / interior;
        console.log(`textbook ${name} without "${what}": ${(100 * off).toFixed(1)}% of ${interior} interior px off by more than 2/255, max ${max}`);
        expect(off).toBeGreaterThan(0.01);
      });
    }
  }
});
