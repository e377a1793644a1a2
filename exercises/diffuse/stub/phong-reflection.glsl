  vec3 Rd = vec3(0.0);  // TODO: kd Id max(cos theta, 0)
