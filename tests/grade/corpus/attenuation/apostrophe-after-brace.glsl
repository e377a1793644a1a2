  R += u_material.ka * u_ambient;
// ---- NEXT BLOCK ----
    float f = 1.0;
#if ATTENUATION
    {// the light's falloff, as in the lecture's formula
      f = attenuation(u_pointLights[k].attenuation, d);
    }
#endif
    R += phongReflection(n, i, v, HALFWAY(k, i, v), f * u_pointLights[k].Ia, f * u_pointLights[k].Id, f * u_pointLights[k].Is, u_material);
