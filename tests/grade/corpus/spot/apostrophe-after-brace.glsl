    float cosS = dot(u_spotLights[k].direction, -i);
    float f = 0.0;
    if (cosS >= u_spotLights[k].cosCutoff && cosS > 0.0) {// it's inside the spot's cone
      f = pow(cosS, u_spotLights[k].exponent);
    }
