  vec3 r = costheta * n - i;
  float cosphi = dot(r, v);
  vec3 Rs = costheta > 0.0 ? m.ks * Is * (cosphi > 0.0 ? pow(cosphi, m.alpha) : 0.0) : vec3(0.0);
