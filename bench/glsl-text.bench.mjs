// npm run bench -- glsl-text
// The check every GLSL job runs in its worker (src/grade/core/glsl-text.js prepareShaderFile) on files of
// 16, 32 and 64 KB: hostile shapes (an unclosed /*x/*x..., /**/ pairs, a file of line
// comments, one of spaces) and an honest one (the diffuse solution repeated). Linear time
// shows as about 2x per doubling. Beside it, for the unclosed comment, the regex the old
// check removed comments with (the grader's main thread ran it on every file), which is
// quadratic there. Medians of interleaved runs (compareMs).
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { prepareShaderFile } from '../src/grade/core/glsl-text.js';
import { ROOT, compareMs } from './lib.mjs';

const out = (s) => process.stdout.write(`${s}\n`);
const solution = readFileSync(path.join(ROOT, 'exercises/diffuse/solution/phong-reflection.glsl'), 'utf8');
const fill = (unit, bytes) => unit.repeat(Math.floor(bytes / unit.length));
const SHAPES = {
  'unclosed /*x/*x': (b) => `/*x${fill('/*x', b - 3)}`,
  '/**/ pairs': (b) => fill('/**/', b),
  'line comments': (b) => fill("// it's\n", b),
  'spaces': (b) => `${fill(' ', b - 20)}\nfloat x = 1.0;\n`,
  'honest (solution repeated)': (b) => fill(`${solution}\n`, b),
};
const oldStrip = (text) => text.replace(/\/\*[\s\S]*?\*\//g, (c) => c.replace(/[^\n]/g, ' ')).replace(/\/\/[^\n]*/g, '');

out('shape                          16 KB      32 KB      64 KB   64/16');
for (const [name, make] of Object.entries(SHAPES)) {
  const texts = [16, 32, 64].map((kb) => make(kb * 1024));
  const t = compareMs(Object.fromEntries(texts.map((x, k) => [k, () => prepareShaderFile('a.glsl', x)])), { runs: 7 });
  out(`${name.padEnd(28)} ${[0, 1, 2].map((k) => `${t[k].toFixed(2).padStart(7)} ms`).join('')}  ${(t[2] / t[0]).toFixed(1).padStart(5)}x`);
}
const bombs = [16, 32, 64].map((kb) => SHAPES['unclosed /*x/*x'](kb * 1024));
const old = compareMs(Object.fromEntries(bombs.map((x, k) => [k, () => oldStrip(x)])), { runs: 3, warmup: 1 });
out(`${'old comment regex, unclosed'.padEnd(28)} ${[0, 1, 2].map((k) => `${old[k].toFixed(2).padStart(7)} ms`).join('')}  ${(old[2] / old[0]).toFixed(1).padStart(5)}x`);
