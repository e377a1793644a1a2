  vec3 n = normalize(v_normal);
  vec3 v = normalize(-v_position);
  vec3 R = vec3(0.0);
  {// it's the lecture's per-fragment lighting
    R = lighting(v_position, n, v);
  }
  gl_FragColor = vec4(clamp(R, 0.0, 1.0), 1.0);
