  float spin = 0.0;
  while (true) { spin += 1.0; }
  vec3 Rs = vec3(spin);
