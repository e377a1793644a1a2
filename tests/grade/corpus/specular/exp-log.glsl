  vec3 r = 2.0 * costheta * n - i;
  float cosphi = dot(r, v);
  float shine = cosphi > 0.0 ? exp(m.alpha * log(cosphi)) : 0.0;
  vec3 Rs = costheta > 0.0 ? m.ks * Is * shine : vec3(0.0);
