// A seeded generator of mutated inputs (mulberry32): the same seed, the same 10,000 inputs, so
// any failure is kept as a regression case by its seed and index.

export { rng } from '../helpers/rng.js';
import { rng } from '../helpers/rng.js';

/**
 * Run `attempt(text)` on `count` mutated inputs made from `seeds` by a generator seeded with
 * `seed`. attempt returns 'ok' or 'error' and throws on anything else; the throw is rethrown
 * with the seed and index, so the failure can be kept as a regression case. Returns the counts
 * and the timing: worst milliseconds for one input, and MB/s over all.
 */
export function fuzz({ seed, seeds, count = 10000, attempt }) {
  const r = rng(seed);
  const counts = { ok: 0, error: 0 };
  let worstMs = 0, totalMs = 0, totalBytes = 0;
  for (let k = 0; k < count; k++) {
    let text = seeds[k % seeds.length];
    const rounds = 1 + Math.floor(r() * 4);
    for (let j = 0; j < rounds; j++) text = mutate(text, r);
    const t0 = performance.now();
    let result;
    try {
      result = attempt(text);
    } catch (err) {
      throw new Error(`seed ${seed}, input ${k}: ${err.name}: ${err.message}\n${JSON.stringify(text.slice(0, 300))}`);
    }
    const ms = performance.now() - t0;
    counts[result]++;
    worstMs = Math.max(worstMs, ms);
    totalMs += ms;
    totalBytes += text.length;
  }
  return { counts, worstMs, mbPerSecond: totalBytes / 1e6 / (totalMs / 1000) };
}

const NUMBERS = ['1e308', '-1e308', '1e-320', '1e999', '-0', 'NaN', 'Infinity', '-Infinity', '0x10', '1.', '.5', '00', '9'.repeat(400), '1e', '-'];

/** One mutation of `text`, chosen by `r`. */
export function mutate(text, r) {
  const pick = (n) => Math.floor(r() * n);
  const k = pick(8);
  const at = pick(text.length + 1);
  switch (k) {
    case 0: { // flip a byte
      const c = text.charCodeAt(Math.min(at, text.length - 1)) ^ (1 << pick(7));
      return text.slice(0, at) + String.fromCharCode(c) + text.slice(at + 1);
    }
    case 1: return text.slice(0, at); // truncate
    case 2: { // replace a number with an extreme or invalid one
      const nums = [...text.matchAll(/-?\d+(\.\d+)?(e-?\d+)?/g)];
      if (!nums.length) return text;
      const m = nums[pick(nums.length)];
      return text.slice(0, m.index) + NUMBERS[pick(NUMBERS.length)] + text.slice(m.index + m[0].length);
    }
    case 3: return text.slice(0, at) + text.slice(pick(text.length)); // splice
    case 4: { // duplicate a slice
      const b = pick(text.length);
      return text.slice(0, at) + text.slice(Math.min(at, b), Math.max(at, b)) + text.slice(at);
    }
    case 5: return text.slice(0, at) + ['{', '}', '[', ']', ',', ':', '"', '\\', '\u0000', '\n'][pick(10)] + text.slice(at);
    case 6: { // swap two string values
      const strs = [...text.matchAll(/"[^"\\]*"/g)];
      if (strs.length < 2) return text;
      const a = strs[pick(strs.length)], b = strs[pick(strs.length)];
      return text.replace(a[0], b[0]);
    }
    default: return text.replace(/\d/, () => String(pick(10))); // a small change
  }
}
