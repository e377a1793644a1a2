  v_position = a_position;
  v_normal = u_normalMatrix * a_normal;
