  vec3 n = normalize(v_normal);
  vec3 v = normalize(-v_position);
  gl_FragColor.rgb = clamp(lighting(v_position, n, v), vec3(0.0), vec3(1.0));
  gl_FragColor.a = 1.0;
