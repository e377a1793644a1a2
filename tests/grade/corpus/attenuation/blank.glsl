// ---- NEXT BLOCK ----
    R += phongReflection(n, i, v, HALFWAY(k, i, v), u_pointLights[k].Ia, u_pointLights[k].Id, u_pointLights[k].Is, u_material);
