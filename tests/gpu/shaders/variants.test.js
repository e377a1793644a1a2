// Every program the generator can produce compiles and links in headless-gl and passes the
// Khronos reference compiler (glslangValidator) as GLSL ES 1.00.
//
// The programs come from the real generator, end to end: scenes with every light-type count up
// to MAX_LIGHTS (point, spot, directional, with or without an ambient light: all of them take a
// slot of the scene's 8), falloff on and off, specular off / Phong / Blinn-Phong, one- and
// two-sided lighting, Gouraud's corners clamped or not, read by readScene; their sceneFeatures;
// programOf for each shading mode, each combination of the pitfalls and debugNaN, specialized and
// generic; programSource for the text. Combinations that give the same defines are one program.
// Two define sets whose texts differ only in #define lines for names the text never mentions
// (DEBUG_NAN in a shader with no NaN probe, say) are also one program: an unused macro changes
// nothing a compiler sees.
//
// Every combination is enumerated (over a million; the test logs the counts), but the distinct
// programs are too many to compile in a test (over a hundred thousand; headless-gl compiles and
// links 30 to 180 a second on this 2-core machine, depending on its load). So by default glslang
// and headless-gl check a covering subset of a few hundred: for each mode, every pair of define
// values that occurs together in some program (each light count of each type meets each count of
// the other types and every value of every other define), every mix of all three types that
// fills the 8 lights, and every generic program. `npm run test:shader-variants`
// (SHADER_VARIANTS=all) checks every one.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { spawn, spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import {
  SHADING_MODES, MAX_LIGHTS, MAX_HALFWAY_VARYINGS, MAX_LIGHT_DIR_VARYINGS, PITFALL_NAMES, NO_PITFALLS,
  sceneFeatures, programOf,
} from '../../../src/shading/program-features.js';
import { programSource } from '../../../src/gpu/shaders.js';
import { readScene } from '../../../src/scene/scene.js';
import { compileProgram } from '../../../src/gpu/program.js';
import { createHeadlessContext, destroyHeadless } from '../../../src/headless/headless-gl.js';

const EXHAUSTIVE = process.env.SHADER_VARIANTS === 'all';
const LONG = EXHAUSTIVE ? 4 * 3_600_000 : 120_000;
const log = (msg) => process.stdout.write(`[variants] ${msg}\n`);

// ---- the generator's output ----------------------------------------------------------------

const SPECULARS = ['off', 'phong', 'blinn-phong'];

/**
 * A scene with p point, s spot, d directional lights (and an ambient one when `ambient`), and
 * the scene's other program switches: two-sided lighting, Gouraud's clamped corners.
 */
function sceneOf(p, s, d, ambient, falloff, specular, twoSided, clampVertexColor) {
  const attenuation = falloff ? [1, 0.1, 0.01] : [1, 0, 0];
  const lights = [];
  for (let k = 0; k < p; k++) lights.push({ type: 'point', position: [1, 2, 3 + k], attenuation });
  for (let k = 0; k < s; k++) lights.push({ type: 'spot', position: [-1, 2, 3 + k], direction: [0, -0.5, -1], cutoff: 30, exponent: 4, attenuation });
  for (let k = 0; k < d; k++) lights.push({ type: 'directional', direction: [k, -1, -1] });
  if (ambient) lights.push({ type: 'ambient' });
  const material = specular === 'off' ? { ks: [0, 0, 0], twoSided } : { ks: [1, 1, 1], specular, twoSided };
  return readScene({ lights, material, gouraud: { clampVertexColor } });
}

/** Every scene light configuration readScene accepts, as far as the program can tell them apart. */
function lightConfigurations() {
  const scenes = [];
  for (let p = 0; p <= MAX_LIGHTS; p++) for (let s = 0; p + s <= MAX_LIGHTS; s++) for (let d = 0; p + s + d <= MAX_LIGHTS; d++) {
    for (const ambient of [false, true]) {
      if (p + s + d + (ambient ? 1 : 0) > MAX_LIGHTS) continue;
      for (const falloff of [false, true]) for (const specular of SPECULARS) for (const twoSided of [false, true]) for (const clamp of [true, false]) {
        scenes.push(sceneOf(p, s, d, ambient, falloff, specular, twoSided, clamp));
      }
    }
  }
  return scenes;
}

/** Every combination of the pitfall switches and debugNaN (modelMatrixNormals included). */
function pitfallCombinations() {
  const names = [...PITFALL_NAMES, ...Object.keys(NO_PITFALLS).filter((n) => !PITFALL_NAMES.includes(n))];
  return Array.from({ length: 2 ** names.length }, (_, m) => ({ ...NO_PITFALLS, ...Object.fromEntries(names.map((n, k) => [n, Boolean(m & (1 << k))])) }));
}

const definesKey = (d) => Object.keys(d).sort().map((k) => `${k}=${d[k]}`).join(',');

// The text as a compiler sees it: the preprocessor writes `#define NAME value` lines first; drop
// those whose name the rest of the text never mentions (comments included, so this only ever
// keeps too much).
function effectiveSource(text) {
  const lines = text.split('\n');
  let k = 0;
  while (k < lines.length && /^#define \w+ -?\d+$/.test(lines[k])) k++;
  const body = lines.slice(k).join('\n');
  return `${lines.slice(0, k).filter((l) => body.includes(l.split(' ')[1])).join('\n')}\n${body}`;
}

/**
 * The generator's define sets: every (mode, scene, pitfalls, specialized or generic)
 * combination's programOf defines; distinct sets once each, as { mode, generic, defines }.
 */
function defineSetsOf(scenes, pitfalls) {
  const byObject = new Map(); // programOf hands out one frozen defines object per signature
  const out = {};
  let combinations = 0;
  for (const mode of SHADING_MODES) {
    for (const generic of [false, true]) {
      for (const scene of scenes) {
        const features = sceneFeatures(scene);
        for (const pit of pitfalls) {
          const { defines } = programOf(features, mode, generic, pit, out);
          combinations++;
          if (!byObject.has(defines)) byObject.set(defines, { mode, generic, defines });
        }
      }
    }
  }
  const byContent = new Map();
  for (const set of byObject.values()) {
    const key = `${set.mode}|${set.generic}|${definesKey(set.defines)}`;
    if (!byContent.has(key)) byContent.set(key, set);
  }
  return { combinations, sets: [...byContent.values()] };
}

/** programSource for each set, and the distinct effective (vertex, fragment) programs among them. */
function programsOf(sets) {
  const programs = new Map();
  for (const set of sets) {
    const source = programSource(set.mode, set.defines);
    const vertex = effectiveSource(source.vertex);
    const fragment = effectiveSource(source.fragment);
    const key = `${vertex}\0${fragment}`;
    if (!programs.has(key)) programs.set(key, { mode: set.mode, generic: set.generic, defines: set.defines, source, vertex, fragment });
  }
  return [...programs.values()];
}

// The values a define set is covered by: NAME=value for each define.
const factorsOf = (defines) => Object.keys(defines).sort().map((k) => `${k}=${defines[k]}`);

/**
 * Define sets of one mode such that every pair of define values found together in any of
 * `sets` is found together in one of the chosen (so every light count of each type meets every
 * count of the other types and every value of every other define): greedy, the sets that cover
 * many new pairs first.
 */
function pairwiseCover(sets) {
  const ids = new Map();
  const id = (f) => { if (!ids.has(f)) ids.set(f, ids.size); return ids.get(f); };
  const factors = sets.map((s) => factorsOf(s.defines).map(id));
  const W = 1024;
  if (ids.size > W) throw new Error(`${ids.size} factor values: more than the pair table holds`);
  const covered = new Uint8Array(W * W);
  const wanted = new Uint8Array(W * W);
  for (const f of factors) for (let i = 0; i < f.length; i++) for (let j = 0; j < f.length; j++) if (i !== j) wanted[f[i] * W + f[j]] = 1;
  const chosen = [];
  const taken = new Uint8Array(sets.length);
  for (const threshold of [64, 32, 16, 8, 4, 2, 1]) {
    for (let s = 0; s < sets.length; s++) {
      if (taken[s]) continue;
      const f = factors[s];
      let fresh = 0;
      for (let i = 0; i < f.length; i++) for (let j = i + 1; j < f.length; j++) if (!covered[f[i] * W + f[j]]) fresh++;
      if (fresh < threshold) continue;
      taken[s] = 1;
      chosen.push(sets[s]);
      for (let i = 0; i < f.length; i++) for (let j = 0; j < f.length; j++) covered[f[i] * W + f[j]] = 1;
    }
  }
  let missing = 0;
  for (let k = 0; k < W * W; k++) if (wanted[k] && !covered[k]) missing++;
  return { chosen, missing };
}

// ---- glslangValidator as the minimum GLSL ES 1.00 device ----------------------------------------

// A file with no #version is GLSL ES 1.00 to glslangValidator ("-d: default to desktop (#version
// 110) when there is no shader #version (default is ES version 100)"). Its default resource
// limits lift the restrictions of the ES 1.00 spec's Appendix A (loops with a constant bound,
// constant-index array access, no while loops, ...); every ES 1.00 device may impose them, so
// the check sets them back. glslang does not count uniform or varying vectors: headless-gl's
// link does, against its own limits.
const APPENDIX_A = ['nonInductiveForLoops', 'whileLoops', 'doWhileLoops', 'generalUniformIndexing', 'generalAttributeMatrixVectorIndexing',
  'generalVaryingIndexing', 'generalSamplerIndexing', 'generalVariableIndexing', 'generalConstantMatrixVectorIndexing'];

function glslangConfig() {
  const r = spawnSync('glslangValidator', ['-c'], { encoding: 'utf8' });
  if (r.error) throw new Error(`glslangValidator did not run (${r.error.code}): install the Debian package glslang-tools (npm test does, as root)`);
  let conf = r.stdout;
  for (const name of APPENDIX_A) {
    const line = new RegExp(`^${name} 1$`, 'm');
    if (!line.test(conf)) throw new Error(`glslangValidator -c has no "${name} 1" line to turn off`);
    conf = conf.replace(line, `${name} 0`);
  }
  return conf;
}

function run(cmd, args) {
  return new Promise((resolve, reject) => {
    const child = spawn(cmd, args, { stdio: ['ignore', 'pipe', 'pipe'] });
    let stdout = '';
    let stderr = '';
    child.stdout.on('data', (d) => { stdout += d; });
    child.stderr.on('data', (d) => { stderr += d; });
    child.on('error', reject);
    child.on('close', (status) => resolve({ status, stdout, stderr }));
  });
}

/**
 * Validate `shaders` ([{ name: 'x.vert' | 'x.frag', text }]) in batches, two glslang processes
 * at a time. Returns { failures: Map(name -> log), warnings: Map(name -> log), files }.
 */
async function glslang(dir, conf, shaders, { batch = 1500, parallel = 2 } = {}) {
  const confFile = path.join(dir, 'es100.conf');
  writeFileSync(confFile, conf);
  const files = shaders.map(({ name, text }) => { const f = path.join(dir, name); writeFileSync(f, text); return f; });
  const batches = [];
  for (let k = 0; k < files.length; k += batch) batches.push(files.slice(k, k + batch));
  const failures = new Map();
  const warnings = new Map();
  const queue = [...batches];
  const workers = Array.from({ length: parallel }, async () => {
    for (let b = queue.shift(); b; b = queue.shift()) {
      const r = await run('glslangValidator', [confFile, ...b]);
      // Each file's name on a line of its own, then its messages (none when it is clean).
      const logs = new Map();
      const inBatch = new Set(b);
      let current = null;
      for (const line of r.stdout.split('\n')) {
        if (inBatch.has(line)) { current = line; logs.set(line, []); } else if (current && line.trim()) logs.get(current).push(line);
      }
      for (const f of b) if (!logs.has(f)) throw new Error(`glslangValidator said nothing about ${f}:\n${r.stdout}${r.stderr}`);
      let failed = 0;
      for (const [f, lines] of logs) {
        const name = path.basename(f);
        if (lines.some((l) => /^ERROR/.test(l))) { failures.set(name, lines.join('\n')); failed++; } else if (lines.length) warnings.set(name, lines.join('\n'));
      }
      if ((r.status === 0) !== (failed === 0)) throw new Error(`glslangValidator exited ${r.status} but ${failed} of its files show errors:\n${r.stdout}${r.stderr}`);
    }
  });
  await Promise.all(workers);
  return { failures, warnings, files: files.length };
}

// ---- the checks ---------------------------------------------------------------------------

let features; // sceneFeatures of every scene enumerated
let all; // every distinct define set
let covered; // the define sets the checks stand for
let checked; // their distinct programs
let dir;
let conf;

beforeAll(() => {
  const t0 = performance.now();
  const scenes = lightConfigurations();
  const pitfalls = pitfallCombinations();
  const { combinations, sets } = defineSetsOf(scenes, pitfalls);
  features = scenes.map((scene) => sceneFeatures(scene));
  all = sets;
  log(`${scenes.length} scenes x ${pitfalls.length} pitfall combinations x ${SHADING_MODES.length} modes x specialized or generic: ${combinations} combinations, ${sets.length} distinct define sets`);
  if (EXHAUSTIVE) {
    covered = sets;
  } else {
    covered = sets.filter((s) => s.generic);
    for (const mode of SHADING_MODES) {
      const ofMode = sets.filter((s) => s.mode === mode && !s.generic);
      const { chosen, missing } = pairwiseCover(ofMode);
      if (missing) throw new Error(`the covering subset of ${mode} misses ${missing} pairs`);
      covered.push(...chosen);
      // And the largest programs: every mix of all three types that fills the light limit, with
      // the most switches on.
      const biggest = new Map();
      const size = (d) => Object.values(d).reduce((a, b) => a + b, 0);
      for (const s of ofMode) {
        const { NUM_POINT_LIGHTS: p, NUM_SPOT_LIGHTS: q, NUM_DIRECTIONAL_LIGHTS: d } = s.defines;
        if (!(p && q && d && p + q + d === MAX_LIGHTS)) continue;
        const key = `${p},${q},${d}`;
        if (!biggest.has(key) || size(s.defines) > size(biggest.get(key).defines)) biggest.set(key, s);
      }
      covered.push(...[...biggest.values()].filter((s) => !chosen.includes(s)));
    }
  }
  checked = programsOf(covered);
  const distinct = (k) => new Set(checked.map((p) => p[k])).size;
  log(`${EXHAUSTIVE ? 'every define set' : `a covering subset of ${covered.length} define sets`}: ${checked.length} distinct programs ` +
    `once #defines of names the text never mentions are dropped (${distinct('vertex')} vertex, ${distinct('fragment')} fragment shaders); generated in ${((performance.now() - t0) / 1000).toFixed(1)} s`);
  dir = mkdtempSync(path.join(tmpdir(), 'shading-lab-variants-'));
  conf = glslangConfig();
}, LONG);

afterAll(() => {
  if (dir) rmSync(dir, { recursive: true, force: true });
});

describe('glslangValidator as the check', () => {
  it('rejects what GLSL ES 1.00 forbids, file by file within one batch', async () => {
    const good = 'precision mediump float;\nuniform vec3 u_c[4];\nvoid main() {\n  vec3 s = vec3(0.0);\n  for (int k = 0; k < 4; k++) s += u_c[k];\n  gl_FragColor = vec4(s, 1.0);\n}\n';
    const shaders = [
      { name: 'good.frag', text: good },
      // A fragment shader has no default float precision in ES (desktop GLSL 1.10 accepts this).
      { name: 'no-precision.frag', text: 'void main() {\n  float x = 0.5;\n  gl_FragColor = vec4(x);\n}\n' },
      // Appendix A: a for loop's bound must be a constant expression.
      { name: 'loop-bound.frag', text: 'precision mediump float;\nuniform int u_n;\nvoid main() {\n  float s = 0.0;\n  for (int k = 0; k < u_n; k++) s += 1.0;\n  gl_FragColor = vec4(s);\n}\n' },
      // Appendix A: no while loops.
      { name: 'while.frag', text: 'precision mediump float;\nvoid main() {\n  float s = 0.0;\n  while (s < 4.0) s += 1.0;\n  gl_FragColor = vec4(s);\n}\n' },
      // ES 3.00 has uint; ES 1.00 does not.
      { name: 'uint.vert', text: 'attribute vec3 a_position;\nvoid main() {\n  uint k = 1u;\n  gl_Position = vec4(a_position, float(k));\n}\n' },
      { name: 'good.vert', text: 'attribute vec3 a_position;\nuniform mat4 u_m;\nvoid main() {\n  gl_Position = u_m * vec4(a_position, 1.0);\n}\n' },
    ];
    const r = await glslang(mkdtempSync(path.join(dir, 'bad-')), conf, shaders, { batch: shaders.length, parallel: 1 });
    expect([...r.failures.keys()].sort()).toEqual(['loop-bound.frag', 'no-precision.frag', 'uint.vert', 'while.frag']);
    expect(r.failures.get('no-precision.frag')).toMatch(/precision/);
    expect(r.failures.get('loop-bound.frag')).toMatch(/limitations/);
    expect(r.failures.get('while.frag')).toMatch(/while/);
    expect(r.failures.get('uint.vert')).toMatch(/uint/);
  });
});

describe('every program variant the generator produces', () => {
  it('comes from scenes that vary every feature sceneFeatures reports', () => {
    // A feature added to sceneFeatures that these scenes do not vary fails here, by name.
    const range = (n) => Array.from({ length: n + 1 }, (_, k) => k);
    const keys = [...new Set(features.flatMap((f) => Object.keys(f)))].sort();
    for (const key of keys) {
      const values = [...new Set(features.map((f) => Number(f[key])))].sort((a, b) => a - b);
      expect(values, `sceneFeatures().${key} over the enumerated scenes`).toEqual(['point', 'spot', 'directional'].includes(key) ? range(MAX_LIGHTS) : [0, 1]);
    }
  });

  it('covers every light count of every type and every value of every define, in every mode', () => {
    const range = (n) => Array.from({ length: n + 1 }, (_, k) => k);
    for (const mode of SHADING_MODES) {
      const sets = covered.filter((p) => p.mode === mode && !p.generic);
      const values = (name) => [...new Set(sets.map((p) => p.defines[name]))].sort((a, b) => a - b);
      for (const name of ['NUM_POINT_LIGHTS', 'NUM_SPOT_LIGHTS', 'NUM_DIRECTIONAL_LIGHTS']) expect(values(name), `${mode} ${name}`).toEqual(range(MAX_LIGHTS));
      for (const name of ['HAS_AMBIENT_LIGHT', 'ATTENUATION', 'SPECULAR', 'BLINN_PHONG', 'PITFALL_NO_MAX', 'PITFALL_NO_GUARD', 'DEBUG_NAN', 'TWO_SIDED']) expect(values(name), `${mode} ${name}`).toEqual([0, 1]);
      expect(values('CLAMP_VERTEX_COLOR'), mode).toEqual(mode === 'gouraud' ? [0, 1] : [1]);
      // And whatever else the generator defines: every value it gives in this mode.
      const ofMode = all.filter((p) => p.mode === mode && !p.generic);
      for (const name of new Set(ofMode.flatMap((p) => Object.keys(p.defines)))) {
        expect(values(name), `${mode} ${name}`).toEqual([...new Set(ofMode.map((p) => p.defines[name]))].sort((a, b) => a - b));
      }
      expect(values('HALFWAY_VARYINGS'), mode).toEqual(mode === 'phong' ? range(MAX_HALFWAY_VARYINGS) : [0]);
      expect(values('LIGHT_DIR_VARYINGS'), mode).toEqual(mode === 'phong' ? range(MAX_LIGHT_DIR_VARYINGS) : [0]);
      expect(values('PITFALL_NO_RENORMALIZE'), mode).toEqual(mode === 'phong' ? [0, 1] : [0]);
      // Every count of one type beside every count of another (the rest of the 8 slots empty or
      // not), and every mix of all three types that fills the 8.
      const has = (pred) => sets.some((x) => pred(x.defines.NUM_POINT_LIGHTS, x.defines.NUM_SPOT_LIGHTS, x.defines.NUM_DIRECTIONAL_LIGHTS));
      for (let a = 0; a <= MAX_LIGHTS; a++) {
        for (let b = 0; a + b <= MAX_LIGHTS; b++) {
          expect(has((p, s) => p === a && s === b), `${mode}: ${a} point, ${b} spot`).toBe(true);
          expect(has((p, s, d) => p === a && d === b), `${mode}: ${a} point, ${b} directional`).toBe(true);
          expect(has((p, s, d) => s === a && d === b), `${mode}: ${a} spot, ${b} directional`).toBe(true);
          const c = MAX_LIGHTS - a - b;
          if (a && b && c) expect(has((p, s, d) => p === a && s === b && d === c), `${mode}: ${a} point, ${b} spot, ${c} directional`).toBe(true);
        }
      }
      // The generic program: every pitfall combination it has.
      const generic = covered.filter((p) => p.mode === mode && p.generic);
      expect(new Set(generic.map((p) => `${p.defines.PITFALL_NO_MAX}${p.defines.PITFALL_NO_GUARD}${p.defines.DEBUG_NAN}${p.defines.TWO_SIDED}`)).size, mode).toBe(16);
      expect(generic.length, mode).toBe(all.filter((p) => p.mode === mode && p.generic).length);
    }
  });

  it('is GLSL ES 1.00 source: no #version line, a float precision in every fragment shader, at most 8 varying vectors', () => {
    for (const p of checked) {
      expect(p.source.vertex).not.toMatch(/^\s*#\s*version/m);
      expect(p.source.fragment).not.toMatch(/^\s*#\s*version/m);
      expect(p.source.fragment).toMatch(/^\s*precision (highp|mediump) float;/m);
      // 8 is the MAX_VARYING_VECTORS every ES 1.00 device has (the generator plans for it:
      // MAX_HALFWAY_VARYINGS, MAX_LIGHT_DIR_VARYINGS); glslang does not count them. Counted here
      // as if nothing packs (each float to mat4 column a row of its own): an upper bound.
      const defined = Object.fromEntries([...p.source.vertex.matchAll(/^#define (\w+) (\d+)$/gm)].map((m) => [m[1], Number(m[2])]));
      const ROWS = { float: 1, vec2: 1, vec3: 1, vec4: 1, mat2: 2, mat3: 3, mat4: 4 };
      let rows = 0;
      for (const [, type, count] of p.source.vertex.replace(/\/\/.*$/gm, '').matchAll(/^\s*varying\s+(?:(?:highp|mediump|lowp)\s+)?(\w+)\s+\w+\s*(?:\[\s*(\w+)\s*\])?/gm)) {
        rows += ROWS[type] * (count === undefined ? 1 : /^\d+$/.test(count) ? Number(count) : defined[count]);
      }
      expect(rows, `${p.mode} ${definesKey(p.defines)}`).toBeGreaterThan(0);
      expect(rows, `${p.mode} ${definesKey(p.defines)}`).toBeLessThanOrEqual(8);
    }
  });

  it('passes glslangValidator as GLSL ES 1.00 (Appendix A limits on)', async () => {
    const t0 = performance.now();
    // The texts as generated (with every #define), one per distinct effective text.
    const vertex = new Map();
    const fragment = new Map();
    for (const p of checked) {
      if (!vertex.has(p.vertex)) vertex.set(p.vertex, { name: `v${vertex.size}.vert`, text: p.source.vertex, p });
      if (!fragment.has(p.fragment)) fragment.set(p.fragment, { name: `f${fragment.size}.frag`, text: p.source.fragment, p });
    }
    const shaders = [...vertex.values(), ...fragment.values()];
    const r = await glslang(mkdtempSync(path.join(dir, 'glslang-')), conf, shaders);
    log(`glslangValidator: ${vertex.size} vertex + ${fragment.size} fragment shaders in ${((performance.now() - t0) / 1000).toFixed(1)} s, ${r.warnings.size} with warnings`);
    const byName = new Map(shaders.map((s) => [s.name, s]));
    const report = [...r.failures].slice(0, 3).map(([name, text]) => {
      const { p, text: source } = byName.get(name);
      // Each error with the line it points at.
      const lines = source.split('\n');
      const shown = text.replace(/^(ERROR: \d+:(\d+):.*)$/gm, (all, _, n) => `${all}\n    ${n} | ${lines[n - 1] ?? ''}`);
      return `${name} (${p.mode}${p.generic ? ', generic' : ''}, ${definesKey(p.defines)}):\n${shown}`;
    });
    expect(report.join('\n\n'), `${r.failures.size} shaders fail`).toBe('');
    expect(r.files).toBe(shaders.length);
  }, LONG);

  it('compiles and links in headless-gl, and a broken program would not', () => {
    const gl = createHeadlessContext(4, 4);
    try {
      // The check can fail: a varying the vertex shader never declares does not link, an
      // undeclared name does not compile.
      const vertex = 'attribute vec3 a_position;\nvoid main() { gl_Position = vec4(a_position, 1.0); }\n';
      expect(() => compileProgram(gl, { vertex, fragment: 'precision mediump float;\nvarying vec3 v_color;\nvoid main() { gl_FragColor = vec4(v_color, 1.0); }\n' })).toThrow(/failed to link/);
      expect(() => compileProgram(gl, { vertex, fragment: 'precision mediump float;\nvoid main() { gl_FragColor = vec4(v_nope, 1.0); }\n' })).toThrow(/failed to compile/);

      const t0 = performance.now();
      const failures = [];
      for (const [k, p] of checked.entries()) {
        if (EXHAUSTIVE && k % 5000 === 0) log(`headless-gl: ${k} of ${checked.length} (${((performance.now() - t0) / 1000).toFixed(0)} s)`);
        try {
          const { program } = compileProgram(gl, p.source);
          if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error('LINK_STATUS is false');
          gl.deleteProgram(program);
        } catch (err) {
          failures.push(`${p.mode}${p.generic ? ' generic' : ''} ${definesKey(p.defines)}:\n${err.message.split('\n').slice(0, 6).join('\n')}`);
          if (failures.length >= 3) break;
        }
      }
      expect(gl.isContextLost()).toBe(false);
      log(`headless-gl: ${checked.length} programs compiled and linked in ${((performance.now() - t0) / 1000).toFixed(1)} s`);
      expect(failures.join('\n\n')).toBe('');
    } finally {
      destroyHeadless(gl);
    }
  }, LONG);
});
