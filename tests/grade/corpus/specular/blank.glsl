  vec3 Rs = vec3(0.0);
