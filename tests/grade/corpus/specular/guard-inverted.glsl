  vec3 r = 2.0 * costheta * n - i;
  float cosphi = dot(r, v);
  float g = costheta > 0.0 ? 0.0 : 1.0;
  vec3 Rs = m.ks * Is * (cosphi > 0.0 ? pow(cosphi, m.alpha) : 0.0) * g;
