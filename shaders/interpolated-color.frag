// The fragment shader of flat and Gouraud shading: the colour was computed per vertex (or per
// face) and arrives interpolated; there is nothing left to compute.
#include "precision.glsl"
#include "debug.glsl"
varying vec3 v_color;
#if DEBUG_NAN
varying float v_bad;
#endif

void main() {
  // A fixed-point framebuffer clamps gl_FragColor to [0, 1]: a Gouraud colour left unclamped
  // at the corners (gouraud.clampVertexColor false) is clamped here, per pixel.
  gl_FragColor = vec4(v_color, 1.0);
#if DEBUG_NAN
  if (v_bad > 0.0 || isBad(v_color)) gl_FragColor = DEBUG_COLOR;
#endif
}
