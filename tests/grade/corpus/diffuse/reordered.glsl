  vec3 Rd = max(0.0, costheta) * Id * m.kd;
