  vec3 v = normalize(-p.xyz);
  vec3 n = u_normalMatrix * a_normal;
  v_color = clamp(lighting(p.xyz, n, v), 0.0, 1.0);
