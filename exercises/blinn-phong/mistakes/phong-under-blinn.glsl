  float cosphi = dot(2.0 * costheta * n - i, v);
