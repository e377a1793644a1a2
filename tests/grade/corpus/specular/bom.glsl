  vec3 r = reflect(-i, n);
  float cosphi = dot(r, v);
  vec3 Rs = costheta > 0.0 && cosphi > 0.0 ? m.ks * Is * pow(cosphi, m.alpha) : vec3(0.0);
