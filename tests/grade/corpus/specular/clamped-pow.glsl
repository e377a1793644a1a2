  vec3 r = reflect(-i, n);
  float cosphi = dot(r, v);
  vec3 Rs = m.ks * Is * pow(clamp(cosphi, 0.0, 1.0), m.alpha) * (costheta > 0.0 ? 1.0 : 0.0);
