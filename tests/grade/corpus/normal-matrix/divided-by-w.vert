  v_position = p.xyz / p.w;
  v_normal = u_normalMatrix * a_normal;
