  vec3 n = normalize(v_normal);
  gl_FragColor = vec4(n * 0.5 + 0.5, 1.0);
