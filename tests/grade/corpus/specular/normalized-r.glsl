  vec3 r = normalize(2.0 * costheta * n - i);
  float cosphi = dot(v, r);
  float guard = costheta > 0.0 ? 1.0 : 0.0;
  vec3 Rs = guard * (cosphi > 0.0 ? pow(cosphi, m.alpha) : 0.0) * Is * m.ks;
