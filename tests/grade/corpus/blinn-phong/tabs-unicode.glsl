	// cos φ = n · h — Blinn (1977)
	float cosphi = dot(n, h);
