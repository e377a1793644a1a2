// The shortcuts act wherever the focus is, but not in a field that takes text, and never with a
// modifier (Ctrl+S stays the browser's); Escape acts even in a text field.
import { describe, it, expect } from 'vitest';
import { bindShortcuts, SHORTCUTS } from '../../src/app/shortcuts.js';

function setup() {
  let listener = null, capture = null;
  const target = { addEventListener: (type, fn, useCapture) => { expect(type).toBe('keydown'); listener = fn; capture = useCapture; } };
  const calls = [];
  const esc = { closes: false };
  const names = ['mode', 'toggleSpecular', 'cycleLayout', 'toggleDifference', 'toggleMarkers', 'cycleWireframe', 'toggleGlsl', 'togglePanel', 'toggleChrome', 'resetCamera', 'screenshot', 'help'];
  const actions = Object.fromEntries(names.map((n) => [n, (...a) => calls.push([n, ...a])]));
  actions.escape = () => { calls.push(['escape']); return esc.closes; };
  bindShortcuts(target, actions);
  const press = (key, target = { tagName: 'CANVAS' }, mods = {}) => {
    const e = { key, target, ...mods, prevented: false, preventDefault() { this.prevented = true; } };
    listener(e);
    return e;
  };
  return { press, calls, esc, capture: () => capture };
}

describe('bindShortcuts', () => {
  it('listens in the capture phase (lil-gui stops keys from bubbling out of the panel)', () => {
    expect(setup().capture()).toBe(true);
  });

  it('maps the keys the help lists to their actions, and keeps the key from the page', () => {
    const { press, calls } = setup();
    for (const key of ['1', '2', '3', 'b', 'v', 'd', 'm', 'w', 'g', 'c', 'f', 'r', 's', '?', 'h']) expect(press(key).prevented, key).toBe(true);
    expect(calls.map((c) => c.join(' '))).toEqual(['mode flat', 'mode gouraud', 'mode phong', 'toggleSpecular', 'cycleLayout', 'toggleDifference', 'toggleMarkers', 'cycleWireframe', 'toggleGlsl', 'togglePanel', 'toggleChrome', 'resetCamera', 'screenshot', 'help', 'help']);
    const listed = SHORTCUTS.map(([k]) => k);
    for (const key of ['1', '2', '3', 'b', 'v', 'd', 'm', 'w', 'g', 'c', 'f', 'r', 's', '?', 'Esc']) expect(listed).toContain(key);
    expect(press('x').prevented).toBe(false);
  });

  it('leaves keys to a field that takes text, not to a checkbox or a menu', () => {
    const { press, calls } = setup();
    for (const el of [{ tagName: 'INPUT', type: 'number' }, { tagName: 'INPUT', type: '' }, { tagName: 'INPUT', type: 'TEXT' }, { tagName: 'TEXTAREA' }, { tagName: 'DIV', isContentEditable: true }]) press('1', el);
    expect(calls).toEqual([]);
    press('1', { tagName: 'INPUT', type: 'checkbox' });
    press('2', { tagName: 'SELECT' });
    press('3', null);
    expect(calls.map((c) => c[1])).toEqual(['flat', 'gouraud', 'phong']);
  });

  it('ignores keys with a modifier, and gives Escape to escape() even in a text field', () => {
    const { press, calls, esc } = setup();
    press('s', { tagName: 'CANVAS' }, { ctrlKey: true });
    press('r', { tagName: 'CANVAS' }, { metaKey: true });
    press('1', { tagName: 'CANVAS' }, { altKey: true });
    expect(calls).toEqual([]);
    esc.closes = true;
    expect(press('Escape', { tagName: 'INPUT', type: 'text' }).prevented).toBe(true);
    esc.closes = false;
    expect(press('Escape').prevented).toBe(false); // nothing to close: the key stays the browser's
    expect(calls).toEqual([['escape'], ['escape']]);
  });
});
