  v_position = p.xyz;
  v_normal = normalize(u_normalMatrix * a_normal);
