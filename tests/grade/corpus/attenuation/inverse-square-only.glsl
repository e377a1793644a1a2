  R += u_material.ka * u_ambient;
// ---- NEXT BLOCK ----
    float f = 1.0 / (d * d);
    R += phongReflection(n, i, v, HALFWAY(k, i, v), f * u_pointLights[k].Ia, f * u_pointLights[k].Id, f * u_pointLights[k].Is, u_material);
