// Phong shading, vertex stage: no lighting here. Pass on what the fragment shader needs to
// evaluate the equation at every pixel: the eye-space position and the eye-space normal.
attribute vec3 a_position;  // object space
attribute vec3 a_normal;    // object space, unit (the averaged vertex normal)
#include "transform.glsl"
varying vec3 v_position;    // eye space
varying vec3 v_normal;      // eye space

#if HALFWAY_VARYINGS
// Blinn-Phong, as the lecture suggests: h = (i + v) / |i + v| per vertex, interpolated, so the
// fragment shader only forms n . h. Each light needs its own i: xyz is the light's eye-space
// position (w = 1) or the direction towards it (w = 0, directional).
uniform vec4 u_halfwayLights[HALFWAY_VARYINGS];
varying vec3 v_halfway[HALFWAY_VARYINGS];
#endif

#if PITFALL_NO_RENORMALIZE
// The lecture's way, for the pitfall toggle: unit vectors v and i formed here and interpolated;
// the fragment shader then uses them without renormalizing (they come out shorter than 1).
varying vec3 v_view;
#if LIGHT_DIR_VARYINGS
uniform vec4 u_lightDirSources[LIGHT_DIR_VARYINGS];  // as u_halfwayLights: position (w = 1) or direction to the light (w = 0)
varying vec3 v_lightDir[LIGHT_DIR_VARYINGS];
#endif
#endif

void main() {
  vec4 p = u_modelView * vec4(a_position, 1.0);
  // ---- YOUR CODE (normal-matrix): the eye-space position and normal, for the fragments ----
  v_position = p.xyz;
  v_normal = u_normalMatrix * a_normal;
  // ---- END OF YOUR CODE (normal-matrix) ----
#if HALFWAY_VARYINGS
  vec3 v = normalize(-p.xyz);
  // @unroll
  for (int k = 0; k < HALFWAY_VARYINGS; k++) {
    vec3 i = normalize(u_halfwayLights[k].xyz - u_halfwayLights[k].w * p.xyz);
    v_halfway[k] = normalize(i + v);
  }
#endif
#if PITFALL_NO_RENORMALIZE
  v_view = normalize(-p.xyz);
#if LIGHT_DIR_VARYINGS
  // @unroll
  for (int k = 0; k < LIGHT_DIR_VARYINGS; k++) {
    v_lightDir[k] = normalize(u_lightDirSources[k].xyz - u_lightDirSources[k].w * p.xyz);
  }
#endif
#endif
  gl_Position = u_projection * p;
}
