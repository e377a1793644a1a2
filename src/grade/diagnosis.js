// Naming a known mistake, for pictures (images.js) and for a JS exercise's numbers (values.js)
// alike. A verdict that failed carries `matches`, the mistakes whose output the student's
// matches on that scene (or case), and `what`, the description of where it is wrong; the
// diagnosis is the best match that is consistent with every scene of the exercise.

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
 * every scene (passing a scene where the mistake shows rules it out). `verdicts` are one
 * exercise's, in scene order; returns them with each failing scene's diagnosis the best
 * consistent match (or none).
 */
export function nameMistakes(verdicts, passMatches = []) {
  // A passing scene has no `matches`; there, a mistake is consistent if its picture is the
  // reference's too (passMatches[k]: the ids whose picture passes as the reference on scene k).
  const consistent = (id) => verdicts.every((v, k) => (v.pass ? (passMatches[k] ?? []).includes(id) : (v.matches ?? []).some((m) => m.id === id)));
  return verdicts.map((v) => {
    if (v.pass || !v.matches) return v;
    const best = v.matches.find((m) => consistent(m.id)) ?? null;
    return withDiagnosis(v, best);
  });
}

