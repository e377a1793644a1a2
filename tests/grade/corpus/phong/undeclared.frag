  vec3 n = normalize(v_normal);
  vec3 v = normalize(-v_position);
  gl_FragColor = vec4(clamp(lighting(v_position, n, viewDir), 0.0, 1.0), 1.0);
