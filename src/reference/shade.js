// One evaluation of the equation as the shaders make it: the body shared by gouraud.vert,
// flat.vert and phong.frag,
//
//   n = normalize(n); v = normalize(-p); color = clamp(lighting(p, n, v), 0.0, 1.0);
//
// with p the eye-space point and n its (not yet unit) eye-space normal, evaluated by the JS
// twin (src/shading/lighting.js) in a stage's arithmetic. The stage's uniforms (the frame's eye-space
// lights, the material) are rounded to its precision once, as uploading them to a shader at
// that precision would; the frame's pitfalls become the arithmetic's switches, as they become
// the program's defines.
import { lighting, lightingVaryings, normalize, clamp01 } from '../shading/lighting.js';

// A number, array or typed array rounded by `round`; anything else as it is.
function roundValue(v, round) {
  if (typeof v === 'number') return round(v);
  if (Array.isArray(v) || ArrayBuffer.isView(v)) return Array.from(v, (x) => (typeof x === 'number' ? round(x) : x));
  return v;
}

/** A light or material with every number rounded by `round` (a uniform at that precision). */
function roundValues(obj, round) {
  const out = {};
  for (const [k, v] of Object.entries(obj)) out[k] = k === 'cutoff' || k === 'index' ? v : roundValue(v, round);
  return out;
}

/**
 * A program stage for `frame` (src/shading/frame.js) in arithmetic `ar`: { ar, lights, material,
 * noRenormalize } with the lights in eye space, in scene order, and the pitfalls' switches.
 */
export function shaderStage(frame, ar) {
  const pit = frame.pitfalls;
  const stageAr = pit.noMax || pit.noSpecularGuard ? Object.freeze({ ...ar, noMax: Boolean(pit.noMax), noSpecularGuard: Boolean(pit.noSpecularGuard) }) : ar;
  return {
    ar: stageAr,
    lights: frame.lights.list.map((L) => roundValues(L, ar.round)),
    material: roundValues(frame.material, ar.round),
    // PITFALL_NO_RENORMALIZE: only Phong's fragment stage has it (program-features.js).
    noRenormalize: frame.program.defines.PITFALL_NO_RENORMALIZE === 1,
    twoSided: frame.program.defines.TWO_SIDED === 1,
    // gouraud.vert's CLAMP_VERTEX_COLOR: every other stage clamps what it outputs.
    clamp: frame.program.defines.CLAMP_VERTEX_COLOR !== 0,
    n: [0, 0, 0], v: [0, 0, 0], p: [0, 0, 0], mv: [0, 0, 0], raw: [0, 0, 0],
  };
}

/**
 * out = clamp(lighting(p, normalize(n), normalize(-p)), 0, 1) in the stage's arithmetic (not
 * clamped in a Gouraud vertex stage with CLAMP_VERTEX_COLOR 0; n turned toward the eye under
 * TWO_SIDED). p and n
 * are rounded to it first (a varying or attribute read at that precision). `varyings`, when
 * given, are the interpolated per-light vectors (lighting.js: lightingVaryings) and, under the
 * no-renormalization pitfall, `view`: the interpolated unit v, used as is with n.
 */
export function shade(out, stage, p, n, varyings = null) {
  const { ar } = stage;
  const R = ar.round;
  const q = stage.p;
  q[0] = R(p[0]); q[1] = R(p[1]); q[2] = R(p[2]);
  stage.raw[0] = R(n[0]); stage.raw[1] = R(n[1]); stage.raw[2] = R(n[2]);
  if (stage.noRenormalize) {
    // phong.frag's PITFALL: n and v as interpolated, shorter than unit between vertices.
    stage.n[0] = stage.raw[0]; stage.n[1] = stage.raw[1]; stage.n[2] = stage.raw[2];
    const w = varyings.view;
    stage.v[0] = R(w[0]); stage.v[1] = R(w[1]); stage.v[2] = R(w[2]);
  } else {
    normalize(stage.n, stage.raw, ar);
    stage.mv[0] = -q[0]; stage.mv[1] = -q[1]; stage.mv[2] = -q[2];
    normalize(stage.v, stage.mv, ar);
  }
  if (stage.twoSided) {
    // FACE_VIEWER of lights.glsl: seen from behind, the normal turns toward the eye.
    const N = stage.n, V = stage.v;
    if (R(R(R(N[0] * V[0]) + R(N[1] * V[1])) + R(N[2] * V[2])) < 0) { N[0] = -N[0]; N[1] = -N[1]; N[2] = -N[2]; }
  }
  if (varyings) lightingVaryings(out, stage.lights, stage.material, q, stage.n, stage.v, varyings, ar);
  else lighting(out, stage.lights, stage.material, q, stage.n, stage.v, ar);
  return stage.clamp ? clamp01(out, out) : out;
}
