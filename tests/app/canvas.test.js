// The drawing buffer: exactly the size asked for, or the CSS size times devicePixelRatio.
import { describe, it, expect, afterEach } from 'vitest';
import { fitCanvas } from '../../src/app/canvas.js';

// A canvas as fitCanvas sees it: its buffer size (each write counted: a write clears the buffer),
// its CSS size and its style.
function fakeCanvas(clientWidth, clientHeight) {
  let width = 300, height = 150;
  const c = { clientWidth, clientHeight, style: { width: '', height: '' }, writes: 0 };
  Object.defineProperty(c, 'width', { get: () => width, set: (v) => { width = v; c.writes += 1; } });
  Object.defineProperty(c, 'height', { get: () => height, set: (v) => { height = v; c.writes += 1; } });
  return c;
}

afterEach(() => { delete globalThis.window; });

describe('fitCanvas', () => {
  it('gives a fixed size exactly, in CSS pixels too, and writes the buffer only when it changes', () => {
    const c = fakeCanvas(640, 480);
    const out = {};
    expect(fitCanvas(c, { width: 97, height: 61 }, out)).toBe(out);
    expect(out).toEqual({ width: 97, height: 61 });
    expect(c.style).toEqual({ width: '97px', height: '61px' });
    fitCanvas(c, { width: 97, height: 61 }, out);
    expect(c.writes).toBe(2);
  });

  it('follows the CSS size times devicePixelRatio, rounded, at least 1, and drops a fixed size\'s style', () => {
    globalThis.window = { devicePixelRatio: 1.5 };
    const c = fakeCanvas(301, 0.2);
    c.style.width = '97px';
    expect(fitCanvas(c, null)).toEqual({ width: 452, height: 1 }); // 301 · 1.5 = 451.5 → 452
    expect(c.style).toEqual({ width: '', height: '' });
  });
});
