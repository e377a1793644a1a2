    float cosS = dot(u_spotLights[k].direction, -i);
    float f = step(u_spotLights[k].cosCutoff, cosS) * pow(max(cosS, 1e-4), u_spotLights[k].exponent);
