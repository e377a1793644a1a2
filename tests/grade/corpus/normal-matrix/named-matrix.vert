  mat3 N = u_normalMatrix;
  vec3 eyeNormal = N * a_normal;
  v_position = p.xyz;
  v_normal = eyeNormal;
