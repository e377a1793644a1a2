// Phong shading, fragment stage: the lighting equation runs once per pixel with the
// interpolated normal, so a highlight between vertices is found where it really is.
#include "precision.glsl"
varying vec3 v_position;  // eye space, interpolated
varying vec3 v_normal;    // eye space, interpolated
#if HALFWAY_VARYINGS
varying vec3 v_halfway[HALFWAY_VARYINGS];  // Blinn-Phong's h per light, interpolated
#endif
#include "lights.glsl"

void main() {
  // ---- YOUR CODE (phong): the equation at this fragment, in eye space ----
  // Renormalize n: the interpolation of unit vectors is shorter than unit between vertices.
  vec3 n = normalize(v_normal);
  // The eye is at the origin of eye space: v points from the surface to it.
  vec3 v = normalize(-v_position);
  vec3 R = lighting(v_position, n, v);
  gl_FragColor = vec4(clamp(R, 0.0, 1.0), 1.0);
  // ---- END OF YOUR CODE (phong) ----
}
