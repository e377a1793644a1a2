  vec3 Rs = vec3(0.0);
  if (costheta > 0.0) {// it's lit from the front
    vec3 r = reflect(-i, n);
    float cosphi = dot(r, v);
    if (cosphi > 0.0) {// the highlight's here
      Rs = m.ks * Is * pow(cosphi, m.alpha);
    }
  }
