// Phong shading, vertex stage: no lighting here. Pass on what the fragment shader needs to
// evaluate the equation at every pixel: the eye-space position and the eye-space normal.
attribute vec3 a_position;  // object space
attribute vec3 a_normal;    // object space, unit (the averaged vertex normal)
#include "transform.glsl"
varying vec3 v_position;    // eye space
varying vec3 v_normal;      // eye space

void main() {
  vec4 p = u_modelView * vec4(a_position, 1.0);
  v_position = p.xyz;
  v_normal = u_normalMatrix * a_normal;
  gl_Position = u_projection * p;
}
