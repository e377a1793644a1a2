// Keyboard shortcuts for the common toggles. Keys typed into the panel's fields are theirs.
export const SHORTCUTS = Object.freeze([
  ['1', 'flat shading'],
  ['2', 'Gouraud shading'],
  ['3', 'Phong shading'],
  ['b', 'Phong / Blinn-Phong specular'],
  ['v', 'next view layout (side by side)'],
  ['d', 'difference map Gouraud vs Phong on / off'],
  ['m', 'light markers on / off'],
  ['g', 'generated GLSL on / off'],
  ['r', 'reset the camera'],
  ['s', 'save the canvas as PNG'],
  ['?', 'this help'],
]);

export function bindShortcuts(target, actions) {
  target.addEventListener('keydown', (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const tag = e.target?.tagName;
    if (tag === 'INPUT' || tag === 'SELECT' || tag === 'TEXTAREA') return;
    const act = {
      1: () => actions.mode('flat'), 2: () => actions.mode('gouraud'), 3: () => actions.mode('phong'),
      b: actions.toggleSpecular, v: actions.cycleLayout, d: actions.toggleDifference, m: actions.toggleMarkers,
      g: actions.toggleGlsl, r: actions.resetCamera, s: actions.screenshot, '?': actions.help, h: actions.help,
    }[e.key];
    if (act) {
      e.preventDefault();
      act();
    }
  });
}
