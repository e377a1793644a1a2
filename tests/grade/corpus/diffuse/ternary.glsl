  float lambert = costheta > 0.0 ? costheta : 0.0;
  vec3 Rd = lambert * m.kd * Id;
