  v_position = p.xyz;
  {// the normal's matrix is M's inverse transpose
    v_normal = u_normalMatrix * a_normal;
  }
