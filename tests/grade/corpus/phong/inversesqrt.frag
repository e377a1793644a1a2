  vec3 n = v_normal * inversesqrt(dot(v_normal, v_normal));
  vec3 v = normalize(-v_position);
  vec3 R = lighting(v_position, n, v);
  gl_FragColor = vec4(clamp(R, 0.0, 1.0), 1.0);
