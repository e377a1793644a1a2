  vec3 r = 2.0 * costheta * n - i;
  float cosphi = dot(r, v);
  vec3 Rs = m.ks * Is * (cosphi > 0.0 ? pow(cosphi, m.alpha) : 0.0);
