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
varying vec3 v_color;

void main() {
  vec3 c = (u_modelView * vec4(a_centroid, 1.0)).xyz;
  vec3 n = normalize(u_normalMatrix * a_normal);
  vec3 v = normalize(-c);
  v_color = clamp(lighting(c, n, v), 0.0, 1.0);
  gl_Position = u_projection * (u_modelView * vec4(a_position, 1.0));
}
