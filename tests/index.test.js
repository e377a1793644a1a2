// src/index.js, the public entry for plain Node: every name the README documents is exported,
// and every export is the very binding of the module that owns it (the entry holds no code of
// its own and no second copy of anything).
import { describe, it, expect } from 'vitest';
import fs from 'node:fs';
import * as entry from '../src/index.js';

// The names README.md's code map promises from src/index.js.
const DOCUMENTED = ['parseOBJ', 'sphere', 'cube', 'faceNormals', 'vertexNormals', 'lookAt', 'lookAtInverse', 'normalMatrix', 'readScene'];

const source = fs.readFileSync(new URL('../src/index.js', import.meta.url), 'utf8');
const reexports = [...source.matchAll(/^export \{([^}]+)\} from '([^']+)';$/gm)].map((m) => ({ names: m[1].split(',').map((s) => s.trim()), from: m[2] }));

describe('src/index.js', () => {
  it('exports every documented name', () => {
    for (const name of DOCUMENTED) expect(entry[name], name).toBeTypeOf('function');
  });

  it('is re-exports only: each name is its owner module\'s own binding', async () => {
    const code = source.split('\n').filter((line) => line.trim() && !line.startsWith('//') && !/^export \{[^}]+\} from '[^']+';$/.test(line));
    expect(code).toEqual([]);
    const listed = [];
    for (const { names, from } of reexports) {
      const owner = await import(new URL(from, new URL('../src/index.js', import.meta.url)).href);
      for (const name of names) {
        expect(name in owner, `${name} in ${from}`).toBe(true);
        expect(entry[name], name).toBe(owner[name]);
        listed.push(name);
      }
    }
    expect(Object.keys(entry).sort()).toEqual(listed.sort());
  });

  it('needs no browser and no GPU: nothing from the renderer, the overlays or headless-gl', () => {
    for (const { from } of reexports) expect(from).not.toMatch(/renderer|overlay|headless|float-target|pixels|program\.js/);
  });
});
