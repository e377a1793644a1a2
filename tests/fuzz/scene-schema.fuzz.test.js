// The scene reader and docs/scene.schema.json on 10,000 mutated scene files (seeded): every
// scene the reader accepts passes the schema, and every scene it refuses fails it, except for
// the checks only the reader can make (a relation between two values, listed in
// scripts/scene-doc.mjs READER_ONLY and in docs/scene-format.md), each of which is seen here.
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import Ajv2020Module from 'ajv/dist/2020.js';
import { readScene, SceneError, DEFAULT_SCENE } from '../../src/scene/scene.js';
import { SCHEMA_FILE } from '../../scripts/scene-doc.mjs';
import { fuzz, rng } from './mutate.js';

const Ajv2020 = Ajv2020Module.default ?? Ajv2020Module;
const validate = new Ajv2020({ strictNumbers: true }).compile(JSON.parse(readFileSync(SCHEMA_FILE, 'utf8')));

const SEED = 20261213;
const seeds = [
  DEFAULT_SCENE,
  { mesh: { shape: 'sphere', segments: 8, rings: 4 }, lights: [{ type: 'spot', position: [1, 2, 3], direction: [0, -1, 0], exponent: 4, cutoff: 30 }, { type: 'ambient', Ia: [0.1, 0.1, 0.1] }, { type: 'directional', direction: [0, 0, -1] }], material: { specular: 'blinn-phong' }, camera: { projection: { type: 'orthographic', left: -2, right: 2, bottom: -2, top: 2, near: 0.1, far: 10 } } },
  { $schema: '../docs/scene.schema.json', mesh: { obj: 'models/x.obj', winding: 'cw', fit: false }, normals: { source: 'file', weighting: 'angle', creaseAngle: 30 }, material: { twoSided: true, ka: [0, 0, 0] }, lights: [{ type: 'point', space: 'eye', position: [0, 0, 0], attenuation: [1, 0, 0] }, { type: 'directional', space: 'world', direction: [1, 1, 1], Id: [1, 1, 1] }], pitfalls: { noMax: true, noRenormalize: false, modelMatrixNormals: true }, gouraud: { clampVertexColor: false }, shading: 'gouraud' },
  { mesh: { shape: 'tetrasphere', subdivisions: 3 }, normals: { source: 'analytic', creaseAngle: null }, camera: { eye: [0, 0, 1.5], at: [0, 0, 0], up: [0, 1, 0], projection: { type: 'orthographic', left: -3, right: 3, bottom: -3, top: 3, near: -10, far: 10 } }, lights: [{ type: 'directional', space: 'eye', direction: [-1, -1, -1] }] },
  { mesh: { shape: 'torus', radius: 1, tube: 0.9, segments: 12, sides: 6 }, transform: { scale: [1, 2, 1], rotate: [10, 20, 30], translate: [0, 0, -1] }, camera: { eye: [0, 3, 0.01], at: [0, 0, 0], up: [0, 1, 0] } },
  { mesh: { shape: 'ellipsoid', radii: [1, 2, 3] }, normals: { source: 'computed', weighting: 'max' }, background: [0.1, 0.2, 0.3] },
].map((s) => JSON.stringify(s, null, 1));

// The reader's refusals the schema cannot express, by the field and the reason it names.
const READER_ONLY = [
  ['mesh.tube', /less than the radius/],
  ['camera.projection.right', /greater than left/],
  ['camera.projection.top', /greater than bottom/],
  ['camera.projection.far', /greater than near/],
  ['camera.eye', /same point/],
  ['camera.up', /parallel/],
];

// Text mutations mostly break the JSON (5 in 6 here). Structural ones keep it JSON and change
// what the schema judges: a value replaced by one from a pool (every enum word and switch, the
// edges of every range, wrong types), a key deleted, added or misspelled.
const WORDS = ['sphere', 'cube', 'torus', 'ellipsoid', 'teapot', 'bunny', 'tetrasphere', 'file', 'computed', 'analytic', 'unweighted', 'area', 'angle', 'max',
  'auto', 'ccw', 'cw', 'world', 'eye', 'ambient', 'point', 'spot', 'directional', 'phong', 'blinn-phong', 'flat', 'gouraud', 'perspective', 'orthographic', '', ' ', 'x.obj'];
const VALUES = [...WORDS, 0, -0, 1, -1, 0.5, 2, 3, 8, 9, 10, 179, 180, 181, 4096, 4097, -1e-9, 1e-9, 1e308, 2.5, true, false, null,
  [0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 1], [2, 0, 0], [1, 2], [1, 2, 3, 4], ['a', 0, 0], {}, [], [{}]];
const KEYS = ['mesh', 'normals', 'transform', 'camera', 'material', 'lights', 'shading', 'background', 'pitfalls', 'gouraud', '$schema', 'shape', 'obj', 'fit', 'winding',
  'segments', 'rings', 'radius', 'tube', 'sides', 'radii', 'subdivisions', 'tessellation', 'source', 'weighting', 'creaseAngle', 'scale', 'rotate', 'translate', 'eye', 'at', 'up',
  'projection', 'type', 'fovy', 'near', 'far', 'left', 'right', 'bottom', 'top', 'ka', 'kd', 'ks', 'alpha', 'specular', 'twoSided', 'space', 'position', 'direction', 'exponent',
  'cutoff', 'Ia', 'Id', 'Is', 'attenuation', 'noRenormalize', 'modelMatrixNormals', 'noMax', 'noSpecularGuard', 'clampVertexColor', 'Ka', 'twosided', 'debugNaN'];

function mutateValue(v, r) {
  const pick = (a) => a[Math.floor(r() * a.length)];
  // Walk to a random container, then change one of its entries.
  let node = v;
  for (let depth = 0; depth < 4; depth++) {
    const kids = node && typeof node === 'object' ? Object.keys(node).filter((k) => node[k] && typeof node[k] === 'object') : [];
    if (!kids.length || r() < 0.3) break;
    node = node[pick(kids)];
  }
  if (!node || typeof node !== 'object') return v;
  const keys = Object.keys(node);
  const op = Math.floor(r() * 4);
  if (Array.isArray(node)) {
    if (keys.length) node[pick(keys)] = structuredClone(pick(VALUES));
  } else if (op === 0 && keys.length) {
    delete node[pick(keys)];
  } else if (op === 1) {
    node[pick(KEYS)] = structuredClone(pick(VALUES));
  } else if (keys.length) {
    node[pick(keys)] = structuredClone(pick(VALUES));
  }
  return v;
}

describe('the scene schema against the reader', () => {
  it('agrees on 10,000 mutated scene files but for the reader-only checks, each of which it meets', () => {
    const seen = { agreeOk: 0, agreeRefused: 0, notJSON: 0 };
    const explained = new Map(READER_ONLY.map(([field]) => [field, 0]));
    const disagreements = [];
    const attempt = (text) => {
      let parsed;
      try { parsed = JSON.parse(text); } catch { parsed = undefined; }
      let err = null;
      try { readScene(text, { source: 'fuzz.json' }); } catch (e) {
        if (!(e instanceof SceneError)) throw e;
        err = e;
      }
      if (parsed === undefined) {
        // Not JSON: nothing for a schema to say; the reader must refuse it.
        if (!err) throw new Error('the reader accepted text that is not JSON');
        seen.notJSON++;
        return 'error';
      }
      const valid = validate(parsed);
      if (!err && valid) seen.agreeOk++;
      else if (err && !valid) seen.agreeRefused++;
      else if (err && valid && READER_ONLY.some(([f, r]) => err.field === f && r.test(err.reason))) explained.set(err.field, explained.get(err.field) + 1);
      else disagreements.push({ text: text.slice(0, 400), reader: err ? err.message : 'accepted', schema: valid ? 'valid' : JSON.stringify(validate.errors.slice(0, 2)) });
      return err ? 'error' : 'ok';
    };
    const { counts } = fuzz({ seed: SEED, seeds, attempt });
    expect(counts.ok + counts.error).toBe(10000);
    const r = rng(SEED + 1);
    const parsedSeeds = seeds.map((t) => JSON.parse(t));
    for (let k = 0; k < 10000; k++) {
      let v = structuredClone(parsedSeeds[k % parsedSeeds.length]);
      const rounds = 1 + Math.floor(r() * 3);
      for (let j = 0; j < rounds; j++) v = mutateValue(v, r);
      attempt(JSON.stringify(v));
    }
    expect(disagreements.slice(0, 5)).toEqual([]);
    // Plenty of each kind of agreement (with these seeds: 1,684 accepted and 9,932 refused JSON
    // scenes, 8,360 texts that are not JSON; the reader-only checks 2 to 7 times each).
    expect(seen.agreeOk).toBeGreaterThan(1000);
    expect(seen.agreeRefused).toBeGreaterThan(5000);
    // Each reader-only check is met on the corpus, so the list is not longer than it must be.
    for (const [field, n] of explained) expect(n, field).toBeGreaterThan(0);
  });
});
