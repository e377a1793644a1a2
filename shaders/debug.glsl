// The NaN/overflow probe (draw option debugNaN, for the extremes suite): a value that is NaN
// (the only float for which x != x) or beyond 1e30 marks its pixel with DEBUG_COLOR, whose alpha
// of 0 no scene produces (every frame is drawn with alpha 1).
#if DEBUG_NAN
#define DEBUG_COLOR vec4(1.0, 0.0, 1.0, 0.0)
bool isBad(vec3 x) {
  return x.x != x.x || x.y != x.y || x.z != x.z || abs(x.x) > 1e30 || abs(x.y) > 1e30 || abs(x.z) > 1e30;
}
#endif
