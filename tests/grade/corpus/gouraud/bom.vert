  vec4 p = u_modelView * vec4(a_position, 1.0);
  vec3 n = normalize(u_normalMatrix * a_normal);
  vec3 v = normalize(-p.xyz);
  v_color = clamp(lighting(p.xyz, n, v), 0.0, 1.0);
  gl_Position = u_projection * p;
