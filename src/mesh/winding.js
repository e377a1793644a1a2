// Which way a mesh's triangles turn, and turning them the lab's way (counter-clockwise seen
// from outside, so the face normal (p1 - p0) x (p2 - p0) points out and back faces are the
// inside).
//
// The signed volume of a closed mesh, V = 1/6 sum over triangles of p0 . (p1 x p2) (the
// divergence theorem over the tetrahedra from the origin to each triangle), is the enclosed
// volume when the triangles are counter-clockwise from outside and its negative when they are
// clockwise: a mesh whose V < 0 is inside-out. It does not depend on where the origin is (the
// extra terms cancel over a closed surface); it is summed in float64 about the bounding box's
// centre all the same, so that a model far from the origin loses no digits to cancellation.
// Only a closed, consistently oriented surface has an inside: an open one's V means nothing,
// and neither does a V at the level of rounding (a closed sheet: two faces back to back), so
// both are left alone. Closed is judged on the surface, not the file's indices (closedSurface).
import { isClosed } from './closed.js';
import { weld } from './weld.js';
import { boundingBox, boundingDiagonal } from './bounds.js';

export const WINDINGS = Object.freeze(['auto', 'ccw', 'cw']);

/** V = 1/6 sum p0 . (p1 x p2), in the mesh's units cubed (meaningful for a closed mesh). */
export function signedVolume({ positions: P, cells }) {
  const b = boundingBox(P);
  const cx = (b[0] + b[3]) / 2, cy = (b[1] + b[4]) / 2, cz = (b[2] + b[5]) / 2;
  let sum = 0;
  for (let c = 0; c + 2 < cells.length; c += 3) {
    const a = cells[c] * 3, b = cells[c + 1] * 3, d = cells[c + 2] * 3;
    const ax = P[a] - cx, ay = P[a + 1] - cy, az = P[a + 2] - cz;
    const bx = P[b] - cx, by = P[b + 1] - cy, bz = P[b + 2] - cz;
    const dx = P[d] - cx, dy = P[d + 1] - cy, dz = P[d + 2] - cz;
    sum += ax * (by * dz - bz * dy) + ay * (bz * dx - bx * dz) + az * (bx * dy - by * dx);
  }
  return sum / 6;
}

/** A copy of `cells` with every triangle turned the other way: (a, b, c) -> (a, c, b). */
export function flipCells(cells, out = new Uint32Array(cells.length)) {
  for (let c = 0; c + 2 < cells.length; c += 3) {
    const b = cells[c + 1];
    out[c] = cells[c]; out[c + 1] = cells[c + 2]; out[c + 2] = b;
  }
  return out;
}

/**
 * Closed as a surface: isClosed once positions are welded (weld's default tolerance, so a pole
 * written once per segment and a seam written twice, even sin(pi) apart, are one vertex) and
 * the triangles that then repeat a vertex (zero area, as each pole quad's second half) are set
 * aside. They add nothing to V; a real hole still leaves an edge without its twin.
 */
function closedSurface({ positions, cells }) {
  return isClosed(weld({ positions, cells }, { dropCollapsed: true }));
}

/**
 * The mesh turned counter-clockwise from outside, by `winding`:
 *   "auto" (default): a closed mesh with a negative signed volume is flipped, anything else
 *                     kept as it is;
 *   "ccw":            the file is counter-clockwise already: kept, whatever its volume;
 *   "cw":             the file is clockwise: every triangle flipped.
 * Returns { mesh, info }: mesh a new { ...mesh, cells } when flipped (positions shared; the
 * input is never changed), and info = { winding, closed, volume, flipped, warning } with
 * `closed` closedSurface's answer, `volume` the signed volume as read (null when the mesh is open, so it has none) and
 * `warning` a { line: null, reason } for an inside-out mesh, or null.
 */
export function orient(mesh, winding = 'auto') {
  if (!WINDINGS.includes(winding)) throw new RangeError(`orient: winding must be one of ${WINDINGS.join(', ')}, got ${winding}`);
  const closed = closedSurface(mesh);
  let volume = null;
  let sign = 0; // -1 inside-out, +1 outward, 0 open or flat
  if (closed) {
    volume = signedVolume(mesh);
    // A volume below 1e-9 of the box's diagonal cubed is a flat or rounding-level one (float64
    // sums of exact float32 products round at about 1e-16 of that per triangle): no sign.
    const d = boundingDiagonal(mesh.positions);
    const floor = 1e-9 * d * d * d;
    sign = volume < -floor ? -1 : volume > floor ? 1 : 0;
  }
  const flipped = winding === 'cw' || (winding === 'auto' && sign < 0);
  const v = volume === null ? '' : volume.toPrecision(3);
  let warning = null;
  if (sign < 0 && winding === 'auto') {
    warning = { line: null, reason: `the mesh is closed and inside-out (signed volume ${v} < 0: its triangles are clockwise seen from outside): flipped every triangle (mesh.winding "auto"; "ccw" keeps the file's winding)` };
  } else if (sign < 0 && winding === 'ccw') {
    warning = { line: null, reason: `the mesh is closed and inside-out (signed volume ${v} < 0), kept as it is because mesh.winding is "ccw": its outside is its back side` };
  } else if (sign > 0 && winding === 'cw') {
    warning = { line: null, reason: `mesh.winding is "cw" but the mesh is closed and counter-clockwise from outside (signed volume ${v} > 0): flipping every triangle turned it inside-out` };
  }
  const info = { winding, closed, volume, flipped, warning };
  return { mesh: flipped ? { ...mesh, cells: flipCells(mesh.cells) } : mesh, info };
}
