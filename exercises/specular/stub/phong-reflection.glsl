  float cosphi = 0.0;  // the lab's generic program only (a benchmark, never graded)
// ---- NEXT BLOCK ----
  // TODO: r, the reflection of i about n, and cos phi = r . v
  float cosphi = 0.0;
// ---- NEXT BLOCK ----
  // TODO: Rs = ks Is max(cos phi, 0)^alpha, and no highlight where cos theta <= 0
  vec3 Rs = vec3(0.0);
