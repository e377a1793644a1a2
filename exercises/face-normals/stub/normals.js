  // TODO: n = (p1 - p0) x (p2 - p0), normalized, into out[3f], out[3f + 1], out[3f + 2] for each
  // triangle f; (0, 0, 0) for a triangle with no area
