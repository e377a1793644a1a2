// The submission file the Practice page downloads (src/practice/submission.js): the JSON the
// batch grader reads as a SUBMISSION, and the batch reads it back to the same files.
import { describe, it, expect } from 'vitest';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { submissionJson } from '../../src/practice/submission.js';
import { readSubmission } from '../../src/grade/batch/read-submission.js';

const ex = { id: 'gouraud', title: 'Gouraud shading', files: ['gouraud.vert', 'gouraud.frag'] };

describe('submissionJson', () => {
  it('holds every file of the exercise (a missing one empty), the command, the score and the time', () => {
    const text = submissionJson(ex, { 'gouraud.vert': 'void main() {}\n', 'other.glsl': 'x' }, { score: 4, max: 10, now: new Date(Date.UTC(2026, 0, 2, 3, 4, 5)) });
    expect(text.endsWith('}\n')).toBe(true);
    expect(JSON.parse(text)).toEqual({
      exercise: 'gouraud',
      title: 'Gouraud shading',
      files: { 'gouraud.vert': 'void main() {}\n', 'gouraud.frag': '' },
      grade: 'npm run grade -- --exercise gouraud gouraud-submission.json',
      page: { score: 4, max: 10 },
      saved: '2026-01-02T03:04:05.000Z',
    });
    expect(JSON.parse(submissionJson(ex, {})).page).toBeNull();
  });

  it('is read back by the batch grader to the same files', async () => {
    const file = path.join(mkdtempSync(path.join(tmpdir(), 'submission-')), 'gouraud-submission.json');
    writeFileSync(file, submissionJson(ex, { 'gouraud.vert': 'a\n', 'gouraud.frag': 'b\n' }));
    const files = await readSubmission(file, ex.files);
    expect(files['gouraud.vert'].text).toBe('a\n');
    expect(files['gouraud.frag'].text).toBe('b\n');
  });
});
