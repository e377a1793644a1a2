import { describe, it, expect } from 'vitest';
import { parseOBJ, formatOBJ, formatFloat32, bunny, vertexNormals } from '../../src/index.js';

describe('parseOBJ and formatOBJ: the bunny round trip', () => {
  it.each([['positions only', false], ['with normals and uvs', true]])('gives the bunny back bit for bit (%s)', async (_, extras) => {
    const m = await bunny();
    const normals = extras ? vertexNormals(m.positions, m.cells) : null;
    const uvs = extras ? new Float32Array(m.positions.length / 3 * 2).map((_, i) => (i % 7) / 7) : null;
    const text = formatOBJ({ ...m, normals, uvs }, { comment: 'the Stanford bunny' });
    const back = parseOBJ(text);
    expect(back.positions).toEqual(m.positions);
    expect(back.cells).toEqual(m.cells);
    expect(back.warnings).toEqual([]);
  });

  it('prints each float32 with the fewest digits that read back as it', () => {
    expect(formatFloat32(0.1)).toBe('0.1');
    expect(formatFloat32(Math.fround(0.1))).toBe('0.1');
    expect(formatFloat32(1 / 3)).toBe('0.33333334');
    expect(formatFloat32(-0)).toBe('0');
    expect(formatFloat32(1e21)).toBe('1e21');
    expect(formatFloat32(1.5e-40)).toBe(String(Number(formatFloat32(1.5e-40))));
    for (const x of [Math.PI, -123.456, 3.4028234663852886e38, 1.401298464324817e-45, 65504.0001]) {
      expect(Math.fround(Number(formatFloat32(x)))).toBe(Math.fround(x));
    }
  });
});
