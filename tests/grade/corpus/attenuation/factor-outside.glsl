  R += u_material.ka * u_ambient;
// ---- NEXT BLOCK ----
#if ATTENUATION
    float f = attenuation(u_pointLights[k].attenuation, d);
#else
    float f = 1.0;
#endif
    R += f * phongReflection(n, i, v, HALFWAY(k, i, v), u_pointLights[k].Ia, u_pointLights[k].Id, u_pointLights[k].Is, u_material);
