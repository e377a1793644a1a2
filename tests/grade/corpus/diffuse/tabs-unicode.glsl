	// Lambert : Rd = kd · Id · max(cos θ, 0) — « la lumière diffuse »
	vec3 Rd = m.kd * Id * max(costheta, 0.0);
