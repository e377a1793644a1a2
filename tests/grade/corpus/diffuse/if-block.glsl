  vec3 Rd = vec3(0.0);
  if (costheta > 0.0) {
    Rd = m.kd * Id * costheta;
  }
