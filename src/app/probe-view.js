// The probe's box: the numbers of the probed pixel, read after each frame, and its anchor (the
// surface point it read, kept in the state) that lets it follow that point when only the
// canvas's size changes. DOM and the store; the reading itself is views.js probeOf.
import { probeOf, probeAnchor, probeRayPoint, probeText } from './views.js';
import { UI_META } from './ui-state.js';

// What the anchor was read under: when only the canvas's size changed since (the tap opened the
// controls, the window was resized), the probe moves to where its point is now instead of
// reading whatever now lies under its old (u, v).
const anchorKey = (st, size) => JSON.stringify([st.view.probe, st.view.layout, st.view.difference, st.scene.camera, size.width, size.height]);
const sameAnchor = (a, b) => JSON.stringify(a) === JSON.stringify(b);

export function createProbeView({ store, meshes, picture, box, text }) {
  let result = null;

  function commitAnchor(anchor) {
    if (!sameAnchor(anchor, store.state.view.probeAnchor)) store.commit({ view: { probeAnchor: anchor } }, UI_META);
  }

  /** After a resize: the probe on the point it read, if nothing but the size changed since. */
  function keepOnPoint(size) {
    const st = store.state, a = st.view.probeAnchor;
    if (!st.view.probe || !a?.point) return;
    if (anchorKey(st, a.size) !== a.key) return; // the probe, camera or layout changed too: it reads its pixel
    const moved = probeAnchor(st, size, st.view.probe.pane, a.point);
    if (moved) store.commit({ view: { probe: moved } }, { source: 'probe' });
  }

  /** Read the probed pixel of the picture as drawn now, and show its numbers. */
  function refresh() {
    const st = store.state;
    box.hidden = !st.view.probe;
    if (!st.view.probe) { result = null; commitAnchor(null); return; }
    try {
      const size = picture.size;
      const p = probeOf(st, meshes.current, size);
      result = p?.result ?? null;
      commitAnchor({ key: anchorKey(st, size), size, point: result?.point ? [...result.point] : probeRayPoint(st, size) });
      text.textContent = st.view.difference !== 'off' ? 'The probe reads the shaded picture: switch the difference map off to probe.' : probeText(st, p);
    } catch (err) {
      text.textContent = `The probe failed here: ${err.message}`;
    }
  }

  /**
   * A tap or click probes: read the point under it at the picture's present size first, then
   * open the controls where the numbers are (the picture may shrink; the probe follows its point).
   */
  function open(probe) {
    store.commit({ view: { probe } }, { source: 'probe' });
    refresh();
    if (!store.state.view.panelOpen) store.commit({ view: { panelOpen: true } }, { source: 'probe' });
    box.scrollTop = 0;
  }

  return { refresh, keepOnPoint, open, get result() { return result; } };
}
