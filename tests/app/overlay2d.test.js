// The 2D overlay, drawn into a recording context: only triangles facing the camera are outlined
// (a mirroring transform does not change which), at the pixels an orthographic camera puts them
// by hand; a mesh over the limit is not outlined; the probe's mark is drawn at its pixel.
import { describe, it, expect } from 'vitest';
import { createOverlay2d, WIREFRAME_LIMIT } from '../../src/app/overlay2d.js';

const W = 200, H = 100;
// Seen from +z, (0,0,0) (1,0,0) (0,1,0) runs counter-clockwise: it faces the eye; the second is its back.
const mesh = (triangleCount = 2) => ({
  positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]), cells: new Uint32Array([0, 1, 2, 0, 2, 1]),
  vertexCount: 3, triangleCount,
});
const scene = (scale = [1, 1, 1]) => ({
  camera: { eye: [0, 0, 5], at: [0, 0, 0], up: [0, 1, 0], projection: { type: 'orthographic', left: -2, right: 2, bottom: -2, top: 2, near: 0.1, far: 100 } },
  transform: { translate: [0, 0, 0], rotate: [0, 0, 0], scale },
});

function recordingCanvas() {
  const log = [];
  const ctx = new Proxy({}, { get: (t, name) => (name in t ? t[name] : (...args) => log.push([name, ...args])), set: (t, name, v) => { t[name] = v; return true; } });
  return { canvas: { width: 0, height: 0, getContext: () => ctx }, log };
}
const paths = (log, name) => log.filter((e) => e[0] === name).map((e) => e.slice(1));

describe('createOverlay2d', () => {
  it('outlines the triangle that faces the eye, where the orthographic box puts it', () => {
    const { canvas, log } = recordingCanvas();
    const drawn = createOverlay2d(canvas).draw({ width: W, height: H, rects: [{ x: 0, width: W }], scenes: [scene()], mesh: mesh(), wireframe: 'edges', probe: null });
    expect(drawn).toBe(true);
    expect([canvas.width, canvas.height]).toEqual([W, H]);
    // The box is 4 wide on a 200 × 100 pane (aspect 2): as the renderer does, x spans -2..2 at
    // this aspect, so x = 1 lands at 3/4 of the width; y = 0 at half the height, y = 1 a quarter up.
    const moves = paths(log, 'moveTo'), lines = paths(log, 'lineTo');
    expect(moves).toHaveLength(1);
    const [[x0, y0]] = moves, [[x1, y1], [x2, y2]] = lines;
    expect([x0, y0, x1, y1]).toEqual([W / 2, H / 2, (3 * W) / 4, H / 2].map((v) => expect.closeTo(v, 4)));
    expect([x2, y2]).toEqual([W / 2, H / 4].map((v) => expect.closeTo(v, 4)));
  });

  it('outlines the same triangle under a mirroring scale, whose winding on screen it reverses', () => {
    const { canvas, log } = recordingCanvas();
    createOverlay2d(canvas).draw({ width: W, height: H, rects: [{ x: 0, width: W }], scenes: [scene([-1, 1, 1])], mesh: mesh(), wireframe: 'edges', probe: null });
    // Mirrored in x, the normal +z still faces the eye: (0,0,0) → (1,0,0), now at x = -1, → (0,1,0).
    const moves = paths(log, 'moveTo'), lines = paths(log, 'lineTo');
    expect(moves).toHaveLength(1);
    expect(lines.flat()).toEqual([W / 4, H / 2, W / 2, H / 4].map((v) => expect.closeTo(v, 4)));
  });

  it('draws no outline over the limit, but still the probe\'s mark, at its pixel', () => {
    const { canvas, log } = recordingCanvas();
    const drawn = createOverlay2d(canvas).draw({ width: W, height: H, rects: [{ x: 0, width: W }], scenes: [scene()], mesh: mesh(WIREFRAME_LIMIT + 1), wireframe: 'edges', probe: { x: 30, y: 40 } });
    expect(drawn).toBe(false);
    const arcs = paths(log, 'arc');
    expect(arcs.map((a) => a.slice(0, 3))).toEqual([[30, 40, 7], [30, 40, 6]]);
  });
});
