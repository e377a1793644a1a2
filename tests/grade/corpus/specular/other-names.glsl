  vec3 mirrored = 2.0 * costheta * n - i;
  float rDotV = dot(mirrored, v);
  float lit = costheta > 0.0 ? 1.0 : 0.0;
  float highlight = rDotV > 0.0 ? pow(rDotV, m.alpha) : 0.0;
  vec3 Rs = m.ks * Is * highlight * lit;
