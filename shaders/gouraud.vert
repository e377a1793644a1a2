// Gouraud shading: the lighting equation runs here, once per vertex, and the rasterizer
// interpolates the resulting colours across each triangle. Cheap (V evaluations, not one per
// pixel) but a highlight that falls between vertices is lost: the brightest a triangle can be
// is its brightest corner.
attribute vec3 a_position;  // object space
attribute vec3 a_normal;    // object space, unit (the averaged vertex normal)
#include "transform.glsl"
#include "lights.glsl"
#include "debug.glsl"
varying vec3 v_color;
#if DEBUG_NAN
varying float v_bad;  // 1 where this vertex computed a NaN or an overflow
#endif

void main() {
  vec4 p = u_modelView * vec4(a_position, 1.0);
  // ---- YOUR CODE (gouraud): light this vertex in eye space; v_color is interpolated ----
  vec3 v = normalize(-p.xyz);
  // Renormalize: M^-T of a scaled modelview does not keep unit length.
  vec3 n = FACE_VIEWER(normalize(u_normalMatrix * a_normal), v);
  vec3 R = lighting(p.xyz, n, v);
#if CLAMP_VERTEX_COLOR
  // Each corner's colour is clamped before the rasterizer blends them: what the lab draws.
  v_color = clamp(R, 0.0, 1.0);
#else
  // The textbook's demos blend the unclamped colours (a corner at 1.4 brightens its
  // neighbours); the framebuffer clamps each pixel at the end.
  v_color = R;
#endif
  // ---- END OF YOUR CODE (gouraud) ----
#if DEBUG_NAN
  v_bad = isBad(R) || isBad(n) || isBad(p.xyz) ? 1.0 : 0.0;
#endif
  gl_Position = u_projection * p;
}
