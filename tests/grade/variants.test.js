// Honest answers written differently from the solution get full marks on every scene, and two
// realistic wrong answers are not given a mistake's name they do not have. Each variant is the
// solution with its region (or the file around it, for a helper function) rewritten as a
// student might: clamp for max, reflect(-i, n) for 2 (n · i) n − i, a normalize more, a helper,
// other names, another order of the same operations. (A larger corpus lives elsewhere; this is
// the grading rule's own check of its tolerances.)
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdirSync, mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { loadExercises } from '../../src/grade/batch/exercise-files.js';
import { createGrader } from '../../src/grade/batch/batch.js';
import { replaceRegion } from '../../src/grade/core/regions.js';

const exercises = await loadExercises();
const byId = new Map(exercises.map((e) => [e.id, e]));
const tmp = mkdtempSync(path.join(tmpdir(), 'shading-lab-variants-'));

// The solution's file with region `id` replaced by `body` (and `before main`, a helper, put
// in front of `void main()` or of the region's function).
function variant(id, body, { before, at = 'void main()' } = {}) {
  const ex = byId.get(id);
  const f = ex.files[0];
  let text = replaceRegion(ex.solution[f], id, body, f);
  if (before) {
    if (!text.includes(at)) throw new Error(`${id}: ${f} has no "${at}" to put the helper before`);
    text = text.replace(at, `${before}\n${at}`);
  }
  return { [f]: text };
}

// The specular region's three blocks: the generic program's cos phi (the lab's benchmark, never
// graded: left as the starter has it), r and cos phi, then Rs with its guard.
const specular = (r, rs) => `  float cosphi = 0.0;\n// ---- NEXT BLOCK ----\n${r}\n// ---- NEXT BLOCK ----\n${rs}`;

const FULL = [
  ['diffuse', 'clamp instead of max', variant('diffuse', '  vec3 Rd = m.kd * Id * clamp(costheta, 0.0, 1.0);')],
  ['diffuse', 'reordered, dot(n, i) again', variant('diffuse', '  vec3 Rd = max(dot(n, i), 0.0) * Id * m.kd;')],
  ['diffuse', 'other names, in two steps', variant('diffuse', '  float lambert = max(costheta, 0.0);\n  vec3 diffuseLight = Id * lambert;\n  vec3 Rd = m.kd * diffuseLight;')],
  ['specular', 'reflect(-i, n)', variant('specular', specular(`  vec3 r = reflect(-i, n);
  float cosphi = dot(r, v);`, `  float costhetag0 = costheta > 0.0 ? 1.0 : 0.0;
  float shine = cosphi > 0.0 ? pow(cosphi, m.alpha) : 0.0;
  vec3 Rs = m.ks * Is * shine * costhetag0;`))],
  ['specular', '2.0 * dot(n, i) * n - i, normalized, with an if', variant('specular', specular(`  vec3 r = normalize(2.0 * dot(n, i) * n - i);
  float cosphi = dot(v, r);`, `  vec3 Rs = vec3(0.0);
  if (costheta > 0.0 && cosphi > 0.0) {
    Rs = Is * m.ks * pow(cosphi, m.alpha);
  }`))],
  ['specular', 'max inside pow, step for the guard', variant('specular', specular(`  vec3 reflected = 2.0 * costheta * n - i;
  float cosphi = dot(reflected, v);`, `  vec3 Rs = m.ks * Is * pow(max(cosphi, 0.0), m.alpha) * step(0.0, costheta) * (cosphi > 0.0 ? 1.0 : 0.0);`))],
  ['blinn-phong', 'max(dot(h, n), 0.0)', variant('blinn-phong', '  float cosphi = max(dot(h, n), 0.0);')],
  ['attenuation', '1.0 / (a + b d + c d²) written out', variant('attenuation', `  R += u_ambient * u_material.ka;
// ---- NEXT BLOCK ----
    vec3 abc = u_pointLights[k].attenuation;
    float att = 1.0 / (abc.x + abc.y * d + abc.z * d * d);
    R += phongReflection(n, i, v, HALFWAY(k, i, v), u_pointLights[k].Ia * att, u_pointLights[k].Id * att, u_pointLights[k].Is * att, u_material);`)],
  ['spot', 'an if, max before pow, -i first', variant('spot', `    float cosS = dot(-i, u_spotLights[k].direction);
    float f = 0.0;
    if (cosS >= u_spotLights[k].cosCutoff) {
      f = pow(max(cosS, 0.0), u_spotLights[k].exponent);
    }`)],
  ['directional', 'normalize(-direction), the light in a variable', variant('directional', `    vec3 toLight = normalize(-u_directionalLights[k].direction);
    vec3 none = vec3(0.0);
    R += phongReflection(n, toLight, v, HALFWAY(NUM_POINT_LIGHTS + NUM_SPOT_LIGHTS + k, toLight, v), none, u_directionalLights[k].Id, u_directionalLights[k].Is, u_material);`)],
  ['normal-matrix', "normalize(u_normalMatrix * a_normal) (the lecture's own form)", variant('normal-matrix', '  v_position = p.xyz;\n  v_normal = normalize(u_normalMatrix * a_normal);')],
  ['normal-matrix', 'a helper function, other order', variant('normal-matrix', '  v_normal = eyeNormal(a_normal);\n  v_position = vec3(p);', { before: 'vec3 eyeNormal(vec3 a) { return normalize(u_normalMatrix * a); }' })],
  ['phong', 'a helper function, max/min for clamp', variant('phong', `  vec3 n = unit(v_normal);
  vec3 v = unit(-v_position);
  gl_FragColor = vec4(min(max(lighting(v_position, n, v), vec3(0.0)), vec3(1.0)), 1.0);`, { before: 'vec3 unit(vec3 x) { return x / length(x); }' })],
  ['gouraud', 'normalized twice, clamp as min/max', variant('gouraud', `  vec4 eye = u_modelView * vec4(a_position, 1.0);
  vec3 nn = normalize(normalize(u_normalMatrix * a_normal));
  vec3 toEye = normalize(vec3(0.0) - eye.xyz);
  v_color = min(max(lighting(eye.xyz, nn, toEye), 0.0), 1.0);
  gl_Position = u_projection * eye;`)],
];

// Wrong answers that must not be named as a mistake they are not, and the hint each gets.
const MISNAMED = [
  // r = (i · n) n − i: the factor 2 missing. Not reflect(i, n), which is −r.
  ['specular', 'r without its factor 2', 'reflectSign', /Hint: Rs is still 0: the highlight needs r = 2 \(i · n\) n − i/, variant('specular', specular(`  vec3 r = dot(i, n) * n - i;
  float cosphi = dot(r, v);`, `  float costhetag0 = costheta > 0.0 ? 1.0 : 0.0;
  float shine = cosphi > 0.0 ? pow(cosphi, m.alpha) : 0.0;
  vec3 Rs = m.ks * Is * shine * costhetag0;`))],
  // The cutoff compared as if cosCutoff were the angle in degrees: never true, so no light at all.
  ['spot', 'the cutoff compared in degrees', 'axisReversed', /Hint: cosCutoff is already the cosine of the cutoff angle/, variant('spot', `    float cosS = dot(u_spotLights[k].direction, -i);
    float f = cosS >= 20.0 ? pow(cosS, u_spotLights[k].exponent) : 0.0;`)],
];

const subs = [...FULL, ...MISNAMED].map(([ex, name, ...rest], k) => {
  const files = rest[rest.length - 1];
  const dir = path.join(tmp, `v${k}`);
  mkdirSync(dir, { recursive: true });
  for (const [f, t] of Object.entries(files)) writeFileSync(path.join(dir, f), t);
  return { name: `${ex}: ${name}`, path: dir, only: [ex] };
});

let grader;
let graded;
beforeAll(async () => {
  grader = await createGrader({ exercises: [...new Set(subs.map((s) => s.only[0]))].map((id) => byId.get(id)) });
  graded = new Map((await grader.grade(subs)).map((g) => [g.name, g.exercises[0]]));
}, 600_000);
afterAll(() => grader?.close());

describe('equivalent answers get full marks on every scene', () => {
  for (const [ex, name] of FULL) {
    it(`${ex}: ${name}`, () => {
      const e = graded.get(`${ex}: ${name}`);
      for (const t of e.tests) expect(t.pass, `${t.name}: ${t.verdict.message}`).toBe(true);
      expect(e.score).toBe(e.max);
    });
  }
});

describe('a wrong answer is not named as a mistake it is not', () => {
  for (const [ex, name, notThis, hint] of MISNAMED) {
    it(`${ex}: ${name} is not "${byId.get(ex).mistakes.find((m) => m.id === notThis).name}"`, () => {
      const e = graded.get(`${ex}: ${name}`);
      expect(e.score).toBeLessThan(e.max);
      for (const t of e.tests) {
        expect(t.verdict.diagnosis?.id ?? null, t.verdict.message).not.toBe(notThis);
        expect(t.verdict.message).not.toMatch(/Looks like a known mistake/);
      }
      // The hint is chosen by what is wrong, not the exercise's first.
      expect(e.tests.find((t) => !t.pass).verdict.message).toMatch(hint);
    });
  }
});
