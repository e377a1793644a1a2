// A UV sphere: `segments` slices around the y axis, `rings` bands from the north pole (+y)
// to the south pole (-y). Welded: one vertex per pole and one seam-free ring of `segments`
// vertices per latitude, so vertex normals can be averaged across every edge.
// Triangles are counter-clockwise seen from outside (right-hand rule: n points out).

export function sphere({ segments = 32, rings = 16, radius = 1 } = {}) {
  if (!Number.isInteger(segments) || segments < 3) throw new RangeError(`sphere: segments must be an integer >= 3, got ${segments}`);
  if (!Number.isInteger(rings) || rings < 2) throw new RangeError(`sphere: rings must be an integer >= 2, got ${rings}`);
  if (!(radius > 0) || !Number.isFinite(radius)) throw new RangeError(`sphere: radius must be a positive number, got ${radius}`);

  const latitudes = rings - 1; // rings of vertices between the poles
  const vertexCount = 2 + latitudes * segments;
  const positions = new Float32Array(vertexCount * 3);
  const NORTH = 0;
  const SOUTH = vertexCount - 1;
  positions[1] = radius;
  positions[SOUTH * 3 + 1] = -radius;
  for (let r = 1; r < rings; r++) {
    const theta = (Math.PI * r) / rings; // polar angle from +y
    const y = Math.cos(theta);
    const s = Math.sin(theta);
    for (let k = 0; k < segments; k++) {
      const phi = (2 * Math.PI * k) / segments; // azimuth, from +z towards +x
      const o = (1 + (r - 1) * segments + k) * 3;
      positions[o] = radius * s * Math.sin(phi);
      positions[o + 1] = radius * y;
      positions[o + 2] = radius * s * Math.cos(phi);
    }
  }

  const ring = (r, k) => 1 + (r - 1) * segments + (k % segments); // r in 1..rings-1
  const triangleCount = 2 * segments + 2 * segments * (latitudes - 1);
  const cells = new Uint32Array(triangleCount * 3);
  let c = 0;
  for (let k = 0; k < segments; k++) {
    // North cap: pole, then two vertices of the first ring, counter-clockwise from outside.
    cells[c++] = NORTH; cells[c++] = ring(1, k); cells[c++] = ring(1, k + 1);
  }
  for (let r = 1; r < latitudes; r++) {
    for (let k = 0; k < segments; k++) {
      const a = ring(r, k), b = ring(r, k + 1), d = ring(r + 1, k), e = ring(r + 1, k + 1);
      cells[c++] = a; cells[c++] = d; cells[c++] = e;
      cells[c++] = a; cells[c++] = e; cells[c++] = b;
    }
  }
  for (let k = 0; k < segments; k++) {
    cells[c++] = SOUTH; cells[c++] = ring(latitudes, k + 1); cells[c++] = ring(latitudes, k);
  }
  return { positions, cells };
}
