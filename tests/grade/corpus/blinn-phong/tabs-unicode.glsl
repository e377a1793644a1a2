	// cos φ = n · h — Blinn (1977)
	return dot(n, h);
