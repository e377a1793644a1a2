// One description of the scene file: docs/scene.schema.json (JSON Schema 2020-12, for editors
// and ajv), the reader src/scene/scene.js, and docs/scene-format.md (generated from the schema).
// These tests hold the three to agreeing: every key the reader fills in is in the schema with
// its default and a description, and in the page; the page is what the generator writes.
// (tests/fuzz/scene-schema.fuzz.test.js checks acceptance, scene by scene, on a fuzz corpus.)
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import Ajv2020Module from 'ajv/dist/2020.js';
import { readScene, SCENE_KEYS, OBJ_NORMALS, SHAPE_NORMALS } from '../../../src/scene/scene.js';
import { sceneFormat, SCHEMA_FILE, DOC_FILE } from '../../../scripts/scene-doc.mjs';

const Ajv2020 = Ajv2020Module.default ?? Ajv2020Module;
const schema = JSON.parse(readFileSync(SCHEMA_FILE, 'utf8'));
const ajv = new Ajv2020({ strictNumbers: true, allErrors: true });
const validate = ajv.compile(schema);
const resolve = (n) => (n && n.$ref ? resolve(n.$ref.split('/').slice(1).reduce((o, k) => o[k], schema)) : n);

// Scenes that take every branch of the reader: each shape, an OBJ file, both projections,
// every light type in both spaces, every switch.
const BRANCHES = [
  {},
  { mesh: { shape: 'cube' } },
  { mesh: { shape: 'torus' }, normals: { source: 'analytic' } },
  { mesh: { shape: 'ellipsoid' } },
  { mesh: { shape: 'teapot' } },
  { mesh: { shape: 'teapot', tessellation: 4 } },
  { mesh: { shape: 'bunny' } },
  { mesh: { shape: 'tetrasphere' }, normals: { source: 'analytic' } },
  { mesh: { obj: 'models/x.obj' } },
  { camera: { projection: { type: 'orthographic' } } },
  { lights: [{ type: 'ambient' }, { type: 'point', position: [0, 0, 1] }, { type: 'spot', space: 'eye', position: [0, 0, 0], direction: [0, 0, -1] }, { type: 'directional', direction: [0, -1, 0] }] },
  { pitfalls: { noMax: true }, gouraud: { clampVertexColor: false }, material: { twoSided: true } },
  // What a scene saved by the app carries (issue 18): an embedded OBJ, aimed spots, its view.
  { mesh: { obj: 'mymesh.obj', text: 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' }, lights: [{ type: 'spot', position: [0, 2, 0], aim: 'center' }, { type: 'spot', position: [0, 2, 1], aim: [0, 0, 0] }], view: { wireframe: 'edges', lightsOff: [1] } },
];

// Every key path in a value: mesh.segments, lights[2].space, camera.projection.fovy, ...
function paths(v, prefix = '', out = new Set()) {
  if (Array.isArray(v)) {
    if (v.some((x) => x && typeof x === 'object')) v.forEach((x, k) => paths(x, `${prefix}[${k}]`, out));
    return out;
  }
  if (v && typeof v === 'object') {
    for (const [k, x] of Object.entries(v)) {
      const p = prefix ? `${prefix}.${k}` : k;
      out.add(p);
      paths(x, p, out);
    }
  }
  return out;
}
const steps = (path) => path.split('.').map((part) => { const m = /^(.*)\[(\d+)\]$/.exec(part); return m ? [m[1], Number(m[2])] : [part, null]; });
const at = (v, path) => steps(path).reduce((o, [k, i]) => (o === undefined ? undefined : i === null ? o[k] : o[k]?.[i]), v);

// The schema node for a key of `scene` (read), following the variant each value picks.
function pick(n, v) {
  n = resolve(n);
  if (n.if) {
    const cond = n.if.required?.includes('obj') ? v !== undefined && 'obj' in v : v?.type === n.if.properties.type.const;
    return pick(cond ? n.then : n.else, v);
  }
  if (n.allOf && v) {
    for (const a of n.allOf) {
      const [[field, want]] = Object.entries(a.if.properties);
      if (want.const !== undefined && v[field] === want.const && a.then.$ref) return resolve(a.then);
    }
  }
  return n;
}
function schemaFor(scene, path) {
  let node = schema;
  let value = scene;
  for (const [key, index] of steps(path)) {
    node = pick(node, value)?.properties?.[key];
    value = value?.[key];
    if (!node) return null;
    if (index !== null) { node = resolve(node).items; value = value?.[index]; }
  }
  return resolve(node);
}

describe('docs/scene.schema.json', () => {
  it('is a valid JSON Schema (draft 2020-12) that ajv compiles', () => {
    expect(schema.$schema).toBe('https://json-schema.org/draft/2020-12/schema');
    expect(ajv.validateSchema(schema)).toBe(true);
  });

  it.each(BRANCHES.map((b) => [JSON.stringify(b), b]))('accepts what the reader makes of %s, key for key', (_, input) => {
    const scene = readScene(input);
    // The reader's output is a complete scene file: the schema (additionalProperties: false
    // everywhere) must describe every key in it.
    expect(validate(scene), JSON.stringify(validate.errors)).toBe(true);
    expect(validate(input), JSON.stringify(validate.errors)).toBe(true);
  });

  it('has a description for every key and, where the reader fills one in, the same default', () => {
    let described = 0, defaulted = 0;
    for (const input of BRANCHES) {
      const scene = readScene(input);
      for (const p of paths(scene)) {
        const node = schemaFor(scene, p);
        expect(node, p).not.toBeNull();
        // A discriminating const (mesh.shape, lights[i].type) is described by its variant.
        expect(node.description, `${p} has a description`).toBeTruthy();
        described++;
        // A key the input left out comes back as the schema's default (the default lights,
        // absent from the input, are the scene's own, not each key's; an OBJ file's normals
        // defaults are the next test's).
        const own = (p.startsWith('lights[') && input.lights === undefined) || (p.startsWith('normals') && input.mesh?.obj);
        if (at(input, p) === undefined && !own && node.default !== undefined) {
          expect(at(scene, p), p).toEqual(node.default);
          defaulted++;
        }
      }
    }
    expect(described).toBeGreaterThan(150);
    expect(defaulted).toBeGreaterThan(80);
  });

  it('says what the mesh-dependent normals defaults are', () => {
    expect(readScene({ mesh: { obj: 'a.obj' } }).normals).toEqual(OBJ_NORMALS);
    expect(readScene({}).normals).toEqual(SHAPE_NORMALS);
    expect(schema.properties.normals.default).toEqual(SHAPE_NORMALS);
    expect(schema.properties.normals.description).toContain(JSON.stringify(OBJ_NORMALS).replace(/,/g, ', ').replace(/:/g, ': '));
  });

  it('has the reader\'s top-level keys, no more, no fewer', () => {
    expect(Object.keys(schema.properties)).toEqual([...SCENE_KEYS]);
  });

  it('refuses, as the reader does, a scene that names the wrong normals for its mesh', () => {
    for (const bad of [{ normals: { source: 'file' } }, { mesh: { shape: 'cube' }, normals: { source: 'analytic' } }, { mesh: { obj: 'a.obj' }, normals: { source: 'analytic' } }]) {
      expect(() => readScene(bad)).toThrow(/normals\.source/);
      expect(validate(bad)).toBe(false);
    }
  });
});

describe('docs/scene-format.md', () => {
  const doc = readFileSync(DOC_FILE, 'utf8');

  it('is what npm run docs:scene writes from the schema', () => {
    expect(doc).toBe(sceneFormat(schema));
  });

  it('names every key the reader accepts', () => {
    const missing = [];
    for (const input of BRANCHES) {
      for (const p of paths(readScene(input))) {
        const key = p.replace(/\[\d+\]/g, '[i]');
        if (!doc.includes(`\`${key}\``) && !doc.includes(`\`${key}: `)) missing.push(key);
      }
    }
    expect(missing).toEqual([]);
    expect(doc).toContain('`$schema`');
    // The keys that the old page left out (it said "point lights only").
    for (const k of ['mesh.text', 'lights[i].aim', 'view.lightsOff', 'view.wireframe', 'normals.source', 'normals.creaseAngle', 'material.specular', 'lights[i].type: "spot"', 'lights[i].type: "directional"', 'lights[i].type: "ambient"', 'mesh.winding', 'lights[i].space', 'pitfalls.noMax', 'gouraud.clampVertexColor', 'material.twoSided', 'mesh.shape: "tetrasphere"']) {
      expect(doc).toContain(`\`${k}\``);
    }
    expect(doc).not.toMatch(/point lights? only|"point" only/i);
  });
});
