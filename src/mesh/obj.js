// A Wavefront OBJ reader for polygon meshes: text in, { positions, cells } out, indexed and
// welded, every problem either an OBJError (the file is wrong: nothing is returned half-read)
// or a warning (the file is odd but readable). The file's normals ride beside the cells
// (fileNormals); src/mesh/prepare.js decides what is drawn. One left-to-right scan with
// charCodeAt, numbers parsed in place, linear time: what it reads, warns about and rejects,
// and why it is written this way, are in docs/meshes.md ("OBJ").
import { weld as weldMesh, weldMap } from './weld.js';

/** Default largest text parseOBJ reads, in characters (64 MiB: about 2M triangles). */
export const OBJ_SIZE_LIMIT = 64 * 1024 * 1024;
/** Warnings kept in `warnings`; `warningCount` counts them all. */
export const OBJ_MAX_WARNINGS = 100;
/**
 * A polygon is called non-planar when a vertex is farther than this fraction of its radius
 * (the farthest vertex from its centroid) off its Newell plane: how thick it is for how wide.
 * Modelling tools' ordinary quads are far from flat: in Blender's Suzanne (the Meshlab export in
 * alecjacobson/common-3d-test-models, 468 quads) the median quad is 0.022 of its radius off its
 * plane, one in ten more than 0.098, the worst 0.27 (its fan folds it by 60 degrees). A warning
 * for each of those is noise (the old threshold, 1e-3, raised 442). Past a third of the radius
 * (a square whose corners are alternately a quarter of its side above and below: folded by
 * 70 degrees along either diagonal) the polygon is two faces rather than one, and which two
 * depends on the diagonal the reader picks.
 */
export const OBJ_NONPLANAR_RATIO = 1 / 3;
const NO_NORMAL = 0xffffffff; // a corner whose face vertex names no `vn`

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

// Statements that carry nothing for a polygon mesh: accepted without a word.
const IGNORED = new Set(['g', 'o', 's', 'usemtl', 'mtllib', 'maplib', 'usemap', 'lod', 'shadow_obj', 'trace_obj', 'bevel', 'c_interp', 'd_interp', 'ctech', 'stech', 'vp']);
const FREE_FORM = new Set(['cstype', 'deg', 'bmat', 'step', 'curv', 'curv2', 'surf', 'parm', 'trim', 'hole', 'scrv', 'sp', 'end', 'con']);

const POW10 = [1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22];
const INDEX_CAP = 2 ** 30; // past any real element count: still out of range, never imprecise

// The statement readers return where they stopped (a small integer, never boxed) and leave
// what they read here: a double returned from a function is a heap allocation, one per
// coordinate. Module state is safe: parsing is synchronous and these are read right away.
const NUMBERS = new Float64Array(3);
let COUNT = 0;

// Skip spaces and tabs, and `\` + line end (a continuation). Returns the first other index.
function skip(s, i) {
  for (;;) {
    const c = s.charCodeAt(i);
    if (c === 32 || c === 9 || c === 11 || c === 12) { i++; continue; }
    if (c === 92) {
      const d = s.charCodeAt(i + 1);
      if (d === 10) { i += 2; continue; }
      if (d === 13) { i += s.charCodeAt(i + 2) === 10 ? 3 : 2; continue; }
    }
    return i;
  }
}

// A token ends at a space, a line end, a comment, a continuation, or the end of the text
// (charCodeAt past the end is NaN, which matches none of the characters a token is made of).
function atSeparator(s, i) {
  const c = s.charCodeAt(i);
  if (c === 32 || c === 10 || c === 13 || c === 9 || c === 35 || c !== c || c === 11 || c === 12) return true;
  if (c === 92) { const d = s.charCodeAt(i + 1); return d === 10 || d === 13; }
  return false;
}

// True where a statement ends: a line end, a comment, or the end of the text.
function atStatementEnd(s, i) {
  const c = s.charCodeAt(i);
  return c === 10 || c === 13 || c === 35 || c !== c;
}

// The end of the statement at i: past comments and continued lines, to its line end (or n).
function toLineEnd(s, i, n) {
  for (;;) {
    if (i >= n) return n;
    const c = s.charCodeAt(i);
    if (c === 10 || c === 13) return i;
    if (c === 92) {
      const d = s.charCodeAt(i + 1);
      if (d === 10) { i += 2; continue; }
      if (d === 13) { i += s.charCodeAt(i + 2) === 10 ? 3 : 2; continue; }
    }
    i++;
  }
}

// The token at i, for a message: up to the next separator, at most 32 characters.
function tokenAt(s, i) {
  let j = i;
  while (j < s.length && j - i < 32 && !atSeparator(s, j)) j++;
  return s.slice(i, j);
}

// Line numbers are counted only when a message needs one, from the last place counted to the
// statement's start; messages come in text order, so all the counting is one pass.
function lineOf(ctx, pos) {
  const s = ctx.s;
  let line = ctx.countedLine;
  for (let j = ctx.countedTo; j < pos; j++) {
    const c = s.charCodeAt(j);
    if (c === 10 || (c === 13 && s.charCodeAt(j + 1) !== 10)) line++;
  }
  ctx.countedTo = pos;
  ctx.countedLine = line;
  return line;
}

// The line of position `pos`, counted from the start (as lineOf counts, for a message after the
// whole text is read).
function lineAt(s, pos) {
  let line = 1;
  for (let j = 0; j < pos; j++) {
    const c = s.charCodeAt(j);
    if (c === 10 || (c === 13 && s.charCodeAt(j + 1) !== 10)) line++;
  }
  return line;
}

function fail(ctx, reason) {
  throw new OBJError(reason, { line: lineOf(ctx, ctx.stmt), source: ctx.source });
}

function warn(ctx, reason) {
  ctx.warningCount++;
  if (ctx.warnings.length < OBJ_MAX_WARNINGS) ctx.warnings.push({ line: lineOf(ctx, ctx.stmt), reason });
}

/**
 * Up to `max` decimal numbers of the statement from i into NUMBERS (COUNT of them), stopping
 * early at the statement's end; returns the index after the last one read. `what` names the
 * element in the message for a token that is not a number.
 */
function readNumbers(s, i, max, ctx, what) {
  let k = 0;
  while (k < max) {
    let c = s.charCodeAt(i);
    while (c === 32 || c === 9) c = s.charCodeAt(++i);
    if (c === 92 || c === 11 || c === 12) { i = skip(s, i); c = s.charCodeAt(i); }
    if (c === 10 || c === 13 || c === 35 || c !== c) break;
    // One number: [sign] digits [. digits] [e [sign] digits], at least one mantissa digit.
    const t0 = i;
    let neg = false;
    if (c === 45) { neg = true; c = s.charCodeAt(++i); } else if (c === 43) c = s.charCodeAt(++i);
    // m collects every digit; with at most 15 of them it is exact (below 2^53). Longer
    // mantissas (leading zeros included) take the Number() path below, which is exact too.
    let m = 0, exp = 0, digits = 0;
    while (c >= 48 && c <= 57) {
      m = m * 10 + (c - 48);
      digits++;
      c = s.charCodeAt(++i);
    }
    if (c === 46) {
      c = s.charCodeAt(++i);
      const d0 = digits;
      while (c >= 48 && c <= 57) {
        m = m * 10 + (c - 48);
        digits++;
        c = s.charCodeAt(++i);
      }
      exp = d0 - digits;
    }
    let ok = digits > 0;
    if (ok && (c === 101 || c === 69)) {
      let e = 0, eneg = false;
      c = s.charCodeAt(++i);
      if (c === 45) { eneg = true; c = s.charCodeAt(++i); } else if (c === 43) c = s.charCodeAt(++i);
      ok = c >= 48 && c <= 57;
      while (c >= 48 && c <= 57) {
        if (e < 100000) e = e * 10 + (c - 48);
        c = s.charCodeAt(++i);
      }
      exp += eneg ? -e : e;
    }
    if (!ok || !(c === 32 || c === 10 || c === 13 || c === 9 || c !== c || atSeparator(s, i))) {
      fail(ctx, `${what} coordinate ${k + 1} is not a finite number: "${tokenAt(s, t0)}"`);
    }
    let v;
    if (m === 0) v = 0;
    else if (digits > 15 || exp > 22 || exp < -22) v = Math.abs(Number(s.slice(t0, i))); // exact, by Number()
    else v = exp >= 0 ? m * POW10[exp] : m / POW10[-exp];
    NUMBERS[k++] = neg ? -v : v;
  }
  COUNT = k;
  return i;
}

/**
 * The vertex references of an `f` statement from i into ctx.face (COUNT of them), as 0-based
 * position indices, each checked (and its vt and vn indices checked) against what has been
 * defined so far; returns the statement's end.
 */
function readFace(s, i, ctx) {
  let face = ctx.face;
  const vCount = ctx.vCount;
  let count = 0;
  for (;;) {
    let c = s.charCodeAt(i);
    while (c === 32 || c === 9) c = s.charCodeAt(++i);
    if (c === 92 || c === 11 || c === 12) { i = skip(s, i); c = s.charCodeAt(i); }
    if (c === 10 || c === 13 || c === 35 || c !== c) break;
    count++;
    const t0 = i;
    // Up to three slash-separated integers: v, v/vt, v//vn, v/vt/vn (vt or vn may be absent).
    let p = 0, vt = 0, vn = 0, bad = false;
    for (let slot = 0; slot < 3; slot++) {
      if (slot > 0) {
        if (c !== 47) break; // '/'
        c = s.charCodeAt(++i);
        if (c === 47 || c === 32 || c === 10 || c === 13 || c === 9 || c !== c) continue; // empty field
      }
      let neg = false;
      if (c === 45) { neg = true; c = s.charCodeAt(++i); } else if (c === 43) c = s.charCodeAt(++i);
      if (!(c >= 48 && c <= 57)) { bad = true; break; }
      let x = 0;
      while (c >= 48 && c <= 57) {
        x = x * 10 + (c - 48);
        c = s.charCodeAt(++i);
      }
      if (x > INDEX_CAP) x = INDEX_CAP; // past any real count: out of range either way
      if (x === 0) { bad = true; break; }
      if (neg) x = -x;
      if (slot === 0) p = x; else if (slot === 1) vt = x; else vn = x;
    }
    if (bad || !(c === 32 || c === 10 || c === 13 || c === 9 || c !== c || atSeparator(s, i))) {
      fail(ctx, `face vertex ${count} is not a valid index: "${tokenAt(s, t0)}"`);
    }
    const v = p > 0 ? p - 1 : vCount + p; // OBJ is 1-based; negative counts back
    if (v < 0 || v >= vCount) {
      const shown = p === INDEX_CAP || p === -INDEX_CAP ? tokenAt(s, t0).split('/')[0] : p;
      fail(ctx, `face vertex ${count} refers to vertex ${shown}, but only ${vCount} vertices are defined so far`);
    }
    if (vt !== 0) {
      const t = vt > 0 ? vt - 1 : ctx.vtCount + vt;
      if (t < 0 || t >= ctx.vtCount) fail(ctx, `face vertex ${count} refers to texture coordinate ${vt}, but only ${ctx.vtCount} are defined so far`);
    }
    let n = NO_NORMAL;
    if (vn !== 0) {
      const t = vn > 0 ? vn - 1 : ctx.vnCount + vn;
      if (t >= 0 && t < ctx.vnCount) {
        n = t;
        ctx.withNormal++;
      } else if (ctx.missingNormal++ === 0) {
        // Not an error: the normals are dropped (all of them) and computed instead.
        ctx.missingAt = ctx.stmt;
        ctx.missingReason = `face vertex ${count} refers to normal ${vn === INDEX_CAP || vn === -INDEX_CAP ? tokenAt(s, t0).split('/')[2] : vn}, but only ${ctx.vnCount} are defined so far`;
      }
    } else if (ctx.withoutNormal++ === 0) {
      ctx.withoutAt = ctx.stmt;
    }
    if (count > face.length) {
      const g = new Uint32Array(face.length * 2); g.set(face); face = ctx.face = g;
      const h = new Uint32Array(face.length); h.set(ctx.faceNormal); ctx.faceNormal = h;
    }
    face[count - 1] = v;
    ctx.faceNormal[count - 1] = n;
  }
  COUNT = count;
  return i;
}

/**
 * Parse OBJ text into { positions: Float32Array, cells: Uint32Array, fileNormals (null, or
 * { values: 3 floats per `vn` line as written, corners: for each entry of `cells` the 0-based
 * `vn` it names }, present only when every face vertex names one), normalsIssue (null, or
 * { line, reason }: why the file's normals cannot be used), warnings, warningCount, welded,
 * normalCount (the `vn` lines) }.
 * opts.source: a name for messages. opts.limit: the largest text read, in characters
 * (OBJ_SIZE_LIMIT). opts.weld: merge repeated positions (default true). opts.tolerance:
 * welding distance relative to the bounding-box diagonal (default 0: equal positions only).
 */
export function parseOBJ(text, { source = null, limit = OBJ_SIZE_LIMIT, weld = true, tolerance = 0 } = {}) {
  if (typeof text !== 'string') throw new OBJError('expected the text of an OBJ file', { source });
  if (text.length > limit) {
    const mb = (x) => `${(x / (1024 * 1024)).toFixed(1)} MiB`;
    throw new OBJError(`the file is ${mb(text.length)}, more than the ${mb(limit)} limit`, { source });
  }
  const s = text;
  const n = s.length;
  let P = new Float32Array(3 * 1024);
  let C = new Uint32Array(3 * 2048);
  let cLen = 0;
  // The reader's state that the statement readers and the messages share, in one object of
  // one shape (closures made per call would change identity on every call and throw the
  // optimized code away each time).
  let N = new Float32Array(3 * 1024); // the `vn` values
  let CN = new Uint32Array(3 * 2048); // the `vn` of each corner, parallel to C
  const ctx = {
    s, source, stmt: 0, countedTo: 0, countedLine: 1,
    vCount: 0, vtCount: 0, vnCount: 0, face: new Uint32Array(64), faceNormal: new Uint32Array(64),
    warnings: [], warningCount: 0, warned: new Set(),
    // Face vertices with a normal, without one, and naming one never defined (where the first
    // of each kind starts, for the issue that names its line: counted only if it is reported,
    // since most files have no vn at all); `vn` lines of zero length (the first's position).
    withNormal: 0, withoutNormal: 0, withoutAt: 0, missingNormal: 0, missingAt: 0, missingReason: '',
    zeroNormals: 0, zeroAt: 0,
    // Polygons off their plane by more than OBJ_NONPLANAR_RATIO: how many, the worst, and the
    // slot in `warnings` their one warning takes (where the first of them is).
    nonPlanar: 0, worstRatio: 0, worstLine: 0, worstCount: 0, nonPlanarSlot: -1,
  };

  let i = s.charCodeAt(0) === 0xfeff ? 1 : 0; // a UTF-8 byte-order mark, decoded
  // The parser's hot loop, one statement per turn, kept in one body: its growing arrays (P, C,
  // N, CN) are locals the loop reassigns, which a split into functions would have to return.
  while (i < n) {
    let c = s.charCodeAt(i);
    if (c === 10 || c === 13) { i++; continue; } // a CRLF is two line ends here; the LF's line is empty
    if (c === 32 || c === 9 || c === 92 || c === 11 || c === 12) {
      i = skip(s, i);
      if (i >= n) break;
      c = s.charCodeAt(i);
      if (c === 10 || c === 13) continue;
    }
    ctx.stmt = i;
    const c1 = s.charCodeAt(i + 1);
    const sep1 = c1 === 32 || c1 === 9 || atSeparator(s, i + 1);

    if (c === 118 && sep1) { // v x y z [w | r g b]
      i = readNumbers(s, i + 1, 3, ctx, 'vertex');
      if (COUNT < 3) fail(ctx, `a vertex needs 3 coordinates, got ${COUNT}`);
      const vc = ctx.vCount;
      if (P.length < (vc + 1) * 3) { const g = new Float32Array(P.length * 2); g.set(P); P = g; }
      for (let k = 0; k < 3; k++) {
        const f = Math.fround(NUMBERS[k]);
        if (f === Infinity || f === -Infinity) fail(ctx, `vertex coordinate ${k + 1} is out of float32 range: ${NUMBERS[k]}`);
        P[vc * 3 + k] = f;
      }
      ctx.vCount = vc + 1;
      // w, or the r g b of the vertex-colour extension: not used.
      if (!atStatementEnd(s, i)) i = toLineEnd(s, i, n);
    } else if (c === 102 && sep1) { // f v1 v2 v3 ...
      i = readFace(s, i + 1, ctx);
      const count = COUNT;
      if (count < 3) fail(ctx, `a face needs at least 3 vertices, got ${count}`);
      const need = cLen + (count - 2) * 3;
      if (C.length < need) {
        let size = C.length * 2;
        while (size < need) size *= 2;
        const g = new Uint32Array(size); g.set(C); C = g;
      }
      const face = ctx.face;
      const v0 = face[0];
      // The corners' normals, only while every face vertex so far has one (else none are used).
      if (ctx.withoutNormal === 0 && ctx.missingNormal === 0) {
        if (CN.length < C.length) { const h = new Uint32Array(C.length); h.set(CN); CN = h; }
        const fn = ctx.faceNormal, n0 = fn[0];
        for (let k = 1, c = cLen; k + 1 < count; k++) { CN[c++] = n0; CN[c++] = fn[k]; CN[c++] = fn[k + 1]; }
      }
      for (let k = 1; k + 1 < count; k++) { C[cLen++] = v0; C[cLen++] = face[k]; C[cLen++] = face[k + 1]; }
      if (count > 3) checkPolygon(P, face, count, ctx);
    } else if (c === 118 && (c1 === 110 || c1 === 116) && atSeparator(s, i + 2)) { // vn x y z, vt u [v [w]]
      const normal = c1 === 110;
      const what = normal ? 'normal' : 'texture';
      i = readNumbers(s, i + 2, 3, ctx, what);
      if (COUNT < (normal ? 3 : 1)) fail(ctx, normal ? `a normal needs 3 coordinates, got ${COUNT}` : 'a texture coordinate needs at least 1 number, got 0');
      for (let k = 0; k < COUNT; k++) {
        if (!Number.isFinite(Math.fround(NUMBERS[k]))) fail(ctx, `${what} coordinate ${k + 1} is out of float32 range: ${NUMBERS[k]}`);
      }
      if (normal) {
        const nc = ctx.vnCount;
        if (N.length < (nc + 1) * 3) { const g = new Float32Array(N.length * 2); g.set(N); N = g; }
        const x = Math.fround(NUMBERS[0]), y = Math.fround(NUMBERS[1]), z = Math.fround(NUMBERS[2]);
        N[nc * 3] = x; N[nc * 3 + 1] = y; N[nc * 3 + 2] = z;
        if (x === 0 && y === 0 && z === 0 && ctx.zeroNormals++ === 0) ctx.zeroAt = ctx.stmt;
        ctx.vnCount = nc + 1;
      } else {
        ctx.vtCount++;
      }
      if (!atStatementEnd(s, i)) i = toLineEnd(s, i, n);
    } else if (c === 35) { // a comment
      i = toLineEnd(s, i, n);
    } else {
      let k1 = i;
      while (k1 < n && !atSeparator(s, k1)) k1++;
      const keyword = s.slice(i, Math.min(k1, i + 32));
      if (!IGNORED.has(keyword) && !ctx.warned.has(keyword)) {
        ctx.warned.add(keyword);
        if (keyword === 'l' || keyword === 'p') warn(ctx, `"${keyword}" (${keyword === 'l' ? 'line' : 'point'}) elements are not drawn: ignored`);
        else if (FREE_FORM.has(keyword)) warn(ctx, `free-form geometry ("${keyword}") is not read: ignored`);
        else warn(ctx, `unknown statement "${keyword}": ignored`);
      }
      i = toLineEnd(s, k1, n);
    }
    // What follows a statement here is a comment, a line end, or the end of the text.
    if (s.charCodeAt(i) === 35) i = toLineEnd(s, i, n);
  }

  if (cLen === 0) throw new OBJError('no faces: the file has no "f" lines', { source });
  if (ctx.nonPlanar > 0 && ctx.nonPlanarSlot >= 0) {
    const k = ctx.nonPlanar;
    ctx.warnings[ctx.nonPlanarSlot] = {
      line: ctx.worstLine,
      reason: `non-planar ${ctx.worstCount}-gon (a vertex is ${ctx.worstRatio.toPrecision(2)} of its radius off its plane), the worst of ${k} polygon${k === 1 ? '' : 's'} more than ${OBJ_NONPLANAR_RATIO.toPrecision(2)} of their radius off their plane: fan-triangulated anyway, so their shape depends on the diagonal`,
    };
  }
  const { fileNormals, normalsIssue } = readNormals(ctx, N, CN, cLen);
  let positions = P.slice(0, ctx.vCount * 3);
  let cells = C.slice(0, cLen);
  let welded = 0;
  if (weld) {
    // Usually no two `v` lines repeat a position: then the map is the identity and the arrays
    // stand as read, without a copy.
    const { count } = weldMap(positions, tolerance);
    if (count < ctx.vCount) {
      const w = weldMesh({ positions, cells }, { tolerance });
      positions = w.positions; cells = w.cells; welded = w.welded;
    }
  }
  return { positions, cells, fileNormals, normalsIssue, warnings: ctx.warnings, warningCount: ctx.warningCount, welded, normalCount: ctx.vnCount };
}

// The file's normals, when every corner has a usable one. Otherwise null, and when the file
// meant to give normals but they cannot be used, `normalsIssue` { line, reason } says why: a
// warning for whoever asks for the file's normals (src/mesh/prepare.js), not for a scene that
// computes its own. A file with no `vn` references at all has no issue: it gives no normals.
function readNormals(ctx, N, CN, cLen) {
  const { withNormal, withoutNormal, missingNormal } = ctx;
  const issue = (at, reason) => ({ fileNormals: null, normalsIssue: { line: lineAt(ctx.s, at), reason: `${reason}: the file's normals are not used; normals are computed` } });
  if (missingNormal > 0) {
    return issue(ctx.missingAt, `${ctx.missingReason}${missingNormal > 1 ? ` (${missingNormal} face vertices name undefined normals, this is the first)` : ''}`);
  }
  if (withNormal === 0) return { fileNormals: null, normalsIssue: null };
  if (withoutNormal > 0) return issue(ctx.withoutAt, `${withoutNormal} face vertices (the first here) name no normal, while ${withNormal} do`);
  if (ctx.zeroNormals > 0) {
    for (let c = 0; c < cLen; c++) {
      const o = CN[c] * 3;
      if (N[o] === 0 && N[o + 1] === 0 && N[o + 2] === 0) {
        return issue(ctx.zeroAt, `a face uses a normal of zero length, which has no direction (${ctx.zeroNormals} such \`vn\` line${ctx.zeroNormals === 1 ? '' : 's'}, the first here)`);
      }
    }
  }
  return { fileNormals: { values: N.slice(0, ctx.vnCount * 3), corners: CN.slice(0, cLen) }, normalsIssue: null };
}

// A polygon of 4 or more vertices, fan-triangulated above: warn when the fan may not be what
// the file meant. Its plane is Newell's (the normal sum over edges of (yi - yj)(zi + zj), ... :
// robust for any simple polygon, and twice the area vector for a planar one). Non-planar: a
// vertex is farther from that plane than OBJ_NONPLANAR_RATIO of the polygon's radius (counted,
// one warning per file). Concave: a corner turns against the normal seen along it (the turn
// (u x v) . n is that of the edges projected onto the plane), by more than rounding (1e-6 of
// the two edges' lengths and the normal's), and the fan folds there (fanFold).
function checkPolygon(P, face, count, ctx) {
  let nx = 0, ny = 0, nz = 0, cx = 0, cy = 0, cz = 0;
  for (let k = 0; k < count; k++) {
    const a = face[k] * 3, b = face[(k + 1) % count] * 3;
    nx += (P[a + 1] - P[b + 1]) * (P[a + 2] + P[b + 2]);
    ny += (P[a + 2] - P[b + 2]) * (P[a] + P[b]);
    nz += (P[a] - P[b]) * (P[a + 1] + P[b + 1]);
    cx += P[a]; cy += P[a + 1]; cz += P[a + 2];
  }
  cx /= count; cy /= count; cz /= count;
  const len = Math.sqrt(nx * nx + ny * ny + nz * nz);
  let radius = 0;
  for (let k = 0; k < count; k++) {
    const a = face[k] * 3;
    radius = Math.max(radius, Math.hypot(P[a] - cx, P[a + 1] - cy, P[a + 2] - cz));
  }
  if (len === 0 || radius === 0) { warn(ctx, `degenerate ${count}-gon: no area`); return; }
  nx /= len; ny /= len; nz /= len;
  let off = 0;
  for (let k = 0; k < count; k++) {
    const a = face[k] * 3;
    off = Math.max(off, Math.abs((P[a] - cx) * nx + (P[a + 1] - cy) * ny + (P[a + 2] - cz) * nz));
  }
  if (off > OBJ_NONPLANAR_RATIO * radius) {
    // One warning for them all, in the place of the first, naming the worst (filled in at the end).
    const ratio = off / radius;
    if (ctx.nonPlanar++ === 0) {
      ctx.warningCount++;
      if (ctx.warnings.length < OBJ_MAX_WARNINGS) ctx.nonPlanarSlot = ctx.warnings.push(null) - 1;
    }
    if (ratio > ctx.worstRatio) { ctx.worstRatio = ratio; ctx.worstLine = lineOf(ctx, ctx.stmt); ctx.worstCount = count; }
    return;
  }
  for (let k = 0; k < count; k++) {
    const a = face[(k + count - 1) % count] * 3, b = face[k] * 3, d = face[(k + 1) % count] * 3;
    const ux = P[b] - P[a], uy = P[b + 1] - P[a + 1], uz = P[b + 2] - P[a + 2];
    const vx = P[d] - P[b], vy = P[d + 1] - P[b + 1], vz = P[d + 2] - P[b + 2];
    const turn = (uy * vz - uz * vy) * nx + (uz * vx - ux * vz) * ny + (ux * vy - uy * vx) * nz;
    if (turn < -1e-6 * Math.hypot(ux, uy, uz) * Math.hypot(vx, vy, vz)) {
      const fold = fanFold(P, face, count, nx, ny, nz);
      if (fold > 0) warn(ctx, `concave ${count}-gon (at its vertex ${k + 1}): the fan from its vertex 1 folds it (triangle ${fold} faces backwards)`);
      return;
    }
  }
}

// The first triangle (1-based) of the fan v0 v1 v2, v0 v2 v3, ... that turns against the
// polygon's normal n, or 0 when none does: a concave polygon whose reflex corners the fan's
// diagonals all reach (a quad dented at v0 or v2) is cut into triangles exactly all the same.
function fanFold(P, face, count, nx, ny, nz) {
  const o = face[0] * 3;
  for (let k = 1; k + 1 < count; k++) {
    const b = face[k] * 3, d = face[k + 1] * 3;
    const ux = P[b] - P[o], uy = P[b + 1] - P[o + 1], uz = P[b + 2] - P[o + 2];
    const vx = P[d] - P[o], vy = P[d + 1] - P[o + 1], vz = P[d + 2] - P[o + 2];
    const turn = (uy * vz - uz * vy) * nx + (uz * vx - ux * vz) * ny + (ux * vy - uy * vx) * nz;
    if (turn < 1e-6 * Math.hypot(ux, uy, uz) * Math.hypot(vx, vy, vz)) return k;
  }
  return 0;
}
