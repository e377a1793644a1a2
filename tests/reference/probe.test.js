// The pixel probe: its terms against the lecture's values, and its colour against the GPU's
// pixel (within 2/255) in every mode, under every pitfall, and with a light lying on the surface.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mat4, vec3, vec4 } from 'gl-matrix';
import { probe } from '../../src/reference/probe.js';
import { frameOf } from '../../src/shading/frame.js';
import { NO_PITFALLS, PITFALL_NAMES, SHADING_MODES } from '../../src/shading/program-features.js';
import { sphere, faceNormals, vertexNormals, readScene } from '../../src/index.js';
import { createHeadlessContext, destroyHeadless } from '../../src/headless/headless-gl.js';
import { renderScene } from '../../src/headless/render-figure.js';

const mesh = sphere({ segments: 64, rings: 32 });
const prepared = { ...mesh, normals: vertexNormals(mesh.positions, mesh.cells), faceNormals: faceNormals(mesh.positions, mesh.cells) };
const SIZE = 101;

describe('the pixel probe', () => {
  const scene = readScene({
    material: { ka: [0.5, 0.5, 0.5], kd: [0.5, 0.5, 0.5], ks: [1, 1, 1], alpha: 10 },
    lights: [{ type: 'point', position: [0, 0, 3], Ia: [0.2, 0.2, 0.2], Id: [0.8, 0.8, 0.8], Is: [0.4, 0.4, 0.4], attenuation: [1, 0, 0] }],
  });
  const frame = (mode) => frameOf(scene, { width: SIZE, height: SIZE, mode });

  it('finds the front of the sphere under the centre pixel, with the lecture\'s terms there', () => {
    const r = probe(frame('phong'), prepared, 50, 50); // the centre pixel looks straight down -z
    // Eye space: the camera at z = 3 looks at the origin, so the front of the sphere is at z = -2.
    expect(r.point[2]).toBeCloseTo(-2, 2);
    expect(r.normal[2]).toBeGreaterThan(0.9999);
    const [L] = r.lights;
    // Light, eye and normal coincide: cos theta = 1, r = v, every term at its full value.
    expect(L.costheta).toBeCloseTo(1, 3);
    expect(L.ambient[0]).toBeCloseTo(0.1, 6);
    expect(L.diffuse[0]).toBeCloseTo(0.4 * L.costheta, 6);
    expect(L.specular[0]).toBeCloseTo(0.4, 2);
    expect(r.color[0]).toBeCloseTo(Math.min(1, L.ambient[0] + L.diffuse[0] + L.specular[0]), 6);
  });

  it('shows Gouraud\'s three vertex colours, each split into its terms, and blends them with the hit\'s barycentrics', () => {
    const r = probe(frame('gouraud'), prepared, 62, 41);
    expect(r.vertexColors).toHaveLength(3);
    expect(r.barycentric.reduce((a, b) => a + b, 0)).toBeCloseTo(1, 9);
    const blended = [0, 1, 2].map((c) => r.barycentric.reduce((s, l, k) => s + l * r.vertexColors[k][c], 0));
    for (let c = 0; c < 3; c++) expect(r.color[c]).toBeCloseTo(blended[c], 12);
    // Each corner's colour is the clamped sum of its own terms.
    r.vertexTerms.forEach((terms, k) => {
      for (let c = 0; c < 3; c++) {
        const sum = terms.reduce((s, t) => s + t.ambient[c] + t.diffuse[c] + t.specular[c], 0);
        expect(r.vertexColors[k][c]).toBeCloseTo(Math.min(1, Math.max(0, sum)), 12);
      }
    });
  });

  it('lights flat shading at the face centroid (in eye space) with the face normal', () => {
    const r = probe(frame('flat'), prepared, 70, 30);
    const t = r.triangle * 3;
    const P = (k) => mesh.positions.subarray(mesh.cells[t + k] * 3, mesh.cells[t + k] * 3 + 3);
    const centroid = [0, 1, 2].map((c) => (P(0)[c] + P(1)[c] + P(2)[c]) / 3);
    // The identity model and gl-matrix's look-at from (0, 0, 3): eye space is world - (0, 0, 3).
    const view = mat4.lookAt([], scene.camera.eye, scene.camera.at, scene.camera.up);
    const want = vec4.transformMat4([], [...centroid, 1], view);
    for (let c = 0; c < 3; c++) expect(r.evaluatedAt[c]).toBeCloseTo(want[c], 5);
    const fn = vec3.normalize([], prepared.faceNormals.subarray(t, t + 3));
    for (let c = 0; c < 3; c++) expect(r.normal[c]).toBeCloseTo(fn[c], 5);
  });

  it('returns null off the surface', () => {
    expect(probe(frame('phong'), prepared, 0, 0)).toBe(null);
  });
});

describe('the probe agrees with the GPU pixel', () => {
  let gl;
  beforeAll(() => { gl = createHeadlessContext(SIZE, SIZE); });
  afterAll(() => destroyHeadless(gl));

  // A coarse, squashed sphere (so the modelMatrixNormals pitfall matters), lit from in front
  // and from behind-left (so no max and no guard change pixels), Blinn-Phong in one scene so
  // Phong shading interpolates h.
  const coarse = sphere({ segments: 16, rings: 8 });
  const coarsePrepared = { ...coarse, normals: vertexNormals(coarse.positions, coarse.cells), faceNormals: faceNormals(coarse.positions, coarse.cells) };
  // A point on the coarse sphere's surface, for the light lying on it: the centroid of a front
  // triangle (under the scene's scale [1, 0.6, 1]), so it is on the drawn surface but at no
  // vertex (at a vertex, the pitfall's per-vertex normalize(p0 - p) has no direction at all,
  // and GPU and JS each round a zero vector their own way).
  const onSurface = (() => {
    const P = coarse.positions, C = coarse.cells;
    let best = null;
    for (let t = 0; t < C.length; t += 3) {
      const c = [0, 1, 2].map((k) => (P[C[t] * 3 + k] + P[C[t + 1] * 3 + k] + P[C[t + 2] * 3 + k]) / 3);
      const score = c[2] - 0.3 * Math.abs(c[0] - 0.3) - 0.3 * Math.abs(c[1] - 0.2);
      if (!best || score > best.score) best = { score, c };
    }
    return [best.c[0], best.c[1] * 0.6, best.c[2]];
  })();
  const SCENES = {
    'two lights': readScene({
      transform: { scale: [1, 0.6, 1], rotate: [10, 25, 0] },
      material: { ka: [0.3, 0.3, 0.3], kd: [0.6, 0.5, 0.4], ks: [0.8, 0.8, 0.8], alpha: 20 },
      lights: [
        { type: 'point', position: [1, 1, 2.5], Ia: [0.1, 0.1, 0.1], Id: [0.8, 0.8, 0.8], Is: [0.8, 0.8, 0.8], attenuation: [1, 0.1, 0.02] },
        { type: 'directional', direction: [1, 0.3, 0.6], Id: [0.5, 0.5, 0.7], Is: [0.6, 0.6, 0.6] },
      ],
    }),
    'Blinn-Phong, a spot': readScene({
      transform: { scale: [1, 0.6, 1] },
      material: { kd: [0.6, 0.6, 0.6], ks: [0.8, 0.8, 0.8], alpha: 40, specular: 'blinn-phong' },
      lights: [
        { type: 'spot', position: [0.5, 1.5, 2.5], direction: [-0.2, -0.5, -1], exponent: 4, cutoff: 40, Id: [0.9, 0.9, 0.9], Is: [0.9, 0.9, 0.9] },
        { type: 'point', position: [-2, 0, -1], Id: [0.6, 0.6, 0.6], Is: [0.6, 0.6, 0.6] },
      ],
    }),
    'a light on the surface': readScene({
      transform: { scale: [1, 0.6, 1] },
      material: { kd: [0.6, 0.6, 0.6], ks: [0.5, 0.5, 0.5], alpha: 10 },
      lights: [{ type: 'point', position: onSurface, Ia: [0.05, 0.05, 0.05], Id: [0.6, 0.6, 0.6], Is: [0.6, 0.6, 0.6], attenuation: [0, 0, 1] }],
    }),
  };
  const PITFALL_SETS = [NO_PITFALLS, ...PITFALL_NAMES.map((name) => ({ ...NO_PITFALLS, [name]: true }))];

  for (const [name, scene] of Object.entries(SCENES)) {
    it(`${name}: every mode, every pitfall, within 2/255 on a grid of pixels`, async () => {
      let compared = 0;
      for (const mode of SHADING_MODES) {
        for (const pitfalls of PITFALL_SETS) {
          const image = await renderScene(scene, { width: SIZE, height: SIZE, mode, pitfalls, mesh: coarsePrepared, gl });
          const frame = frameOf(scene, { width: SIZE, height: SIZE, mode, pitfalls });
          const what = `${mode} ${JSON.stringify(pitfalls)}`;
          for (let py = 4; py < SIZE - 4; py += 4) {
            for (let px = 4; px < SIZE - 4; px += 4) {
              const r = probe(frame, coarsePrepared, px, py);
              if (!r) continue;
              // A pixel whose neighbours fall on other triangles may be drawn by either: skip it.
              const near = [[-1, 0], [1, 0], [0, -1], [0, 1]].map(([dx, dy]) => probe(frame, coarsePrepared, px + dx, py + dy));
              if (near.some((q) => !q || q.triangle !== r.triangle)) continue;
              const k = (py * SIZE + px) * 4;
              for (let c = 0; c < 3; c++) {
                const want = Math.round(Math.min(Math.max(r.color[c], 0), 1) * 255);
                expect(Math.abs(image.data[k + c] - want), `${what} pixel (${px}, ${py}) channel ${c}: GPU ${image.data[k + c]}, probe ${want}`).toBeLessThanOrEqual(2);
              }
              compared++;
            }
          }
        }
      }
      expect(compared).toBeGreaterThan(3 * 5 * 60);
    });
  }
});
