// Projections, from gl-matrix (the lecture uses a fixed one; the lab lets you choose).
// perspective: fovy in degrees, aspect = width / height of the viewport.
// orthographic: the box is used exactly as the scene gives it, whatever the viewport's aspect.
import { mat4 } from 'gl-matrix';

export function projectionMatrix(p, aspect, out = mat4.create()) {
  if (p.type === 'orthographic') return mat4.ortho(out, p.left, p.right, p.bottom, p.top, p.near, p.far);
  return mat4.perspective(out, (p.fovy * Math.PI) / 180, aspect, p.near, p.far);
}
