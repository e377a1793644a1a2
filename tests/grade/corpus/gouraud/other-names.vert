  vec4 eyePos = u_modelView * vec4(a_position, 1.0);
  vec3 N = normalize(u_normalMatrix * a_normal);
  vec3 V = normalize(-eyePos.xyz);
  vec3 colour = lighting(eyePos.xyz, N, V);
  v_color = clamp(colour, vec3(0.0), vec3(1.0));
  gl_Position = u_projection * eyePos;
