  /* don't subtract light: a "negative" cos θ isn't light, it's shadow */
  vec3 Rd = m.kd * Id * max(costheta, 0.0);
