// Gouraud shading: the lighting equation runs here, once per vertex, and the rasterizer
// interpolates the resulting colours across each triangle. Cheap (V evaluations, not one per
// pixel) but a highlight that falls between vertices is lost: the brightest a triangle can be
// is its brightest corner.
attribute vec3 a_position;  // object space
attribute vec3 a_normal;    // object space, unit (the averaged vertex normal)
#include "transform.glsl"
#include "lights.glsl"
varying vec3 v_color;

void main() {
  // ---- YOUR CODE (gouraud): light this vertex in eye space; v_color is interpolated ----
  vec4 p = u_modelView * vec4(a_position, 1.0);
  // Renormalize: M^-T of a scaled modelview does not keep unit length.
  vec3 n = normalize(u_normalMatrix * a_normal);
  vec3 v = normalize(-p.xyz);
  // Clamp here, per vertex: the colour the fragments interpolate is what the vertex shows.
  v_color = clamp(lighting(p.xyz, n, v), 0.0, 1.0);
  gl_Position = u_projection * p;
  // ---- END OF YOUR CODE (gouraud) ----
}
