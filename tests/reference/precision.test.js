// The precision emulation (src/reference/precision.js) against IEEE 754 binary16 worked out by
// hand and against a slow, obviously correct rounding, and the lighting twin's arithmetic
// argument: absent, or FLOAT64, it computes what it always did; float32 and mediump round each
// step; and what mediump costs a sharp highlight.
import { describe, it, expect } from 'vitest';
import { FLOAT64, FLOAT32, MEDIUMP, FP16, roundHalf, roundMediump, precisionStages } from '../../src/reference/precision.js';
import { phongReflection, lighting, halfway, attenuation } from '../../src/shading/lighting.js';
import { referenceImage } from '../../src/reference/reference.js';
import { errorMeasures } from '../../src/reference/errors.js';
import { readScene } from '../../src/scene/scene.js';
import { rng } from '../helpers/rng.js';

// Round to nearest on 11 significant bits, ties to even, by finding the exponent with a loop
// and working on the integer significand: slow and plain.
function slowRound11(x) {
  if (x === 0 || !Number.isFinite(x)) return x;
  const a = Math.abs(x);
  let e = 0;
  while (2 ** e > a) e--;
  while (2 ** (e + 1) <= a) e++;
  const q = 2 ** (e - 10); // the spacing of 11-bit significands in [2^e, 2^(e+1))
  const m = a / q;        // exact: a division by a power of two
  let f = Math.floor(m);
  const rest = m - f;
  if (rest > 0.5 || (rest === 0.5 && f % 2 === 1)) f++;
  return Math.sign(x) * f * q;
}

describe('binary16 (fp16) rounding', () => {
  it('gives the values of the IEEE 754 binary16 tables', () => {
    expect(roundHalf(1 / 3)).toBe(0.333251953125); // 0x3555
    expect(roundHalf(0.1)).toBe(0.0999755859375);  // 0x2e66
    expect(roundHalf(2049)).toBe(2048);            // a tie: to the even significand
    expect(roundHalf(2051)).toBe(2052);            // a tie: to the even significand
    expect(roundHalf(1 + 2 ** -11)).toBe(1);       // a tie: down to even
    expect(roundHalf(1 + 3 * 2 ** -11)).toBe(1 + 2 ** -9); // a tie: up to even
    expect(roundHalf(65504)).toBe(65504);          // the largest finite half
    expect(roundHalf(65519)).toBe(65504);
    expect(roundHalf(65520)).toBe(Infinity);       // rounds past the largest: overflow
    expect(roundHalf(-1e6)).toBe(-Infinity);
    expect(roundHalf(2 ** -24)).toBe(2 ** -24);    // the smallest subnormal
    expect(roundHalf(2 ** -25)).toBe(0);           // half of it: a tie, to even (zero)
    expect(roundHalf(3 * 2 ** -25)).toBe(2 ** -23);
    expect(roundHalf(1e-5)).toBe(168 * 2 ** -24);  // subnormal: a multiple of 2^-24
    expect(Object.is(roundHalf(-1e-9), -0)).toBe(true);
  });

  it('matches a slow rounding on a million random values of every magnitude', () => {
    let bad = 0;
    for (let k = 0; k < 1e6; k++) {
      const e = Math.floor(Math.random() * 28) - 14; // normal range of binary16
      let x = (1 + Math.random()) * 2 ** e * (k % 2 ? 1 : -1);
      if (k % 4 === 0) x = (Math.floor(Math.abs(x) / 2 ** (e - 10)) + 0.5) * 2 ** (e - 10) * Math.sign(x); // force a tie
      if (roundHalf(x) !== slowRound11(x)) bad++;
    }
    expect(bad).toBe(0);
  });
});

describe('the GLSL ES 1.00 mediump minimum', () => {
  it('has 11 significant bits, magnitudes below 2^14 and no denormals', () => {
    expect(roundMediump(1 / 3)).toBe(roundHalf(1 / 3));
    expect(roundMediump(16376)).toBe(16376);        // 2^14 - 8: the largest below 2^14
    expect(roundMediump(16380)).toBe(Infinity);      // a tie rounding up to 2^14: out of range
    expect(roundMediump(2 ** 14)).toBe(Infinity);
    expect(roundMediump(-20000)).toBe(-Infinity);
    expect(roundMediump(2 ** -14)).toBe(2 ** -14);   // the smallest magnitude promised
    expect(roundMediump(2 ** -15)).toBe(0);          // flushed
    expect(Object.is(roundMediump(-(2 ** -15)), -0)).toBe(true);
    for (let k = 0; k < 1e5; k++) {
      const x = (Math.random() - 0.5) * 2 ** 15;
      const want = Math.abs(slowRound11(x)) >= 2 ** 14 ? Math.sign(x) * Infinity : Math.abs(x) < 2 ** -14 ? 0 : slowRound11(x);
      if (roundMediump(x) !== want) throw new Error(`roundMediump(${x}) = ${roundMediump(x)}, want ${want}`);
    }
  });

  it('overflows d^2 where the shader would: length(vec3(200, 0, 0)) is Infinity in mediump', () => {
    // 200^2 = 40000 > 2^14. Math.hypot would say 200; the shader's dot product cannot.
    expect(FLOAT64.length3(200, 0, 0)).toBe(200);
    expect(FLOAT32.length3(200, 0, 0)).toBe(200);
    expect(MEDIUMP.length3(200, 0, 0)).toBe(Infinity);
    expect(FP16.length3(200, 0, 0)).toBe(200); // binary16 reaches 65504
    // And with it, attenuation at distance 200 is 0 in mediump, not 1/40000.
    expect(attenuation([0, 0, 1], 200, MEDIUMP)).toBe(0);
  });

  it('runs the vertex stage at highp (float32) whatever the fragment stage gets', () => {
    expect(precisionStages('mediump').vertex).toBe(FLOAT32);
    expect(precisionStages('mediump').fragment).toBe(MEDIUMP);
    expect(precisionStages('float64').fragment).toBe(FLOAT64);
    expect(() => precisionStages('lowp')).toThrow(/unknown precision/);
  });
});

describe('the lighting twin\'s arithmetic argument', () => {
  const rnd = () => Math.random() * 2 - 1;
  const unit = () => { const v = [rnd(), rnd(), rnd()]; const l = Math.hypot(...v); return v.map((x) => x / l); };

  // The lecture's equation written out again, plainly, in float64 and with none of the twin's
  // code: d^2 spelt out (not Horner's form), the spot's cone by the angle, h and r by hand.
  // lighting(..., FLOAT64) must be this, to the last few bits; FLOAT32 must not be (the argument
  // is really used).
  const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const dot3 = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const unit3 = (a) => { const l = Math.hypot(a[0], a[1], a[2]); return [a[0] / l, a[1] / l, a[2] / l]; };
  function textbook(lights, m, p, n, v) {
    const out = [0, 0, 0];
    for (const L of lights) {
      if (L.type === 'ambient') { for (let c = 0; c < 3; c++) out[c] += m.ka[c] * L.Ia[c]; continue; }
      let i, f = 1, Ia = [0, 0, 0];
      if (L.type === 'directional') {
        i = unit3(L.direction.map((x) => -x));
      } else {
        const t = sub(L.position, p), d = Math.hypot(t[0], t[1], t[2]);
        i = [t[0] / d, t[1] / d, t[2] / d];
        const [a, b, cq] = L.attenuation;
        f = Math.min(1 / (a + b * d + cq * d * d), 1e4);
        if (L.type === 'spot') {
          const angle = (Math.acos(Math.min(1, dot3(unit3(L.direction), i.map((x) => -x)))) * 180) / Math.PI;
          f *= angle <= L.cutoff ? Math.cos((angle * Math.PI) / 180) ** L.exponent : 0;
        }
        Ia = L.Ia;
      }
      const costheta = dot3(i, n);
      let cosphi;
      if (m.specular === 'blinn-phong') cosphi = dot3(n, unit3([i[0] + v[0], i[1] + v[1], i[2] + v[2]]));
      else cosphi = dot3([2 * costheta * n[0] - i[0], 2 * costheta * n[1] - i[1], 2 * costheta * n[2] - i[2]], v);
      const spec = costheta > 0 && cosphi > 0 ? cosphi ** m.alpha : 0;
      for (let c = 0; c < 3; c++) out[c] += f * (m.ka[c] * Ia[c] + m.kd[c] * L.Id[c] * Math.max(costheta, 0) + m.ks[c] * L.Is[c] * spec);
    }
    return out;
  }

  it('is plain float64 arithmetic when it is FLOAT64: the textbook equation written out apart, to 1e-12; FLOAT32 rounds', () => {
    const r = rng(1107);
    const rn = () => r() * 2 - 1;
    const u = () => unit3([rn(), rn(), rn()]);
    const lights = [
      { type: 'ambient', Ia: [0.1, 0.2, 0.3] },
      { type: 'point', position: [1, 2, 3], Ia: [0.1, 0.1, 0.1], Id: [0.7, 0.6, 0.5], Is: [0.8, 0.8, 0.8], attenuation: [1, 0.1, 0.05] },
      { type: 'spot', position: [-1, 1, 2], direction: [0.3, -0.2, -1], exponent: 7, cutoff: 15, Ia: [0.05, 0, 0], Id: [0.5, 0.5, 0.5], Is: [0.3, 0.3, 0.3], attenuation: [1, 0, 0.2] },
      { type: 'directional', direction: [-1, -1, -1], Id: [0.2, 0.2, 0.2], Is: [0.4, 0.4, 0.4] },
    ];
    let compared = 0, rounded = 0, inCone = 0, guarded = 0;
    for (let k = 0; k < 2000; k++) {
      const m = { ka: [0.3, 0.2, 0.1], kd: [0.6, 0.5, 0.4], ks: [0.9, 0.9, 0.9], alpha: 1 + (k % 300), specular: k % 2 ? 'phong' : 'blinn-phong' };
      const p = [rn(), rn(), rn() - 2], n = u(), v = u();
      // Skip the knife edges, where a rounding may fall either side of a comparison.
      const spot = lights[2];
      const cosS = dot3(unit3(spot.direction), unit3(sub(p, spot.position)));
      if (Math.abs(cosS - Math.cos((spot.cutoff * Math.PI) / 180)) < 1e-9) continue;
      if (lights.slice(1).some((L) => Math.abs(dot3(L.position ? unit3(sub(L.position, p)) : unit3(L.direction.map((x) => -x)), n)) < 1e-9)) continue;
      const want = textbook(lights, m, p, n, v);
      const got = lighting([], lights, m, p, n, v, FLOAT64);
      for (let c = 0; c < 3; c++) expect(Math.abs(got[c] - want[c]), `case ${k}, channel ${c}`).toBeLessThan(1e-12 * Math.max(1, Math.abs(want[c])));
      compared++;
      if (cosS > Math.cos((spot.cutoff * Math.PI) / 180)) inCone++;
      if (dot3(unit3(sub(lights[1].position, p)), n) <= 0) guarded++;
      const f32 = lighting([], lights, m, p, n, v, FLOAT32);
      if (f32.some((x, c) => x !== got[c])) rounded++;
    }
    // The cases cover what the textbook's branches do: inside and outside the cone, in front of
    // and behind the surface; and float32 rounds nearly every one of them.
    expect(compared).toBeGreaterThan(1990);
    expect(inCone).toBeGreaterThan(50);
    expect(compared - inCone).toBeGreaterThan(50);
    expect(guarded).toBeGreaterThan(200);
    expect(rounded).toBeGreaterThan(0.9 * compared);
  });

  it('rounds every step in float32: phongReflection against the same equation written with Math.fround', () => {
    const f = Math.fround;
    for (let k = 0; k < 2000; k++) {
      const n = unit().map(f), i = unit().map(f), v = unit().map(f);
      const m = { ka: [0.5, 0.5, 0.5], kd: [0.5, 0.5, 0.5], ks: [1, 1, 1], alpha: 10, specular: 'phong' };
      const c = f(f(f(i[0] * n[0]) + f(i[1] * n[1])) + f(i[2] * n[2]));
      const r = [0, 1, 2].map((j) => f(f(f(2 * c) * n[j]) - i[j]));
      const cosphi = f(f(f(r[0] * v[0]) + f(r[1] * v[1])) + f(r[2] * v[2]));
      const shine = c > 0 ? f(Math.pow(Math.max(cosphi, 0), 10)) : 0;
      const I = f(0.8), A = f(0.1);
      const want = f(f(f(f(0.5) * A) + f(f(f(0.5) * I) * Math.max(c, 0))) + f(f(1 * I) * shine));
      const got = phongReflection([], n, i, v, [0, 0, 1], [A, A, A], [I, I, I], [I, I, I], { ...m, ka: m.ka.map(f), kd: m.kd.map(f) }, FLOAT32);
      expect(got[0]).toBe(want);
    }
  });

  it('quantizes a sharp highlight in mediump: near the peak, cos phi takes only 2^-11 steps', () => {
    // n . h within 0.05 rad of the peak: in float64 every angle gives its own value, in
    // mediump n . h in [cos 0.05, 1] = [0.99875, 1] can only be 1, 1 - 2^-11, 1 - 2^-10, ...:
    // (1 - cos 0.05) / 2^-11 = 2.6, so at most 4 distinct highlights.
    const m = { ka: [0, 0, 0], kd: [0, 0, 0], ks: [1, 1, 1], alpha: 512, specular: 'blinn-phong' };
    const levels = (ar) => {
      const seen = new Set();
      for (let k = 0; k < 1000; k++) {
        const a = (0.05 * k) / 1000;
        const n = [Math.sin(a), 0, Math.cos(a)].map(ar.round), i = [0, 0, 1], v = [0, 0, 1];
        const h = halfway([], i, v, ar);
        seen.add(phongReflection([], n, i, v, h, [0, 0, 0], [0, 0, 0], [1, 1, 1], m, ar)[0]);
      }
      return seen.size;
    };
    expect(levels(FLOAT64)).toBeGreaterThan(900);
    expect(levels(MEDIUMP)).toBeLessThanOrEqual(4);
  });
});

describe('what precision costs the reference image', () => {
  it('float32 stays within 1/255 of float64; mediump bands an alpha = 512 highlight by tens of levels', () => {
    const scene = readScene({
      mesh: { shape: 'sphere' }, camera: { eye: [0, 0, 3] },
      material: { ka: [0.3, 0.3, 0.3], kd: [0.6, 0.6, 0.6], ks: [0.6, 0.6, 0.6], alpha: 512 },
      lights: [{ type: 'point', position: [2, 2, 3], Ia: [0.1, 0.1, 0.1], Id: [0.7, 0.7, 0.7], Is: [0.8, 0.8, 0.8] }],
    });
    const size = { width: 160, height: 160 };
    const exact = referenceImage(scene, null, size);
    const f32 = errorMeasures(referenceImage(scene, null, { ...size, precision: 'float32' }), exact);
    const half = errorMeasures(referenceImage(scene, null, { ...size, precision: 'mediump' }), exact);
    // float32's relative error is 2^-24 a step: far below the 8-bit output's 2^-9 half step.
    expect(f32.interior.max).toBeLessThanOrEqual(1);
    // mediump's cos phi near 1 moves in steps of 2^-11, and (1 - 2^-11)^512 = 0.78: a single
    // step takes 22% of the highlight, ks Is x 0.22 x 255 = 0.48 x 0.22 x 255 = 27 levels at the
    // peak (and the normalizations before it can take more than one step).
    expect(half.interior.max).toBeGreaterThanOrEqual(15);
  });
});
