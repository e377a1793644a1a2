// The panel's mirror is copied into in place: lil-gui's controllers hold references to its
// objects and arrays, so those must survive a copy while their values change.
import { describe, it, expect } from 'vitest';
import { assignInto, showNote } from '../../src/app/panel-model.js';

describe('assignInto', () => {
  it('keeps the objects and same-length arrays it has, with the new values in them', () => {
    const target = { camera: { eye: [0, 0, 5], at: [0, 0, 0] }, lights: [{ type: 'point', position: [1, 2, 3] }] };
    const eye = target.camera.eye, light = target.lights[0], position = light.position;
    assignInto(target, { camera: { eye: [1, 2, 3], at: [0, 0, 0] }, lights: [{ type: 'point', position: [4, 5, 6] }] });
    expect(target.camera.eye).toBe(eye);
    expect(eye).toEqual([1, 2, 3]);
    expect(target.lights[0]).toBe(light);
    expect(position).toEqual([4, 5, 6]);
    expect(light.position).toBe(position);
  });

  it('replaces an array whose length changed, drops keys the source lacks, and never shares the source\'s objects', () => {
    const target = { lights: [{ Id: [1, 1, 1] }], probe: { pane: 0, u: 0.5, v: 0.5 } };
    const lights = target.lights;
    const source = { lights: [{ Id: [1, 0, 0] }, { Id: [0, 1, 0] }], message: { title: 't' } };
    assignInto(target, source);
    expect(target.lights).not.toBe(lights);
    expect(target.lights).toEqual(source.lights);
    expect(target.lights[1]).not.toBe(source.lights[1]);
    expect(target.message).not.toBe(source.message);
    expect('probe' in target).toBe(false);
    source.lights[1].Id[0] = 9;
    expect(target.lights[1].Id[0]).toBe(0);
  });
});

describe('showNote', () => {
  it('hides an empty note and writes the text only when it changed', () => {
    let writes = 0, text = '';
    const el = { hidden: false, get textContent() { return text; }, set textContent(t) { writes += 1; text = t; } };
    showNote(el, '');
    expect([el.hidden, writes]).toEqual([true, 0]);
    showNote(el, 'The split draws its own modes.');
    showNote(el, 'The split draws its own modes.');
    expect([el.hidden, writes, text]).toEqual([false, 1, 'The split draws its own modes.']);
  });
});
