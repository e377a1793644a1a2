  v_position = p.xyz;
  v_normal = (u_modelView * vec4(a_normal, 1.0)).xyz;
