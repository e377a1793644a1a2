// One fragment: Gouraud's blend of three corner colours by the weights (worked by hand), the
// framebuffer's clamp, and Phong's interpolated p and n lit as the equation says at that point.
import { describe, it, expect } from 'vitest';
import { fragmentContext, fragmentColor } from '../../src/reference/fragment-stage.js';
import { vertexContext } from '../../src/reference/vertex-stage.js';
import { shaderStage } from '../../src/reference/shade.js';
import { FLOAT64, MEDIUMP } from '../../src/reference/precision.js';
import { frameOf } from '../../src/shading/frame.js';
import { readScene } from '../../src/scene/scene.js';

const scene = readScene({
  camera: { eye: [0, 0, 5], at: [0, 0, 0], up: [0, 1, 0], projection: { type: 'orthographic', left: -2, right: 2, bottom: -2, top: 2, near: 0.5, far: 20 } },
  material: { ka: [0, 0, 0], kd: [0.3, 0.3, 0.3], ks: [0.2, 0.2, 0.2], alpha: 5, specular: 'phong' },
  lights: [{ type: 'directional', direction: [0, 0, -1], Id: [1, 1, 1], Is: [1, 1, 1] }],
});
const contextOf = (mode, ar = FLOAT64, pitfalls) => {
  const frame = frameOf(scene, { width: 8, height: 8, mode, ...(pitfalls ? { pitfalls } : {}) });
  const vc = vertexContext(frame, mode, shaderStage(frame, FLOAT64), FLOAT64);
  return fragmentContext(frame, vc, shaderStage(frame, ar));
};

describe('fragmentColor', () => {
  it('blends Gouraud\'s corner colours by the weights', () => {
    const fc = contextOf('gouraud');
    // Three vertices of 7 numbers (4 clip, 3 colour); only the colours are read.
    const D = new Float64Array([0, 0, 0, 1, 1, 0, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 1]);
    const c = fragmentColor(fc, [0, 0, 0], D, 0, 7, 14, 0.2, 0.3, 0.5);
    expect(c[0]).toBeCloseTo(0.2, 15); expect(c[1]).toBeCloseTo(0.3, 15); expect(c[2]).toBeCloseTo(0.5, 15);
  });

  it('rounds the blend to the fragment arithmetic (mediump: 11 significant bits)', () => {
    const fc = contextOf('gouraud', MEDIUMP);
    const D = new Float64Array([0, 0, 0, 1, 0.1, 0.1, 0.1, 0, 0, 0, 1, 0.1, 0.1, 0.1, 0, 0, 0, 1, 0.1, 0.1, 0.1]);
    const c = fragmentColor(fc, [0, 0, 0], D, 0, 7, 14, 1 / 3, 1 / 3, 1 / 3);
    expect(c[0] * 2 ** 14).toBe(Math.round(0.1 * 2 ** 14)); // 0.1 in [2^-4, 2^-3): a step of 2^-14
  });

  it('lights Phong\'s interpolated point with the normalized interpolated normal', () => {
    const fc = contextOf('phong');
    // p = (0, 0, -3) at all three; normals of different lengths along +z: n . i = r . v = 1.
    const vertex = (len) => [0, 0, 0, 1, 0, 0, -3, 0, 0, len];
    const D = new Float64Array([...vertex(1), ...vertex(2), ...vertex(4)]);
    const c = fragmentColor(fc, [0, 0, 0], D, 0, 10, 20, 0.5, 0.25, 0.25);
    for (const x of c) expect(x).toBeCloseTo(0.3 + 0.2, 14);
    expect(fc.p).toEqual([0, 0, -3]);
    expect(fc.n).toEqual([0, 0, 2]); // 0.5 + 0.5 + 1: interpolated, not yet normalized
  });
});
