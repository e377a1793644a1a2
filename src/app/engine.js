// The app's calls into the engine modules (src/frame.js, src/probe.js, src/transform.js,
// src/projection.js, src/camera.js, src/orbit.js), each in one place, so a change of argument
// order there is a one-line change here.
import { mat4 } from 'gl-matrix';
import { modelMatrix } from '../transform.js';
import { projectionMatrix } from '../projection.js';
import { lookAt } from '../camera.js';
import { orbit } from '../orbit.js';
import { probe } from '../probe.js';
import { frameOf } from '../frame.js';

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
 * closed }. The frame is the one the GPU draws with (src/frame.js), so the probe honours every
 * pitfall. Its vectors are in eye space.
 */
export function probePixel(scene, mesh, { width, height, mode, pitfalls }, px, py) {
  const frame = frameOf(scene, { width, height, mode, pitfalls, closed: mesh.closed });
  return probe(frame, mesh, px, py);
}
