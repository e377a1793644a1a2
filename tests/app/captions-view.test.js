// The captions under the picture: one per pane, naming what it draws, or one for the
// difference map saying what its pixels measure.
import { describe, it, expect } from 'vitest';
import { captionList } from '../../src/app/captions-view.js';
import { VIEW_DEFAULTS } from '../../src/app/state.js';
import { readScene } from '../../src/scene/scene.js';

const state = (view) => ({ scene: readScene({ shading: 'phong' }), view: { ...VIEW_DEFAULTS, ...view } });

describe('captionList', () => {
  it('gives each pane of a split its own caption, left to right', () => {
    const list = captionList(state({ layout: 'flat | Gouraud | Phong' }), 'unused');
    expect(list.map((c) => c.label)).toEqual(['Flat', 'Gouraud', 'Phong']);
    for (const c of list) expect(c.name).toBe(`${c.label}:`);
  });

  it('gives the difference map one caption, saying what is measured and how to leave it', () => {
    const [c, ...rest] = captionList(state({ layout: 'flat | Gouraud', difference: 'Gouraud vs Phong' }), '|Gouraud − Phong|');
    expect(rest).toEqual([]);
    expect(c.label).toBe('Difference map: Gouraud vs Phong');
    expect(c.short).toBe('|Gouraud − Phong| per pixel, the largest of |ΔR|, |ΔG|, |ΔB|');
    expect(c.formula).toMatch(/the flat \| Gouraud layout returns when the map is off; d switches it off\)$/);
  });

  it('explains the exact reference only for the map against it', () => {
    const [c] = captionList(state({ difference: 'mode vs exact reference' }), '…');
    expect(c.short).toMatch(/\(exact: the lecture's equation on the true surface\)$/);
    expect(c.formula).toMatch(/\(d switches it off\)\. The exact reference is /);
  });
});
