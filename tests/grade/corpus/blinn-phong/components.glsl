  float cosphi = n.x * h.x + n.y * h.y + n.z * h.z;
