// The grading rule for pictures (src/grade/core/grade-images.js) on small pictures made by hand:
// a 16×16 disc of flat grey. The same picture passes; one whose interior is off by more than
// the tolerance fails with the share of wrong pixels; NaN scores 0; progress is counted from
// the starter's picture; a mistake's picture is named; the chamfer depth of a square.
import { describe, it, expect } from 'vitest';
import { gradeImages, depthInside, invisibleMistakes } from '../../../src/grade/core/grade-images.js';

const W = 16, H = 16;
const inDisc = (x, y) => (x - 7.5) ** 2 + (y - 7.5) ** 2 <= 36;
// A disc of `level(x, y)` grey on black, with its coverage.
function picture(level = () => 128, { coverage = true } = {}) {
  const data = new Uint8Array(W * H * 4), cov = new Uint8Array(W * H);
  for (let y = 0; y < H; y++) {
    for (let x = 0; x < W; x++) {
      const k = y * W + x;
      data[4 * k + 3] = 255;
      if (!inDisc(x, y)) continue;
      cov[k] = 1;
      data[4 * k] = data[4 * k + 1] = data[4 * k + 2] = level(x, y);
    }
  }
  return coverage ? { width: W, height: H, data, coverage: cov } : { width: W, height: H, data };
}
const reference = picture();
let surface = 0;
for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) surface += inDisc(x, y) ? 1 : 0;
// Off by 40 levels on the left half of the disc (x < 8): far past the 3-level tolerance.
const leftDark = (x) => (x < 8 ? 88 : 128);

describe('gradeImages', () => {
  it('the reference itself passes, and so does a picture 3 levels off everywhere', () => {
    expect(gradeImages(picture(), reference)).toMatchObject({ pass: true, score: 1 });
    expect(gradeImages(picture(() => 131, { coverage: false }), reference)).toMatchObject({ pass: true, score: 1 });
  });

  it('half the surface 40 levels darker fails, with the wrong pixels counted', () => {
    const v = gradeImages(picture(leftDark), reference);
    expect(v.pass).toBe(false);
    expect(v.reason).toBe('differs');
    expect(v.measures.surface).toBe(surface);
    expect(v.measures.wrong).toBe(surface / 2); // the disc is symmetric about x = 7.5
    // Without a starter, progress is from one that gets everything wrong: half right.
    expect(v.score).toBe(0.5);
  });

  it('scores the progress from the starter, and 0 without partial credit', () => {
    const starter = picture(() => 0);
    const v = gradeImages(picture(leftDark), reference, [], { starter });
    expect(v.measures.progress).toEqual({ starterWrong: surface, gained: surface / 2, broken: 0 });
    expect(v.score).toBe(0.5);
    expect(gradeImages(picture(() => 0), reference, [], { starter })).toMatchObject({ score: 0, asStarter: true });
    expect(gradeImages(picture(leftDark), reference, [], { starter, partialCredit: false }).score).toBe(0);
  });

  it('NaN or infinite output scores 0 and says where the first is', () => {
    const v = gradeImages({ ...picture(), nonFinite: 2, firstNonFinite: [3, 4] }, reference);
    expect(v).toMatchObject({ pass: false, score: 0, reason: 'non-finite' });
    expect(v.message).toContain('x = 3, y = 4');
  });

  it('names the mistake whose picture the answer draws, and not one it does not', () => {
    const mistakes = [
      { id: 'leftDark', name: 'Left half dark', image: picture(leftDark) },
      { id: 'allWhite', name: 'All white', image: picture(() => 255) },
    ];
    const v = gradeImages(picture(leftDark), reference, mistakes);
    expect(v.reason).toBe('mistake');
    expect(v.diagnosis.id).toBe('leftDark');
    expect(v.matches.map((m) => m.id)).toEqual(['leftDark']);
    expect(invisibleMistakes(reference, mistakes)).toEqual([]);
    expect(invisibleMistakes(reference, [{ id: 'same', image: picture() }])).toEqual(['same']);
  });

  it('a picture of another size is refused', () => {
    expect(gradeImages({ width: 8, height: 8, data: new Uint8Array(256) }, reference)).toMatchObject({ pass: false, score: 0, reason: 'size' });
  });
});

describe('depthInside', () => {
  it('is 1 on the border of a covered square, 2 one pixel in, 0 outside', () => {
    // A 5×5 square in a 7×7 image: chamfer distance to the nearest uncovered pixel, in pixels.
    const cov = new Uint8Array(49);
    for (let y = 1; y < 6; y++) for (let x = 1; x < 6; x++) cov[y * 7 + x] = 1;
    const d = depthInside(cov, 7, 7);
    expect(d[0]).toBe(0);
    expect(d[1 * 7 + 1]).toBe(1);
    expect(d[1 * 7 + 3]).toBe(1);
    expect(d[2 * 7 + 3]).toBe(2);
    expect(d[3 * 7 + 3]).toBe(3);
  });
});
