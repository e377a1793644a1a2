// The JavaScript twin of shaders/phong-reflection.glsl: the same functions, the same names, the
// same order of operations, in float64. Tests hold the GPU's pixels against it, and later the
// reference renderer and the pixel probe evaluate it. Read the two files side by side.
// Vectors are arrays (or typed arrays) of 3; results are written to `out` and returned.

const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/** float attenuation(vec3 abc, float d): 1 / (a + b d + c d^2). */
export function attenuation(abc, d) {
  return 1 / (abc[0] + abc[1] * d + abc[2] * d * d);
}

/**
 * vec3 phongReflection(n, i, v, Ia, Id, Is, m): Ra + Rd + Rs for unit n, i, v and attenuated
 * intensities. m = { ka, kd, ks, alpha }.
 */
export function phongReflection(out, n, i, v, Ia, Id, Is, m) {
  const costheta = dot(i, n);
  const diffuse = Math.max(costheta, 0);
  // r = 2 (i . n) n - i
  const r0 = 2 * costheta * n[0] - i[0], r1 = 2 * costheta * n[1] - i[1], r2 = 2 * costheta * n[2] - i[2];
  const cosphi = r0 * v[0] + r1 * v[1] + r2 * v[2];
  const costhetag0 = costheta > 0 ? 1 : 0;
  const shine = Math.pow(Math.max(cosphi, 0), m.alpha) * costhetag0;
  for (let k = 0; k < 3; k++) {
    out[k] = m.ka[k] * Ia[k] + m.kd[k] * Id[k] * diffuse + m.ks[k] * Is[k] * shine;
  }
  return out;
}

/**
 * vec3 pointLightReflection(L, m, p, n, v): one point light L = { position, Ia, Id, Is,
 * attenuation } (position in the same space as p: eye space on the GPU).
 */
export function pointLightReflection(out, L, m, p, n, v) {
  const tx = L.position[0] - p[0], ty = L.position[1] - p[1], tz = L.position[2] - p[2];
  const d = Math.hypot(tx, ty, tz);
  const i = [tx / d, ty / d, tz / d];
  const att = attenuation(L.attenuation, d);
  const scaled = (I) => [att * I[0], att * I[1], att * I[2]];
  return phongReflection(out, n, i, v, scaled(L.Ia), scaled(L.Id), scaled(L.Is), m);
}

/** vec3 lighting(p, n, v): the sum over every light (not clamped; the caller clamps once). */
export function lighting(out, lights, m, p, n, v) {
  out[0] = 0; out[1] = 0; out[2] = 0;
  const one = [0, 0, 0];
  for (const L of lights) {
    pointLightReflection(one, L, m, p, n, v);
    out[0] += one[0]; out[1] += one[1]; out[2] += one[2];
  }
  return out;
}

/** clamp(x, 0.0, 1.0) per component. */
export function clamp01(out, a) {
  for (let k = 0; k < 3; k++) out[k] = Math.min(Math.max(a[k], 0), 1);
  return out;
}
