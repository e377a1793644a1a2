  v_position = p.xyz;
  v_normal = u_normalMatrix * a_normal;
