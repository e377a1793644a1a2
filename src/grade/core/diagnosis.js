// Naming a known mistake, for pictures (grade-images.js) and for a JS exercise's numbers (grade-values.js)
// alike. A verdict that failed carries `matches`, the mistakes whose output the student's
// matches on that scene (or case), and `what`, the description of where it is wrong; the
// diagnosis is the best match that is consistent with every scene of the exercise.

/**
 * Partial credit from right/wrong counts: (gained - broken) / starterWrong, floored to hundredths
 * in integer arithmetic (100 * n / d is exact enough for any picture: the floor never rounds a
 * share up past a hundredth) and held in [0, 0.99]. A starter with nothing wrong leaves nothing
 * to make progress on: 0 (the tests hold that no exercise has such a scene).
 */
export function progressScore(gained, broken, starterWrong) {
  if (!(starterWrong > 0)) return 0;
  return Math.min(Math.max(Math.floor((100 * (gained - broken)) / starterWrong) / 100, 0), 0.99);
}

/** The verdict with `diagnosis` (a match, or null) named in its message. */
export function withDiagnosis(verdict, diagnosis) {
  const d = diagnosis ? { id: diagnosis.id, name: diagnosis.name, slide: diagnosis.slide, explain: diagnosis.explain } : null;
  const others = d ? (verdict.matches ?? []).filter((m) => m.id !== d.id && m.name !== d.name).map((m) => m.name) : [];
  const message = d
    ? `Looks like a known mistake: ${d.name}.${d.slide ? ` Lecture: ${d.slide}.` : ''}${d.explain ? ` ${d.explain}` : ''}${others.length ? ` (On this scene it also looks like: ${others.join('; ')}.)` : ''} ${verdict.what}`
    : verdict.what;
  return { ...verdict, reason: d ? 'mistake' : verdict.reason === 'mistake' ? 'differs' : verdict.reason, diagnosis: d, message };
}

/**
 * Name mistakes across the scenes of one exercise: a mistake is named only where it is
 * consistent with every scene, that is where the student's picture matches that mistake's on
 * every scene (passing a scene where the mistake shows rules it out), and where it is told
 * apart from the untouched starter on a scene the student fails: a mistake that draws what the
 * starter draws wherever the student matches it is no evidence of that mistake. `verdicts` are
 * one exercise's, in scene order; `passMatches[k]` the ids of the mistakes whose picture passes
 * as the reference on scene k; `likeStarter[k]` those whose picture is the starter's there.
 * Returns the verdicts with each failing scene's diagnosis the best such match (or none).
 */
export function nameMistakes(verdicts, passMatches = [], likeStarter = []) {
  const consistent = (id) => verdicts.every((v, k) => (v.pass ? (passMatches[k] ?? []).includes(id) : (v.matches ?? []).some((m) => m.id === id)));
  const distinct = (id) => verdicts.some((v, k) => !v.pass && !(likeStarter[k] ?? []).includes(id) && (v.matches ?? []).some((m) => m.id === id));
  return verdicts.map((v) => {
    if (v.pass || !v.matches || v.asStarter || v.asBlank) return v;
    const best = v.matches.find((m) => consistent(m.id) && distinct(m.id)) ?? null;
    return withDiagnosis(v, best);
  });
}
