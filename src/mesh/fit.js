// Fit a model into the unit sphere at the origin: centre its bounding box at the origin and
// scale so that the farthest vertex is at distance 1. Models come in arbitrary units (the
// teapot is 32 wide, the bunny 10 tall); the built-in shapes are never fitted.

export function fitUnitSphere({ positions, cells }) {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i += 3) {
    for (let k = 0; k < 3; k++) {
      const x = positions[i + k];
      if (x < lo[k]) lo[k] = x;
      if (x > hi[k]) hi[k] = x;
    }
  }
  const c = [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2];
  let r2 = 0;
  for (let i = 0; i < positions.length; i += 3) {
    const dx = positions[i] - c[0], dy = positions[i + 1] - c[1], dz = positions[i + 2] - c[2];
    r2 = Math.max(r2, dx * dx + dy * dy + dz * dz);
  }
  const s = r2 > 0 ? 1 / Math.sqrt(r2) : 1;
  const out = new Float32Array(positions.length);
  for (let i = 0; i < positions.length; i += 3) {
    for (let k = 0; k < 3; k++) out[i + k] = (positions[i + k] - c[k]) * s;
  }
  return { positions: out, cells };
}
