// The reference honours every pitfall as the GPU's program has it: the JS rasterizer's image of
// each mode with each pitfall on against headless-gl's, within 1/255 on at least 99.9% of the
// interior pixels (the silhouette's partly covered pixels are not compared). Each scene is
// chosen so the pitfall changes its picture: a test where the pitfall does nothing would not
// show that the reference honours it.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { createHeadlessContext, destroyHeadless } from '../../src/headless/headless-gl.js';
import { renderScene } from '../../src/headless/render-figure.js';
import { readScene } from '../../src/scene/scene.js';
import { sphere } from '../../src/mesh/sphere.js';
import { vertexNormals } from '../../src/mesh/normals.js';
import { NO_PITFALLS, PITFALL_NAMES, SHADING_MODES } from '../../src/shading/program-features.js';
import { referenceImage } from '../../src/reference/reference.js';
import { pixelDelta, silhouetteMask } from '../../src/reference/errors.js';

const SIZE = 160;
let gl;
beforeAll(() => { gl = createHeadlessContext(SIZE, SIZE); });
afterAll(() => destroyHeadless(gl));

const base = sphere({ segments: 24, rings: 12 });
const mesh = { ...base, normals: vertexNormals(base.positions, base.cells) };
// A squashed, turned sphere (M^-T differs from M), a light in front and one behind-left (no
// max and no guard change what the far side gets), Phong's r . v or Blinn-Phong's n . h.
const scene = (specular) => readScene({
  transform: { scale: [1.2, 0.5, 0.9], rotate: [15, 30, 0] },
  material: { ka: [0.2, 0.2, 0.2], kd: [0.6, 0.5, 0.4], ks: [0.9, 0.9, 0.9], alpha: 24, specular },
  lights: [
    { type: 'point', position: [1.5, 1, 2.5], Ia: [0.1, 0.1, 0.1], Id: [0.8, 0.8, 0.8], Is: [0.8, 0.8, 0.8], attenuation: [1, 0.05, 0.01] },
    { type: 'directional', direction: [1, -0.2, 0.8], Id: [0.4, 0.4, 0.6], Is: [0.7, 0.7, 0.7] },
    { type: 'ambient', Ia: [0.05, 0.05, 0.05] },
  ],
});

// The rasterizer emulates the GPU's float32 arithmetic; the reference's 8-bit output against
// the GPU's: |delta| per pixel (max over channels).
function compare(image, ref) {
  const delta = pixelDelta(image, ref);
  const edge = silhouetteMask(ref.coverage, SIZE, SIZE);
  let interior = 0, within = 0, max = 0;
  for (let k = 0; k < delta.length; k++) {
    if (!ref.coverage[k] || edge[k]) continue;
    interior++;
    if (delta[k] <= 1) within++;
    max = Math.max(max, delta[k]);
  }
  return { interior, within, max };
}

const differs = (a, b) => a.data.some((x, k) => x !== b.data[k]);

describe('the reference with each pitfall on matches the GPU with it on', () => {
  for (const specular of ['phong', 'blinn-phong']) {
    for (const name of PITFALL_NAMES) {
      it(`${name} (${specular}): every mode within 1/255 on 99.9% of interior pixels`, async () => {
        const s = scene(specular);
        const pitfalls = { ...NO_PITFALLS, [name]: true };
        let changed = 0;
        for (const mode of SHADING_MODES) {
          const image = await renderScene(s, { width: SIZE, height: SIZE, mode, pitfalls, mesh, gl });
          const ref = referenceImage(s, mesh, { width: SIZE, height: SIZE, mode, precision: 'float32', pitfalls });
          const { interior, within, max } = compare(image, ref);
          console.log(`pitfall ${name} ${specular} ${mode}: ${interior} interior px, ${((100 * within) / interior).toFixed(3)}% within 1/255, max ${max}`);
          expect(interior).toBeGreaterThan(5000);
          expect(within / interior, `${mode}: ${interior - within} pixels off by more than 1/255 (max ${max})`).toBeGreaterThanOrEqual(0.999);
          // The pitfall must change this mode's reference, or the match above proves nothing.
          const clean = referenceImage(s, mesh, { width: SIZE, height: SIZE, mode, precision: 'float32' });
          if (differs(ref, clean)) changed++;
        }
        // noRenormalize acts in Phong only (program-features.js); the others in every mode.
        expect(changed).toBe(name === 'noRenormalize' ? 1 : 3);
      });
    }
  }
});
