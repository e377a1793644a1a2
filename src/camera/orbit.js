// Orbit for the look-at camera: the mouse moves the eye on a sphere around `at`, keeping `up`.
// A pure function on [x, y, z] arrays; the app feeds it mouse deltas (and zooms along the view
// line itself, within the mesh's limits: src/app/navigate.js).
import { vec3, quat } from 'gl-matrix';

const MIN_POLAR = 0.02; // radians kept between the view direction and +/- up: never parallel

/**
 * The eye after turning by `azimuth` radians about `up` (through `at`) and tilting by
 * `elevation` radians towards `up`. The tilt stops short of the poles, where up would be
 * parallel to the view direction and the look-at basis undefined.
 */
export function orbit(eye, at, up, azimuth, elevation, out = vec3.create()) {
  const offset = vec3.sub(vec3.create(), eye, at);
  const axisUp = vec3.normalize(vec3.create(), up);
  const q = quat.setAxisAngle(quat.create(), axisUp, azimuth);
  vec3.transformQuat(offset, offset, q);
  const r = vec3.length(offset);
  const polar = Math.acos(Math.min(1, Math.max(-1, vec3.dot(offset, axisUp) / r)));
  const target = Math.min(Math.PI - MIN_POLAR, Math.max(MIN_POLAR, polar - elevation));
  const right = vec3.cross(vec3.create(), axisUp, offset);
  if (vec3.length(right) > 1e-12 && target !== polar) {
    vec3.normalize(right, right);
    // Rotating about right = up x offset by +t moves offset away from up (polar grows).
    quat.setAxisAngle(q, right, target - polar);
    vec3.transformQuat(offset, offset, q);
  }
  return vec3.add(out, at, offset);
}
