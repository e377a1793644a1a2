// The scene file's own switches, through the whole pipeline (frame, GPU, JS reference): lights
// fixed to the camera, two-sided lighting, Gouraud without the per-vertex clamp, and pitfalls
// named in the scene.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mat4, vec4 } from 'gl-matrix';
import { createHeadlessContext, destroyHeadless } from '../../../src/headless/headless-gl.js';
import { renderScene } from '../../../src/headless/render-figure.js';
import { readScene } from '../../../src/scene/scene.js';
import { sphere } from '../../../src/mesh/sphere.js';
import { vertexNormals } from '../../../src/mesh/normals.js';
import { SHADING_MODES, NO_PITFALLS } from '../../../src/shading/program-features.js';
import { referenceImage } from '../../../src/reference/reference.js';
import { pixelDelta, silhouetteMask } from '../../../src/reference/errors.js';

const SIZE = 96;
let gl;
beforeAll(() => { gl = createHeadlessContext(SIZE, SIZE); });
afterAll(() => destroyHeadless(gl));

const ball = sphere({ segments: 16, rings: 8 });
const ballMesh = { ...ball, normals: vertexNormals(ball.positions, ball.cells) };
const draw = (scene, mode, mesh = ballMesh, pitfalls) => renderScene(scene, { width: SIZE, height: SIZE, mode, mesh, gl, pitfalls });
const maxDelta = (a, b) => a.data.reduce((m, x, k) => Math.max(m, Math.abs(x - b.data[k])), 0);
const lit = (img) => { let n = 0; for (let k = 0; k < img.data.length; k += 4) if (img.data[k] + img.data[k + 1] + img.data[k + 2] > 0) n++; return n; };

// Reference (float32, every mode) against the GPU on the interior pixels: the share within 1/255.
function agreement(image, ref) {
  const delta = pixelDelta(image, ref);
  const edge = silhouetteMask(ref.coverage, SIZE, SIZE);
  let interior = 0, within = 0;
  for (let k = 0; k < delta.length; k++) if (ref.coverage[k] && !edge[k]) { interior++; if (delta[k] <= 1) within++; }
  return { interior, share: within / interior };
}

describe('lights in eye space (lights[i].space: "eye")', () => {
  it('draw what the world-space light at the camera-fixed position draws, from several cameras', async () => {
    const eyeLight = { type: 'point', space: 'eye', position: [0.6, 0.8, 0.5], Ia: [0.1, 0.1, 0.1], Id: [0.8, 0.8, 0.8], Is: [0.8, 0.8, 0.8], attenuation: [1, 0.1, 0] };
    const eyeSpot = { type: 'spot', space: 'eye', position: [0, 0, 0], direction: [0, 0, -1], exponent: 8, cutoff: 20, Id: [0.7, 0.7, 0.7], Is: [0.5, 0.5, 0.5] };
    for (const eye of [[0, 0, 3], [2.5, 1, 1.5], [-1, 2.5, -1.8], [0.3, -2.8, 1]]) {
      const camera = { eye, at: [0, 0, 0], up: [0, 1, 0] };
      const fixed = readScene({ camera, material: { alpha: 30 }, lights: [eyeLight, eyeSpot] });
      // The same lights in world space: the camera's inverse view (gl-matrix) takes them there.
      const inv = mat4.invert([], mat4.lookAt([], eye, camera.at, camera.up));
      const p = vec4.transformMat4([], [...eyeLight.position, 1], inv);
      const q = vec4.transformMat4([], [0, 0, 0, 1], inv);
      const d = vec4.transformMat4([], [0, 0, -1, 0], inv);
      const world = readScene({
        camera, material: { alpha: 30 },
        lights: [{ ...eyeLight, space: 'world', position: p.slice(0, 3) }, { ...eyeSpot, space: 'world', position: q.slice(0, 3), direction: d.slice(0, 3) }],
      });
      for (const mode of SHADING_MODES) {
        const a = await draw(fixed, mode), b = await draw(world, mode);
        expect(maxDelta(a, b), `eye ${eye} ${mode}`).toBeLessThanOrEqual(1);
        expect(lit(a)).toBeGreaterThan(1000);
      }
    }
  });

  it('follow the camera in the reference too: the JS image equals the GPU\'s', async () => {
    const scene = readScene({ camera: { eye: [2, 1, 2] }, transform: { scale: [1, 0.6, 1] }, lights: [{ type: 'point', space: 'eye', position: [0.5, 0.5, 0], Id: [0.9, 0.9, 0.9], Is: [0.9, 0.9, 0.9] }] });
    for (const mode of SHADING_MODES) {
      const { interior, share } = agreement(await draw(scene, mode), referenceImage(scene, ballMesh, { width: SIZE, height: SIZE, mode, precision: 'float32' }));
      expect(interior).toBeGreaterThan(2000);
      expect(share, mode).toBeGreaterThanOrEqual(0.999);
    }
  });
});

describe('two-sided lighting (material.twoSided)', () => {
  // An open bowl: the sphere's lower half, seen from above, so its inside faces the eye with
  // normals pointing away (outward).
  const half = (() => {
    const keep = [];
    for (let t = 0; t < ball.cells.length; t += 3) {
      const y = (ball.positions[ball.cells[t] * 3 + 1] + ball.positions[ball.cells[t + 1] * 3 + 1] + ball.positions[ball.cells[t + 2] * 3 + 1]) / 3;
      if (y < 0) keep.push(ball.cells[t], ball.cells[t + 1], ball.cells[t + 2]);
    }
    const cells = Uint32Array.from(keep);
    return { positions: ball.positions, cells, normals: vertexNormals(ball.positions, cells), closed: false };
  })();
  const bowl = (twoSided) => readScene({
    camera: { eye: [0, 3, 0.8], at: [0, -0.3, 0], up: [0, 0, -1] },
    material: { ka: [0.1, 0.1, 0.1], kd: [0.7, 0.7, 0.7], ks: [0.5, 0.5, 0.5], alpha: 20, twoSided },
    lights: [{ type: 'point', position: [0.5, 2, 1], Id: [0.9, 0.9, 0.9], Is: [0.9, 0.9, 0.9] }],
  });

  it('lights the inside of an open mesh, which one-sided lighting leaves at its ambient term', async () => {
    for (const mode of SHADING_MODES) {
      const one = await draw(bowl(false), mode, half), two = await draw(bowl(true), mode, half);
      // Brightness summed over the picture: the inside lit from the front is far brighter.
      const sum = (img) => img.data.reduce((s, x, k) => s + (k % 4 === 3 ? 0 : x), 0);
      expect(sum(two), mode).toBeGreaterThan(2 * sum(one));
    }
  });

  it('in the reference as on the GPU', async () => {
    for (const mode of SHADING_MODES) {
      const scene = bowl(true);
      const { interior, share } = agreement(await draw(scene, mode, half), referenceImage(scene, half, { width: SIZE, height: SIZE, mode, precision: 'float32' }));
      expect(interior).toBeGreaterThan(1500);
      expect(share, mode).toBeGreaterThanOrEqual(0.999);
    }
  });
});

describe('Gouraud without the per-vertex clamp (gouraud.clampVertexColor: false)', () => {
  // Bright enough that corners pass 1: clamped first, they blend to at most 1 and the edge
  // between a saturated and a dim corner is darker than unclamped blending makes it.
  const scene = (clampVertexColor) => readScene({
    material: { ka: [0.2, 0.2, 0.2], kd: [0.9, 0.9, 0.9], ks: [1, 1, 1], alpha: 8 },
    lights: [{ type: 'point', position: [1, 1, 3], Ia: [0.3, 0.3, 0.3], Id: [1.5, 1.5, 1.5], Is: [1, 1, 1] }],
    gouraud: { clampVertexColor },
  });

  it('draws brighter blends than the lab\'s clamped corners, and the reference agrees', async () => {
    const clamped = await draw(scene(true), 'gouraud'), raw = await draw(scene(false), 'gouraud');
    let brighter = 0, darker = 0;
    for (let k = 0; k < raw.data.length; k++) { if (raw.data[k] > clamped.data[k]) brighter++; if (raw.data[k] < clamped.data[k]) darker++; }
    expect(brighter).toBeGreaterThan(200);
    expect(darker).toBe(0);
    const s = scene(false);
    const { share } = agreement(raw, referenceImage(s, ballMesh, { width: SIZE, height: SIZE, mode: 'gouraud', precision: 'float32' }));
    expect(share).toBeGreaterThanOrEqual(0.999);
    // Phong and flat have no corners to clamp: the switch changes nothing there.
    for (const mode of ['flat', 'phong']) expect(maxDelta(await draw(scene(true), mode), await draw(scene(false), mode))).toBe(0);
  });
});

describe('pitfalls named in the scene file', () => {
  it('are drawn as the draw option would draw them, and an explicit option overrides them', async () => {
    const base = { transform: { scale: [1.5, 0.5, 1] }, lights: [{ type: 'point', position: [2, 2, 2] }, { type: 'point', position: [-2, -1, -2] }] };
    for (const name of ['noMax', 'modelMatrixNormals', 'noSpecularGuard', 'noRenormalize']) {
      const inFile = readScene({ ...base, pitfalls: { [name]: true } });
      const clean = readScene(base);
      const byFile = await draw(inFile, 'phong');
      const byOption = await draw(clean, 'phong', ballMesh, { ...NO_PITFALLS, [name]: true });
      expect(maxDelta(byFile, byOption), name).toBe(0);
      expect(maxDelta(byFile, await draw(clean, 'phong')), `${name} changes the picture`).toBeGreaterThan(0);
      expect(maxDelta(await draw(inFile, 'phong', ballMesh, NO_PITFALLS), await draw(clean, 'phong')), `${name} overridden`).toBe(0);
    }
  });
});
