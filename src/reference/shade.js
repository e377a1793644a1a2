// One evaluation of the equation as the shaders make it: the body shared by gouraud.vert,
// flat.vert and phong.frag,
//
//   n = normalize(n); v = normalize(-p); color = clamp(lighting(p, n, v), 0.0, 1.0);
//
// with p the eye-space point and n its (not yet unit) eye-space normal, evaluated by the JS
// twin (src/lighting.js) in a stage's arithmetic. The stage's uniforms (lights, material) are
// rounded to its precision once, as uploading them to a shader at that precision would.
import { lighting, lightingHalfwayVaryings, normalize, clamp01 } from '../lighting.js';
import { roundValues } from './space.js';

/**
 * A program stage: { ar, lights, material } with `lights` in eye space (space.js: eyeLights).
 * halfwayVaryings: the Phong program interpolates Blinn-Phong's h (shaders/phong.vert).
 */
export function shaderStage(lights, material, ar) {
  return {
    ar,
    lights: lights.map((L) => roundValues(L, ar.round)),
    material: roundValues(material, ar.round),
    n: [0, 0, 0], v: [0, 0, 0], p: [0, 0, 0], mv: [0, 0, 0], raw: [0, 0, 0],
  };
}

/**
 * out = clamp(lighting(p, normalize(n), normalize(-p)), 0, 1) in the stage's arithmetic. p and n
 * are rounded to it first (a varying or attribute read at that precision). `halfways`, when
 * given, are the interpolated v_halfway varyings (one per light, by index).
 */
export function shade(out, stage, p, n, halfways = null) {
  const { ar } = stage;
  const R = ar.round;
  const q = stage.p;
  q[0] = R(p[0]); q[1] = R(p[1]); q[2] = R(p[2]);
  stage.raw[0] = R(n[0]); stage.raw[1] = R(n[1]); stage.raw[2] = R(n[2]);
  normalize(stage.n, stage.raw, ar);
  stage.mv[0] = -q[0]; stage.mv[1] = -q[1]; stage.mv[2] = -q[2];
  normalize(stage.v, stage.mv, ar);
  if (halfways) {
    const h = halfways.map((x) => (x ? [R(x[0]), R(x[1]), R(x[2])] : x));
    lightingHalfwayVaryings(out, stage.lights, stage.material, q, stage.n, stage.v, h, ar);
  } else {
    lighting(out, stage.lights, stage.material, q, stage.n, stage.v, ar);
  }
  return clamp01(out, out);
}
