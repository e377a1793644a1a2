// The submission file the page downloads: one JSON holding the exercise's files, the form the
// batch grader reads as a SUBMISSION argument (src/grade/batch/read-submission.js readSubmission:
// { "files": { "<name>": "<text>" } }; the other keys are for people and are not read).
//
//   npm run grade -- --exercise diffuse diffuse-submission.json

/** The submission's JSON text for exercise `ex` and the student's `files`. */
export function submissionJson(ex, files, { score = null, max = null, now = new Date() } = {}) {
  const doc = {
    exercise: ex.id,
    title: ex.title,
    files: Object.fromEntries(ex.files.map((f) => [f, files[f] ?? ''])),
    grade: `npm run grade -- --exercise ${ex.id} ${ex.id}-submission.json`,
    page: score === null ? null : { score, max },
    saved: now.toISOString(),
  };
  return `${JSON.stringify(doc, null, 2)}\n`;
}

/** Offer `text` as a file download named `name` (a Blob link: nothing leaves the machine). */
export function download(name, text) {
  const url = URL.createObjectURL(new Blob([text], { type: 'application/json' }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.hidden = true;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}
