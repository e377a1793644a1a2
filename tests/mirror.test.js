// tests/ mirrors src/: each module src/X.js has its tests in tests/X.test.js, or in a folder
// tests/X/ when they are several files. The few without one are listed below with the reason;
// the test fails when a module without tests is added, and when a listed one gains tests or
// goes, so the list stays short and true. The README's code map is held to the folders too.
import { describe, it, expect } from 'vitest';
import { readdirSync, readFileSync, existsSync, statSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');

// Modules whose behaviour is tested elsewhere than at their mirrored path, and why.
const UNMIRRORED = {
  'src/app/app.js': "the lab page's entry and wiring: tests/e2e/app.test.js and every browser test",
  'src/app/lab-handle.js': 'getters over a live page (window.lab): every browser test drives it',
  'src/app/overlay-controls.js': "the page's buttons and focus moves: tests/e2e/focus.test.js, robust.test.js, probe.test.js",
  'src/app/panel.js': 'lil-gui needs a page (no DOM in the Node tests): tests/e2e/controls.test.js, notes.test.js, scenes.test.js',
  'src/app/panel-camera.js': 'a lil-gui folder: tests/e2e/controls.test.js',
  'src/app/panel-lights.js': 'a lil-gui folder: tests/e2e/controls.test.js, notes.test.js',
  'src/app/panel-material.js': 'a lil-gui folder: tests/e2e/controls.test.js',
  'src/app/panel-mesh.js': 'a lil-gui folder: tests/e2e/controls.test.js',
  'src/app/panel-pitfalls.js': 'a lil-gui folder: tests/e2e/controls.test.js, notes.test.js',
  'src/app/panel-scenes.js': 'a lil-gui folder: tests/e2e/controls.test.js, scenes.test.js',
  'src/app/panel-view.js': 'a lil-gui folder: tests/e2e/controls.test.js',
  'src/app/picture.js': 'a WebGL canvas and its 2D overlays in a page: tests/e2e/app.test.js, robust.test.js',
  'src/grade/page/grade-js.js': 'runs each call in a browser Worker: tests/e2e/practice-isolate.test.js',
  'src/grade/page/js-worker.js': 'a Worker entry: tests/e2e/practice-isolate.test.js',
  'src/grade/page/render-worker.js': 'a Worker entry drawing with OffscreenCanvas WebGL: tests/e2e/render-worker.test.js',
  'src/practice/editor.js': 'CodeMirror in the browser: tests/e2e/practice.test.js',
  'src/practice/practice-views.js': 'builds the page with DOM calls (no DOM in the Node tests): tests/e2e/practice.test.js',
  'src/practice/practice.js': "the Practice page's entry and wiring: tests/e2e/practice.test.js",
};

function filesUnder(dir) {
  const out = [];
  for (const e of readdirSync(path.join(root, dir), { withFileTypes: true })) {
    const p = `${dir}/${e.name}`;
    if (e.isDirectory()) out.push(...filesUnder(p));
    else out.push(p);
  }
  return out;
}

const modules = filesUnder('src').filter((f) => f.endsWith('.js'));
const mirrorOf = (f) => `tests/${f.slice('src/'.length, -'.js'.length)}`;
const hasTests = (f) => {
  const m = mirrorOf(f);
  if (existsSync(path.join(root, `${m}.test.js`))) return true;
  return existsSync(path.join(root, m)) && statSync(path.join(root, m)).isDirectory() && filesUnder(m).some((t) => t.endsWith('.test.js'));
};

describe('tests/ mirrors src/', () => {
  it('every module has its tests at its own path, or is listed with a reason', () => {
    expect(modules.filter((f) => !hasTests(f) && !(f in UNMIRRORED))).toEqual([]);
  });

  it('every listed module exists and still has no tests of its own', () => {
    expect(Object.keys(UNMIRRORED).filter((f) => !modules.includes(f) || hasTests(f))).toEqual([]);
  });

  it('no file name is used twice in src/', () => {
    const seen = new Map();
    for (const f of filesUnder('src')) {
      const name = path.basename(f);
      seen.set(name, [...(seen.get(name) ?? []), f]);
    }
    expect([...seen.values()].filter((fs) => fs.length > 1)).toEqual([]);
  });

  it("src/'s root holds only the public entry", () => {
    expect(readdirSync(path.join(root, 'src'), { withFileTypes: true }).filter((e) => e.isFile()).map((e) => e.name)).toEqual(['index.js']);
  });
});

describe("the README's code map", () => {
  const readme = readFileSync(path.join(root, 'README.md'), 'utf8');
  const map = readme.slice(readme.indexOf('## Code map'));
  const named = [...new Set([...map.matchAll(/`(src\/[\w\-/]+?)\/?`/g)].map((m) => m[1]))];

  it('names every folder of src/', () => {
    const folders = filesUnder('src').map((f) => path.dirname(f)).filter((d) => d !== 'src');
    expect([...new Set(folders)].filter((d) => !named.includes(d))).toEqual([]);
  });

  it('names only folders and files that exist', () => {
    expect(named.length).toBeGreaterThan(0);
    expect(named.filter((p) => !existsSync(path.join(root, p)) && !existsSync(path.join(root, `${p}.js`)))).toEqual([]);
  });
});
