  attribute vec3 a_extra;
  vec4 p = u_modelView * vec4(a_position, 1.0);
  v_color = vec3(1.0);
  gl_Position = u_projection * p;
