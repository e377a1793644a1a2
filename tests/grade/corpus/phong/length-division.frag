  vec3 n = v_normal / length(v_normal);
  vec3 v = normalize(vec3(0.0) - v_position);
  vec3 R = lighting(v_position, n, v);
  gl_FragColor = vec4(clamp(R, 0.0, 1.0), 1.0);
