// The fragment shader of flat and Gouraud shading: the colour was computed per vertex (or per
// face) and arrives interpolated; there is nothing left to compute.
#include "precision.glsl"
varying vec3 v_color;

void main() {
  gl_FragColor = vec4(v_color, 1.0);
}
