// The regions of the lab's files that exercises ask students to write, marked by two comment lines:
//
//   // ---- YOUR CODE (diffuse): the diffuse term Rd ----
//   ...the lab's own code, which the student writes...
//   // ---- END OF YOUR CODE (diffuse) ----
//
// The id in brackets is the exercise's (its "region"). A file may hold several regions (lights.glsl
// has one per light type, each its own exercise), and one exercise's region may come in several
// blocks of a file (the ambient light and the point light's loop are apart in lights.glsl). A
// starter has every region of the file stubbed, its own and the others (no starter shows another
// exercise's answer); the grader puts the lab's code back in those of the exercises before it
// (withLabRegions). A body
// for several blocks (a stub, a mistake variant) separates them with a line
// `// ---- NEXT BLOCK ----`. `//` comments mean the same in GLSL and JavaScript, so one marker
// serves both.

const BEGIN = /^[ \t]*\/\/ -{4} YOUR CODE \(([A-Za-z0-9_-]+)\)/;
const END = /^[ \t]*\/\/ -{4} END OF YOUR CODE \(([A-Za-z0-9_-]+)\)/;
const NEXT_BLOCK = /^[ \t]*\/\/ -{4} NEXT BLOCK -{4}[ \t]*$/;

/**
 * The regions of `text`: [{ id, begin, end }] with begin/end the 0-based line indices of the
 * marker lines. Throws on an unclosed, unopened or nested region (naming `source` and the line).
 */
export function findRegions(text, source = 'file') {
  const lines = text.split('\n');
  const out = [];
  let open = null;
  for (let k = 0; k < lines.length; k++) {
    const b = BEGIN.exec(lines[k]);
    const e = END.exec(lines[k]);
    if (b) {
      if (open) throw new Error(`${source}:${k + 1}: region "${b[1]}" begins inside region "${open.id}" (line ${open.begin + 1})`);
      open = { id: b[1], begin: k };
    } else if (e) {
      if (!open) throw new Error(`${source}:${k + 1}: "END OF YOUR CODE (${e[1]})" without its "YOUR CODE (${e[1]})" line`);
      if (e[1] !== open.id) throw new Error(`${source}:${k + 1}: region "${open.id}" (line ${open.begin + 1}) ends as "${e[1]}"`);
      out.push({ id: open.id, begin: open.begin, end: k });
      open = null;
    }
  }
  if (open) throw new Error(`${source}:${open.begin + 1}: region "${open.id}" has no "END OF YOUR CODE (${open.id})" line`);
  return out;
}

/** The text between the markers of region `id` (its blocks joined by NEXT BLOCK lines), or null. */
export function regionBody(text, id, source) {
  const blocks = findRegions(text, source).filter((x) => x.id === id);
  if (!blocks.length) return null;
  const lines = text.split('\n');
  return blocks.map((r) => lines.slice(r.begin + 1, r.end).join('\n')).join('\n// ---- NEXT BLOCK ----\n');
}

/**
 * `text` with the body of region `id` replaced by `body` (the marker lines kept): one body per
 * block, separated by NEXT BLOCK lines (or '' for all: an empty region).
 */
export function replaceRegion(text, id, body, source) {
  const blocks = findRegions(text, source).filter((x) => x.id === id);
  if (!blocks.length) throw new Error(`${source ?? 'file'}: no region "${id}" (a "// ---- YOUR CODE (${id})" line) to replace`);
  const inner = body.endsWith('\n') ? body.slice(0, -1) : body;
  const parts = [[]];
  for (const line of inner.split('\n')) {
    if (NEXT_BLOCK.test(line)) parts.push([]); else parts[parts.length - 1].push(line);
  }
  if (body === '') while (parts.length < blocks.length) parts.push([]);
  if (parts.length !== blocks.length) throw new Error(`${source ?? 'file'}: region "${id}" has ${blocks.length} block${blocks.length === 1 ? '' : 's'}, the replacement ${parts.length}`);
  const lines = text.split('\n');
  const out = [];
  let at = 0;
  blocks.forEach((r, k) => {
    out.push(...lines.slice(at, r.begin + 1), ...(body === '' ? [] : parts[k]));
    at = r.end;
  });
  out.push(...lines.slice(at));
  return out.join('\n');
}

/**
 * `text` (a student's file) with the body of each region of `lab` named in `restore` replaced by
 * the lab's, where `text` has that region in as many blocks; the rest of the file stays as they
 * wrote it (their own region, helpers, their own lines around it).
 * A region the student's file lacks, or split differently, stays as the student wrote it; so does
 * the whole file when its markers do not read (an unclosed region). Returns { text, lines, lost }:
 * lines[k] is the student's line (1-based) of line k + 1 of the result; a line put back from the
 * lab's is their marker line of that region (where a compiler's complaint about it belongs);
 * lost, the ids in `restore` the lab's file has that could not be put back for want of markers.
 */
export function withLabRegions(text, lab, restore) {
  let mine;
  try { mine = findRegions(text); } catch { mine = []; }
  const src = text.split('\n');
  const theirs = findRegions(lab, 'the lab\'s file');
  const labLines = lab.split('\n');
  const put = new Map(); // begin line of a student's block -> the lab's block
  const lost = [];
  for (const id of new Set(theirs.map((r) => r.id))) {
    if (!restore.includes(id)) continue;
    const a = mine.filter((r) => r.id === id), b = theirs.filter((r) => r.id === id);
    if (a.length === b.length) a.forEach((r, k) => put.set(r.begin, { end: r.end, from: b[k] }));
    else lost.push(id);
  }
  if (!put.size) return { text, lines: src.map((_, k) => k + 1), lost };
  const out = [], lines = [];
  for (let k = 0; k < src.length; k++) {
    out.push(src[k]);
    lines.push(k + 1);
    const p = put.get(k);
    if (!p) continue;
    for (let j = p.from.begin + 1; j < p.from.end; j++) { out.push(labLines[j]); lines.push(k + 1); }
    k = p.end - 1; // the student's body is dropped; their END line comes next
  }
  return { text: out.join('\n'), lines, lost };
}
