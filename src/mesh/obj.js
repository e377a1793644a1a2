// A first Wavefront OBJ reader: `v` (positions) and `f` (faces) make the mesh; polygons are
// fan-triangulated (v0 v1 v2, v0 v2 v3, ...), which is exact for convex planar polygons.
// Every face index form is accepted (v, v/vt, v//vn, v/vt/vn) and only the position index is
// used; negative indices count back from the last `v` read so far. Other statements
// (vn, vt, g, o, s, usemtl, mtllib, ...) and comments are skipped. A malformed line throws an
// OBJError naming the line and the reason; nothing is returned half-read.

export class OBJError extends Error {
  constructor(reason, { line = null, source = null } = {}) {
    const where = [source, line != null ? `line ${line}` : null].filter(Boolean).join(': ');
    super(where ? `${where}: ${reason}` : reason);
    this.name = 'OBJError';
    this.line = line;
    this.source = source;
    this.reason = reason;
  }
}

export function parseOBJ(text, { source = null } = {}) {
  if (typeof text !== 'string') throw new OBJError('expected the text of an OBJ file', { source });
  const positions = [];
  const cells = [];
  const lines = text.split(/\r?\n/);
  for (let ln = 0; ln < lines.length; ln++) {
    const line = lines[ln];
    const hash = line.indexOf('#');
    const body = (hash >= 0 ? line.slice(0, hash) : line).trim();
    if (body === '') continue;
    const tokens = body.split(/\s+/);
    const fail = (reason) => { throw new OBJError(reason, { line: ln + 1, source }); };
    if (tokens[0] === 'v') {
      if (tokens.length < 4) fail(`a vertex needs 3 coordinates, got ${tokens.length - 1}`);
      for (let k = 1; k <= 3; k++) {
        const x = Number(tokens[k]);
        if (!Number.isFinite(x)) fail(`vertex coordinate ${k} is not a finite number: "${tokens[k].slice(0, 32)}"`);
        positions.push(x);
      }
    } else if (tokens[0] === 'f') {
      if (tokens.length < 4) fail(`a face needs at least 3 vertices, got ${tokens.length - 1}`);
      const count = positions.length / 3;
      const idx = new Array(tokens.length - 1);
      for (let k = 1; k < tokens.length; k++) {
        const first = tokens[k].split('/')[0];
        const i = Number(first);
        if (first === '' || !Number.isInteger(i) || i === 0) fail(`face vertex ${k} is not a valid index: "${tokens[k].slice(0, 32)}"`);
        const v = i > 0 ? i - 1 : count + i; // OBJ is 1-based; negative counts back
        if (v < 0 || v >= count) fail(`face vertex ${k} refers to vertex ${i}, but only ${count} vertices are defined so far`);
        idx[k - 1] = v;
      }
      for (let k = 1; k + 1 < idx.length; k++) cells.push(idx[0], idx[k], idx[k + 1]);
    }
  }
  if (cells.length === 0) throw new OBJError('no faces: the file has no "f" lines', { source });
  return { positions: new Float32Array(positions), cells: new Uint32Array(cells) };
}
