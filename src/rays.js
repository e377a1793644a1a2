// Pixel -> world-space ray for a scene's camera (gl-matrix: inverse of projection * view, in
// float64 so a hit can be checked to 1e-9). (px, py) in pixels with row 0 at the top; the ray
// passes through the pixel's centre. Returns { origin (on the near plane), dir (unit), far }.
import { mat4, vec3, vec4 } from 'gl-matrix';

export function pixelRay(scene, width, height, px, py) {
  const { eye, at, up, projection: p } = scene.camera;
  const M = () => new Float64Array(16);
  const view = mat4.lookAt(M(), eye, at, up);
  const proj = p.type === 'orthographic'
    ? mat4.ortho(M(), p.left, p.right, p.bottom, p.top, p.near, p.far)
    : mat4.perspective(M(), (p.fovy * Math.PI) / 180, width / height, p.near, p.far);
  const inv = mat4.invert(M(), mat4.multiply(M(), proj, view));
  const x = ((px + 0.5) / width) * 2 - 1;
  const y = 1 - ((py + 0.5) / height) * 2;
  const unproject = (z) => {
    const q = vec4.transformMat4([], [x, y, z, 1], inv);
    return [q[0] / q[3], q[1] / q[3], q[2] / q[3]];
  };
  const origin = unproject(-1);
  const far = unproject(1);
  const dir = vec3.normalize([], vec3.sub([], far, origin));
  return { origin, dir, far };
}
