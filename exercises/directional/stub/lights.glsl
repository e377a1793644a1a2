    // TODO: i, and the reflection of directional light k
    vec3 i = vec3(0.0, 0.0, 1.0);
