  v_normal = u_normalMatrix * a_normal;
  v_position = p.xyz;
