#extension GL_OES_standard_derivatives : enable
  vec3 Rd = m.kd * Id * max(costheta, 0.0);
