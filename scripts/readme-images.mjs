#!/usr/bin/env node
// npm run docs:images: the README's pictures of each mode, rendered by the CLI from the
// default scene (the lecture's teapot) and from a coarse sphere, so they are never drawn by hand.
import { spawnSync } from 'node:child_process';
import { writeFileSync, mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { DEFAULT_SCENE } from '../src/scene/scene.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const tmp = mkdtempSync(path.join(tmpdir(), 'shading-lab-docs-'));
const teapot = path.join(tmp, 'teapot.json');
writeFileSync(teapot, JSON.stringify(DEFAULT_SCENE));
const jobs = [
  ...['flat', 'gouraud', 'phong'].map((mode) => ({ scene: teapot, out: `teapot-${mode}.png`, mode })),
  ...['flat', 'gouraud', 'phong'].map((mode) => ({ scene: path.join(root, 'tests', 'scenes', 'sphere-coarse.json'), out: `sphere-${mode}.png`, mode })),
];
for (const j of jobs) {
  const r = spawnSync(process.execPath, [path.join(root, 'scripts', 'render.mjs'), '--scene', j.scene, '--out', path.join(root, 'docs', 'images', j.out), '--mode', j.mode, '--width', '320', '--height', '240'], { stdio: 'inherit' });
  if (r.status !== 0) process.exit(r.status ?? 1);
}
