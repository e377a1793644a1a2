    float cosS = dot(u_spotLights[k].direction, -i);
    float f = pow(max(cosS, 0.0), u_spotLights[k].exponent);
