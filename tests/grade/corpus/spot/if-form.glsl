    float cosS = dot(-i, u_spotLights[k].direction);
    float f = 0.0;
    if (cosS >= u_spotLights[k].cosCutoff && cosS > 0.0) {
      f = pow(cosS, u_spotLights[k].exponent);
    }
