// The model transform of a scene: M_model = T * Rz * Ry * Rx * S. A point is scaled first,
// then rotated about x, then y, then z (degrees, right-handed), then translated. gl-matrix does
// the products; the modelview is view * model, and normals use the inverse transpose of the
// whole modelview (src/camera/camera.js: normalMatrix), which is what makes a non-uniform scale correct.
import { mat4 } from 'gl-matrix';

const DEG = Math.PI / 180;

export function modelMatrix({ scale, rotate, translate }, out = mat4.create()) {
  mat4.fromTranslation(out, translate);
  mat4.rotateZ(out, out, rotate[2] * DEG);
  mat4.rotateY(out, out, rotate[1] * DEG);
  mat4.rotateX(out, out, rotate[0] * DEG);
  mat4.scale(out, out, scale);
  return out;
}
