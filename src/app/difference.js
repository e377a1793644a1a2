// The difference map, off the main thread: the pictures to compare are read back from the GPU
// here (a few milliseconds), and the exact reference (a ray cast or a float64 rasterization,
// up to a second) and the |A - B| heat map are computed in a Web Worker
// (reference-worker.js). Buffers are transferred, not copied; a result that is not for the
// latest request is dropped; while one is being computed the legend says so and how long it
// has taken.
import { readImage } from '../image.js';
import { DIFFERENCE_PAIRS, drawnScene, drawPitfalls, anyPitfall, NO_PITFALL_SET, fitView } from './state.js';

export function createDifference({ onResult, onProgress }) {
  const worker = new Worker(new URL('./reference-worker.js', import.meta.url), { type: 'module' });
  let job = 0;
  let shownKey = null;      // the request whose map is on screen
  let pendingKey = null;    // the request being computed
  let sentMesh = 0;
  let heat = null;
  let started = 0;
  let waiters = [];
  let error = null;

  worker.onmessage = ({ data }) => {
    if (data.job !== job) return; // a stale answer: a newer request is on its way
    if (data.type === 'progress') { onProgress?.({ stage: data.stage, started }); return; }
    pendingKey = null;
    if (data.type === 'error') {
      error = data.message;
      heat = null;
    } else {
      error = null;
      shownKey = data.key;
      heat = { image: { width: data.width, height: data.height, data: new Uint8ClampedArray(data.image) }, max: data.max, mean: data.mean, differing: data.differing, scale: data.scale, what: data.what, ms: performance.now() - started, workerMs: data.ms, referenceMs: data.referenceMs };
    }
    onResult?.(heat, error);
    const w = waiters; waiters = [];
    w.forEach((r) => r());
  };
  worker.onerror = (e) => {
    pendingKey = null;
    error = `The difference worker failed: ${e.message ?? 'unknown error'}`;
    onResult?.(null, error);
  };

  function sendMesh(mesh) {
    if (sentMesh === mesh.id) return;
    sentMesh = mesh.id;
    const copy = { positions: mesh.positions.slice(), cells: mesh.cells.slice(), normals: mesh.normals.slice(), closed: mesh.closed };
    worker.postMessage({ type: 'mesh', id: mesh.id, mesh: copy }, [copy.positions.buffer, copy.cells.buffer, copy.normals.buffer]);
  }

  /**
   * Draw what the map compares into the canvas and ask for the map when the request changed.
   * Leaves picture A on the canvas. `draw(scene, mode, pitfalls)` draws one full-size picture.
   */
  function update(state, size, mesh, draw, gl) {
    const { view } = state;
    const scene = drawnScene(state.scene, view);
    const pit = drawPitfalls(view.pitfalls);
    const exact = view.difference === 'mode vs exact reference';
    const pair = DIFFERENCE_PAIRS[view.difference];
    const [a, b] = pair ?? [scene.shading, scene.shading];
    // A pair of modes is compared without the pitfalls; "with pitfalls vs without" and the exact
    // reference compare the scene's own mode with them.
    const pitA = pair ? drawPitfalls(NO_PITFALL_SET) : pit;
    const withPit = anyPitfall(view.pitfalls) ? ' with pitfalls' : '';
    const what = exact ? `|${scene.shading}${withPit} − exact|` : `|${a}${pair ? '' : withPit} − ${b}|`;
    const key = JSON.stringify([view.difference, scene, view.pitfalls, size.width, size.height, mesh?.id]);
    if (key === shownKey || key === pendingKey || !mesh) { draw(scene, a, pitA); return; }
    let imgB = null;
    if (!exact) { draw(scene, b, drawPitfalls(NO_PITFALL_SET)); imgB = readImage(gl); }
    draw(scene, a, pitA);
    const imgA = readImage(gl);
    sendMesh(mesh);
    job++;
    pendingKey = key;
    started = performance.now();
    const transfer = [imgA.data.buffer];
    if (imgB) transfer.push(imgB.data.buffer);
    worker.postMessage({
      type: 'difference', job, key, what, width: size.width, height: size.height,
      a: imgA.data.buffer, b: imgB ? imgB.data.buffer : null,
      // The reference of the scene as the pane draws it (an orthographic box widened to the
      // canvas, a tall canvas's field of view), or it would compare another picture.
      reference: exact ? { scene: fitView(scene, size.width / size.height), meshId: mesh.id } : null,
    }, transfer);
    onProgress?.({ stage: exact ? 'reference' : 'map', started });
  }

  return {
    update,
    get heat() { return heat; },
    get error() { return error; },
    get pending() { return pendingKey !== null; },
    /** Resolves when no map is being computed. */
    settled() { return pendingKey === null ? Promise.resolve() : new Promise((r) => waiters.push(r)); },
    /** Forget what is on screen (the map was switched off): the next request is computed anew. */
    reset() { shownKey = null; },
    terminate() { worker.terminate(); },
  };
}
