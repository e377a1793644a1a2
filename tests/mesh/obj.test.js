import { describe, it, expect } from 'vitest';
import { readFileSync, readdirSync } from 'node:fs';
import { parseOBJ, OBJError, weld, OBJ_SIZE_LIMIT, OBJ_NONPLANAR_RATIO } from '../../src/index.js';

describe('parseOBJ', () => {
  it('reads v and f lines into typed arrays, 0-based', () => {
    const m = parseOBJ('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n');
    expect(m.positions).toBeInstanceOf(Float32Array);
    expect(m.cells).toBeInstanceOf(Uint32Array);
    expect([...m.positions]).toEqual([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    expect([...m.cells]).toEqual([0, 1, 2]);
  });

  it('fan-triangulates polygons: v0 v1 v2, v0 v2 v3, ...', () => {
    const m = parseOBJ('v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv -1 0.5 0\nf 1 2 3 4 5\n');
    expect([...m.cells]).toEqual([0, 1, 2, 0, 2, 3, 0, 3, 4]);
  });

  it('accepts every face index form and uses the position index', () => {
    const text = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1 2/1 3/1\nf 1//1 2//1 3//1\nf 1/1/1 2/1/1 3/1/1\n';
    expect([...parseOBJ(text).cells]).toEqual([0, 1, 2, 0, 1, 2, 0, 1, 2]);
  });

  it('counts negative indices back from the last vertex read', () => {
    const m = parseOBJ('v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nf -4 -3 -1\n');
    expect([...m.cells]).toEqual([0, 1, 2, 0, 1, 3]);
  });

  it('skips comments, blank lines, CRLF and statements it does not use', () => {
    const text = '# a comment\r\n\r\nmtllib x.mtl\r\no thing\r\ng group\r\ns 1\r\nusemtl red\r\nv 0 0 0 # trailing\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n';
    expect([...parseOBJ(text).cells]).toEqual([0, 1, 2]);
  });

  it.each([
    ['v 0 0\nf 1 1 1\n', 1, /3 coordinates/],
    ['v 0 0 nope\n', 1, /not a finite number/],
    ['v 0 0 0\nv 1 0 0\nf 1 2\n', 3, /at least 3 vertices/],
    ['v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n', 4, /vertex 4, but only 3/],
    ['v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n', 4, /not a valid index/],
    ['v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n', 4, /refers to vertex -4/],
    ['v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n', 4, /not a valid index/],
  ])('rejects %j at line %i', (text, line, reason) => {
    let err;
    try { parseOBJ(text, { source: 'bad.obj' }); } catch (e) { err = e; }
    expect(err).toBeInstanceOf(OBJError);
    expect(err.line).toBe(line);
    expect(err.reason).toMatch(reason);
    expect(err.message).toMatch(new RegExp(`^bad\\.obj: line ${line}: `));
  });

  it('rejects a file with no faces', () => {
    expect(() => parseOBJ('v 0 0 0\n')).toThrow(/no faces/);
  });

  it('reads the dodecahedron in models/: 12 pentagons, 36 triangles, all outward', () => {
    const m = weld(parseOBJ(readFileSync(new URL('../../models/dodecahedron.obj', import.meta.url), 'utf8')));
    expect(m.positions.length / 3).toBe(20);
    expect(m.cells.length / 3).toBe(36);
    for (let c = 0; c < m.cells.length; c += 3) {
      const p = [0, 1, 2].map((k) => [...m.positions.subarray(m.cells[c + k] * 3, m.cells[c + k] * 3 + 3)]);
      const v1 = p[1].map((x, k) => x - p[0][k]), v2 = p[2].map((x, k) => x - p[0][k]);
      const n = [v1[1] * v2[2] - v1[2] * v2[1], v1[2] * v2[0] - v1[0] * v2[2], v1[0] * v2[1] - v1[1] * v2[0]];
      const centroid = [0, 1, 2].map((k) => (p[0][k] + p[1][k] + p[2][k]) / 3);
      expect(n[0] * centroid[0] + n[1] * centroid[1] + n[2] * centroid[2]).toBeGreaterThan(0);
    }
  });
});

// ---- The full format: every form, every error, the warnings, and robustness. ----

const fixture = (name) => readFileSync(new URL(`../fixtures/${name}`, import.meta.url), 'utf8');

function closedOutward({ positions: P, cells }) {
  const directed = new Set();
  let volume = 0;
  for (let c = 0; c < cells.length; c += 3) {
    for (let k = 0; k < 3; k++) directed.add(`${cells[c + k]}>${cells[c + ((k + 1) % 3)]}`);
    const [a, b, d] = [0, 1, 2].map((k) => cells[c + k] * 3);
    volume += (P[a] * (P[b + 1] * P[d + 2] - P[b + 2] * P[d + 1]) - P[a + 1] * (P[b] * P[d + 2] - P[b + 2] * P[d]) + P[a + 2] * (P[b] * P[d + 1] - P[b + 1] * P[d])) / 6;
  }
  const closed = [...directed].every((e) => { const [a, b] = e.split('>'); return directed.has(`${b}>${a}`); });
  return { closed, volume };
}

describe('parseOBJ: the format', () => {
  it.each([
    ['LF', fixture('forms.obj')],
    ['CRLF', fixture('forms-crlf.obj')],
    ['lone CR', fixture('forms.obj').replace(/\n/g, '\r')],
    ['a byte-order mark', `\ufeff${fixture('forms.obj')}`],
    ['no final line end', fixture('forms.obj').trimEnd()],
  ])('reads every index form, negative indices, polygons, comments and continuations (%s)', (_, text) => {
    const m = parseOBJ(text, { source: 'forms.obj' });
    expect(m.positions.length / 3).toBe(8);
    expect(m.cells.length / 3).toBe(12); // 5 quads fanned into 2, and 2 triangles
    expect(m.warnings).toEqual([]);
    expect(m.welded).toBe(0);
    expect(closedOutward(m)).toEqual({ closed: true, volume: expect.closeTo(1, 6) }); // the unit cube
  });

  it('counts lines as an editor does: CRLF is one line end, a continued statement reports its first line', () => {
    const text = 'v 0 0 0\r\nv 1 0 0\r\n# comment \\\r\nstill the comment\r\nv 0 1 \\\r\n 0\r\n\r\nf 1 2 9\r\n';
    let err;
    try { parseOBJ(text); } catch (e) { err = e; }
    expect(err.line).toBe(8);
    expect(() => parseOBJ('v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 4\r')).toThrow(/line 4:/);
    const ok = parseOBJ('v 0 0 0\nv 1 \\\n0 0\nv 0 1 0\nf 1 2 3 # the end \\\n');
    expect([...ok.positions]).toEqual([0, 0, 0, 1, 0, 0, 0, 1, 0]);
  });

  it('reads numbers as Number() does, in every notation', () => {
    const tokens = ['0.1', '-.5', '+2.', '1e-7', '-1.5E+3', '123456789012345678', '0.000000000000000000000000123', '3.4028234e38', '-0', '007', '1e-46'];
    const text = `v ${tokens.slice(0, 3).join(' ')}\nv ${tokens.slice(3, 6).join(' ')}\nv ${tokens.slice(6, 9).join(' ')}\nv ${tokens[9]} ${tokens[10]} 0\nf 1 2 3\n`;
    const m = parseOBJ(text, { weld: false });
    const expected = [...tokens, '0'].map((t) => Math.fround(Number(t)));
    expect([...m.positions]).toEqual(expected);
    expect(Object.is(m.positions[8], -0)).toBe(true);
  });

  it('merges repeated positions (by position index, whatever the vt and vn), unless told not to', () => {
    const text = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 0 0\nvt 0 0\nvn 0 0 1\nvn 0 0 -1\nf 1/1/1 2/1/1 3/1/1\nf 3/1/2 4/1/2 1/1/2\n';
    const m = parseOBJ(text);
    expect(m.welded).toBe(1);
    expect(m.positions.length / 3).toBe(3);
    expect([...m.cells]).toEqual([0, 1, 2, 2, 1, 0]);
    expect(parseOBJ(text, { weld: false }).positions.length / 3).toBe(4);
    // With a tolerance (relative to the box's diagonal), near-equal positions merge too.
    const near = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1.0000001 0 0\nf 1 2 3\nf 3 4 1\n';
    expect(parseOBJ(near).welded).toBe(0);
    expect(parseOBJ(near, { tolerance: 1e-6 }).welded).toBe(1);
  });

  it('warns, with the line, on non-planar and concave polygons and on what it ignores', () => {
    const m = parseOBJ(fixture('warnings.obj'));
    expect(m.warnings.map((w) => w.line)).toEqual([12, 14, 15, 16, 17, 20]);
    const reasons = m.warnings.map((w) => w.reason);
    expect(reasons[0]).toMatch(/^non-planar 4-gon \(a vertex is 0\.58 of its radius off its plane\), the worst of 1 polygon/);
    expect(reasons[1]).toMatch(/^concave 5-gon \(at its vertex 2\): the fan from its vertex 1 folds it \(triangle 1 faces backwards\)/);
    expect(reasons[2]).toMatch(/"l" \(line\) elements are not drawn/);
    expect(reasons[3]).toMatch(/free-form geometry \("cstype"\)/);
    expect(reasons[4]).toMatch(/free-form geometry \("curv"\)/);
    expect(reasons[5]).toMatch(/unknown statement "thing"/);
    expect(m.warningCount).toBe(6);
    expect(m.cells.length / 3).toBe(2 + 3 + 1);
  });

  // A saddle: the unit square's corners alternately e below and e above its plane z = 0. Its
  // Newell plane is z = 0, its radius sqrt(1/2 + e^2); its fan folds it by 2 atan(2 sqrt 2 e).
  const saddle = (e, first = 1) => ({
    v: [[0, 0, -e], [1, 0, e], [1, 1, -e], [0, 1, e]].map((p) => `v ${p.join(' ')}`).join('\n'),
    f: `f ${first} ${first + 1} ${first + 2} ${first + 3}`,
  });
  const oneQuad = (e) => { const q = saddle(e); return parseOBJ(`${q.v}\n${q.f}\n`).warnings; };

  it(`calls a polygon non-planar past ${OBJ_NONPLANAR_RATIO.toFixed(3)} of its radius off its plane, not a modeller's bent quad`, () => {
    expect(OBJ_NONPLANAR_RATIO).toBeCloseTo(1 / 3, 12);
    expect(oneQuad(0.2)).toEqual([]); // 0.27 of its radius, as Suzanne's worst quad (folded 59 degrees)
    expect(oneQuad(1e-5)).toEqual([]); // rounding
    expect(oneQuad(0.3)).toEqual([{ line: 5, reason: expect.stringMatching(/^non-planar 4-gon \(a vertex is 0\.39 of its radius off its plane\), the worst of 1 polygon more than 0\.33 of their radius off their plane: fan-triangulated anyway/) }]);
    // Suzanne's line 1311 (f 333 327 329 339): 0.27 of its radius off its plane, no word.
    const suzanne = 'v -2.744062 0.751686 4.494517\nv -2.728437 0.900123 4.510142\nv -2.673750 0.837623 4.361705\nv -2.619062 0.712623 4.463267\nf 1 2 3 4\n';
    expect(parseOBJ(suzanne).warnings).toEqual([]);
  });

  it('measures a vertex off the plane on either side: a hexagon with one corner pulled below warns, written either way', () => {
    // A regular hexagon in z = 0 with its first corner at z = -1.5: that corner is 0.42 of the
    // radius from the Newell plane, on the side opposite the normal when the hexagon is
    // counter-clockwise from +z; the other corners are 0.28 of it off, on the normal's side.
    const v = Array.from({ length: 6 }, (_, k) => `v ${Math.cos((Math.PI * k) / 3)} ${Math.sin((Math.PI * k) / 3)} ${k === 0 ? -1.5 : 0}`).join('\n');
    for (const f of ['f 1 2 3 4 5 6', 'f 6 5 4 3 2 1']) {
      const w = parseOBJ(`${v}\n${f}\n`).warnings;
      expect(w, f).toEqual([{ line: 7, reason: expect.stringMatching(/^non-planar 6-gon \(a vertex is 0\.42 of its radius off its plane\)/) }]);
    }
  });

  it('counts the non-planar polygons in one warning, where the first is, naming the worst', () => {
    const q = [saddle(0.3, 1), saddle(1, 5), saddle(0.5, 9)]; // 0.39, 0.82, 0.58 of their radius
    const text = `${q.map((x) => x.v).join('\n')}\nthing\n${`${q.map((x) => x.f).join('\n')}\n`.repeat(40)}other\n`;
    const m = parseOBJ(text);
    expect(m.warningCount).toBe(3);
    expect(m.warnings.map((w) => w.line)).toEqual([13, 15, 134]); // "thing", the quads' (the first e = 1 quad), "other"
    expect(m.warnings[1].reason).toMatch(/^non-planar 4-gon \(a vertex is 0\.82 .* the worst of 120 polygons/);
  });

  it('warns on a concave polygon only where the fan from its first vertex folds it', () => {
    // A dart, counter-clockwise: A (0,0), B (2,1), C (0,2), D (0.5,1), dented at D.
    const dart = (order) => parseOBJ(`v 0 0 0\nv 2 1 0\nv 0 2 0\nv 0.5 1 0\nf ${order}\n`).warnings;
    // From A the diagonal A-C runs outside the dart: (A, C, D) turns backwards.
    expect(dart('1 2 3 4')).toEqual([{ line: 5, reason: expect.stringMatching(/^concave 4-gon \(at its vertex 4\): the fan from its vertex 1 folds it \(triangle 2 faces backwards\)/) }]);
    expect(dart('3 4 1 2')).toEqual([{ line: 5, reason: expect.stringMatching(/^concave 4-gon \(at its vertex 2\): .*triangle 1 faces backwards/) }]);
    // From B, or from the dent itself, the fan's diagonals lie inside: exact, no word.
    expect(dart('2 3 4 1')).toEqual([]);
    expect(dart('4 1 2 3')).toEqual([]);
  });

  it('keeps the first 100 warnings and counts them all', () => {
    const text = 'v 0 0 0\nv 2 1 0\nv 0 2 0\nv 0.5 1 0\n' + 'f 1 2 3 4\n'.repeat(150); // the dart the fan folds
    const m = parseOBJ(text);
    expect(m.warnings).toHaveLength(100);
    expect(m.warningCount).toBe(150);
    expect(m.warnings[99].line).toBe(104);
  });

  const errorFixtures = readdirSync(new URL('../fixtures/', import.meta.url)).filter((f) => f.startsWith('bad-')).sort();
  it('has an error fixture for each kind of error', () => expect(errorFixtures.length).toBeGreaterThanOrEqual(13));
  it.each(errorFixtures)('rejects %s with the line and reason its first line states', (name) => {
    const text = fixture(name);
    const [, line, reason] = /^# error(?: at line (\d+))?: ([^\r\n]*)/.exec(text);
    let err;
    try { parseOBJ(text, { source: name }); } catch (e) { err = e; }
    expect(err).toBeInstanceOf(OBJError);
    expect(err.source).toBe(name);
    expect(err.line).toBe(line ? Number(line) : null);
    expect(err.reason.startsWith(reason)).toBe(true);
    expect(err.message).toBe(`${name}: ${line ? `line ${line}: ` : ''}${err.reason}`);
  });

  it('refuses text over the size limit, before reading any of it', () => {
    expect(OBJ_SIZE_LIMIT).toBe(64 * 1024 * 1024);
    let err;
    try { parseOBJ('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n', { limit: 16, source: 'big.obj' }); } catch (e) { err = e; }
    expect(err).toBeInstanceOf(OBJError);
    expect(err.line).toBeNull();
    expect(err.reason).toMatch(/more than the 0\.0 MiB limit/);
    expect(() => parseOBJ(42)).toThrow(OBJError);
  });
});

describe('parseOBJ: robustness (a taste of the fuzzing to come)', () => {
  // A seeded generator, so a failure is reproducible.
  function rng(seed) {
    let s = seed >>> 0;
    return () => { s = (Math.imul(s, 1664525) + 1013904223) >>> 0; return s / 2 ** 32; };
  }

  it('either reads or throws an OBJError for 500 mutations of a valid file, none hanging', () => {
    const base = fixture('forms.obj');
    const alphabet = ' \t\n\r/\\#-+.e0123456789vfnt';
    const random = rng(12345);
    let read = 0, rejected = 0;
    for (let k = 0; k < 500; k++) {
      let text = base;
      const edits = 1 + Math.floor(random() * 8);
      for (let e = 0; e < edits; e++) {
        const at = Math.floor(random() * text.length);
        const ch = alphabet[Math.floor(random() * alphabet.length)];
        const op = random();
        text = op < 0.33 ? text.slice(0, at) + text.slice(at + 1) : op < 0.66 ? text.slice(0, at) + ch + text.slice(at) : text.slice(0, at) + ch + text.slice(at + 1);
      }
      try {
        const m = parseOBJ(text);
        const n = m.positions.length / 3;
        expect(m.cells.every((i) => i < n)).toBe(true);
        expect(m.positions.every(Number.isFinite)).toBe(true);
        read++;
      } catch (err) {
        if (!(err instanceof OBJError)) throw err;
        expect(typeof err.reason).toBe('string');
        rejected++;
      }
    }
    // A hang fails by the test's timeout; how long each takes is `npm run bench -- obj-hostile`.
    expect(read).toBeGreaterThan(0);
    expect(rejected).toBeGreaterThan(0);
  });

  it.each([
    ['a 500,000-vertex polygon', 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf ' + '1 2 3 '.repeat(166666) + '\n'],
    ['a million-digit number', `v 1${'0'.repeat(1e6)} 0 0\nf 1 1 1\n`],
    ['a million continuations', `v 0 0 0${' \\\n'.repeat(1e6)}\nf 1 1 1\n`],
    ['a million slashes', `v 0 0 0\nf 1${'/'.repeat(1e6)}\n`],
    ['a million comment characters', `#${'#'.repeat(1e6)}\nv 0 0 0\nf 1 1 1\n`],
    ['a million unknown statements', 'x\n'.repeat(5e5) + 'v 0 0 0\nf 1 1 1\n'],
  ])('reads or refuses with an OBJError %s', (_, text) => {
    // Each is 1-3 MB: a linear pass takes tens of milliseconds, a quadratic one hours, so a
    // quadratic one fails by the test's timeout. The time itself: `npm run bench -- obj-hostile`.
    let m = null;
    try { m = parseOBJ(text); } catch (err) { if (!(err instanceof OBJError)) throw err; expect(err.reason).toEqual(expect.any(String)); }
    if (m) expect(m.positions.every(Number.isFinite)).toBe(true);
  });
});
