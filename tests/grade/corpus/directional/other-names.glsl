    vec3 toLight = -u_directionalLights[k].direction;
    vec3 noAmbient = vec3(0.0);
    vec3 diffuseI = u_directionalLights[k].Id;
    vec3 specularI = u_directionalLights[k].Is;
    vec3 i = toLight;
    R += phongReflection(n, toLight, v, HALFWAY(NUM_POINT_LIGHTS + NUM_SPOT_LIGHTS + k, toLight, v), noAmbient, diffuseI, specularI, u_material);
