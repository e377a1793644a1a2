    float cosS = dot(u_spotLights[k].direction, -i);
    float angle = degrees(acos(clamp(cosS, -1.0, 1.0)));
    float f = angle <= u_spotLights[k].cosCutoff ? pow(max(cosS, 0.0), u_spotLights[k].exponent) : 0.0;
