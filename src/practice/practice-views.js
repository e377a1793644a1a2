// The page's views, made with the DOM's own calls (textContent, never innerHTML: an exercise's
// text is the lab's, but a verdict quotes the student's compiler log and their JS errors).
//
//   renderList(nav, exercises, onPick)         the exercises in lecture order
//   markScore(nav, id, { score, max } | null)  an exercise's last score in the list
//   renderText(section, ex)                    title, lecture section, task, hints
//   renderResults(section, ex, graded, shown)  the score, and per scene its pictures and verdict
import { differenceImage } from '../grade/core/grade-images.js';
import { roundPoints } from '../grade/core/points.js';

const el = (tag, attrs = {}, ...children) => {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === null || v === undefined || v === false) continue;
    if (k === 'class') e.className = v;
    else if (k === 'text') e.textContent = v;
    else if (k.startsWith('data-') || k.startsWith('aria-') || k === 'role' || k === 'id' || k === 'href' || k === 'type' || k === 'tabindex') e.setAttribute(k, v === true ? '' : String(v));
    else e[k] = v;
  }
  e.append(...children.filter((c) => c !== null && c !== undefined && c !== false));
  return e;
};

export function renderList(nav, exercises, onPick) {
  const list = el('ol', { class: 'exercise-list' });
  exercises.forEach((ex, k) => {
    const a = el('a', { href: `#${ex.id}`, 'data-id': ex.id, class: 'exercise-link' },
      el('span', { class: 'n', text: `${k + 1}.` }), ' ', el('span', { class: 'title', text: ex.title }),
      el('span', { class: 'kind', text: ex.kind === 'js' ? ' JS' : ' GLSL' }), el('span', { class: 'progress' }));
    a.addEventListener('click', (e) => {
      if (e.button !== 0 || e.metaKey || e.ctrlKey || e.shiftKey) return;
      e.preventDefault();
      onPick(ex.id, e);
    });
    list.append(el('li', {}, a));
  });
  nav.replaceChildren(el('h2', { class: 'visually-hidden', text: 'Exercises' }), list);
}

export function markScore(nav, id, result) {
  const span = nav.querySelector(`a.exercise-link[data-id="${CSS.escape(id)}"] .progress`);
  if (!span) return;
  const full = result && result.score >= result.max;
  span.textContent = result ? ` ${full ? '✓ ' : ''}${result.score}/${result.max}` : '';
  span.classList.toggle('full', Boolean(full));
}

export function markCurrent(nav, id) {
  for (const a of nav.querySelectorAll('a.exercise-link')) {
    if (a.dataset.id !== id) { a.removeAttribute('aria-current'); continue; }
    a.setAttribute('aria-current', 'page');
    // On a phone the list is a strip that scrolls sideways: the current exercise in it, in view
    // (scrollLeft, not scrollIntoView, which would scroll the page too).
    const list = a.closest('.exercise-list');
    const li = a.parentElement;
    if (list && list.scrollWidth > list.clientWidth) list.scrollLeft = Math.max(0, li.offsetLeft - list.offsetLeft - 24);
  }
}

export function renderText(section, ex) {
  const hints = ex.hints.length
    ? el('details', { class: 'hints' }, el('summary', { text: `Hints (${ex.hints.length})` }), el('ul', {}, ...ex.hints.map((h) => el('li', { text: h }))))
    : null;
  const graded = ex.kind === 'glsl'
    ? `Graded on ${ex.scenes.length} scene${ex.scenes.length === 1 ? '' : 's'}, ${ex.points} points; you write ${ex.files.join(', ')}.`
    : `Graded on ${ex.cases.length} case${ex.cases.length === 1 ? '' : 's'} against the lab's ${ex.fn.name}, ${ex.points} points; you write ${ex.files.join(', ')}.`;
  section.replaceChildren(
    el('h2', { id: 'exercise-title', text: ex.title }),
    el('p', { class: 'lecture' }, el('span', { class: 'label', text: 'Lecture: ' }), ex.lecture),
    el('p', { class: 'task', text: ex.task }),
    el('p', { class: 'graded', text: graded }),
    hints,
  );
}

function paint(canvas, image) {
  canvas.width = image.width;
  canvas.height = image.height;
  const ctx = canvas.getContext('2d');
  ctx.putImageData(new ImageData(new Uint8ClampedArray(image.data.buffer, image.data.byteOffset, image.width * image.height * 4).slice(), image.width, image.height), 0, 0);
}

function picture(label, image, description) {
  const canvas = el('canvas', { role: 'img', 'aria-label': description });
  if (image) paint(canvas, image);
  return el('figure', { class: 'picture' }, canvas, el('figcaption', { text: label }));
}

function verdictBody(v) {
  if (v.diagnosis) {
    const d = v.diagnosis;
    return [
      el('p', { class: 'mistake' }, el('strong', { text: `Looks like a known mistake: ${d.name}.` })),
      d.slide ? el('p', { class: 'slide' }, el('span', { class: 'label', text: 'Lecture: ' }), d.slide) : null,
      d.explain ? el('p', { class: 'explain', text: d.explain }) : null,
      v.what ? el('p', { class: 'where', text: v.what }) : null,
    ];
  }
  return [el('p', { class: 'message', text: v.message ?? '' })];
}

const fmt = (x) => String(roundPoints(x));

/**
 * The results: `graded` is the latest verdict ({ drawn, reason, message, tests, total }),
 * `shown` the latest that drew pictures (the same when the text compiles; the last version that
 * compiled when it does not, its pictures shown dimmed under the current verdict: the badges
 * and scores on every card are the current version's, as the summary's are).
 */
export function renderResults(section, ex, graded, shown) {
  const { score, max } = graded.total;
  const pass = graded.tests.every((t) => t.pass);
  const stale = Boolean(shown && shown !== graded && shown.tests.some((t) => t.image));
  // Why it is not full: the whole file's reason (does not compile, time limit), or the first failing scene's.
  const reason = graded.reason ?? (pass ? 'pass' : graded.tests.find((t) => !t.pass).verdict.reason);
  const summary = el('div', { id: 'summary', class: `summary ${pass ? 'pass' : 'fail'}`, 'data-score': score, 'data-max': max, 'data-reason': reason },
    el('p', { class: 'total' }, el('span', { class: 'badge', text: pass ? 'Pass' : 'Not yet' }), ` ${fmt(score)} / ${fmt(max)} points`));
  if (!graded.drawn && graded.message) {
    const title = { compile: 'Does not compile', rejected: 'Not accepted', refused: 'Not accepted', timeout: 'Time limit', memory: 'Memory limit', threw: 'Does not run', crash: 'Does not run' }[graded.reason] ?? 'Not graded';
    summary.append(el('p', { class: 'failure-title' }, el('strong', { text: `${title}:` })), el('pre', { class: 'failure', text: graded.message }));
    if (stale) summary.append(el('p', { class: 'note', text: `The pictures below are your last version that drew (${fmt(shown.total.score)} / ${fmt(shown.total.max)}).` }));
  }
  // Each card's badge and score are the current version's, as the summary's are; when that
  // version did not draw, the pictures are the last version's that did, dimmed and said so.
  const cards = graded.tests.map((live, k) => {
    const drawn = stale ? shown.tests[k] : live;
    const why = ex.kind === 'glsl' ? ex.scenes[k].why : ex.cases[k].why;
    const v = live.verdict;
    const head = el('h3', {}, el('span', { class: 'name', text: live.name }), ' ',
      el('span', { class: 'badge', text: live.pass ? 'Pass' : 'Fail' }), ' ',
      el('span', { class: 'score', text: `${fmt(live.score)} / ${fmt(live.max)}` }));
    const pictures = drawn?.image
      ? el('div', { class: 'pictures' },
        picture(stale ? `Yours (last that drew: ${fmt(drawn.score)} / ${fmt(drawn.max)})` : 'Yours', drawn.image, `your picture of the scene "${live.name}"`),
        picture('Reference', drawn.reference, `the reference picture of the scene "${live.name}" (the lab's shaders)`),
        picture('Difference', differenceImage(drawn.image, drawn.reference, { tolerance: ex.tolerance }), `the difference map of the scene "${live.name}": black where right, red to yellow to white as the error grows, blue where one picture covers a pixel the other does not`))
      : null;
    return el('article', { class: `scene ${live.pass ? 'pass' : 'fail'}${stale ? ' stale' : ''}`, 'data-scene': k, 'data-pass': String(live.pass), 'data-mistake': v.diagnosis?.id ?? null, 'aria-label': `scene ${live.name}` },
      head, why ? el('p', { class: 'why', text: why }) : null, pictures,
      el('div', { class: 'verdict' }, ...(stale ? [el('p', { class: 'message', text: 'Not drawn for the text now in the editor (see above).' })] : verdictBody(v))));
  });
  const legend = ex.kind === 'glsl' ? el('p', { class: 'legend', text: 'Difference map: black where right (grey: the surface, within tolerance), red → yellow → white as the error grows to 64/255, blue where only one picture covers the pixel.' }) : null;
  // replaceChildren writes a null as the text "null": only what there is.
  section.replaceChildren(...[el('h2', { class: 'visually-hidden', text: 'Results' }), summary, ...cards, legend].filter(Boolean));
}

export function renderPending(section, text) {
  section.replaceChildren(el('h2', { class: 'visually-hidden', text: 'Results' }), el('p', { class: 'pending', text }));
}

export { el };
