// A pixel's ray in eye space, through the frame's own projection (src/shading/frame.js): what the GPU
// rasterizes at that pixel lies on it. The reference's ray caster and the pixel probe both use
// it, so they look through the same pixel centre the GPU samples.

/**
 * The eye-space ray through pixel (px, py) (row 0 at the top) of a width x height viewport, at
 * its centre, as WebGL samples it: origin on the near plane, origin + dir on the far plane (a
 * parameter t in [0, 1] spans the depth range). `inverseProjection`: float64, column-major.
 */
export function pixelRay(inverseProjection, width, height, px, py, out = { origin: [0, 0, 0], dir: [0, 0, 0] }) {
  const x = ((px + 0.5) / width) * 2 - 1;
  const y = 1 - ((py + 0.5) / height) * 2;
  const m = inverseProjection;
  // Unproject (x, y, z) for z = -1 (near) and z = 1 (far).
  const wn = m[3] * x + m[7] * y - m[11] + m[15];
  const ox = (m[0] * x + m[4] * y - m[8] + m[12]) / wn;
  const oy = (m[1] * x + m[5] * y - m[9] + m[13]) / wn;
  const oz = (m[2] * x + m[6] * y - m[10] + m[14]) / wn;
  const wf = m[3] * x + m[7] * y + m[11] + m[15];
  out.origin[0] = ox; out.origin[1] = oy; out.origin[2] = oz;
  out.dir[0] = (m[0] * x + m[4] * y + m[8] + m[12]) / wf - ox;
  out.dir[1] = (m[1] * x + m[5] * y + m[9] + m[13]) / wf - oy;
  out.dir[2] = (m[2] * x + m[6] * y + m[10] + m[14]) / wf - oz;
  return out;
}
