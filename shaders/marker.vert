// Light markers and the spot's axis and cone: plain coloured lines in world space, drawn over
// the scene. No lighting: these show where the lights are, they are not lit themselves.
attribute vec3 a_position;  // world space
attribute vec3 a_color;
uniform mat4 u_viewProjection;
varying vec3 v_color;

void main() {
  v_color = a_color;
  gl_Position = u_viewProjection * vec4(a_position, 1.0);
}
