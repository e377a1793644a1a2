// Write a mesh as OBJ text: `v` lines, optional `vn` and `vt` lines (one per vertex, same
// index), and one `f` line per triangle. Coordinates are printed with the fewest digits that
// read back as the same float32 (at most 9), so parseOBJ(formatOBJ(mesh)) gives the mesh back
// bit for bit: that is what the round-trip test checks, and what a saved model must do.

/** The shortest decimal that parses back to the float32 value x. */
export function formatFloat32(x) {
  if (x === 0) return '0'; // and -0: a sign on zero means nothing to a mesh
  const f = Math.fround(x);
  for (let p = 1; p < 9; p++) {
    const t = f.toPrecision(p);
    if (Math.fround(Number(t)) === f) return trimNumber(t);
  }
  return trimNumber(f.toPrecision(9));
}

// toPrecision writes 1.50 and 1.0e+21; the reader takes 1.5 and 1e21 just as well.
function trimNumber(t) {
  const e = t.indexOf('e');
  let m = e < 0 ? t : t.slice(0, e);
  const x = e < 0 ? '' : t.slice(e).replace('+', '');
  if (m.includes('.')) m = m.replace(/0+$/, '').replace(/\.$/, '');
  return m + x;
}

/**
 * OBJ text for { positions, cells } and, when given, per-vertex `normals` (3 floats) and `uvs`
 * (2 floats): faces then use the v//vn or v/vt/vn form. opts.comment: a first `#` line.
 */
export function formatOBJ({ positions, cells, normals = null, uvs = null }, { comment = null } = {}) {
  const out = [];
  if (comment != null) out.push(`# ${String(comment).replace(/[\r\n]+/g, ' ')}`);
  const vc = positions.length / 3;
  for (let v = 0; v < vc; v++) {
    out.push(`v ${formatFloat32(positions[v * 3])} ${formatFloat32(positions[v * 3 + 1])} ${formatFloat32(positions[v * 3 + 2])}`);
  }
  if (uvs) for (let v = 0; v < vc; v++) out.push(`vt ${formatFloat32(uvs[v * 2])} ${formatFloat32(uvs[v * 2 + 1])}`);
  if (normals) for (let v = 0; v < vc; v++) out.push(`vn ${formatFloat32(normals[v * 3])} ${formatFloat32(normals[v * 3 + 1])} ${formatFloat32(normals[v * 3 + 2])}`);
  const ref = uvs && normals ? (i) => `${i}/${i}/${i}` : uvs ? (i) => `${i}/${i}` : normals ? (i) => `${i}//${i}` : (i) => `${i}`;
  for (let c = 0; c + 2 < cells.length; c += 3) {
    out.push(`f ${ref(cells[c] + 1)} ${ref(cells[c + 1] + 1)} ${ref(cells[c + 2] + 1)}`);
  }
  out.push('');
  return out.join('\n');
}
