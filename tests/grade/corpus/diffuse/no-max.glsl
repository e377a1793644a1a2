  vec3 Rd = m.kd * Id * costheta;
