#define LAMBERT(c) max((c), 0.0)
  vec3 Rd = m.kd * Id * LAMBERT(costheta);
