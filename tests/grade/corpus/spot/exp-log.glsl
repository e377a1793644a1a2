    float cosS = dot(u_spotLights[k].direction, -i);
    float f = cosS >= u_spotLights[k].cosCutoff && cosS > 0.0 ? exp(u_spotLights[k].exponent * log(cosS)) : 0.0;
