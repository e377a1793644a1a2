// One evaluation as the shaders make it, against the equation worked by hand: a directional
// light straight behind the camera, so i = v = n and every term is at its full value.
import { describe, it, expect } from 'vitest';
import { shaderStage, shade } from '../../src/reference/shade.js';
import { FLOAT64, FLOAT32 } from '../../src/reference/precision.js';
import { frameOf } from '../../src/shading/frame.js';
import { readScene } from '../../src/scene/scene.js';

const sceneOf = (material) => readScene({
  camera: { eye: [0, 0, 5], at: [0, 0, 0], up: [0, 1, 0], projection: { type: 'orthographic', left: -2, right: 2, bottom: -2, top: 2, near: 0.1, far: 20 } },
  material: { ka: [0, 0, 0], alpha: 7, specular: 'phong', ...material },
  lights: [{ type: 'directional', direction: [0, 0, -1], Id: [1, 0.5, 0], Is: [1, 1, 1] }],
});

describe('shade', () => {
  const frame = frameOf(sceneOf({ kd: [0.3, 0.3, 0.3], ks: [0.2, 0.2, 0.2] }), { width: 8, height: 8, mode: 'phong' });
  const stage = shaderStage(frame, FLOAT64);

  it('is kd Id (n . i) + ks Is (r . v)^alpha with n, i, v all +z, whatever n\'s length', () => {
    // kd Id = (0.3, 0.15, 0), ks Is 1^7 = 0.2.
    for (const n of [[0, 0, 1], [0, 0, 5]]) {
      const c = shade([0, 0, 0], stage, [0, 0, -3], n);
      expect(c[0]).toBeCloseTo(0.5, 14); expect(c[1]).toBeCloseTo(0.35, 14); expect(c[2]).toBeCloseTo(0.2, 14);
    }
    expect(stage.n.map((x) => x + 0)).toEqual([0, 0, 1]); // what it used, for the probe
    expect(stage.v.map((x) => x + 0)).toEqual([0, 0, 1]); // + 0: -0 as 0
  });

  it('turns away from the light to the specular-free, diffuse-free black', () => {
    // n at 90 degrees to i: n . i = 0, and r = -i points away from v.
    expect(shade([0, 0, 0], stage, [0, 0, -3], [1, 0, 0])).toEqual([0, 0, 0]);
  });

  it('clamps what it outputs to [0, 1]', () => {
    const bright = shaderStage(frameOf(sceneOf({ kd: [1, 1, 1], ks: [1, 1, 1] }), { width: 8, height: 8, mode: 'phong' }), FLOAT64);
    expect(shade([0, 0, 0], bright, [0, 0, -3], [0, 0, 1])).toEqual([1, 1, 1]);
  });

  it('rounds the uniforms and every step to the stage\'s precision', () => {
    const s32 = shaderStage(frame, FLOAT32);
    expect(s32.material.kd[0]).toBe(Math.fround(0.3));
    const c = shade([0, 0, 0], s32, [0, 0, -3], [0, 0, 1]);
    for (const x of c) expect(Math.fround(x)).toBe(x);
    expect(c[0]).toBeCloseTo(0.5, 6);
  });
});
