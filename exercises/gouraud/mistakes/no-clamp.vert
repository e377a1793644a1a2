  vec3 v = normalize(-p.xyz);
  vec3 n = normalize(u_normalMatrix * a_normal);
  v_color = lighting(p.xyz, n, v);
