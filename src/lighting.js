// The JavaScript twin of shaders/phong-reflection.glsl and shaders/lights.glsl: the same
// functions, the same names, the same order of operations, in float64. Tests hold the GPU's
// pixels against it, and the reference renderer and the pixel probe evaluate it. Read the
// files side by side. Vectors are arrays (or typed arrays) of 3; results go to `out`.
//
// Here lights are scene lights as the scene file gives them: positions and directions in the
// same space as the point p (the tests use world space; the GPU works in eye space, where the
// renderer has moved them). Directions need not be unit length: they are normalized here.

const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/** float attenuation(vec3 abc, float d): 1 / (a + b d + c d^2). */
export function attenuation(abc, d) {
  return 1 / (abc[0] + abc[1] * d + abc[2] * d * d);
}

/** The halfway vector h = (i + v) / |i + v| (Blinn-Phong). */
export function halfway(out, i, v) {
  const x = i[0] + v[0], y = i[1] + v[1], z = i[2] + v[2];
  const l = Math.hypot(x, y, z);
  out[0] = x / l; out[1] = y / l; out[2] = z / l;
  return out;
}

/**
 * vec3 phongReflection(n, i, v, h, Ia, Id, Is, m): Ra + Rd + Rs for unit n, i, v (and h, used
 * by Blinn-Phong only) and attenuated intensities. m = { ka, kd, ks, alpha, specular }.
 */
export function phongReflection(out, n, i, v, h, Ia, Id, Is, m) {
  const costheta = dot(i, n);
  const diffuse = Math.max(costheta, 0);
  let cosphi;
  if (m.specular === 'blinn-phong') {
    cosphi = dot(n, h);
  } else {
    // r = 2 (i . n) n - i
    const r0 = 2 * costheta * n[0] - i[0], r1 = 2 * costheta * n[1] - i[1], r2 = 2 * costheta * n[2] - i[2];
    cosphi = r0 * v[0] + r1 * v[1] + r2 * v[2];
  }
  const costhetag0 = costheta > 0 ? 1 : 0;
  const hasSpecular = m.ks[0] > 0 || m.ks[1] > 0 || m.ks[2] > 0; // SPECULAR 0: no term at all
  const shine = hasSpecular ? Math.pow(Math.max(cosphi, 0), m.alpha) * costhetag0 : 0;
  for (let k = 0; k < 3; k++) {
    out[k] = m.ka[k] * Ia[k] + m.kd[k] * Id[k] * diffuse + m.ks[k] * Is[k] * shine;
  }
  return out;
}

/**
 * What one light delivers at point p: { i, f } with i the unit vector towards the light and f
 * the factor on its intensities (attenuation, and the spot's cone), as in lights.glsl.
 */
export function incidence(L, p) {
  if (L.type === 'directional') {
    const l = Math.hypot(...L.direction);
    return { i: [-L.direction[0] / l, -L.direction[1] / l, -L.direction[2] / l], f: 1 };
  }
  const tx = L.position[0] - p[0], ty = L.position[1] - p[1], tz = L.position[2] - p[2];
  const d = Math.hypot(tx, ty, tz);
  const i = [tx / d, ty / d, tz / d];
  let f = attenuation(L.attenuation, d);
  if (L.type === 'spot') {
    const ul = Math.hypot(...L.direction);
    // cos theta_s = u . (p - p0) / |p - p0| = u . (-i)
    const cosS = -(L.direction[0] * i[0] + L.direction[1] * i[1] + L.direction[2] * i[2]) / ul;
    const cosCutoff = Math.cos((L.cutoff * Math.PI) / 180);
    f *= cosS >= cosCutoff && cosS > 0 ? Math.pow(cosS, L.exponent) : 0;
  }
  return { i, f };
}

/** vec3 lighting(p, n, v): the sum over every light (not clamped; the caller clamps once). */
export function lighting(out, lights, m, p, n, v) {
  out[0] = 0; out[1] = 0; out[2] = 0;
  const one = [0, 0, 0];
  const h = [0, 0, 0];
  const zero = [0, 0, 0];
  for (const L of lights) {
    if (L.type === 'ambient') {
      for (let k = 0; k < 3; k++) out[k] += m.ka[k] * L.Ia[k];
      continue;
    }
    const { i, f } = incidence(L, p);
    halfway(h, i, v);
    const Ia = L.type === 'directional' ? zero : L.Ia.map((x) => f * x);
    phongReflection(one, n, i, v, h, Ia, L.Id.map((x) => f * x), L.Is.map((x) => f * x), m);
    out[0] += one[0]; out[1] += one[1]; out[2] += one[2];
  }
  return out;
}

/** Shorthand for one point light: lighting(out, [L], m, p, n, v). */
export function pointLightReflection(out, L, m, p, n, v) {
  return lighting(out, [{ type: 'point', ...L }], m, p, n, v);
}

/** clamp(x, 0.0, 1.0) per component. */
export function clamp01(out, a) {
  for (let k = 0; k < 3; k++) out[k] = Math.min(Math.max(a[k], 0), 1);
  return out;
}
