  vec3 Rd = vec3(0.0);
  if (costheta > 0.0) {// the light's in front
    Rd = m.kd * Id * costheta;
  }
