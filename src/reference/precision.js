// The arithmetics the reference renderer can evaluate the lighting in, for src/shading/lighting.js's
// last argument: each is { name, round, length3, pow }, and round(x) is applied to the result
// of every operation: float64, float32 (highp), mediump (the GLSL ES 1.00 minimum) and fp16
// (IEEE binary16), and which of them each program stage runs at. What each models, and what it
// does not (a GPU may round worse than once per operation), is docs/accuracy.md, §2.

import { FLOAT64 } from '../shading/lighting.js';

export { FLOAT64 };

// Veltkamp's splitting: c - (c - x) with c = (2^(53-11) + 1) x is x rounded to nearest on 11
// significant bits, ties to even, in three float64 operations (no exponent extraction). It is
// exact while |x| < 2^970; the callers below handle everything that large first.
const SPLIT = 2 ** 42 + 1;
function round11(x) {
  const c = SPLIT * x;
  return c - (c - x);
}

const MEDIUMP_MAX = 2 ** 14;
const MEDIUMP_MIN = 2 ** -14;
const HALF_MAX = 65504;
const HALF_MIN_NORMAL = 2 ** -14;
// Adding and subtracting 1.5 * 2^28 rounds a float64 below 2^27 to a multiple of 2^-24 (its
// unit in the last place), ties to even: binary16's subnormal spacing.
const HALF_SUBNORMAL = 1.5 * 2 ** 28;

/**
 * x rounded to the GLSL ES 1.00 mediump minimum: 11 significant bits, ties to even; +-Infinity
 * from 2^14 (past the promised range, so an overflow shows); below 2^-14 a signed zero.
 */
export function roundMediump(x) {
  if (!(Math.abs(x) < MEDIUMP_MAX)) return Number.isNaN(x) ? x : x > 0 ? Infinity : -Infinity;
  const r = round11(x);
  if (Math.abs(r) >= MEDIUMP_MAX) return r > 0 ? Infinity : -Infinity;
  if (Math.abs(r) < MEDIUMP_MIN) return r < 0 || Object.is(r, -0) ? -0 : 0;
  return r;
}

/** x rounded to IEEE 754 binary16 (round to nearest, ties to even; overflow to Infinity). */
export function roundHalf(x) {
  const a = Math.abs(x);
  if (!(a < 65520)) return Number.isNaN(x) ? x : x > 0 ? Infinity : -Infinity;
  if (a < HALF_MIN_NORMAL) {
    const r = (x + HALF_SUBNORMAL) - HALF_SUBNORMAL;
    return r === 0 && (x < 0 || Object.is(x, -0)) ? -0 : r;
  }
  const r = round11(x);
  return Math.abs(r) > HALF_MAX ? (r > 0 ? Infinity : -Infinity) : r;
}

/**
 * An arithmetic from its rounding: length3 is sqrt(dot(a, a)) rounded at every step (so, unlike
 * Math.hypot, its squares overflow where the shader's would), pow is correctly rounded.
 */
export function arithmetic(name, round) {
  return Object.freeze({
    name,
    round,
    length3: (x, y, z) => round(Math.sqrt(round(round(round(x * x) + round(y * y)) + round(z * z)))),
    pow: (x, y) => round(Math.pow(x, y)),
  });
}

export const FLOAT32 = arithmetic('float32', Math.fround);
export const MEDIUMP = arithmetic('mediump', roundMediump);
export const FP16 = arithmetic('fp16', roundHalf);

// A precision setting for a whole program: the vertex stage always runs at highp (GLSL ES 1.00
// gives vertex shaders highp float by default, and shaders/*.vert never lower it); the fragment
// stage runs at what shaders/precision.glsl gets (highp where the device has it, else mediump).
// `uniforms`: how the frame's matrices and lights are stored (src/shading/frame.js createFrame): as
// the GPU gets them (float32), except in the exact float64 image.
export const PRECISIONS = Object.freeze({
  float64: Object.freeze({ name: 'float64', vertex: FLOAT64, fragment: FLOAT64, uniforms: Float64Array }),
  float32: Object.freeze({ name: 'float32', vertex: FLOAT32, fragment: FLOAT32, uniforms: Float32Array }),
  mediump: Object.freeze({ name: 'mediump', vertex: FLOAT32, fragment: MEDIUMP, uniforms: Float32Array }),
  fp16: Object.freeze({ name: 'fp16', vertex: FLOAT32, fragment: FP16, uniforms: Float32Array }),
});

/** The stages' arithmetics for a precision name ('float64', 'float32', 'mediump', 'fp16'). */
export function precisionStages(name = 'float64') {
  const p = PRECISIONS[name];
  if (!p) throw new RangeError(`unknown precision "${name}"; one of ${Object.keys(PRECISIONS).join(', ')}`);
  return p;
}
