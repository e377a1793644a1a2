  vec3 Rd = 0.5 * m.kd * Id * max(costheta, 0.0);
