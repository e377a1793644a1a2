  v_position = p.xyz;
  v_normal = mat3(u_modelView) * a_normal;
