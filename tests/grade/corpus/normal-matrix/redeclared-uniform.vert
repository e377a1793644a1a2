  uniform mat3 u_other;
  v_position = p.xyz;
  v_normal = u_normalMatrix * a_normal;
