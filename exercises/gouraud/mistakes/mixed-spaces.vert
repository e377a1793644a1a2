  vec3 n = normalize(u_normalMatrix * a_normal);
  v_color = clamp(lighting(a_position, n, normalize(-a_position)), 0.0, 1.0);
