  vec3 Rs = vec3(0.0);
  if (costheta > 0.0) {
    vec3 r = 2.0 * costheta * n - i;
    float cosphi = dot(r, v);
    if (cosphi > 0.0) {
      Rs = m.ks * Is * pow(cosphi, m.alpha);
    }
  }
