// The JS twin of the GLSL equation against values worked out by hand from the lecture.
import { describe, it, expect } from 'vitest';
import { attenuation, phongReflection, pointLightReflection, lighting } from '../../src/index.js';

const m = { ka: [0.5, 0.5, 0.5], kd: [0.5, 0.5, 0.5], ks: [1, 1, 1], alpha: 10 };
const I = (x) => [x, x, x];

describe('attenuation 1 / (a + b d + c d^2)', () => {
  it('is the lecture\'s 1/d^2 for (0, 0, 1) and no falloff for (1, 0, 0)', () => {
    expect(attenuation([0, 0, 1], 2)).toBe(0.25);
    expect(attenuation([1, 0, 0], 1234)).toBe(1);
    expect(attenuation([1, 0.5, 0.25], 2)).toBe(1 / 3);
  });
});

describe('phongReflection', () => {
  it('gives ka Ia + kd Id + ks Is when light, eye and normal coincide', () => {
    const out = phongReflection([], [0, 0, 1], [0, 0, 1], [0, 0, 1], I(0.1), I(0.8), I(0.8), m);
    expect(out[0]).toBeCloseTo(0.05 + 0.4 + 0.8, 12);
  });

  it('has cos theta = i . n in the diffuse term and no specular away from the mirror direction', () => {
    const c = Math.cos(Math.PI / 3); // 60 degrees
    const i = [Math.sin(Math.PI / 3), 0, c];
    // Eye on the light's side: r = 2 (i.n) n - i = (-sin, 0, cos) is 120 degrees from v = i, so r.v < 0.
    const out = phongReflection([], [0, 0, 1], i, i, I(0), I(1), I(1), m);
    expect(out[0]).toBeCloseTo(0.5 * c, 12);
  });

  it('raises r . v to the power alpha at the mirror direction\'s neighbours', () => {
    const t = Math.PI / 6;
    const i = [Math.sin(t), 0, Math.cos(t)];
    const phi = 0.1; // the eye 0.1 rad off the mirror direction r = (-sin t, 0, cos t)
    const v = [-Math.sin(t + phi), 0, Math.cos(t + phi)];
    const out = phongReflection([], [0, 0, 1], i, v, I(0), I(0), I(1), m);
    expect(out[0]).toBeCloseTo(Math.cos(phi) ** 10, 12);
  });

  it('leaves exactly ka Ia for a light behind the surface, even where r . v = 1', () => {
    // cos theta < 0: diffuse is clamped to 0 and the costhetag0 guard drops the highlight,
    // although the eye sits exactly on r = 2 (i . n) n - i, where max(r . v, 0)^alpha = 1.
    const t = 2.5; // 143 degrees from n
    const i = [Math.sin(t), 0, Math.cos(t)];
    const r = [-Math.sin(t), 0, Math.cos(t)];
    const out = phongReflection([], [0, 0, 1], i, r, I(0.2), I(1), I(1), m);
    expect(out[0]).toBeCloseTo(0.5 * 0.2, 12);
  });
});

describe('pointLightReflection and lighting', () => {
  it('attenuates Ia, Id and Is alike by the distance to the light', () => {
    const L = { position: [0, 0, 2], Ia: I(0.1), Id: I(0.8), Is: I(0.8), attenuation: [0, 0, 1] };
    // p at the origin, n and v up the z axis: everything scaled by 1 / 2^2.
    const out = pointLightReflection([], L, m, [0, 0, 0], [0, 0, 1], [0, 0, 1]);
    expect(out[0]).toBeCloseTo((0.05 + 0.4 + 0.8) / 4, 12);
  });

  it('sums the lights without clamping', () => {
    const L = { position: [0, 0, 1], Ia: I(1), Id: I(1), Is: I(1), attenuation: [1, 0, 0] };
    const out = lighting([], [L, L], m, [0, 0, 0], [0, 0, 1], [0, 0, 1]);
    expect(out[0]).toBeCloseTo(2 * (0.5 + 0.5 + 1), 12);
  });
});
