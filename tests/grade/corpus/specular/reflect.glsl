  vec3 r = reflect(-i, n);
  float cosphi = dot(r, v);
  float costhetag0 = costheta > 0.0 ? 1.0 : 0.0;
  float shine = cosphi > 0.0 ? pow(cosphi, m.alpha) : 0.0;
  vec3 Rs = m.ks * Is * shine * costhetag0;
