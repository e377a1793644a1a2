// Keyboard shortcuts: they act wherever the focus is, except in a field that takes text (a
// number or colour typed into the panel keeps its keys). Escape closes the topmost overlay.
export const SHORTCUTS = Object.freeze([
  ['1', 'flat shading'],
  ['2', 'Gouraud shading'],
  ['3', 'Phong shading'],
  ['b', 'Phong / Blinn-Phong specular'],
  ['v', 'next view layout (side by side)'],
  ['d', 'difference map on / off (the one chosen last; Gouraud vs Phong at first)'],
  ['m', 'light markers on / off'],
  ['w', 'wireframe: off, edges, edges + vertices'],
  ['g', 'generated GLSL on / off'],
  ['c', 'controls panel open / closed'],
  ['f', 'picture only (for projecting) on / off'],
  ['r', 'reset the camera'],
  ['s', 'save the canvas as PNG'],
  ['?', 'this help'],
  ['Esc', 'close the topmost overlay'],
  ['← → ↑ ↓', 'orbit (on the picture; Shift: faster)'],
  ['+ −', 'zoom (on the picture)'],
]);

const TEXT_INPUTS = new Set(['text', 'number', 'search', 'email', 'password', 'url', 'tel']);

/** Does typing into `el` produce text (so its keys are not shortcuts)? */
function takesText(el) {
  if (!el) return false;
  if (el.isContentEditable) return true;
  if (el.tagName === 'TEXTAREA') return true;
  return el.tagName === 'INPUT' && TEXT_INPUTS.has((el.type || 'text').toLowerCase());
}

// Heard in the capture phase: lil-gui stops every key event inside its panel from bubbling
// (so a page's shortcuts do not fire while one types there), which silenced the shortcuts after
// any click on a checkbox or a menu of the panel.
export function bindShortcuts(target, actions) {
  target.addEventListener('keydown', (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    if (e.key === 'Escape') {
      if (actions.escape()) e.preventDefault();
      return;
    }
    if (takesText(e.target)) return;
    const act = {
      1: () => actions.mode('flat'), 2: () => actions.mode('gouraud'), 3: () => actions.mode('phong'),
      b: actions.toggleSpecular, v: actions.cycleLayout, d: actions.toggleDifference, m: actions.toggleMarkers,
      w: actions.cycleWireframe, g: actions.toggleGlsl, c: actions.togglePanel, f: actions.toggleChrome,
      r: actions.resetCamera, s: actions.screenshot, '?': actions.help, h: actions.help,
    }[e.key];
    if (act) {
      e.preventDefault(); // also keeps a focused <select> from jumping to an option by its letter
      act();
    }
  }, true);
}
