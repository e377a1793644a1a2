// The app's calls into the engine modules (src/shading/frame.js, src/reference/probe.js, src/camera/transform.js,
// src/camera/projection.js, src/camera/camera.js, src/camera/orbit.js), each in one place, so a change of argument
// order there is a one-line change here.
import { mat4 } from 'gl-matrix';
import { modelMatrix } from '../camera/transform.js';
import { projectionMatrix } from '../camera/projection.js';
import { lookAt } from '../camera/camera.js';
import { orbit } from '../camera/orbit.js';
import { probe } from '../reference/probe.js';
import { frameOf } from '../shading/frame.js';

/** The scene's model matrix M (T Rz Ry Rx S). */
export const modelOf = (transform, out = mat4.create()) => modelMatrix(transform, out);

/** The projection matrix of `projection` at an aspect ratio. */
export const projectionOf = (projection, aspect, out = mat4.create()) => projectionMatrix(projection, aspect, out);

/** The camera's view matrix (world to eye). */
export const viewOf = (camera, out = mat4.create()) => lookAt(camera.eye, camera.at, camera.up, out);

/** The eye after an orbit about `at` (azimuth about up, elevation towards it, radians). */
export const orbitEye = (camera, azimuth, elevation) => orbit(camera.eye, camera.at, camera.up, azimuth, elevation, [0, 0, 0]);

/**
 * The probe of pixel (px, py) (row 0 at the top) of a width x height pane drawing `scene` in
 * `mode` with `pitfalls`; `mesh` is the app's CPU mesh { positions, cells, normals, faceNormals,
 * closed }. The frame is the one the GPU draws with (src/shading/frame.js), so the probe honours every
 * pitfall. Its vectors are in eye space.
 */
export function probePixel(scene, mesh, { width, height, mode, pitfalls }, px, py) {
  const frame = frameOf(scene, { width, height, mode, pitfalls, closed: mesh.closed });
  return probe(frame, mesh, px, py);
}
