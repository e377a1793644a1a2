// referenceImage: which method each mode takes, its argument checks, and images whose pixels
// are known without the code: an ambient-only scene is ka Ia on every covered pixel, and an
// orthographic view of a unit sphere covers the disc of its radius (pi r^2 pixels).
import { describe, it, expect } from 'vitest';
import { referenceImage } from '../../src/reference/reference.js';
import { sphere } from '../../src/mesh/sphere.js';
import { readScene } from '../../src/scene/scene.js';

const SIZE = 64;
const scene = readScene({
  mesh: { shape: 'sphere' },
  camera: { eye: [0, 0, 5], at: [0, 0, 0], up: [0, 1, 0], projection: { type: 'orthographic', left: -1.6, right: 1.6, bottom: -1.6, top: 1.6, near: 0.1, far: 20 } },
  material: { ka: [0.5, 0.3, 1], kd: [0, 0, 0], ks: [0, 0, 0], alpha: 10 },
  lights: [{ type: 'ambient', Ia: [0.4, 0.4, 0.4] }],
  background: [0, 0, 1],
});
const mesh = sphere({ segments: 32, rings: 16 });
const opts = { width: SIZE, height: SIZE };

describe('referenceImage', () => {
  it('ray-casts an analytic shape in exact mode and rasterizes the rest', () => {
    expect(referenceImage(scene, null, opts).method).toBe('raycast');
    expect(referenceImage(scene, mesh, { ...opts, mode: 'gouraud' }).method).toBe('rasterize');
    const teapotScene = { ...scene, mesh: { shape: 'teapot', fit: true } };
    expect(referenceImage(teapotScene, mesh, opts).method).toBe('rasterize');
    expect(() => referenceImage(teapotScene, null, opts)).toThrow(/mesh/);
  });

  it('refuses an unknown mode and a missing size', () => {
    expect(() => referenceImage(scene, mesh, { ...opts, mode: 'toon' })).toThrow(RangeError);
    expect(() => referenceImage(scene, mesh, {})).toThrow(RangeError);
  });

  it('makes the sphere\'s own mesh when none is passed', () => {
    const img = referenceImage(scene, null, { ...opts, mode: 'phong' });
    expect(img.coverage.some((x) => x === 1)).toBe(true);
  });

  for (const mode of ['exact', 'flat', 'gouraud', 'phong', 'blinn-phong']) {
    it(`${mode}: ka Ia on the covered disc, the background elsewhere`, () => {
      const img = referenceImage(scene, mode === 'exact' ? null : mesh, { ...opts, mode });
      // ka Ia = (0.2, 0.12, 0.4): bytes 51, 31 (30.6), 102.
      let covered = 0;
      for (let k = 0; k < SIZE * SIZE; k++) {
        const px = Array.from(img.data.subarray(4 * k, 4 * k + 4));
        if (img.coverage[k]) { covered++; expect(px).toEqual([51, 31, 102, 255]); } else expect(px).toEqual([0, 0, 255, 255]);
      }
      // A radius of 1 is 20 pixels (64 pixels span 3.2): pi 20^2 = 1257, give or take the rim
      // (and a 32-gon's area is 0.6% smaller than the circle's).
      expect(Math.abs(covered - Math.PI * 400)).toBeLessThan(2 * Math.PI * 20);
    });
  }
});
