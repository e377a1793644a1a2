// A student's work kept in localStorage (src/practice/storage.js): saved and read back per
// exercise, only the files asked for, and a browser that refuses storage loses nothing shown.
import { describe, it, expect, beforeEach, afterEach } from 'vitest';
import { loadWork, saveWork, clearWork, loadScore, saveScore } from '../../src/practice/storage.js';

// A Map behind the Storage interface; `refuse` makes setItem throw as a full quota does.
function fakeStorage({ refuse = false } = {}) {
  const m = new Map();
  return {
    items: m,
    getItem: (k) => (m.has(k) ? m.get(k) : null),
    setItem: (k, v) => { if (refuse) { const e = new Error('quota'); e.name = 'QuotaExceededError'; throw e; } m.set(k, String(v)); },
    removeItem: (k) => { m.delete(k); },
  };
}

let storage;
beforeEach(() => { storage = fakeStorage(); globalThis.localStorage = storage; });
afterEach(() => { delete globalThis.localStorage; });

describe('work', () => {
  it('reads back what was saved, only the names asked for and only text', () => {
    expect(saveWork('diffuse', { 'a.glsl': 'A', 'b.glsl': 'B' })).toBeNull();
    expect(JSON.parse(storage.items.get('shading-lab.practice.diffuse')).files).toEqual({ 'a.glsl': 'A', 'b.glsl': 'B' });
    expect(loadWork('diffuse', ['a.glsl', 'c.glsl'])).toEqual({ 'a.glsl': 'A' });
    expect(loadWork('diffuse', ['c.glsl'])).toBeNull();
    expect(loadWork('phong', ['a.glsl'])).toBeNull();
    storage.setItem('shading-lab.practice.bad', '{not json');
    expect(loadWork('bad', ['a.glsl'])).toBeNull();
    storage.setItem('shading-lab.practice.num', JSON.stringify({ files: { 'a.glsl': 3 } }));
    expect(loadWork('num', ['a.glsl'])).toBeNull();
  });

  it('says why when the browser refuses, and when it keeps no storage', () => {
    globalThis.localStorage = fakeStorage({ refuse: true });
    expect(saveWork('diffuse', { 'a.glsl': 'A' })).toMatch(/its storage is full.*download the submission/);
    delete globalThis.localStorage;
    expect(saveWork('diffuse', { 'a.glsl': 'A' })).toMatch(/keeps no local storage/);
    expect(loadWork('diffuse', ['a.glsl'])).toBeNull();
  });

  it('clearWork forgets the work and the score of that exercise only', () => {
    saveWork('diffuse', { 'a.glsl': 'A' });
    saveWork('phong', { 'a.glsl': 'P' });
    saveScore('diffuse', { score: 5, max: 10 });
    clearWork('diffuse');
    expect(loadWork('diffuse', ['a.glsl'])).toBeNull();
    expect(loadScore('diffuse')).toBeNull();
    expect(loadWork('phong', ['a.glsl'])).toEqual({ 'a.glsl': 'P' });
  });
});

describe('score', () => {
  it('keeps the last { score, max }, forgets it on null, and refuses nonsense', () => {
    saveScore('diffuse', { score: 7.5, max: 10, tests: [1, 2] });
    expect(loadScore('diffuse')).toEqual({ score: 7.5, max: 10 });
    saveScore('diffuse', null);
    expect(loadScore('diffuse')).toBeNull();
    storage.setItem('shading-lab.practice-score.x', JSON.stringify({ score: 1, max: 0 }));
    expect(loadScore('x')).toBeNull();
    storage.setItem('shading-lab.practice-score.y', JSON.stringify({ score: 'NaN', max: 10 }));
    expect(loadScore('y')).toBeNull();
  });

  it('a refusal to keep the score throws nothing', () => {
    globalThis.localStorage = fakeStorage({ refuse: true });
    expect(() => saveScore('diffuse', { score: 1, max: 10 })).not.toThrow();
  });
});
