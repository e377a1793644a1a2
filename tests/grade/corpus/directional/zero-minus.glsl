    vec3 i = vec3(0.0) - u_directionalLights[k].direction;
    R += phongReflection(n, i, v, HALFWAY(NUM_POINT_LIGHTS + NUM_SPOT_LIGHTS + k, i, v), vec3(0.0), u_directionalLights[k].Id, u_directionalLights[k].Is, u_material);
