  R += u_material.ka * u_ambient;
// ---- NEXT BLOCK ----
#if ATTENUATION
    vec3 c = u_pointLights[k].attenuation;
    float q = c.x + c.y * d + c.z * d * d;
#else
    float q = 1.0;
#endif
    R += phongReflection(n, i, v, HALFWAY(k, i, v), u_pointLights[k].Ia / q, u_pointLights[k].Id / q, u_pointLights[k].Is / q, u_material);
