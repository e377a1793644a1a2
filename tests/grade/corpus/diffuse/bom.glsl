  vec3 Rd = m.kd * Id * clamp(costheta, 0.0, 1.0);
