    float cosS = dot(u_spotLights[k].direction, -i);
    float f = cosS >= u_spotLights[k].cosCutoff ? 1.0 : 0.0;
