  vec4 p = u_modelView * vec4(a_position, 1.0);
  vec3 pos = p.xyz;
  vec3 n = normalize(u_normalMatrix * a_normal);
  vec3 v = -normalize(pos);
  v_color = clamp(lighting(pos, n, v), 0.0, 1.0);
  gl_Position = u_projection * p;
