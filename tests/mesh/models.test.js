import { describe, it, expect } from 'vitest';
import { teapot, bunny } from '../../src/index.js';

describe('models', () => {
  it.each([['teapot', teapot, 992], ['bunny', bunny, 3674]])('%s loads welded, with positive volume (outward winding)', async (_, load, triangles) => {
    const { positions, cells } = await load();
    expect(cells.length / 3).toBe(triangles);
    let volume = 0;
    for (let c = 0; c < cells.length; c += 3) {
      const [a, b, d] = [0, 1, 2].map((k) => cells[c + k] * 3);
      const P = positions;
      volume += (P[a] * (P[b + 1] * P[d + 2] - P[b + 2] * P[d + 1]) - P[a + 1] * (P[b] * P[d + 2] - P[b + 2] * P[d]) + P[a + 2] * (P[b] * P[d + 1] - P[b + 1] * P[d])) / 6;
    }
    expect(volume).toBeGreaterThan(0);
  });
});
