  R += u_material.ka * u_ambient;
// ---- NEXT BLOCK ----
#if ATTENUATION
    float f = attenuation(u_pointLights[k].attenuation, d);
#else
    float f = 1.0;
#endif
    vec3 Ia = u_pointLights[k].Ia * f;
    vec3 Id = u_pointLights[k].Id * f;
    vec3 Is = u_pointLights[k].Is * f;
    R += phongReflection(n, i, v, HALFWAY(k, i, v), Ia, Id, Is, u_material);
