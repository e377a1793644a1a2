// The region of a starter file that the student writes, marked by two comment lines:
//
//   // ---- YOUR CODE (diffuse): the diffuse term Rd ----
//   ...what the student writes...
//   // ---- END OF YOUR CODE (diffuse) ----
//
// The id in brackets is the exercise's. A file may hold several regions (lights.glsl has one per
// light type, each its own exercise), and one exercise's region may come in several blocks of a
// file (the ambient light and the point light's loop are apart in lights.glsl); a starter has its
// own exercise's blocks stubbed and the others written out, so every starter compiles and draws.
// A body for several blocks (a mistake variant's file) separates them with a line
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
 * Whether two versions of a file differ only inside region `id` (the starter against the
 * solution: a starter must not change what the student is not asked to write).
 */
export function sameOutsideRegion(a, b, id, source) {
  const strip = (t) => replaceRegion(t, id, '', source);
  return strip(a) === strip(b);
}
