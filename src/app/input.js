// Pointer and keyboard input on the picture, as commits of new cameras: one finger or the mouse
// drags to orbit, two fingers pinch to zoom and move together to pan (the right button or
// Shift-drag pans with a mouse), the wheel zooms, a tap or click that does not move probes the
// pixel. On the focused canvas the arrows orbit and + / − zoom. Zoom stops just outside the
// mesh's bounding sphere and at 20 times its radius (navigate.js).
import { orbitCamera, zoomCamera, panCamera, worldBounds } from './navigate.js';
import { paneRect } from './state.js';

const TAP_SLOP = 4;          // px a tap may move
const ORBIT_PER_PX = 0.01;   // radians per CSS pixel
const KEY_ORBIT = (5 * Math.PI) / 180;

export function bindInput({ canvas, store, meshes, panesCount, onProbe, onLimit }) {
  const pointers = new Map();
  let gesture = null;
  let gestures = 0;

  const bounds = () => {
    const mesh = meshes.current;
    return mesh ? worldBounds(mesh.bounds, store.state.scene.transform) : { center: store.state.scene.camera.at, radius: 1 };
  };
  const setCamera = (camera, source) => store.commit({ scene: { camera } }, { source });
  const zoomBy = (factor, source) => {
    const { camera, limit } = zoomCamera(store.state.scene.camera, factor, bounds());
    setCamera(camera, source);
    if (limit) onLimit?.(limit);
  };

  const mid = () => { const [a, b] = [...pointers.values()]; return { x: (a.x + b.x) / 2, y: (a.y + b.y) / 2, d: Math.hypot(a.x - b.x, a.y - b.y) }; };

  canvas.addEventListener('pointerdown', (e) => {
    canvas.setPointerCapture(e.pointerId);
    pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
    if (pointers.size === 1) {
      gestures++;
      gesture = { kind: e.button === 2 || e.shiftKey ? 'pan' : 'orbit', x0: e.clientX, y0: e.clientY, moved: false, id: gestures };
    } else if (pointers.size === 2) {
      const m = mid();
      gesture = { kind: 'pinch', ...m, moved: true, id: gesture?.id ?? ++gestures };
    }
  });
  canvas.addEventListener('pointermove', (e) => {
    const p = pointers.get(e.pointerId);
    if (!p || !gesture) return;
    const dx = e.clientX - p.x, dy = e.clientY - p.y;
    p.x = e.clientX; p.y = e.clientY;
    const source = `gesture${gesture.id}`;
    if (gesture.kind === 'pinch') {
      if (pointers.size < 2) return;
      const m = mid();
      const cam0 = store.state.scene.camera;
      // Fingers apart: closer. The midpoint's move pans the camera with it.
      const panned = panCamera(cam0, m.x - gesture.x, m.y - gesture.y, canvas.clientHeight);
      store.commit({ scene: { camera: panned } }, { source });
      if (m.d > 0 && gesture.d > 0) zoomBy(gesture.d / m.d, source);
      Object.assign(gesture, m);
      return;
    }
    if (!gesture.moved && Math.hypot(e.clientX - gesture.x0, e.clientY - gesture.y0) < TAP_SLOP) return;
    gesture.moved = true;
    const cam = store.state.scene.camera;
    if (gesture.kind === 'pan') setCamera(panCamera(cam, dx, dy, canvas.clientHeight), source);
    else setCamera(orbitCamera(cam, -dx * ORBIT_PER_PX, dy * ORBIT_PER_PX), source);
  });
  const end = (e, cancelled) => {
    if (!pointers.has(e.pointerId)) return;
    pointers.delete(e.pointerId);
    if (!cancelled && gesture && !gesture.moved && pointers.size === 0) {
      // A click that did not move is a probe, not an orbit.
      const r = canvas.getBoundingClientRect();
      const n = panesCount();
      const x = e.clientX - r.left, y = e.clientY - r.top;
      const k = Math.min(n - 1, Math.max(0, Math.floor((x / r.width) * n)));
      const pr = paneRect(k, n, r.width);
      onProbe({ pane: k, u: Math.min(1, Math.max(0, (x - pr.x) / pr.width)), v: Math.min(1, Math.max(0, y / r.height)) });
    }
    if (pointers.size === 0) gesture = null;
    else if (pointers.size === 1 && gesture?.kind === 'pinch') {
      // One finger lifted: the other goes on orbiting from where it is.
      const [p] = pointers.values();
      gesture = { kind: 'orbit', x0: p.x, y0: p.y, moved: true, id: gesture.id };
    }
  };
  canvas.addEventListener('pointerup', (e) => end(e, false));
  // The picture reads touch as pointer events only. The click a browser sends after a tap is
  // hit-tested once the tap's probe has opened the sheet, so it landed on whatever moved under
  // the finger ("Hide controls" closed the sheet at once): a touch that ends here sends none.
  canvas.addEventListener('touchend', (e) => { if (e.cancelable) e.preventDefault(); }, { passive: false });
  canvas.addEventListener('pointercancel', (e) => end(e, true));
  canvas.addEventListener('contextmenu', (e) => e.preventDefault());
  let wheelGesture = 0, wheelAt = 0;
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    // Wheel turns close together are one zoom (one history entry).
    const now = performance.now();
    if (now - wheelAt > 400) wheelGesture = ++gestures;
    wheelAt = now;
    zoomBy(Math.exp(e.deltaY * 0.001), `gesture${wheelGesture}`);
  }, { passive: false });

  canvas.addEventListener('keydown', (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const step = e.shiftKey ? 3 * KEY_ORBIT : KEY_ORBIT;
    const cam = store.state.scene.camera;
    const orbitBy = { ArrowLeft: [step, 0], ArrowRight: [-step, 0], ArrowUp: [0, step], ArrowDown: [0, -step] }[e.key];
    if (orbitBy) { e.preventDefault(); setCamera(orbitCamera(cam, orbitBy[0], orbitBy[1]), 'keys-orbit'); return; }
    if (e.key === '+' || e.key === '=') { e.preventDefault(); zoomBy(1 / 1.15, 'keys-zoom'); }
    else if (e.key === '-' || e.key === '_') { e.preventDefault(); zoomBy(1.15, 'keys-zoom'); }
  });
}
