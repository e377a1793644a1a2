  vec3 Rd = m.kd * Id * (costheta * step(0.0, costheta));
