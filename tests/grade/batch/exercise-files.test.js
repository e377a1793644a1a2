// Exercises from disk (src/grade/batch/exercise-files.js): every exercises/<id>/ folder in
// lecture order, its starter made from the lab's file with the stub on disk in the region, a
// broken folder refused by file, and the starters written out as DIR/<id>/<file>.
import { describe, it, expect } from 'vitest';
import { mkdtempSync, mkdirSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { loadExercises, writeStarters, EXERCISES_DIR } from '../../../src/grade/batch/exercise-files.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..', '..');
const exercises = await loadExercises();

describe('loadExercises', () => {
  it('loads every folder of exercises/ holding an exercise.json, in lecture order', () => {
    const onDisk = readdirSync(path.join(ROOT, 'exercises'), { withFileTypes: true }).filter((e) => e.isDirectory() && readdirSync(path.join(ROOT, 'exercises', e.name)).includes('exercise.json')).map((e) => e.name);
    expect(EXERCISES_DIR).toBe(path.join(ROOT, 'exercises'));
    expect(exercises.map((e) => e.id).sort()).toEqual(onDisk.sort());
    const orders = exercises.map((e) => JSON.parse(readFileSync(path.join(ROOT, 'exercises', e.id, 'exercise.json'), 'utf8')).order ?? 1000);
    expect(orders).toEqual([...orders].sort((a, b) => a - b));
  });

  it('puts the stub from disk in the starter and the lab\'s file in the solution', () => {
    const ex = exercises.find((e) => e.id === 'diffuse');
    const f = ex.files[0];
    const stub = readFileSync(path.join(ROOT, 'exercises', 'diffuse', 'stub', f), 'utf8');
    expect(ex.solution[f]).toBe(readFileSync(path.join(ROOT, 'shaders', f), 'utf8').replace(/\r\n/g, '\n'));
    expect(ex.starter[f]).toContain(stub.trim());
    expect(ex.solution[f]).not.toContain(stub.trim());
  });

  it('refuses a folder that is not valid JSON, and an empty folder, by name', async () => {
    const dir = mkdtempSync(path.join(tmpdir(), 'exercises-'));
    await expect(loadExercises(dir)).rejects.toThrow(`no exercises in ${dir}`);
    mkdirSync(path.join(dir, 'broken'));
    writeFileSync(path.join(dir, 'broken', 'exercise.json'), '{ "title": ');
    await expect(loadExercises(dir)).rejects.toThrow(`${path.join(dir, 'broken', 'exercise.json')}: not valid JSON`);
    await expect(loadExercises(path.join(dir, 'none'))).rejects.toThrow(/no such folder/);
  });
});

describe('writeStarters', () => {
  it('writes each exercise\'s starter files as DIR/<id>/<file>', async () => {
    const dir = mkdtempSync(path.join(tmpdir(), 'starters-'));
    const some = exercises.slice(0, 2);
    const written = await writeStarters(dir, some);
    expect(written).toEqual(some.flatMap((ex) => ex.files.map((f) => path.join(dir, ex.id, f))));
    for (const ex of some) for (const f of ex.files) expect(readFileSync(path.join(dir, ex.id, f), 'utf8')).toBe(ex.starter[f]);
  });
});
