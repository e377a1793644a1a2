  v_position = (u_modelView * vec4(a_position, 1.0)).xyz;
  v_normal = u_normalMatrix * a_normal;
