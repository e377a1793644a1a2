  vec3 n = normalize(v_normal);
  vec3 v = vec3(0.0, 0.0, 1.0);
  gl_FragColor = vec4(clamp(lighting(v_position, n, v), 0.0, 1.0), 1.0);
