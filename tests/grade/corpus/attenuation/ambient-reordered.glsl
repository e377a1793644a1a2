  R += u_ambient * u_material.ka;
// ---- NEXT BLOCK ----
#if ATTENUATION
    vec3 abc = u_pointLights[k].attenuation;
    float f = 1.0 / (abc.x + d * (abc.y + abc.z * d));
#else
    float f = 1.0;
#endif
    R += phongReflection(n, i, v, HALFWAY(k, i, v), f * u_pointLights[k].Ia, f * u_pointLights[k].Id, f * u_pointLights[k].Is, u_material);
