// The GLSL grade workers (src/grade/batch/process-pool.js, glsl-worker.js) given a student's raw files:
// the text an editor writes is normalized in the worker (a BOM, CRLF, tabs, comments holding
// any characters) and draws the same picture as the clean file; what must not reach the driver
// is refused there with the file, the line and the reason; a worker has a memory cap as well
// as a time limit, and dies with the grader that started it.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { spawn, execFileSync } from 'node:child_process';
import { mkdtempSync, mkdirSync, writeFileSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { fileURLToPath } from 'node:url';
import path from 'node:path';
import { loadExercises } from '../../../src/grade/batch/exercise-files.js';
import { createPool } from '../../../src/grade/batch/process-pool.js';
import { createGrader } from '../../../src/grade/batch/batch.js';
import { file, solution, scenes, ANCHOR, at } from '../../helpers/diffuse-job.js';

const exercises = await loadExercises();
const ex = exercises.find((e) => e.id === 'diffuse');

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..', '..');
const lineOf = (text, what) => text.split('\n').findIndex((l) => l.includes(what)) + 1;

let pool, clean;
beforeAll(async () => {
  pool = createPool({ size: 1, timeoutMs: 8000 });
  clean = await pool.render({ [file]: solution }, scenes);
}, 60_000);
afterAll(() => pool?.close());

const sameImages = (r) => {
  expect(r.error, JSON.stringify(r.error)?.slice(0, 400)).toBeUndefined();
  r.images.forEach((img, k) => expect(Buffer.compare(Buffer.from(img.data), Buffer.from(clean.images[k].data)), `scene ${k}`).toBe(0));
};

describe('text an editor writes draws what the clean file draws', () => {
  it('the clean solution draws', () => {
    expect(clean.error).toBeUndefined();
    expect(clean.images).toHaveLength(scenes.length);
  });
  const honest = {
    'a UTF-8 byte order mark': `\uFEFF${solution}`,
    'CRLF line ends': solution.replace(/\n/g, '\r\n'),
    'old Mac CR line ends': solution.replace(/\n/g, '\r'),
    'tabs and form feeds as space': solution.replace(/^ {2}/gm, '\t').replace(ANCHOR, `\f${ANCHOR}\v`),
    "an apostrophe in a comment right after a brace": at(`${ANCHOR}\n  if (costheta > 2.0) {// the light's in front\n    costheta = 2.0;\n  }`),
    'non-ASCII comments': at(`// θ is the angle — “cos θ” ≥ 0 ✓ ü\n  /* ∑ Ω 漢字 😀 */ ${ANCHOR}`),
    'comments holding any characters': at(`// " \\ @ $ \` ' \u0000 \u0007 \u001b #extension all : warn\n  /* #version 300 es ' " \\\n */ ${ANCHOR} /* /* nested-looking */`),
    'a /*/ that does not close its comment': at(`/*/ still a comment */ ${ANCHOR}`),
    'a comment ending in a backslash': at(`${ANCHOR} // C:\\path\\`),
    'loops of the forms WebGL 1 allows': at(`${ANCHOR}\n  for (int q = 0; q < 3; ++q) { costheta += 0.0; }\n  for (mediump float t = 1.0; t >= 0.5; t -= 0.25) costheta += 0.0 * t;`),
  };
  for (const [name, text] of Object.entries(honest)) {
    it(name, async () => sameImages(await pool.render({ [file]: text }, scenes)), 30_000);
  }

  it('every GLSL exercise: its solution with a BOM, CRLF and a comment after every brace draws as the plain one', async () => {
    for (const e of exercises.filter((x) => x.kind === 'glsl')) {
      const sc = e.scenes.map((s) => ({ scene: s.scene, width: s.width, height: s.height }));
      const plain = Object.fromEntries(e.files.map((f) => [f, e.solution[f]]));
      const edited = Object.fromEntries(e.files.map((f) => [f, `\uFEFF${e.solution[f].replace(/\{\n/g, "{// it's the student's — ‘note’\n").replace(/\n/g, '\r\n')}`]));
      const a = await pool.render(plain, sc);
      const b = await pool.render(edited, sc);
      expect(a.error, `${e.id}: ${JSON.stringify(a.error)?.slice(0, 300)}`).toBeUndefined();
      expect(b.error, `${e.id}: ${JSON.stringify(b.error)?.slice(0, 300)}`).toBeUndefined();
      b.images.forEach((img, k) => expect(Buffer.compare(Buffer.from(img.data), Buffer.from(a.images[k].data)), `${e.id} scene ${k}`).toBe(0));
    }
  }, 120_000);

  it("a compile error in a CRLF, commented file still names the student's own line", async () => {
    const text = at(`/* a comment\n   over lines */ ${ANCHOR}\n  float broken = ;`).replace(/\n/g, '\r\n');
    const r = await pool.render({ [file]: `\uFEFF${text}` }, scenes);
    expect(r.error.kind).toBe('compile');
    expect(r.error.names).toContain(file);
    const { drawFailure } = await import('../../../src/grade/core/glsl-text.js');
    const { marks } = drawFailure(r.error, [file]);
    expect(marks[0]).toMatchObject({ file, line: lineOf(text.replace(/\r/g, ''), 'float broken') });
  }, 30_000);
});

describe('what must not reach the driver is refused in the worker, with its line and reason', () => {
  const refused = {
    'a form feed between # and extension': [at(`${ANCHOR}\n#\fextension GL_OES_standard_derivatives : enable`), /#extension is not allowed/, '#\fext'],
    'a vertical tab between # and extension': [`#\vextension GL_OES_standard_derivatives : enable\n${solution}`, /#extension is not allowed/, '#\vext'],
    '#version': [`#version 100\n${solution}`, /#version is not allowed/, '#version'],
    'an #extension continued over lines': [at(`${ANCHOR}\n#ext\\\nension GL_OES_standard_derivatives : enable`), /#extension is not allowed/, '#ext\\'],
    'a backslash in code': [at(`${ANCHOR} float a\\\nb = 1.0;`), /backslash/, 'float a\\'],
    'a while loop, which WebGL 1 refuses and the driver deletes': [at(`${ANCHOR} while (true) { costheta += 0.0001; }`), /while loop is not allowed/, 'while'],
    'a for loop with no index': [at(`${ANCHOR} for (;;) { costheta += 0.0001; }`), /for loop/, 'for (;;)'],
    'a for loop that never counts': [at(`${ANCHOR} for (int q = 0; q < 10; q += 0) { costheta += 0.0001; }`), /for loop/, 'q += 0'],
    'a for loop whose body moves its index back': [at(`${ANCHOR}\n  for (int q = 0; q < 10; q++) {\n    q -= 1;\n  }`), /loop index q is changed inside the loop/, 'q -= 1'],
    'a while hidden in a #define': [`#define FOREVER while (true)\n${solution}`, /a loop in a #define is not allowed/, 'FOREVER'],
    'a non-ASCII character in code': [at(`${ANCHOR} float é = 1.0;`), /U\+00E9/, 'é'],
    'a control character in code': [at(`${ANCHOR} float a\u0007b = 1.0;`), /control character \(code 7\)/, 'a\u0007b'],
    'an unclosed comment': [at(`${ANCHOR} /* never closed`), /never closed/, 'never closed'],
  };
  for (const [name, [text, reason, where]] of Object.entries(refused)) {
    it(name, async () => {
      const r = await pool.render({ [file]: text }, scenes);
      expect(r.error).toMatchObject({ kind: 'rejected', file, line: lineOf(text.replace(/\r/g, ''), where) });
      expect(r.error.message).toMatch(reason);
    }, 30_000);
  }

  it('a 64 KB /*x/*x... file is refused at once, in the worker, and the next job draws', async () => {
    const bomb = `/*x${'/*x'.repeat(Math.floor((64 * 1024 - 3) / 3))}`;
    expect(new TextEncoder().encode(bomb).length).toBeLessThanOrEqual(64 * 1024);
    const jobs = pool.stats.jobs;
    const r = await pool.render({ [file]: bomb }, scenes);
    expect(r.error).toMatchObject({ kind: 'rejected', file, line: 1 });
    expect(r.error.message).toMatch(/never closed/);
    expect(pool.stats.jobs).toBe(jobs + 1); // answered by the worker, as a job
    sameImages(await pool.render({ [file]: solution }, scenes));
  }, 30_000);
});

describe('limits', () => {
  it('a while (true) gets the same refusal every time', async () => {
    const text = at(`${ANCHOR} while (true) { costheta += 0.0001; }`);
    const a = await pool.render({ [file]: text }, scenes);
    const b = await pool.render({ [file]: text }, scenes);
    expect(a.error?.kind).toBe('rejected');
    expect(b.error).toEqual(a.error);
  }, 30_000);

  it('a while (true) scores 0 on every scene, graded twice', async () => {
    const dir = mkdtempSync(path.join(tmpdir(), 'shading-lab-loop-'));
    const sub = { name: 'loop', path: path.join(dir, 'loop') };
    mkdirSync(sub.path);
    writeFileSync(path.join(sub.path, file), at(`${ANCHOR} while (true) { costheta += 0.0001; }`));
    const grader = await createGrader({ exercises: [ex], workers: 1, cacheDir: null });
    try {
      for (const run of [1, 2]) {
        const [graded] = await grader.grade([sub]);
        for (const t of graded.exercises[0].tests) {
          expect(t.score, `run ${run}, ${t.name}: ${t.verdict.message}`).toBe(0);
          expect(t.verdict.reason).toBe('rejected');
          expect(t.verdict.message).toMatch(/while loop is not allowed/);
        }
      }
    } finally { grader.close(); }
  }, 120_000);

  it("a macro bomb is stopped by the worker's memory cap: that job answers 'memory', the next draws", async () => {
    const small = createPool({ size: 1, timeoutMs: 120_000, memoryMb: 700 });
    try {
      const bomb = `#define A0 1.0+\n${Array.from({ length: 28 }, (_, k) => `#define A${k + 1} A${k} A${k}`).join('\n')}\nfloat bomb() { return A28 1.0; }\n${solution}`;
      const r = await small.render({ [file]: bomb }, scenes);
      expect(r.error?.kind).toBe('memory');
      expect(r.error.message).toMatch(/700 MB/);
      const next = await small.render({ [file]: solution }, scenes);
      expect(next.error).toBeUndefined();
    } finally { small.close(); }
  }, 180_000);

  it('a link error that reserves much memory but uses little is still a link error, not a memory verdict', async () => {
    // headless-gl reserves over 1 GB (untouched) to report this one: a cap on the address space
    // or data segment at the cap itself turned it into "memory".
    const r = await pool.render({ [file]: `${solution}\nuniform vec3 u_modelView;\n` }, scenes);
    expect(r.error).toMatchObject({ kind: 'compile', stage: 'link' });
  }, 60_000);

  it('a worker dies with its grader, even while a student loop holds it in a draw', async () => {
    // A grader of its own: starts a pool, gives it a loop that runs long, says its pid, waits.
    const script = `
      import { createPool } from ${JSON.stringify(path.join(ROOT, 'src/grade/batch/process-pool.js'))};
      const pool = createPool({ size: 1, timeoutMs: 600000 });
      await pool.glInfo;
      pool.render({ ${JSON.stringify(file)}: ${JSON.stringify(at(`${ANCHOR} for (int q = 0; q < 1000000000; q++) { costheta += 1e-9; }`))} }, ${JSON.stringify(scenes)});
      setTimeout(() => process.stdout.write('drawing\\n'), 1500);
      setInterval(() => {}, 1000);`;
    const parent = spawn(process.execPath, ['--import', path.join(ROOT, 'scripts/register-raw.mjs'), '--input-type=module', '-e', script], { stdio: ['ignore', 'pipe', 'inherit'] });
    await new Promise((resolve, reject) => {
      parent.stdout.on('data', (d) => { if (String(d).includes('drawing')) resolve(); });
      parent.on('exit', (code) => reject(new Error(`the test grader exited (${code})`)));
    });
    const children = execFileSync('pgrep', ['-P', String(parent.pid)], { encoding: 'utf8' }).trim().split('\n').map(Number);
    expect(children.length).toBeGreaterThan(0);
    // Gone, or a zombie waiting for whoever adopted it to reap it.
    const alive = (pid) => { try { return !/^\d+ \(.*\) Z/.test(readFileSync(`/proc/${pid}/stat`, 'utf8')); } catch { return false; } };
    expect(children.every(alive)).toBe(true);
    parent.kill('SIGKILL');
    for (let k = 0; k < 200 && children.some(alive); k++) await new Promise((r) => setTimeout(r, 100));
    const left = children.filter(alive);
    for (const pid of left) process.kill(pid, 'SIGKILL'); // not to leave a loop running when this fails
    expect(left).toEqual([]);
  }, 60_000);
});
