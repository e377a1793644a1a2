// Fit a model into the unit sphere at the origin: centre its bounding box at the origin and
// scale so that the farthest vertex is at distance 1. Models come in arbitrary units (the
// teapot is 32 wide, the bunny 10 tall); the built-in shapes are never fitted.
import { boundingSphere } from './bounds.js';
export function fitUnitSphere({ positions, cells }) {
  const { center: c, radius } = boundingSphere(positions);
  const s = radius > 0 ? 1 / radius : 1;
  const out = new Float32Array(positions.length);
  for (let i = 0; i < positions.length; i += 3) {
    for (let k = 0; k < 3; k++) out[i + k] = (positions[i + k] - c[k]) * s;
  }
  return { positions: out, cells };
}
