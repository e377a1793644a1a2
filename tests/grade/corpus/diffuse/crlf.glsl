  // Windows line ends
  vec3 Rd = m.kd * Id * max(dot(n, i), 0.0);
