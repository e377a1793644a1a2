// Phong shading, fragment stage: the lighting equation runs once per pixel with the
// interpolated normal, so a highlight between vertices is found where it really is.
#include "precision.glsl"
varying vec3 v_position;  // eye space, interpolated
varying vec3 v_normal;    // eye space, interpolated
#if HALFWAY_VARYINGS
varying vec3 v_halfway[HALFWAY_VARYINGS];  // Blinn-Phong's h per light, interpolated
#endif
#if PITFALL_NO_RENORMALIZE
varying vec3 v_view;
#if LIGHT_DIR_VARYINGS
varying vec3 v_lightDir[LIGHT_DIR_VARYINGS];
#endif
#endif
#include "lights.glsl"
#include "debug.glsl"

void main() {
  // ---- YOUR CODE (phong): the equation at this fragment, in eye space ----
  // Renormalize n: the interpolation of unit vectors is shorter than unit between vertices
  // (the chord of the arc), and the equation assumes |n| = 1.
#if PITFALL_NO_RENORMALIZE
  vec3 n = v_normal;  // PITFALL: interpolated, not renormalized
  vec3 v = v_view;    // PITFALL: the lecture's interpolated unit v, not renormalized
#else
  vec3 n = normalize(v_normal);
  // The lecture interpolates the unit vectors i and v and renormalizes them here. Interpolating
  // the position instead and forming i = normalize(p0 - p), v = normalize(-p) per fragment is
  // exact: the position is affine across the triangle, so its interpolation is the true point.
  vec3 v = normalize(-v_position);
#endif
  n = FACE_VIEWER(n, v);
  vec3 R = lighting(v_position, n, v);
  gl_FragColor = vec4(clamp(R, 0.0, 1.0), 1.0);
  // ---- END OF YOUR CODE (phong) ----
#if DEBUG_NAN
  if (isBad(R) || isBad(n) || isBad(v) || isBad(v_position)) gl_FragColor = DEBUG_COLOR;
#endif
}
