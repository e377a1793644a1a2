// A small deterministic generator (mulberry32): the same seed, the same numbers, so a failure
// reproduces from its seed. The grader's seeded cases use the same one: src/grade/core/js-cases.js owns it.
export { seeded as rng } from '../../src/grade/core/js-cases.js';
