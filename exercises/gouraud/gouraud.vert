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
  // TODO: p, n and v in eye space, v_color = the clamped lighting(p, n, v)
  v_color = vec3(0.0);
  gl_Position = u_projection * u_modelView * vec4(a_position, 1.0);
  // ---- END OF YOUR CODE (gouraud) ----
}
