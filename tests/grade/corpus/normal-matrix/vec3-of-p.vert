  v_position = vec3(p);
  v_normal = u_normalMatrix * a_normal;
