// Counts in words that agree with their number ("1 light", "2 lights"): one place for the
// app's text.
/** `${n} ${one}` for n = 1, else `${n} ${many}` (default: one + 's'). */
export const count = (n, one, many = `${one}s`) => `${n} ${n === 1 ? one : many}`;
