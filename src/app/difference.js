// The difference map, off the main thread: the pictures to compare are read back from the GPU
// here; the exact reference and the |A - B| heat map are computed in a Web Worker
// (reference-worker.js), buffers transferred. While it computes, only the newest request waits
// to be read back and sent; an answer for an older request is dropped.
import { readImage } from '../gpu/pixels.js';
import { NO_PITFALLS } from '../shading/program-features.js';
import { DIFFERENCE_PAIRS, drawnScene, drawPitfalls, anyPitfall, fitView } from './state.js';

/**
 * What the map of `state` at `size` compares: the drawn scene, modes A and B, A's pitfalls,
 * whether B is the exact reference, what its pixels measure, and the request's key.
 */
export function differenceRequest(state, size, meshId) {
  const { view } = state;
  const scene = drawnScene(state.scene, view);
  const exact = view.difference === 'mode vs exact reference';
  const pair = DIFFERENCE_PAIRS[view.difference];
  const [a, b] = pair ?? [scene.shading, scene.shading];
  // A pair of modes is compared without the pitfalls; "with pitfalls vs without" and the exact
  // reference compare the scene's own mode with them.
  const pitA = pair ? NO_PITFALLS : drawPitfalls(view.pitfalls);
  const withPit = anyPitfall(view.pitfalls) ? ' with pitfalls' : '';
  const what = exact ? `|${scene.shading}${withPit} − exact|` : `|${a}${pair ? '' : withPit} − ${b}|`;
  const key = JSON.stringify([view.difference, scene, view.pitfalls, size.width, size.height, meshId]);
  return { scene, a, b, pitA, exact, what, key };
}

// The mesh as the worker takes it: copies of its arrays, whose buffers are transferred.
function meshMessage(mesh) {
  const copy = { positions: mesh.positions.slice(), cells: mesh.cells.slice(), normals: mesh.normals.slice(), closed: mesh.closed };
  return [{ type: 'mesh', id: mesh.id, mesh: copy }, [copy.positions.buffer, copy.cells.buffer, copy.normals.buffer]];
}

// The request as the worker takes it, with the pictures' buffers transferred. The reference
// is of the scene as the pane draws it (an orthographic box widened to the canvas, a tall
// canvas's field of view), or it would compare another picture.
function differenceMessage({ job, key, what, size, imgA, imgB, reference }) {
  const transfer = [imgA.data.buffer];
  if (imgB) transfer.push(imgB.data.buffer);
  return [{
    type: 'difference', job, key, what, width: size.width, height: size.height,
    a: imgA.data.buffer, b: imgB ? imgB.data.buffer : null,
    reference: reference ? { scene: fitView(reference.scene, size.width / size.height), meshId: reference.meshId } : null,
  }, transfer];
}

export function createDifference({ onResult, onProgress, onStale }) {
  const worker = new Worker(new URL('./reference-worker.js', import.meta.url), { type: 'module' });
  let job = 0;
  let shownKey = null;      // the request whose map is on screen
  let pendingKey = null;    // the request being computed
  let wantedKey = null;     // a newer request, sent when the worker is free
  let sentMesh = 0;
  let heat = null;
  let started = 0;
  let waiters = [];
  let error = null;

  let answers = 0;           // how many answers came back, stale ones too
  worker.onmessage = ({ data }) => {
    if (data.job !== job) return; // a stale answer: a newer request is on its way
    if (data.type === 'progress') { onProgress?.({ stage: data.stage, started }); return; }
    answers++;
    pendingKey = null;
    if (wantedKey !== null) {
      // Stale: the state changed while it was computed. The next frame sends the newest request.
      onStale?.();
      return;
    }
    if (data.type === 'error') {
      error = data.message;
      heat = null;
    } else {
      error = null;
      shownKey = data.key;
      heat = { image: { width: data.width, height: data.height, data: new Uint8ClampedArray(data.image) }, max: data.max, mean: data.mean, differing: data.differing, scale: data.scale, what: data.what, ms: performance.now() - started, workerMs: data.ms, referenceMs: data.referenceMs };
    }
    onResult?.(heat, error);
    settle();
  };
  function settle() {
    if (pendingKey !== null || wantedKey !== null) return;
    const w = waiters; waiters = [];
    w.forEach((r) => r());
  }
  worker.onerror = (e) => {
    pendingKey = null;
    wantedKey = null;
    error = `The difference worker failed: ${e.message ?? 'unknown error'}`;
    onResult?.(null, error);
    settle();
  };

  function sendMesh(mesh) {
    if (sentMesh === mesh.id) return;
    sentMesh = mesh.id;
    worker.postMessage(...meshMessage(mesh));
  }

  /**
   * Ask for the map when the request changed: draw what it compares into the canvas, read it
   * back and send it (leaving picture A on the canvas). Otherwise the canvas is left as it is —
   * the map lies over it, or, while the first map is computed, the picture A sent for it — so
   * the main thread draws nothing while the worker computes (SwiftShader would draw on the
   * cores the worker is using), unless `always` (a readback of the canvas follows). Returns
   * whether it drew. `draw(scene, mode, pitfalls)` draws one full-size picture.
   */
  function update(state, size, mesh, draw, gl, { always = false } = {}) {
    const { scene, a, b, pitA, exact, what, key } = differenceRequest(state, size, mesh?.id);
    // With no map on screen and none coming (an error, no mesh), the canvas shows picture A.
    const show = always || (heat === null && pendingKey === null);
    if (key === shownKey || key === pendingKey || !mesh) {
      // On screen or being computed: nothing to send (an answer in flight for another state is stale).
      wantedKey = pendingKey !== null && key !== pendingKey ? key : null;
      if (show) draw(scene, a, pitA);
      settle();
      return show;
    }
    if (pendingKey !== null) {
      // The worker is busy: keep the newest request for when it is free.
      wantedKey = key;
      if (always) draw(scene, a, pitA);
      return always;
    }
    wantedKey = null;
    let imgB = null;
    if (!exact) { draw(scene, b, NO_PITFALLS); imgB = readImage(gl); }
    draw(scene, a, pitA);
    const imgA = readImage(gl);
    sendMesh(mesh);
    job++;
    pendingKey = key;
    started = performance.now();
    worker.postMessage(...differenceMessage({ job, key, what, size, imgA, imgB, reference: exact ? { scene, meshId: mesh.id } : null }));
    onProgress?.({ stage: exact ? 'reference' : 'map', started });
    return true;
  }

  return {
    update,
    get heat() { return heat; },
    get answers() { return answers; },
    get error() { return error; },
    get pending() { return pendingKey !== null || wantedKey !== null; },
    /** Resolves when no map is being computed or waiting to be. */
    settled() { return pendingKey === null && wantedKey === null ? Promise.resolve() : new Promise((r) => waiters.push(r)); },
    /** Forget what is on screen (the map was switched off): the next request is computed anew. */
    reset() { shownKey = null; wantedKey = null; settle(); },
    terminate() { worker.terminate(); },
  };
}
