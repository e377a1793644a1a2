  vec3 N = normalize(v_normal);
  vec3 toEye = normalize(-v_position);
  vec3 colour = lighting(v_position, N, toEye);
  gl_FragColor = vec4(min(max(colour, 0.0), 1.0), 1.0);
