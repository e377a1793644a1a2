  vec3 r = reflect(i, n);
  float cosphi = dot(r, v);
  float shine = cosphi > 0.0 ? pow(cosphi, m.alpha) : 0.0;
  vec3 Rs = costheta > 0.0 ? m.ks * Is * shine : vec3(0.0);
