  vec3 Rd = Id * max(costheta, 0.0);
