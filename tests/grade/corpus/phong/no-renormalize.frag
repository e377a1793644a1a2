  vec3 n = v_normal;
  vec3 v = normalize(-v_position);
  gl_FragColor = vec4(clamp(lighting(v_position, n, v), 0.0, 1.0), 1.0);
