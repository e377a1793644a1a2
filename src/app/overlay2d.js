// What is drawn over the picture in 2D: the mesh's edges and vertices (why Gouraud misses a
// highlight is where its vertices are), and the probed pixel's mark. Vertices are projected with
// the frame's own matrices; only triangles facing the camera are outlined, so the far side does
// not clutter the picture. Dense meshes are not outlined (the caption says so).
import { mat4, vec4 } from 'gl-matrix';
import { modelOf, viewOf, projectionOf } from './engine.js';

export const WIREFRAME_LIMIT = 20000; // triangles

export function createOverlay2d(canvas) {
  const ctx = canvas.getContext('2d');
  const mvp = mat4.create(), tmp = mat4.create();
  let screen = new Float32Array(0);
  const q = vec4.create();

  function project(mesh, scene, w, h) {
    const n = mesh.vertexCount;
    if (screen.length < n * 3) screen = new Float32Array(n * 3);
    mat4.multiply(tmp, viewOf(scene.camera), modelOf(scene.transform));
    mat4.multiply(mvp, projectionOf(scene.camera.projection, w / h), tmp);
    const P = mesh.positions;
    for (let v = 0; v < n; v++) {
      vec4.set(q, P[v * 3], P[v * 3 + 1], P[v * 3 + 2], 1);
      vec4.transformMat4(q, q, mvp);
      // Behind the eye: marked with w <= 0, never drawn.
      screen[v * 3] = ((q[0] / q[3]) * 0.5 + 0.5) * w;
      screen[v * 3 + 1] = (0.5 - (q[1] / q[3]) * 0.5) * h;
      screen[v * 3 + 2] = q[3];
    }
    return mat4.determinant(modelOf(scene.transform)) < 0;
  }

  function wireframe(mesh, scene, x0, w, h, dots, dpr) {
    const mirrored = project(mesh, scene, w, h);
    const C = mesh.cells, S = screen;
    const used = dots ? new Uint8Array(mesh.vertexCount) : null;
    ctx.save();
    ctx.beginPath();
    ctx.rect(x0, 0, w, h);
    ctx.clip();
    ctx.beginPath();
    for (let c = 0; c < C.length; c += 3) {
      const a = C[c] * 3, b = C[c + 1] * 3, e = C[c + 2] * 3;
      if (S[a + 2] <= 0 || S[b + 2] <= 0 || S[e + 2] <= 0) continue;
      // Screen y points down: a counter-clockwise triangle has a negative signed area here.
      const area = (S[b] - S[a]) * (S[e + 1] - S[a + 1]) - (S[e] - S[a]) * (S[b + 1] - S[a + 1]);
      if (mirrored ? area <= 0 : area >= 0) continue;
      ctx.moveTo(x0 + S[a], S[a + 1]); ctx.lineTo(x0 + S[b], S[b + 1]); ctx.lineTo(x0 + S[e], S[e + 1]); ctx.closePath();
      if (used) { used[C[c]] = 1; used[C[c + 1]] = 1; used[C[c + 2]] = 1; }
    }
    ctx.lineWidth = dpr;
    ctx.strokeStyle = 'rgba(120, 200, 255, 0.55)';
    ctx.stroke();
    if (used) {
      ctx.fillStyle = 'rgba(255, 240, 120, 0.95)';
      ctx.strokeStyle = 'rgba(0, 0, 0, 0.8)';
      const r = 2.5 * dpr;
      ctx.beginPath();
      for (let v = 0; v < mesh.vertexCount; v++) {
        if (!used[v]) continue;
        ctx.moveTo(x0 + S[v * 3] + r, S[v * 3 + 1]);
        ctx.arc(x0 + S[v * 3], S[v * 3 + 1], r, 0, 2 * Math.PI);
      }
      ctx.fill();
      ctx.stroke();
    }
    ctx.restore();
  }

  function mark(x, y, dpr) {
    ctx.save();
    ctx.lineWidth = 2 * dpr;
    for (const [color, r] of [['#000', 7], ['#fff', 6]]) {
      ctx.strokeStyle = color;
      ctx.beginPath();
      ctx.arc(x, y, r * dpr, 0, 2 * Math.PI);
      ctx.moveTo(x - 11 * dpr, y); ctx.lineTo(x - 3 * dpr, y);
      ctx.moveTo(x + 3 * dpr, y); ctx.lineTo(x + 11 * dpr, y);
      ctx.moveTo(x, y - 11 * dpr); ctx.lineTo(x, y - 3 * dpr);
      ctx.moveTo(x, y + 3 * dpr); ctx.lineTo(x, y + 11 * dpr);
      ctx.stroke();
    }
    ctx.restore();
  }

  return {
    /**
     * Redraw: `rects` the panes ({ x, width } in canvas pixels, full height), `scenes` their
     * scenes; `probe` the probed pane and its pixel, or null. Returns whether the wireframe
     * was drawn (false when the mesh is too dense).
     */
    draw({ width, height, rects, scenes, mesh, wireframe: wf, probe, dpr = 1 }) {
      if (canvas.width !== width || canvas.height !== height) { canvas.width = width; canvas.height = height; }
      ctx.clearRect(0, 0, width, height);
      let drawn = false;
      if (mesh && wf !== 'off' && mesh.triangleCount <= WIREFRAME_LIMIT) {
        rects.forEach((r, k) => wireframe(mesh, scenes[k], r.x, r.width, height, wf === 'edges + vertices', dpr));
        drawn = true;
      }
      if (probe) mark(probe.x, probe.y, dpr);
      return drawn;
    },
    clear() { ctx.clearRect(0, 0, canvas.width, canvas.height); },
  };
}
