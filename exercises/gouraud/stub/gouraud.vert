  // TODO: n and v in eye space, v_color = the clamped lighting(p.xyz, n, v)
  v_color = vec3(0.0);
