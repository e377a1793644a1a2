  vec3 r = 2.0 * dot(n, i) * n - i;
  float cosphi = dot(r, v);
  vec3 Rs = costheta > 0.0 ? m.ks * Is * pow(max(cosphi, 0.0), m.alpha) : vec3(0.0);
