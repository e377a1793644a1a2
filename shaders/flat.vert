// Flat shading: one reflection per face. Each triangle has its own three vertices (nothing is
// shared), all carrying the face normal and the face's centroid, and the lighting equation is
// evaluated at the centroid. The three corners compute the same colour, so "interpolating" it
// across the face changes nothing: the face has a single colour, and neighbouring faces with
// different normals jump at the shared edge.
attribute vec3 a_position;  // object space
attribute vec3 a_normal;    // the face's unit normal, object space
attribute vec3 a_centroid;  // the face's centroid, object space
#include "transform.glsl"
#include "lights.glsl"
#include "debug.glsl"
varying vec3 v_color;
#if DEBUG_NAN
varying float v_bad;  // 1 where this vertex computed a NaN or an overflow
#endif

void main() {
  vec3 c = (u_modelView * vec4(a_centroid, 1.0)).xyz;
  vec3 v = normalize(-c);
  vec3 n = FACE_VIEWER(normalize(u_normalMatrix * a_normal), v);
  vec3 R = lighting(c, n, v);
  v_color = clamp(R, 0.0, 1.0);
#if DEBUG_NAN
  v_bad = isBad(R) || isBad(n) || isBad(c) ? 1.0 : 0.0;
#endif
  gl_Position = u_projection * (u_modelView * vec4(a_position, 1.0));
}
