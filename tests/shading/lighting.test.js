// The JS twin of the GLSL equation against values worked out by hand from the lecture.
import { describe, it, expect } from 'vitest';
import fs from 'node:fs';
import { attenuation, halfway, phongReflection, pointLightReflection, lighting, incidence } from '../../src/index.js';
import { FLOAT64, POW_BY_SQUARING_MAX } from '../../src/shading/lighting.js';
import { rng } from '../helpers/rng.js';
import { readScene } from '../../src/scene/scene.js';
import { withNormals } from '../../src/mesh/prepare.js';
import { createRenderer } from '../../src/gpu/renderer.js';
import { createHeadlessContext, destroyHeadless, readImage } from '../../src/headless/headless-gl.js';

const m = { ka: [0.5, 0.5, 0.5], kd: [0.5, 0.5, 0.5], ks: [1, 1, 1], alpha: 10, specular: 'phong' };
const NO_H = [0, 0, 1]; // h is read by Blinn-Phong only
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
    const out = phongReflection([], [0, 0, 1], [0, 0, 1], [0, 0, 1], NO_H, I(0.1), I(0.8), I(0.8), m);
    expect(out[0]).toBeCloseTo(0.05 + 0.4 + 0.8, 12);
  });

  it('has cos theta = i . n in the diffuse term and no specular away from the mirror direction', () => {
    const c = Math.cos(Math.PI / 3); // 60 degrees
    const i = [Math.sin(Math.PI / 3), 0, c];
    // Eye on the light's side: r = 2 (i.n) n - i = (-sin, 0, cos) is 120 degrees from v = i, so r.v < 0.
    const out = phongReflection([], [0, 0, 1], i, i, NO_H, I(0), I(1), I(1), m);
    expect(out[0]).toBeCloseTo(0.5 * c, 12);
  });

  it('raises r . v to the power alpha at the mirror direction\'s neighbours', () => {
    const t = Math.PI / 6;
    const i = [Math.sin(t), 0, Math.cos(t)];
    const phi = 0.1; // the eye 0.1 rad off the mirror direction r = (-sin t, 0, cos t)
    const v = [-Math.sin(t + phi), 0, Math.cos(t + phi)];
    const out = phongReflection([], [0, 0, 1], i, v, NO_H, I(0), I(0), I(1), m);
    expect(out[0]).toBeCloseTo(Math.cos(phi) ** 10, 12);
  });

  it('leaves exactly ka Ia for a light behind the surface, even where r . v = 1', () => {
    // cos theta < 0: diffuse is clamped to 0 and the costhetag0 guard drops the highlight,
    // although the eye sits exactly on r = 2 (i . n) n - i, where max(r . v, 0)^alpha = 1.
    const t = 2.5; // 143 degrees from n
    const i = [Math.sin(t), 0, Math.cos(t)];
    const r = [-Math.sin(t), 0, Math.cos(t)];
    const out = phongReflection([], [0, 0, 1], i, r, NO_H, I(0.2), I(1), I(1), m);
    expect(out[0]).toBeCloseTo(0.5 * 0.2, 12);
  });
});

describe('Blinn-Phong', () => {
  const bm = { ...m, specular: 'blinn-phong' };

  it('uses n . h with h = (i + v) / |i + v|', () => {
    const t = 0.4;
    const i = [Math.sin(t), 0, Math.cos(t)];
    const v = [0, 0, 1];
    const h = halfway([], i, v);
    expect(h[0]).toBeCloseTo(Math.sin(t / 2), 12); // h bisects i and v
    const out = phongReflection([], [0, 0, 1], i, v, h, I(0), I(0), I(1), bm);
    expect(out[0]).toBeCloseTo(Math.cos(t / 2) ** 10, 12);
  });

  it('peaks where Phong peaks: at the mirror direction both cosines are 1', () => {
    const t = 0.3;
    const i = [Math.sin(t), 0, Math.cos(t)];
    const r = [-Math.sin(t), 0, Math.cos(t)];
    const phong = phongReflection([], [0, 0, 1], i, r, NO_H, I(0), I(0), I(1), m)[0];
    const blinn = phongReflection([], [0, 0, 1], i, r, halfway([], i, r), I(0), I(0), I(1), bm)[0];
    expect(phong).toBeCloseTo(1, 12);
    expect(blinn).toBeCloseTo(1, 12);
  });

  it('needs about 4 alpha to match Phong\'s falloff near the peak (the angle n-h is about half of r-v)', () => {
    // In the plane of incidence, with v off the mirror direction by phi, the angle between n
    // and h is exactly phi / 2. cos(phi/2)^(4 alpha) ~ exp(-alpha phi^2 / 2) ~ cos(phi)^alpha.
    const t = 0.5, phi = 0.15, alpha = 50;
    const i = [Math.sin(t), 0, Math.cos(t)];
    const v = [-Math.sin(t + phi), 0, Math.cos(t + phi)];
    const phong = phongReflection([], [0, 0, 1], i, v, NO_H, I(0), I(0), I(1), { ...m, alpha })[0];
    const blinn4 = phongReflection([], [0, 0, 1], i, v, halfway([], i, v), I(0), I(0), I(1), { ...bm, alpha: 4 * alpha })[0];
    const blinn1 = phongReflection([], [0, 0, 1], i, v, halfway([], i, v), I(0), I(0), I(1), { ...bm, alpha })[0];
    expect(Math.abs(blinn4 - phong)).toBeLessThan(0.01);
    expect(blinn1 - phong).toBeGreaterThan(0.15); // same alpha: a much wider highlight
  });
});

describe('light types', () => {
  const p = [0, 0, 0], n = [0, 0, 1], v = [0, 0, 1];
  const noSpec = { ...m, ks: [0, 0, 0] };

  it('ambient: ka Ia, not attenuated, wherever the point is', () => {
    const out = lighting([], [{ type: 'ambient', Ia: I(0.4) }], m, [100, 5, -3], n, v);
    expect(out[0]).toBeCloseTo(0.2, 12);
  });

  it('directional: i = -direction everywhere, no attenuation, no ambient part', () => {
    const L = { type: 'directional', direction: [0, 0, -2], Id: I(0.8), Is: I(0) };
    expect(incidence(L, [7, 7, 7])).toEqual({ i: [-0, -0, 1], f: 1 });
    expect(lighting([], [L], noSpec, [50, 0, 0], n, v)[0]).toBeCloseTo(0.5 * 0.8, 12);
  });

  it('spot: cos^e of the angle off its axis, times the attenuation, zero outside the cutoff', () => {
    // Spot at height 2 pointing straight down; the point is 2 to the side: 45 degrees off axis.
    const base = { type: 'spot', position: [2, 0, 2], direction: [0, 0, -1], Ia: I(0), Id: I(1), Is: I(0), attenuation: [0, 0, 1] };
    const d2 = 8; // |p - p0|^2
    const cosS = Math.SQRT1_2;
    const costheta = Math.SQRT1_2; // i . n for i towards (2, 0, 2)
    const L = { ...base, exponent: 3, cutoff: 60 };
    expect(lighting([], [L], noSpec, p, n, v)[0]).toBeCloseTo((0.5 * costheta * cosS ** 3) / d2, 12);
    expect(lighting([], [{ ...L, cutoff: 44 }], noSpec, p, n, v)[0]).toBe(0);
    expect(lighting([], [{ ...L, exponent: 0 }], noSpec, p, n, v)[0]).toBeCloseTo((0.5 * costheta) / d2, 12);
  });

  it('spot: a point exactly on the cutoff cone is inside it (cos theta_s >= cos cutoff)', () => {
    // Straight below the spot, cos theta_s is exactly 1: a cutoff of 0 degrees (cos 1) still
    // lights that one point, with the attenuation alone (cos^e = 1), from the angle or the uniform.
    const L = { type: 'spot', position: [0, 0, 2], direction: [0, 0, -1], exponent: 5, cutoff: 0, Ia: I(0), Id: I(1), Is: I(0), attenuation: [0, 0, 1] };
    expect(incidence(L, p)).toEqual({ i: [0, 0, 1], f: 0.25 });
    expect(incidence({ ...L, cosCutoff: 1 }, p).f).toBe(0.25);
    expect(lighting([], [L], noSpec, p, n, v)[0]).toBe(0.5 * 0.25);
    // A hair off the axis is outside that cone.
    expect(incidence(L, [1e-3, 0, 0]).f).toBe(0);
  });

  it('point: the lecture\'s 1/d^2 on all three terms, and the lights sum', () => {
    const L = { type: 'point', position: [0, 0, 2], Ia: I(0.1), Id: I(0.8), Is: I(0.8), attenuation: [0, 0, 1] };
    const one = lighting([], [L], m, p, n, v)[0];
    expect(one).toBeCloseTo((0.05 + 0.4 + 0.8) / 4, 12);
    expect(lighting([], [L, L, { type: 'ambient', Ia: I(0.2) }], m, p, n, v)[0]).toBeCloseTo(2 * one + 0.1, 12);
  });

  it('drops the specular term entirely when ks = 0', () => {
    const L = { type: 'point', position: [0, 0, 1], Ia: I(0), Id: I(0), Is: I(1), attenuation: [1, 0, 0] };
    expect(lighting([], [L], { ...m, ks: [0, 0, 0] }, p, n, v)[0]).toBe(0);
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

describe('the guards the shaders have too', () => {
  it('gives no highlight where r . v <= 0 even with shininess 0 (pow(0, 0) is undefined in GLSL)', () => {
    const i = [0, 0, 1], v = [1, 0, 0]; // r = i, r . v = 0
    const out = phongReflection([], [0, 0, 1], i, v, [0, 0, 1], I(0), I(0), I(1), { ...m, alpha: 0 });
    expect(out[0]).toBe(0);
    const out2 = phongReflection([], [0, 0, 1], [0, 0.6, 0.8], [0, 0, 1], [0, 0, 1], I(0), I(0), I(1), { ...m, alpha: 0 });
    expect(out2[0]).toBe(1); // r . v > 0: x^0 = 1
  });

  it('caps attenuation, so a light on the surface saturates instead of dividing by zero', () => {
    expect(attenuation([0, 0, 1], 0)).toBe(1e4);
    expect(attenuation([0, 0, 1], 1e-3)).toBe(1e4);
    expect(attenuation([0, 0, 1], 0.5)).toBe(4);
    const L = { type: 'point', position: [0, 0, 0], Ia: I(0), Id: I(1), Is: I(0), attenuation: [0, 0, 1] };
    const out = lighting([], [L], m, [0, 0, 0], [0, 0, 1], [0, 0, 1]);
    expect(out.every(Number.isFinite)).toBe(true);
    expect(out[0]).toBe(0.5 * 1e4); // i = n: cos theta = 1, times the cap
  });

  it('caps at the GLSL\'s own MAX_ATTENUATION (shaders/phong-reflection.glsl)', () => {
    const glsl = fs.readFileSync(new URL('../../shaders/phong-reflection.glsl', import.meta.url), 'utf8');
    const cap = Number(/^#define MAX_ATTENUATION (\S+)$/m.exec(glsl)[1]);
    expect(cap).toBeGreaterThan(1);
    expect(attenuation([0, 0, 1], 0)).toBe(cap);
  });
});

describe('pow of the float64 arithmetic (FLOAT64.pow)', () => {
  // A double as an exact rational: x = m 2^e with m a BigInt.
  const exact = (x) => {
    const v = new DataView(new ArrayBuffer(8));
    v.setFloat64(0, x);
    const hi = v.getUint32(0), lo = v.getUint32(4);
    const expBits = (hi >>> 20) & 0x7ff;
    const mant = (BigInt(hi & 0xfffff) << 32n) | BigInt(lo);
    return expBits === 0 ? { m: mant, e: -1074 } : { m: mant | (1n << 52n), e: expBits - 1075 };
  };
  // |a - b| / b in units of 2^-53 (b > 0), a and b exact rationals.
  const ulps = (a, b) => {
    const e = Math.min(a.e, b.e);
    const A = a.m << BigInt(a.e - e), B = b.m << BigInt(b.e - e);
    const d = A > B ? A - B : B - A;
    return Number((d << 80n) / B) / 2 ** 80 / 2 ** -53;
  };
  const rand = rng(11);
  const xs = Array.from({ length: 400 }, (_, k) => (k < 200 ? rand() : 0.9 + 0.1 * rand())); // cos phi, and near 1 where shine is bright

  it('a whole exponent up to POW_BY_SQUARING_MAX: within y ulps of the exact power', () => {
    let worst = 0;
    for (const y of [1, 2, 3, 5, 10, 17, 32, 64, 100, POW_BY_SQUARING_MAX - 1, POW_BY_SQUARING_MAX]) {
      for (const x of xs) {
        const got = FLOAT64.pow(x, y);
        const { m, e } = exact(x);
        const want = { m: m ** BigInt(y), e: e * y };
        if (Math.pow(x, y) < 2 ** -1022) {
          // Below the normal doubles the error is absolute: nothing a colour could show.
          expect(got, `${x}^${y}`).toBeLessThan(2 ** -1021);
          continue;
        }
        const err = ulps(exact(got), want);
        worst = Math.max(worst, err / y);
        expect(err, `${x}^${y}`).toBeLessThanOrEqual(y);
      }
    }
    expect(worst).toBeGreaterThan(0); // it rounds: the check can tell
  });

  it('is Math.pow for every other exponent, and for the special values', () => {
    for (const [x, y] of [[0.7, 10.5], [0.7, -2], [0.7, POW_BY_SQUARING_MAX + 1], [0.5, 1e9], [0.3, 0.25]]) expect(FLOAT64.pow(x, y)).toBe(Math.pow(x, y));
    for (const [x, y] of [[0, 0], [NaN, 0], [0, 10], [1, 128], [-2, 3], [Infinity, 2], [2, 128]]) expect(FLOAT64.pow(x, y)).toBe(Math.pow(x, y));
    // Up to the limit it really squares: somewhere its last bits are not Math.pow's.
    expect(xs.some((x) => FLOAT64.pow(x, POW_BY_SQUARING_MAX) !== Math.pow(x, POW_BY_SQUARING_MAX))).toBe(true);
  });
});

// The same cone edge in the shaders (lights.glsl and lights-generic.glsl), drawn by headless-gl:
// Gouraud lights the vertex exactly on the spot's axis, where cos theta_s is exactly 1 in float32
// too (camera and spot at the origin looking down -z, the vertex at (0, 0, -2): every product
// and normalization exact), so a 0-degree cutoff still lights that vertex and the pixels near it.
describe('the spot cutoff in the shaders', () => {
  it('lights the vertex exactly on the cone (cutoff 0 degrees), in the generated and the generic program', () => {
    const SIZE = 33;
    const scene = readScene({
      camera: { eye: [0, 0, 0], at: [0, 0, -1], up: [0, 1, 0] },
      transform: { translate: [0, 0, 0] },
      material: { ka: [0, 0, 0], kd: [1, 1, 1], ks: [0, 0, 0], alpha: 1 },
      lights: [{ type: 'spot', position: [0, 0, 0], direction: [0, 0, -1], exponent: 1, cutoff: 0, Ia: [0, 0, 0], Id: [1, 1, 1], Is: [0, 0, 0], attenuation: [1, 0, 0] }],
      background: [0, 0, 0],
      shading: 'gouraud',
    });
    // A square at z = -2 fanned from its centre (vertex 4, on the axis), facing the camera.
    const square = withNormals({
      positions: new Float32Array([-1, -1, -2, 1, -1, -2, 1, 1, -2, -1, 1, -2, 0, 0, -2]),
      cells: new Uint32Array([4, 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0]),
    }, scene.normals);
    const gl = createHeadlessContext(SIZE, SIZE);
    try {
      const renderer = createRenderer(gl);
      const gpu = renderer.upload(square);
      for (const generic of [false, true]) {
        renderer.draw(gpu, scene, { width: SIZE, height: SIZE, mode: 'gouraud', generic });
        const { data } = readImage(gl, SIZE, SIZE);
        const centre = ((SIZE - 1) / 2) * (SIZE + 1) * 4; // the middle pixel, at the vertex
        expect(data[centre], `generic ${generic}`).toBeGreaterThan(200);
        let lit = 0;
        for (let k = 0; k < data.length; k += 4) if (data[k] > 0) lit++;
        expect(lit, `generic ${generic}`).toBeGreaterThan(9);
      }
      renderer.release(gpu);
      renderer.dispose();
    } finally {
      destroyHeadless(gl);
    }
  });
});
