  v_position = p.xyz;
  v_normal = a_normal * u_normalMatrix;
