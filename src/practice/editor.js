// The code editor: CodeMirror 6, GLSL highlighted by the legacy clike `shader` mode (through
// StreamLanguage) or JavaScript by lang-javascript, and the grader's messages as inline
// diagnostics at the student's own lines (src/grade/core/glsl-text.js maps the compiler's lines of the
// pasted program back to the file's). No autocompletion (Enter must always mean a new line) and
// Tab left to move the focus (keyboard users can leave the editor).
//
//   const ed = createEditor(parent, { text, language: 'glsl' | 'js', label, region, noteOf, onChange });
//   ed.text; ed.setText(t); ed.setMessages([{ line, column?, severity, message }]); ed.reveal(line);
//   ed.destroy();
import { EditorView, Decoration, WidgetType, keymap, lineNumbers, highlightActiveLineGutter, highlightSpecialChars, drawSelection, highlightActiveLine } from '@codemirror/view';
import { EditorState, StateField, RangeSetBuilder } from '@codemirror/state';
import { StreamLanguage, HighlightStyle, syntaxHighlighting, defaultHighlightStyle, bracketMatching, indentOnInput } from '@codemirror/language';
import { history, defaultKeymap, historyKeymap } from '@codemirror/commands';
import { lintGutter, setDiagnostics, lintKeymap } from '@codemirror/lint';
import { shader } from '@codemirror/legacy-modes/mode/clike';
import { javascript } from '@codemirror/lang-javascript';
import { findRegions } from '../grade/core/regions.js';

const glsl = StreamLanguage.define(shader);

const BACKGROUND = [0xfd, 0xfd, 0xfb];
const ACTIVE_LINE = [0xf1, 0xf4, 0xfa];

// WCAG's contrast ratio of two sRGB colours [r, g, b] (0-255).
function contrast(a, b) {
  const lum = ([r, g, b]) => {
    const f = (c) => { const x = c / 255; return x <= 0.03928 ? x / 12.92 : ((x + 0.055) / 1.055) ** 2.4; };
    return 0.2126 * f(r) + 0.7152 * f(g) + 0.0722 * f(b);
  };
  const [hi, lo] = [lum(a), lum(b)].sort((x, y) => y - x);
  return (hi + 0.05) / (lo + 0.05);
}

// CodeMirror's default colours, darkened where they are too light to read (WCAG AA, 4.5:1)
// on the editor's background and its active line: #085 for types, #e40, #f00.
function readable(color) {
  const m = /^#([0-9a-f]{3}|[0-9a-f]{6})$/i.exec(color ?? '');
  if (!m) return color;
  const h = m[1].length === 3 ? [...m[1]].map((c) => c + c).join('') : m[1];
  let rgb = [0, 2, 4].map((k) => parseInt(h.slice(k, k + 2), 16));
  while (Math.min(contrast(rgb, BACKGROUND), contrast(rgb, ACTIVE_LINE)) < 4.6) rgb = rgb.map((c) => Math.floor(c * 0.9));
  return `#${rgb.map((c) => c.toString(16).padStart(2, '0')).join('')}`;
}
const highlightStyle = HighlightStyle.define(defaultHighlightStyle.specs.map((spec) => ({ ...spec, color: readable(spec.color) })));

const theme = EditorView.theme({
  '&': { fontSize: '13px', backgroundColor: '#fdfdfb', color: '#1a1a1a', border: '1px solid #556', borderRadius: '4px' },
  '&.cm-focused': { outline: '2px solid #6cf', outlineOffset: '1px' },
  '.cm-scroller': { fontFamily: 'ui-monospace, SFMono-Regular, Menlo, Consolas, monospace', lineHeight: '1.45' },
  '.cm-content': { caretColor: '#000' },
  '.cm-gutters': { backgroundColor: '#eeeeea', color: '#444', borderRight: '1px solid #ccc' },
  '.cm-activeLine': { backgroundColor: '#f1f4fa' }, // ACTIVE_LINE
  '.cm-activeLineGutter': { backgroundColor: '#dde4f0' },
  '.cm-diagnostic': { whiteSpace: 'pre-wrap' },
  '.cm-other-region': { boxShadow: 'inset 4px 0 #9aa0ad' },
  '.cm-other-note': { display: 'inline-block', marginLeft: '1em', padding: '0 6px', borderRadius: '3px', backgroundColor: '#e4e6ec', color: '#333', fontFamily: 'system-ui, sans-serif', fontSize: '12px' },
});

class Note extends WidgetType {
  constructor(text) { super(); this.text = text; }
  eq(other) { return other.text === this.text; }
  toDOM() {
    const span = document.createElement('span');
    span.className = 'cm-other-note';
    span.textContent = this.text;
    return span;
  }
}

// Other exercises' regions in the file (their stubs hold TODOs too): a bar beside their lines
// and, on the first marker of each, `noteOf(id)`, what it is here. Read again as the text changes.
function otherRegions(own, noteOf) {
  const build = (state) => {
    let regions;
    try { regions = findRegions(state.doc.toString()); } catch { return Decoration.none; }
    const b = new RangeSetBuilder();
    const noted = new Set();
    for (const r of regions) {
      if (r.id === own) continue;
      for (let k = r.begin; k <= r.end; k++) {
        const line = state.doc.line(k + 1);
        b.add(line.from, line.from, Decoration.line({ class: 'cm-other-region' }));
        if (k === r.begin && !noted.has(r.id)) b.add(line.to, line.to, Decoration.widget({ widget: new Note(noteOf(r.id)), side: 1 }));
      }
      noted.add(r.id);
    }
    return b.finish();
  };
  return StateField.define({ create: build, update: (deco, tr) => (tr.docChanged ? build(tr.state) : deco), provide: (f) => EditorView.decorations.from(f) });
}

export function createEditor(parent, { text, language = 'glsl', label = 'code', region = null, noteOf = null, onChange }) {
  let silent = false;
  const view = new EditorView({
    parent,
    state: EditorState.create({
      doc: text,
      extensions: [
        lineNumbers(), highlightActiveLineGutter(), highlightSpecialChars(), history(), drawSelection(),
        indentOnInput(), bracketMatching(), highlightActiveLine(), lintGutter(),
        syntaxHighlighting(highlightStyle),
        language === 'js' ? javascript() : glsl,
        keymap.of([...defaultKeymap, ...historyKeymap, ...lintKeymap]),
        theme,
        EditorView.lineWrapping,
        region && noteOf ? otherRegions(region, noteOf) : [],
        // tabindex: the text is a Tab stop of its own, and the scroller around it (the editor is
        // a window's height at most) has a focusable child, as axe's scrollable-region rule asks.
        EditorView.contentAttributes.of({ 'aria-label': label, tabindex: '0' }),
        EditorView.updateListener.of((u) => { if (u.docChanged && !silent) onChange?.(u.state.doc.toString()); }),
      ],
    }),
  });
  return {
    view,
    get text() { return view.state.doc.toString(); },
    /** Replace the whole text (reset, another exercise): no change event. */
    setText(t) {
      silent = true;
      view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: t } });
      silent = false;
    },
    /**
     * Show messages as diagnostics: [{ line (1-based, or null: the top of the file), column
     * (1-based, optional: the mark starts there), severity, message }]. Lines past the end go
     * on the last line, columns past the end at its end.
     */
    setMessages(messages) {
      const doc = view.state.doc;
      const diagnostics = messages.map((m) => {
        const line = doc.line(Math.min(Math.max(m.line ?? 1, 1), doc.lines));
        const from = m.column ? line.from + Math.min(m.column - 1, line.length) : line.from + (line.text.length - line.text.trimStart().length);
        const to = m.column ? Math.min(from + 1, line.to) : line.to;
        return { from, to: Math.max(to, from), severity: m.severity === 'warning' ? 'warning' : 'error', message: m.message };
      });
      view.dispatch(setDiagnostics(view.state, diagnostics));
    },
    /**
     * The cursor at the start of `line` (1-based), near the top of the editor's own scroller
     * (a few lines of context above it), so the page above the editor stays where it is.
     */
    reveal(lineNumber) {
      const line = view.state.doc.line(Math.min(Math.max(lineNumber, 1), view.state.doc.lines));
      view.dispatch({ selection: { anchor: line.from } });
      // The editor's own scroller only: scrollIntoView would scroll the page as well.
      view.requestMeasure({ read: () => view.lineBlockAt(line.from).top, write: (top) => { view.scrollDOM.scrollTop = Math.max(0, top - 60); } });
    },
    focus() { view.focus(); },
    destroy() { view.destroy(); },
  };
}
