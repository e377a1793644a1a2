  vec3 Rd = m.kd * Id * abs(costheta);
