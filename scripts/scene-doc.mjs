#!/usr/bin/env node
// npm run docs:scene: write docs/scene-format.md from docs/scene.schema.json, so the page says
// exactly what the schema (and so the reader, tests/scene/scene/schema.test.js) accepts. Imported,
// it exports sceneFormat(schema), the page as a string, for the test that holds the two equal.
import { readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
export const SCHEMA_FILE = path.join(root, 'docs', 'scene.schema.json');
export const DOC_FILE = path.join(root, 'docs', 'scene-format.md');

// What the reader checks that JSON Schema cannot say (a relation between two values): the
// schema accepts these scenes, readScene refuses them with a message naming the field.
export const READER_ONLY = [
  ['mesh.tube', 'must be less than mesh.radius (a self-intersecting torus has no well-defined normals)'],
  ['camera.projection.right, top, far', 'must be greater than left, bottom, near'],
  ['camera.eye', 'must differ from camera.at (by more than 1e-9 of their size): otherwise there is no view direction'],
  ['camera.up', 'must not be parallel to eye - at: otherwise the camera\'s roll is undefined'],
  ['lights[i].aim', 'is for a spot in world space only, and must not be the light\'s own position (it would leave no axis)'],
  ['view.lightsOff', 'names lights the scene has (indices below the number of lights)'],
];

const resolve = (schema, node) => {
  let n = node;
  while (n && n.$ref) n = n.$ref.split('/').slice(1).reduce((o, k) => o[k], schema);
  return n;
};
const json = (v) => JSON.stringify(v).replace(/,/g, ', ').replace(/:/g, ': ');
const code = (s) => `\`${s}\``;
const cell = (s) => String(s).replace(/\|/g, '\\|').replace(/\n/g, ' ');

function range(n) {
  const lo = n.exclusiveMinimum !== undefined ? `> ${n.exclusiveMinimum}` : n.minimum !== undefined ? `≥ ${n.minimum}` : null;
  const hi = n.exclusiveMaximum !== undefined ? `< ${n.exclusiveMaximum}` : n.maximum !== undefined ? `≤ ${n.maximum}` : null;
  if (lo && hi && n.minimum !== undefined && n.maximum !== undefined) return `${n.minimum} to ${n.maximum}`;
  return [lo, hi].filter(Boolean).join(', ');
}

/** A short statement of what a leaf accepts. */
function kind(schema, node) {
  const n = resolve(schema, node);
  if (n.const !== undefined) return code(json(n.const));
  if (n.oneOf) return n.oneOf.map((x) => kind(schema, x)).join(' or ');
  if (n.enum) return n.enum.map((v) => code(json(v))).join(', ');
  const type = Array.isArray(n.type) ? n.type.join(' or ') : n.type;
  if (type === 'array') {
    const item = resolve(schema, n.items);
    const r = range(item);
    const not0 = item.not?.const === 0 ? ', none 0' : '';
    const numbers = item.type === 'integer' ? 'integers' : 'numbers';
    const size = n.minItems !== undefined && n.minItems === n.maxItems ? `${n.minItems} ${numbers}` : numbers;
    return `${size}${r ? ` ${r}` : ''}${not0}${n.not?.const ? `, not ${json(n.not.const)}` : ''}`;
  }
  if (type === 'string' && n.pattern) return 'a non-empty string';
  const r = range(n);
  return `${type}${r ? ` ${r}` : ''}`;
}

// The variants of a node: [{ title, schema }] from if/then/else and allOf of if/then.
function variants(schema, n) {
  const out = [];
  if (n.then) out.push(resolve(schema, n.then));
  if (n.else) {
    const e = resolve(schema, n.else);
    if (e.allOf) for (const a of e.allOf) out.push(resolve(schema, a.then));
    else out.push(e);
  }
  if (n.allOf) for (const a of n.allOf) if (a.then?.$ref) out.push(resolve(schema, a.then));
  return out;
}

// Rows [key, accepts, default, meaning] for every key under `n`, named from `prefix`.
function rows(schema, n, prefix, out) {
  const node = resolve(schema, n);
  const vs = variants(schema, node);
  if (vs.length) {
    for (const v of vs) {
      const disc = Object.entries(v.properties).find(([, p]) => p.const !== undefined);
      const head = disc ? `${prefix}.${disc[0]}: ${json(disc[1].const)}` : `${prefix}.${v.required[0]}`;
      out.push({ heading: `${v.title}: ${code(head)}`, text: disc ? disc[1].description : v.description });
      leafRows(schema, v, prefix, out, disc?.[0]);
    }
    return;
  }
  leafRows(schema, node, prefix, out, null);
}

function leafRows(schema, node, prefix, out, skip) {
  for (const [k, child] of Object.entries(node.properties ?? {})) {
    if (k === skip) continue;
    const c = resolve(schema, child);
    const key = prefix ? `${prefix}.${k}` : k;
    const nested = c.type === 'object' && (c.properties || c.then) && variants(schema, c).length > 0;
    if (nested) {
      out.push({ row: [key, 'an object', child.default !== undefined ? code(json(child.default)) : '', child.description ?? c.description] });
      rows(schema, c, key, out);
      continue;
    }
    const required = node.required?.includes(k);
    const dflt = child.default !== undefined ? code(json(child.default)) : c.default !== undefined ? code(json(c.default)) : required ? 'required' : '';
    out.push({ row: [key, kind(schema, child), dflt, child.description ?? c.description ?? ''] });
  }
}

function section(schema, key, node) {
  const out = [];
  const n = resolve(schema, node);
  const lines = [`## ${code(key)}`, '', node.description ?? n.description, ''];
  if (key === 'lights') {
    lines.push(`At most ${n.maxItems}. Default: ${code(json(n.default))}.`, '');
    rows(schema, n.items, 'lights[i]', out);
  } else if (n.type === 'object' && (n.properties || n.then)) {
    if (n.default !== undefined) lines.push(`Default: ${code(json(n.default))}.`, '');
    rows(schema, n, key, out);
  } else {
    out.push({ row: [key, kind(schema, node), node.default !== undefined ? code(json(node.default)) : '', ''] });
  }
  let open = false;
  for (const item of out) {
    if (item.heading) {
      lines.push('', `### ${item.heading}`, '', item.text, '');
      open = false;
      continue;
    }
    if (!open) { lines.push('| key | accepts | default | meaning |', '| --- | --- | --- | --- |'); open = true; }
    const [k, accepts, dflt, meaning] = item.row;
    lines.push(`| ${code(k)} | ${cell(accepts)} | ${cell(dflt)} | ${cell(meaning)} |`);
  }
  return lines.join('\n');
}

// JSON with one key a line and the arrays of numbers kept on theirs.
function pretty(v, indent = '') {
  if (Array.isArray(v) && v.every((x) => typeof x !== 'object' || x === null)) return json(v);
  const inner = `${indent}  `;
  if (Array.isArray(v)) return `[\n${v.map((x) => inner + pretty(x, inner)).join(',\n')}\n${indent}]`;
  if (v && typeof v === 'object') return `{\n${Object.entries(v).map(([k, x]) => `${inner}${JSON.stringify(k)}: ${pretty(x, inner)}`).join(',\n')}\n${indent}}`;
  return JSON.stringify(v);
}

/** docs/scene-format.md, from the schema. */
export function sceneFormat(schema) {
  const example = {};
  for (const [k, p] of Object.entries(schema.properties)) if (p.default !== undefined) example[k] = p.default;
  const parts = [
    '<!-- Generated from docs/scene.schema.json by `npm run docs:scene`: edit the schema, then run it. -->',
    '# The scene file',
    '',
    schema.description,
    '',
    'A bad field stops with a message that names it and says what was expected, for example',
    '`scene.json: lights[0].attenuation: [0, 0, 0] divides by zero`. Unknown keys are errors too, with',
    'the closest allowed key suggested (a typo like `"Ka"` would otherwise be silently ignored).',
    '',
    'Editors that read JSON Schema (VS Code and others) complete and check a scene file that names',
    'the schema: `"$schema": "../docs/scene.schema.json"` (a path relative to the scene file).',
    '',
    'Every key, with its default (the scene `{}` is valid: a unit sphere seen from z = 3 under one',
    'white light):',
    '',
    '```json',
    pretty(example),
    '```',
    '',
  ];
  for (const [k, p] of Object.entries(schema.properties)) parts.push(section(schema, k, p), '');
  parts.push(
    '## What only the reader checks',
    '',
    'The schema cannot relate two values; `readScene` also refuses these (tests/fuzz/scene-schema.fuzz.test.js',
    'checks that these are the only scenes on which the two disagree):',
    '',
    ...READER_ONLY.map(([k, why]) => `- ${code(k)} ${why}.`),
    '- Numbers must be finite: JSON text such as `1e999` parses to Infinity (ajv agrees with `strictNumbers`).',
    '',
    '## The picture',
    '',
    'The image is linear (no gamma curve), each channel clamped to [0, 1] once, after the sum over',
    'lights; PNG row 0 is the top row.',
    '',
    'The app starts on `DEFAULT_SCENE` (in `src/scene/scene.js`): the lecture\'s lab, a teapot lit by one',
    'point light at p0 = (0, 0, .6) with 1/d², ka = kd = .5, ks = 1, Ia = .1, Id = Is = .8, α = 10.',
    'The teapot is fitted into the unit sphere and moved to z = −1, so that the light sits about one',
    'unit in front of its body, where 1/d² is near 1 (the lecture\'s picture); the camera looks at it',
    'from z = 1.5.',
    '',
  );
  return parts.join('\n');
}

if (process.argv[1] && import.meta.url === pathToFileURL(path.resolve(process.argv[1])).href) {
  const schema = JSON.parse(readFileSync(SCHEMA_FILE, 'utf8'));
  writeFileSync(DOC_FILE, sceneFormat(schema));
  process.stdout.write(`${path.relative(process.cwd(), DOC_FILE)}: written from ${path.relative(process.cwd(), SCHEMA_FILE)}\n`);
}
