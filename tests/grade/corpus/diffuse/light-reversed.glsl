  vec3 Rd = m.kd * Id * max(dot(-i, n), 0.0);
