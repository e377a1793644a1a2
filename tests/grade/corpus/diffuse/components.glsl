  vec3 Rd = vec3(m.kd.r * Id.r, m.kd.g * Id.g, m.kd.b * Id.b) * max(costheta, 0.0);
