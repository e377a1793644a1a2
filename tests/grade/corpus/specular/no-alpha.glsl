  vec3 r = 2.0 * costheta * n - i;
  float cosphi = dot(r, v);
  vec3 Rs = costheta > 0.0 ? m.ks * Is * max(cosphi, 0.0) : vec3(0.0);
