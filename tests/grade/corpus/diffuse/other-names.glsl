  float lambertTerm = max(costheta, 0.0);
  vec3 diffuseColour = m.kd * Id;
  vec3 Rd = diffuseColour * lambertTerm;
