    float cosS = -dot(u_spotLights[k].direction, i);
    float f = cosS >= u_spotLights[k].cosCutoff && cosS > 0.0 ? pow(cosS, u_spotLights[k].exponent) : 0.0;
