  v_position = p.xyz;
  v_normal = a_normal;  // TODO: the eye-space normal
