    float f = 1.0;  // TODO: cos^e(theta_s) inside the cutoff cone, 0 outside
