  v_color = vec3(0.0);
  gl_Position = u_projection * u_modelView * vec4(a_position, 1.0);
