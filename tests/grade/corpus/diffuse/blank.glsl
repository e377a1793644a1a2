  vec3 Rd = vec3(0.0);
