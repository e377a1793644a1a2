  // TODO: the ambient light, ka Ia (Ia: u_ambient)
// ---- NEXT BLOCK ----
#if ATTENUATION
    // TODO: f = 1 / (a + b d + c d^2) for (a, b, c) = u_pointLights[k].attenuation (it exists only here)
#endif
    // TODO: Ia, Id and Is times f
    R += phongReflection(n, i, v, HALFWAY(k, i, v), u_pointLights[k].Ia, u_pointLights[k].Id, u_pointLights[k].Is, u_material);
