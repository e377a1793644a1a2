// The buttons and captions that open and close the page's overlays (the message, the probe, the
// formulas, Auto's table, the help, the drawer, picture-only mode), each a commit of ui-state.js,
// and the help's focus: taken when it opens, given back when it closes.
import { messageShown, messageHidden, formulasToggled, UI_META } from './ui-state.js';

const NOTICE_MS = 2500;

export function bindOverlayControls({ store, canvas, $ }) {
  const view = (patch, meta) => store.commit({ view: patch }, meta);
  const showMessage = (title, err, from = null) => view(messageShown(title, err, from), UI_META);
  /** Hide the message: any message (the user dismissed it), or only one that `from` showed. */
  const hideMessage = (from) => { const patch = messageHidden(store.state.view, from); if (patch) view(patch, UI_META); };

  // What only the status region said (zoom limits), shown for a moment beside the stats too.
  let noticeTimer = 0;
  function notice(text) {
    $('status').textContent = text;
    view({ notice: text }, UI_META);
    clearTimeout(noticeTimer);
    noticeTimer = setTimeout(() => view({ notice: null }, UI_META), NOTICE_MS);
  }

  // The whole formulas: a click on a caption (or Enter on it), the Formulas button; they are in
  // the panel, which opens for them.
  const toggleFormulas = () => {
    view(formulasToggled(store.state.view));
    if (store.state.view.formulas) $('formulas').scrollIntoView({ block: 'nearest' });
  };
  $('captions').addEventListener('click', (e) => { if (e.target.closest('.pane-caption')) toggleFormulas(); });
  $('captions').addEventListener('keydown', (e) => {
    if ((e.key === 'Enter' || e.key === ' ') && e.target.closest('.pane-caption')) { e.preventDefault(); toggleFormulas(); }
  });
  $('formulas-toggle').addEventListener('click', toggleFormulas);
  $('formulas-close').addEventListener('click', () => view({ formulas: false }));
  $('message-close').addEventListener('click', () => hideMessage());
  $('probe-close').addEventListener('click', () => view({ probe: null }));
  $('auto-close').addEventListener('click', () => view({ autoResult: null }, UI_META));
  $('help-close').addEventListener('click', () => view({ help: false }));
  $('panel-toggle').addEventListener('click', () => view({ panelOpen: !store.state.view.panelOpen }));
  $('chrome-hint').addEventListener('click', () => view({ chrome: true }));

  // The ? list takes the focus when it opens (its rows scroll with the keys) and gives it back
  // where it was when it closes, unless the user has put it elsewhere meanwhile.
  let focusBeforeHelp = null;
  /** Move the focus for a change of view.help; call before the help is shown or hidden. */
  function helpFocus(state, previous) {
    if (!previous || state.view.help === previous.view.help) return () => {};
    const helpHadFocus = $('help').contains(document.activeElement);
    return () => {
      if (state.view.help) {
        focusBeforeHelp = document.activeElement;
        $('help').focus();
      } else {
        if (helpHadFocus || document.activeElement === document.body) (focusBeforeHelp?.isConnected ? focusBeforeHelp : canvas).focus();
        focusBeforeHelp = null;
      }
    };
  }

  return { showMessage, hideMessage, notice, helpFocus };
}
