// What the reference needs beyond the frame (src/shading/frame.js), which holds what the GPU gets: the
// inverses that take a pixel back to a ray, in float64 from the frame's own (float32) matrices,
// so the reference casts its rays through the very transforms the GPU draws with.
import { mat4 } from 'gl-matrix';

/** { inverseModelView, inverseProjection } of `frame`, float64, column-major. */
export function frameInverses(frame) {
  const inverseModelView = mat4.invert(new Float64Array(16), Float64Array.from(frame.modelView));
  const inverseProjection = mat4.invert(new Float64Array(16), Float64Array.from(frame.projection));
  if (!inverseModelView || !inverseProjection) throw new RangeError('reference: the frame\'s modelview or projection is singular');
  return { inverseModelView, inverseProjection };
}
