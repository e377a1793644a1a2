  vec3 Rd = m.kd * Id * max(-costheta, 0.0);
