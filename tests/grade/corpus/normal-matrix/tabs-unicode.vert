	// Les normales se transforment par M⁻ᵀ (et non par M) — voir le cours
	v_position = p.xyz;
	v_normal = u_normalMatrix * a_normal;
