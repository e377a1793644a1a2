// The JavaScript twin of shaders/phong-reflection.glsl and shaders/lights.glsl: the same
// functions, the same names, the same order of operations, in float64. Tests hold the GPU's
// pixels against it, and the reference renderer and the pixel probe evaluate it. Read the
// files side by side. Vectors are arrays (or typed arrays) of 3; results go to `out`.
//
// Here lights are scene lights as the scene file gives them: positions and directions in the
// same space as the point p (the tests use world space; the GPU works in eye space, where the
// renderer has moved them). Directions need not be unit length: they are normalized here.
//
// Every function takes an optional last argument `ar`, the arithmetic: `round(x)` is applied
// to the result of each operation (in the order the GLSL evaluates them), `length3(x, y, z)` is
// GLSL's length() and `pow(x, y)` its pow(). The default, FLOAT64, is plain JavaScript: round is
// the identity and length3 is sqrt(x^2 + y^2 + z^2).
// src/reference/precision.js makes float32 and mediump (fp16) arithmetics, to see what a
// shader's precision costs.

/**
 * x^y for the float64 arithmetic: a whole exponent up to POW_BY_SQUARING_MAX (the lecture's
 * shininess 10, the presets' exponents) by repeated squaring; any other y is Math.pow's. Each
 * squaring doubles the relative error it is given, so the result is within about y ulps of
 * the exact power: at most 1.5e-14 of it at y = 128, eleven orders below one 8-bit step
 * (tests/shading/lighting.test.js holds it against exact BigInt powers). Why not Math.pow:
 * docs/lighting.md, "The JavaScript twin's pow".
 */
export const POW_BY_SQUARING_MAX = 128;
function pow64(x, y) {
  if (!(y >= 0 && y <= POW_BY_SQUARING_MAX && Math.floor(y) === y)) return Math.pow(x, y);
  let r = 1, b = x;
  for (let n = y; n > 0; n >>= 1) {
    if (n & 1) r *= b;
    if (n > 1) b *= b;
  }
  return r;
}

/** JavaScript's own arithmetic (float64): what every function here uses when given none. */
// length3 is GLSL's length(), sqrt(dot(a, a)): no rescaling against overflow (Math.hypot's,
// which is also several times slower), as the shader has none; float64 overflows only past 1e154.
export const FLOAT64 = Object.freeze({ name: 'float64', round: (x) => x, length3: (x, y, z) => Math.sqrt(x * x + y * y + z * z), pow: pow64 });

const dot = (a, b, R) => R(R(R(a[0] * b[0]) + R(a[1] * b[1])) + R(a[2] * b[2]));

/** MAX_ATTENUATION of the GLSL: a light on the surface (d -> 0, a = 0) saturates instead of NaN. */
const MAX_ATTENUATION = 1e4;

/** float attenuation(vec3 abc, float d): min(1 / (a + d (b + c d)), MAX_ATTENUATION), Horner's form. */
export function attenuation(abc, d, ar = FLOAT64) {
  const R = ar.round;
  return Math.min(R(1 / R(abc[0] + R(d * R(abc[1] + R(abc[2] * d))))), MAX_ATTENUATION);
}

/** vec3 normalize(vec3 a): a / |a| (GLSL's built-in, as the shaders use it on n, v and h). */
export function normalize(out, a, ar = FLOAT64) {
  const R = ar.round;
  const l = ar.length3(a[0], a[1], a[2]);
  out[0] = R(a[0] / l); out[1] = R(a[1] / l); out[2] = R(a[2] / l);
  return out;
}

/** The halfway vector h = (i + v) / |i + v| (Blinn-Phong). */
export function halfway(out, i, v, ar = FLOAT64) {
  const R = ar.round;
  const x = R(i[0] + v[0]), y = R(i[1] + v[1]), z = R(i[2] + v[2]);
  const l = ar.length3(x, y, z);
  out[0] = R(x / l); out[1] = R(y / l); out[2] = R(z / l);
  return out;
}

/**
 * vec3 phongReflection(n, i, v, h, Ia, Id, Is, m): Ra + Rd + Rs for unit n, i, v (and h, used
 * by Blinn-Phong only) and attenuated intensities. m = { ka, kd, ks, alpha, specular }.
 * The arithmetic's pitfall switches (ar.noMax, ar.noSpecularGuard) are PITFALL_NO_MAX and
 * PITFALL_NO_GUARD of the GLSL.
 */
export function phongReflection(out, n, i, v, h, Ia, Id, Is, m, ar = FLOAT64) {
  const R = ar.round;
  const costheta = dot(i, n, R);
  const diffuse = ar.noMax ? costheta : Math.max(costheta, 0);
  let cosphi;
  if (m.specular === 'blinn-phong') {
    cosphi = dot(n, h, R);
  } else {
    // r = 2 (i . n) n - i
    const c2 = R(2 * costheta);
    const r0 = R(R(c2 * n[0]) - i[0]), r1 = R(R(c2 * n[1]) - i[1]), r2 = R(R(c2 * n[2]) - i[2]);
    cosphi = R(R(R(r0 * v[0]) + R(r1 * v[1])) + R(r2 * v[2]));
  }
  const costhetag0 = ar.noSpecularGuard || costheta > 0 ? 1 : 0;
  const hasSpecular = m.ks[0] > 0 || m.ks[1] > 0 || m.ks[2] > 0; // SPECULAR 0: no term at all
  // No pow where r.v <= 0, as in the GLSL: pow(0, 0) is undefined there (JS would say 1).
  const shine = hasSpecular && cosphi > 0 ? ar.pow(cosphi, m.alpha) * costhetag0 : 0;
  for (let k = 0; k < 3; k++) {
    out[k] = R(R(R(m.ka[k] * Ia[k]) + R(R(m.kd[k] * Id[k]) * diffuse)) + R(R(m.ks[k] * Is[k]) * shine));
  }
  return out;
}

/**
 * What one light delivers at point p: out = { i, f } with i the unit vector towards the light
 * and f the factor on its intensities (attenuation, and the spot's cone), as in lights.glsl.
 * `n` is the normal (TO_LIGHT takes i = n for a light exactly at p); `iv`, when given, is the
 * interpolated unit i of the no-renormalization pitfall (LIGHT_DIR_VARYINGS), used as is.
 */
export function incidence(L, p, ar = FLOAT64, n = null, out = { i: [0, 0, 0], f: 0 }, iv = null) {
  const R = ar.round;
  const i = out.i;
  if (L.type === 'directional') {
    if (iv) { i[0] = iv[0]; i[1] = iv[1]; i[2] = iv[2]; out.f = 1; return out; }
    const l = ar.length3(L.direction[0], L.direction[1], L.direction[2]);
    i[0] = R(-L.direction[0] / l); i[1] = R(-L.direction[1] / l); i[2] = R(-L.direction[2] / l);
    out.f = 1;
    return out;
  }
  const tx = R(L.position[0] - p[0]), ty = R(L.position[1] - p[1]), tz = R(L.position[2] - p[2]);
  // DISTANCE in lights.glsl: scaled by the largest component m, so no square overflows mediump.
  const m = Math.max(Math.abs(tx), Math.abs(ty), Math.abs(tz));
  const ux = m > 0 ? R(tx / m) : 0, uy = m > 0 ? R(ty / m) : 0, uz = m > 0 ? R(tz / m) : 0;
  const lu = ar.length3(ux, uy, uz);
  const d = R(m * lu);
  if (iv) {
    i[0] = iv[0]; i[1] = iv[1]; i[2] = iv[2];
  } else if (lu > 0) {
    i[0] = R(ux / lu); i[1] = R(uy / lu); i[2] = R(uz / lu);
  } else if (n) {
    // A light exactly at p has no direction: the GLSL's TO_LIGHT takes i = n there.
    i[0] = n[0]; i[1] = n[1]; i[2] = n[2];
  } else {
    i[0] = 0; i[1] = 0; i[2] = 0;
  }
  let f = attenuation(L.attenuation, d, ar);
  if (L.type === 'spot') {
    const ul = ar.length3(L.direction[0], L.direction[1], L.direction[2]);
    // cos theta_s = u . (p - p0) / |p - p0| = u . (-i)
    const cosS = R(-R(R(R(L.direction[0] * i[0]) + R(L.direction[1] * i[1])) + R(L.direction[2] * i[2])) / ul);
    // A uniform, computed on the CPU (src/shading/frame.js); a scene light as the file gives it has
    // only the angle.
    const cosCutoff = R(L.cosCutoff ?? Math.cos((L.cutoff * Math.PI) / 180));
    f = R(f * (cosS >= cosCutoff && cosS > 0 ? ar.pow(cosS, L.exponent) : 0));
  }
  out.f = f;
  return out;
}

// Scratch for sumLights: it runs per pixel in the reference, so it allocates nothing.
const S_ONE = [0, 0, 0], S_H = [0, 0, 0], S_IA = [0, 0, 0], S_ID = [0, 0, 0], S_IS = [0, 0, 0];
const S_INC = { i: [0, 0, 0], f: 0 };
const ZERO3 = Object.freeze([0, 0, 0]);

// The sum over every light of lights.glsl's lighting(). `varyings` is null or the interpolated
// per-light vectors the program reads instead of forming them here, by index in `lights`
// (ambient entries unused): `halfways` (HALFWAY_VARYINGS: h formed at the vertices) and
// `lightDirs` (LIGHT_DIR_VARYINGS: the no-renormalization pitfall's interpolated unit i).
function sumLights(out, lights, m, p, n, v, varyings, ar) {
  const R = ar.round;
  let r0 = 0, r1 = 0, r2 = 0;
  const halfways = varyings ? varyings.halfways : null;
  const lightDirs = varyings ? varyings.lightDirs : null;
  const blinn = m.specular === 'blinn-phong';
  for (let k = 0; k < lights.length; k++) {
    const L = lights[k];
    if (L.type === 'ambient') {
      r0 = R(r0 + R(m.ka[0] * L.Ia[0])); r1 = R(r1 + R(m.ka[1] * L.Ia[1])); r2 = R(r2 + R(m.ka[2] * L.Ia[2]));
      continue;
    }
    const { i, f } = incidence(L, p, ar, n, S_INC, lightDirs ? lightDirs[k] : null);
    // h only where Blinn-Phong reads it (the shader compiler drops HALFWAY's normalize too).
    if (blinn) {
      if (halfways) normalize(S_H, halfways[k], ar);
      else halfway(S_H, i, v, ar);
    }
    const Ia = L.type === 'directional' ? ZERO3 : S_IA;
    if (L.type !== 'directional') { S_IA[0] = R(f * L.Ia[0]); S_IA[1] = R(f * L.Ia[1]); S_IA[2] = R(f * L.Ia[2]); }
    S_ID[0] = R(f * L.Id[0]); S_ID[1] = R(f * L.Id[1]); S_ID[2] = R(f * L.Id[2]);
    S_IS[0] = R(f * L.Is[0]); S_IS[1] = R(f * L.Is[1]); S_IS[2] = R(f * L.Is[2]);
    phongReflection(S_ONE, n, i, v, S_H, Ia, S_ID, S_IS, m, ar);
    r0 = R(r0 + S_ONE[0]); r1 = R(r1 + S_ONE[1]); r2 = R(r2 + S_ONE[2]);
  }
  out[0] = r0; out[1] = r1; out[2] = r2;
  return out;
}

/** vec3 lighting(p, n, v): the sum over every light (not clamped; the caller clamps once). */
export function lighting(out, lights, m, p, n, v, ar = FLOAT64) {
  return sumLights(out, lights, m, p, n, v, null, ar);
}

/**
 * lighting(p, n, v) with the program's interpolated per-light varyings (see sumLights):
 * `varyings.halfways[k]` is light k's h as phong.vert formed it at the vertices and the
 * rasterizer interpolated (HALFWAY_VARYINGS: Phong shading with Blinn-Phong, at most six
 * lights), `varyings.lightDirs[k]` its interpolated unit i (the no-renormalization pitfall).
 */
export function lightingVaryings(out, lights, m, p, n, v, varyings, ar = FLOAT64) {
  return sumLights(out, lights, m, p, n, v, varyings, ar);
}

/** Shorthand for one point light: lighting(out, [L], m, p, n, v). */
export function pointLightReflection(out, L, m, p, n, v, ar = FLOAT64) {
  return lighting(out, [{ type: 'point', ...L }], m, p, n, v, ar);
}

/** clamp(x, 0.0, 1.0) per component. */
export function clamp01(out, a) {
  for (let k = 0; k < 3; k++) out[k] = Math.min(Math.max(a[k], 0), 1);
  return out;
}
