// The falloff plots, drawn into a recording 2D context: the curves' points are read back as
// values (y of the box, 0 at the axis, 1 at its top) and held against cos^e and 1/(a+bd+cd²)
// computed here.
import { describe, it, expect } from 'vitest';
import { plotAttenuation, plotSpot, plotNote } from '../../src/app/plots.js';

const W = 200, H = 120, PAD = 24, TOP = 20 + PAD / 4;

// A canvas whose context records the path of each stroke and every text drawn; text is 6 px a character.
function recordingCanvas() {
  const strokes = [], texts = [];
  let path = [];
  const ctx = {
    clearRect() {}, fillRect() {}, beginPath() { path = []; }, stroke() { strokes.push(path); },
    moveTo(x, y) { path.push([x, y]); }, lineTo(x, y) { path.push([x, y]); },
    fillText(t, x, y) { texts.push({ t, x, y }); }, measureText: (t) => ({ width: 6 * t.length }),
  };
  return { canvas: { width: W, height: H, getContext: () => ctx }, strokes, texts };
}
// The value (0..1 of the box) a curve point stands for, and its t along the x axis.
const value = ([, py]) => (H - PAD - py) / (H - PAD - TOP);
const tOf = ([px]) => (px - PAD) / (W - 1.5 * PAD);

describe('plotSpot', () => {
  it('draws cos^e θ from 0 to 90°, zero past the cutoff', () => {
    const { canvas, strokes } = recordingCanvas();
    plotSpot(canvas, 8, 30);
    const curve = strokes[1]; // after the axes
    expect(curve).toHaveLength(181);
    for (const p of curve) {
      const deg = tOf(p) * 90;
      const want = deg > 30 + 1e-9 ? 0 : Math.cos((deg * Math.PI) / 180) ** 8;
      expect(value(p), `${deg}°`).toBeCloseTo(want, 9);
    }
  });
});

describe('plotAttenuation', () => {
  it('draws 1/(a + b d + c d²) over 0..dMax, scaled to its value at d = 0, and marks the distance', () => {
    const { canvas, strokes, texts } = recordingCanvas();
    plotAttenuation(canvas, [0.5, 0, 1], { dMax: 4, distance: 2 });
    const [, curve, mark] = strokes;
    expect(texts.map((x) => x.t)).toContain('2.0'); // 1/0.5 at d = 0: the top of the y axis
    for (const p of curve) {
      const d = tOf(p) * 4;
      expect(value(p) * 2, `d = ${d}`).toBeCloseTo(1 / (0.5 + d * d), 9);
    }
    expect(tOf(mark[0]) * 4).toBeCloseTo(2, 9);
  });

  it('clips a light brighter than 4 at d = 0 at the top of the box', () => {
    const { canvas, strokes } = recordingCanvas();
    plotAttenuation(canvas, [0, 0, 1]); // infinite at d = 0
    expect(Math.max(...strokes[1].map(value))).toBeCloseTo(1, 9);
  });
});

describe('plotNote', () => {
  it('wraps its words to the plot\'s width, centred on its middle line', () => {
    const { canvas, texts } = recordingCanvas();
    plotNote(canvas, 'no falloff: a directional light is infinitely far away from everything');
    // 6 px a character, 184 px a line: at most 30 characters.
    expect(texts.map((x) => x.t)).toEqual(['no falloff: a directional', 'light is infinitely far away', 'from everything']);
    expect(texts.map((x) => x.y)).toEqual([H / 2 + 4 - 14, H / 2 + 4, H / 2 + 4 + 14]);
  });
});
