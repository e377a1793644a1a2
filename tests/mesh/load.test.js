import { describe, it, expect } from 'vitest';
import { loadMesh } from '../../src/index.js';

describe('loadMesh', () => {
  it('leaves built-in shapes in world units unless asked', async () => {
    const m = await loadMesh({ shape: 'sphere', segments: 8, rings: 4, radius: 3, fit: false });
    expect(Math.hypot(m.positions[0], m.positions[1], m.positions[2])).toBeCloseTo(3, 5);
  });
});
