// The overlays as state: which one Escape closes is a function of the view alone (the old
// handler read the message's and Auto's boxes from the DOM), and messages are taken back only
// by what showed them.
import { describe, it, expect } from 'vitest';
import { escapeChange, messageShown, messageHidden, formulasToggled, metaFor, UI_META } from '../../src/app/ui-state.js';
import { VIEW_DEFAULTS } from '../../src/app/state.js';

// Every overlay open at once, topmost first as the page stacks them.
const ALL_OPEN = {
  help: true, message: { title: 'Cannot load x', text: 'x: line 1', from: 'mesh' }, chrome: false,
  probe: { pane: 0, u: 0.5, v: 0.5 }, formulas: true, autoResult: 'Auto: …', panelOpen: true,
};

describe('escapeChange', () => {
  it('closes the topmost overlay, one per press, in the page\'s order', () => {
    let view = { ...VIEW_DEFAULTS, ...ALL_OPEN };
    const closed = [];
    for (let patch; (patch = escapeChange(view, { narrow: true })) !== null;) {
      closed.push(patch);
      view = { ...view, ...patch };
    }
    expect(closed).toEqual([{ help: false }, { message: null }, { chrome: true }, { probe: null }, { formulas: false }, { autoResult: null }, { panelOpen: false }]);
  });

  it('leaves the drawer open on a wide screen, where it does not cover the picture', () => {
    expect(escapeChange({ ...VIEW_DEFAULTS, panelOpen: true }, { narrow: false })).toBe(null);
    expect(escapeChange({ ...VIEW_DEFAULTS, panelOpen: true }, { narrow: true })).toEqual({ panelOpen: false });
  });

  it('has nothing to close in the default view on a wide screen', () => {
    expect(escapeChange(VIEW_DEFAULTS)).toBe(null);
  });
});

describe('messages', () => {
  it('keep the error\'s text, or a string\'s, and who showed them', () => {
    expect(messageShown('Cannot load teapot', new Error('no such model'), 'mesh')).toEqual({ message: { title: 'Cannot load teapot', text: 'no such model', from: 'mesh' } });
    expect(messageShown('Bad', 'plain words').message.text).toBe('plain words');
    expect(messageShown('Title only').message).toEqual({ title: 'Title only', text: '', from: null });
  });

  it('are taken back only by what showed them, or by anyone when dismissed', () => {
    const view = { ...VIEW_DEFAULTS, ...messageShown('This link holds a scene that cannot be read', new Error('bad'), null) };
    expect(messageHidden(view, 'mesh')).toBe(null); // a mesh that loads keeps a bad link's message
    expect(messageHidden(view, null)).toEqual({ message: null });
    expect(messageHidden(view, undefined)).toEqual({ message: null });
    expect(messageHidden(VIEW_DEFAULTS, undefined)).toBe(null); // nothing shown: no commit
  });
});

describe('the UI commits', () => {
  it('are marked for the picture and the link to skip when they change only what is around the picture', () => {
    expect(metaFor({ message: null })).toBe(UI_META);
    expect(metaFor({ autoResult: null, notice: null })).toBe(UI_META);
    expect(metaFor({ probe: null })).toEqual({});
    expect(metaFor({ help: false })).toEqual({});
  });

  it('open the panel with the formulas, and close the formulas alone', () => {
    expect(formulasToggled({ formulas: false, panelOpen: false })).toEqual({ formulas: true, panelOpen: true });
    expect(formulasToggled({ formulas: true, panelOpen: true })).toEqual({ formulas: false });
  });
});
