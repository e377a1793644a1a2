    float cosS = dot(u_spotLights[k].direction, -i);
    float f = cosS >= u_spotLights[k].cosCutoff && cosS > 0.0 ? 1.0 : 0.0;
