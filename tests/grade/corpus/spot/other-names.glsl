    vec3 axis = u_spotLights[k].direction;
    vec3 fromLight = -i;
    float cosAngle = dot(axis, fromLight);
    bool inside = cosAngle >= u_spotLights[k].cosCutoff && cosAngle > 0.0;
    float f = inside ? pow(cosAngle, u_spotLights[k].exponent) : 0.0;
