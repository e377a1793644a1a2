// npm run grade as an instructor runs it: --list, --table, then a batch written to --out as
// results.json (validated against Gradescope's format with ajv), grades.csv and report.html;
// exit 0 whatever the scores, the same results twice, nothing from a submission's name
// reaching the page or a spreadsheet as markup or a formula.
import { describe, it, expect, beforeAll } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, mkdirSync, readFileSync, writeFileSync, copyFileSync, readdirSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import Ajv from 'ajv';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const tmp = mkdtempSync(path.join(tmpdir(), 'shading-lab-grade-cli-'));
const grade = (...args) => spawnSync(process.execPath, [path.join(root, 'scripts', 'grade.mjs'), ...args], { cwd: root, encoding: 'utf8', timeout: 300_000 });
const schema = JSON.parse(readFileSync(path.join(root, 'tests', 'grade', 'gradescope-results.schema.json'), 'utf8'));
const validate = new Ajv({ allErrors: true }).compile(schema);

function folder(name, files) {
  const dir = path.join(tmp, 'subs', name);
  mkdirSync(dir, { recursive: true });
  for (const [f, t] of Object.entries(files)) writeFileSync(path.join(dir, f), t);
  return dir;
}
const labFiles = () => {
  const out = {};
  for (const f of readdirSync(path.join(root, 'shaders'))) out[f] = readFileSync(path.join(root, 'shaders', f), 'utf8');
  for (const f of ['mesh/normals.js', 'camera/camera.js']) out[path.basename(f)] = readFileSync(path.join(root, 'src', f), 'utf8');
  return out;
};

let lab, broken, evil, formula, first, second;
beforeAll(() => {
  lab = folder('lab', labFiles());
  const bad = labFiles();
  bad['phong.frag'] = bad['phong.frag'].replace('void main() {', 'void main() {\n  float = 1.0;');
  broken = folder('broken', bad);
  evil = folder('evil<img src=x onerror=alert(1)>', { 'phong.frag': '<b>not glsl</b>\nvoid main() { gl_FragColor = vec4(1.0); }\n' });
  formula = folder('=HYPERLINK("x")', {});
  first = grade('--exercise', 'all', lab, broken, evil, formula, '--out', path.join(tmp, 'out1'), '--quiet');
  second = grade('--exercise', 'all', lab, broken, evil, formula, '--out', path.join(tmp, 'out2'), '--quiet');
}, 600_000);

describe('npm run grade', () => {
  it('--list prints every exercise with the files it grades, in lecture order', () => {
    const r = grade('--list');
    expect(r.status, r.stderr).toBe(0);
    const lines = r.stdout.trim().split('\n');
    expect(lines.length).toBeGreaterThanOrEqual(10);
    expect(lines[0]).toMatch(/^diffuse\s+glsl\s+phong-reflection\.glsl/);
    expect(r.stdout).toMatch(/^face-normals\s+js\s+normals\.js/m);
    expect(r.stdout).toMatch(/^look-at-inverse\s+js\s+camera\.js/m);
  });

  it('--table prints the untouched starter, each listed mistake and the solution, per exercise', () => {
    const r = grade('--table', '--exercise', 'spot');
    expect(r.status, r.stderr).toBe(0);
    const lines = r.stdout.trim().split('\n');
    expect(lines[0]).toBe('| exercise | untouched starter | each listed mistake | solution |');
    expect(lines).toHaveLength(3);
    expect(lines[2]).toMatch(/^\| `spot` \| 0 \| noCutoff \d+(\.\d+)?; noExponent \d+(\.\d+)?; axisReversed \d+(\.\d+)? \| 10 \/ 10 \|$/);
  });

  it('exits 0 when grading ran, whatever the scores, and writes results.json, grades.csv and report.html', () => {
    expect(first.status, first.stderr).toBe(0);
    for (const f of ['results.json', 'grades.csv', 'report.html']) expect(existsSync(path.join(tmp, 'out1', f)), f).toBe(true);
  });

  it("results.json is in Gradescope's format, and so is each submission's own", () => {
    const results = JSON.parse(readFileSync(path.join(tmp, 'out1', 'results.json'), 'utf8'));
    expect(validate(results), JSON.stringify(validate.errors)).toBe(true);
    const total = results.tests.reduce((a, t) => a + t.score, 0);
    expect(results.score).toBeCloseTo(total, 6);
    for (const name of readdirSync(path.join(tmp, 'out1', 'submissions'))) {
      const own = JSON.parse(readFileSync(path.join(tmp, 'out1', 'submissions', name, 'results.json'), 'utf8'));
      expect(validate(own), `${name}: ${JSON.stringify(validate.errors)}`).toBe(true);
    }
    // The lab's own files: every test passed, every point earned.
    const mine = results.tests.filter((t) => t.name.startsWith('lab: '));
    expect(mine.length).toBeGreaterThan(20);
    for (const t of mine) { expect(t.status).toBe('passed'); expect(t.score).toBe(t.max_score); }
    // The broken phong.frag: 0 on the phong exercise, with the line in the student's file.
    const phong = results.tests.filter((t) => t.name.startsWith('broken: phong /'));
    expect(phong.length).toBe(2);
    for (const t of phong) { expect(t.score).toBe(0); expect(t.output).toMatch(/phong\.frag:\d+: error/); }
  });

  it('an invalid results.json is caught by the schema (the check can fail)', () => {
    expect(validate({ score: 1, tests: [{ name: 'x', score: 1, max_score: 0, output: '' }] })).toBe(false);
    expect(validate({ tests: [] })).toBe(false);
    expect(validate({ score: 1, tests: [{ name: 'x', score: 1, max_score: 1, output: '', status: 'ok' }] })).toBe(false);
  });

  it('grades.csv has a row per submission and a column per exercise; a name cannot become a formula', () => {
    const csv = readFileSync(path.join(tmp, 'out1', 'grades.csv'), 'utf8').trim().split('\n');
    expect(csv[0]).toMatch(/^submission,diffuse,specular,attenuation,.*,total,max$/);
    expect(csv).toHaveLength(5);
    expect(csv.find((l) => l.startsWith('lab,'))).toMatch(/,120,120$/);
    expect(csv.some((l) => /^"'=HYPERLINK/.test(l))).toBe(true);
    expect(csv.some((l) => /^=/.test(l))).toBe(false);
  });

  it('report.html escapes what comes from a submission, has no script, and links only its own pictures', () => {
    const html = readFileSync(path.join(tmp, 'out1', 'report.html'), 'utf8');
    expect(html).not.toMatch(/<script/i);
    expect(html).toContain('evil&lt;img src=x onerror=alert(1)&gt;');
    expect(html).not.toContain('<img src=x');
    expect(html).not.toContain('<b>not glsl</b>');
    const srcs = [...html.matchAll(/src="([^"]+)"/g)].map((m) => m[1]);
    expect(srcs.length).toBeGreaterThan(0);
    for (const s of srcs) {
      expect(s).toMatch(/^images\/[a-z0-9-]+\.png$/);
      expect(existsSync(path.join(tmp, 'out1', s)), s).toBe(true);
    }
  });

  it('the same submissions graded twice give the same results', () => {
    expect(second.status, second.stderr).toBe(0);
    const read = (d) => { const r = JSON.parse(readFileSync(path.join(tmp, d, 'results.json'), 'utf8')); delete r.execution_time; return r; };
    expect(read('out2')).toEqual(read('out1'));
    expect(readFileSync(path.join(tmp, 'out2', 'grades.csv'), 'utf8')).toBe(readFileSync(path.join(tmp, 'out1', 'grades.csv'), 'utf8'));
  });

  it('reads a submission given as one .json file of its files (what the page will download)', () => {
    const file = path.join(tmp, 'subs', 'carol.json');
    writeFileSync(file, JSON.stringify({ files: { 'phong.frag': readFileSync(path.join(root, 'shaders', 'phong.frag'), 'utf8') } }));
    const r = grade('--exercise', 'phong', file, '--out', path.join(tmp, 'out4'));
    expect(r.status, r.stderr).toBe(0);
    expect(r.stdout).toMatch(/^carol: 10\/10$/m);
    writeFileSync(file, '{"files": 3}');
    const bad = grade('--exercise', 'phong', file, '--out', path.join(tmp, 'out5'));
    expect(bad.status).toBe(0);
    const results = JSON.parse(readFileSync(path.join(tmp, 'out5', 'results.json'), 'utf8'));
    expect(results.score).toBe(0);
    expect(results.tests[0].output).toMatch(/carol\.json: expected \{ "files"/);
  });

  it('says what is wrong with a bad command line, and exits 2', () => {
    const r1 = grade('--exercise', 'no-such-exercise', lab);
    expect(r1.status).toBe(2);
    expect(r1.stderr).toMatch(/no exercise "no-such-exercise"; there are: diffuse, specular/);
    const r2 = grade('--exercise', 'all');
    expect(r2.status).toBe(2);
    expect(r2.stderr).toMatch(/needs at least one SUBMISSION/);
    const r3 = grade('--exercise', 'all', lab, '--timeout', 'soon');
    expect(r3.status).toBe(2);
    expect(r3.stderr).toMatch(/--timeout must be a number of seconds/);
    const r4 = grade('--list', '--exercises', path.join(tmp, 'nowhere'));
    expect(r4.status).toBe(1);
    expect(r4.stderr).toMatch(/cannot read the exercises folder .*nowhere.*no such folder/);
  });

  it('--exercises DIR grades a course\'s own folder of exercises, and names a broken exercise.json\'s field', () => {
    const dir = path.join(tmp, 'course');
    for (const sub of ['stub', 'mistakes']) {
      mkdirSync(path.join(dir, 'my-diffuse', sub), { recursive: true });
      for (const f of readdirSync(path.join(root, 'exercises', 'diffuse', sub))) copyFileSync(path.join(root, 'exercises', 'diffuse', sub, f), path.join(dir, 'my-diffuse', sub, f));
    }
    // The lab's region is named after the lab's exercise: a course's exercise names the one it grades.
    const own = JSON.parse(readFileSync(path.join(root, 'exercises', 'diffuse', 'exercise.json'), 'utf8'));
    writeFileSync(path.join(dir, 'my-diffuse', 'exercise.json'), JSON.stringify({ ...own, region: 'diffuse' }));
    const r = grade('--exercises', dir, '--exercise', 'my-diffuse', lab, '--out', path.join(tmp, 'out3'));
    expect(r.status, r.stderr).toBe(0);
    expect(r.stdout).toMatch(/^lab: 10\/10$/m);
    const j = JSON.parse(readFileSync(path.join(dir, 'my-diffuse', 'exercise.json'), 'utf8'));
    j.scenes[0].scene.lights[0].atenuation = [1, 0, 0];
    writeFileSync(path.join(dir, 'my-diffuse', 'exercise.json'), JSON.stringify(j));
    const bad = grade('--exercises', dir, '--list');
    expect(bad.status).toBe(1);
    expect(bad.stderr).toMatch(/scenes\[0\]\.scene.*lights\[0\]\.atenuation.*unknown key.*attenuation/);
  });
});
