// A seeded generator of mutated inputs (mulberry32): the same seed, the same 10,000 inputs, so
// any failure is kept as a regression case by its seed and index.

export function rng(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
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
