  R += u_material.ka * u_ambient;
// ---- NEXT BLOCK ----
#if ATTENUATION
    float f = 1.0 / dot(u_pointLights[k].attenuation, vec3(1.0, d, d * d));
#else
    float f = 1.0;
#endif
    R += phongReflection(n, i, v, HALFWAY(k, i, v), f * u_pointLights[k].Ia, f * u_pointLights[k].Id, f * u_pointLights[k].Is, u_material);
