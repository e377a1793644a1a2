// The vertex stage against gl-matrix and hand-worked vectors: clip coordinates are the
// projection (built here from the scene's own numbers) of the eye point; Phong's varyings are
// p, the unnormalized eye normal, then h per light; toSource is the unit vector to a light.
import { describe, it, expect } from 'vitest';
import { mat4, vec4 } from 'gl-matrix';
import { vertexContext, vertexOut, vertexStage, flatColor, toSource } from '../../src/reference/vertex-stage.js';
import { shaderStage } from '../../src/reference/shade.js';
import { FLOAT64, FLOAT32 } from '../../src/reference/precision.js';
import { faceNormals } from '../../src/mesh/normals.js';
import { frameOf } from '../../src/shading/frame.js';
import { readScene } from '../../src/scene/scene.js';

// Camera at z = 5 looking down -z with no model transform: eye space is world space moved by -5 in z.
const ortho = { type: 'orthographic', left: -2, right: 2, bottom: -1, top: 1, near: 0.5, far: 20 };
const sceneOf = (specular = 'phong') => readScene({
  camera: { eye: [0, 0, 5], at: [0, 0, 0], up: [0, 1, 0], projection: ortho },
  material: { ka: [0.1, 0.1, 0.1], kd: [0.5, 0.5, 0.5], ks: [0.5, 0.5, 0.5], alpha: 5, specular },
  lights: [{ type: 'directional', direction: [0, 0, -1], Id: [1, 1, 1], Is: [1, 1, 1] }],
});
const contextOf = (mode, specular, ar = FLOAT64) => {
  const frame = frameOf(sceneOf(specular), { width: 40, height: 20, mode });
  return vertexContext(frame, mode, shaderStage(frame, ar), ar);
};

describe('toSource', () => {
  it('is normalize(xyz - w p): towards a point light, and a directional light\'s own direction', () => {
    const sources = [0, 0, 0, 1, 0, 0, 2, 0];
    expect(toSource([0, 0, 0], sources, 0, [3, 4, 0], FLOAT64)).toEqual([-0.6, -0.8, 0]);
    expect(toSource([0, 0, 0], sources, 1, [3, 4, 0], FLOAT64)).toEqual([0, 0, 1]);
  });
});

describe('vertexOut', () => {
  const P = new Float32Array([1, 0.5, 0, 0, 0, 0, 0, 0, 0]);
  const Nrm = new Float32Array([0, 0, 2, 0, 0, 2, 0, 0, 2]);

  it('writes the clip coordinates of the projected eye point and Phong\'s p and n', () => {
    const vc = contextOf('phong', 'phong');
    expect(vc.K).toBe(6); // p, n: no h per light in Phong's specular model
    const D = new Float64Array(vc.S);
    vertexOut(vc, D, 0, P, Nrm, 0);
    const clip = vec4.transformMat4([], [1, 0.5, -5, 1], mat4.ortho(mat4.create(), -2, 2, -1, 1, 0.5, 20));
    for (let k = 0; k < 4; k++) expect(D[k]).toBeCloseTo(clip[k], 6);
    expect(Array.from(D.subarray(4, 10))).toEqual([1, 0.5, -5, 0, 0, 2]);
    expect(vc.p).toEqual([1, 0.5, -5]);
  });

  it('adds h per light under Blinn-Phong: normalize(i + v)', () => {
    const vc = contextOf('phong', 'blinn-phong');
    expect(vc.Hv).toBe(1);
    const D = new Float64Array(vc.S);
    vertexOut(vc, D, 0, new Float32Array([3, 0, 1]), Nrm, 0); // eye (3, 0, -4): v = (-0.6, 0, 0.8), i = +z
    const l = Math.hypot(-0.6, 1.8);
    expect(D[10]).toBeCloseTo(-0.6 / l, 6); expect(D[11] + 0).toBe(0); expect(D[12]).toBeCloseTo(1.8 / l, 6);
  });

  it('stores Gouraud\'s lit colour: kd + ks with n, i, v all +z (no ambient light)', () => {
    const vc = contextOf('gouraud', 'phong');
    const D = new Float64Array(vc.S);
    vertexOut(vc, D, 0, new Float32Array([0, 0, 0]), Nrm, 0);
    expect(Array.from(D.subarray(4, 7)).map((x) => x.toFixed(12))).toEqual(['1.000000000000', '1.000000000000', '1.000000000000']);
  });

  it('rounds the eye point to the stage\'s arithmetic', () => {
    const vc = contextOf('phong', 'phong', FLOAT32);
    const D = new Float64Array(vc.S);
    vertexOut(vc, D, 0, new Float32Array([0.1, 0, 0]), Nrm, 0);
    expect(D[4]).toBe(Math.fround(0.1));
  });
});

describe('vertexStage', () => {
  const mesh = { positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0]), cells: new Uint32Array([0, 1, 2, 1, 3, 2]) };
  const storeOf = (S) => {
    const store = { S, count: 0, data: new Float64Array(64 * S) };
    store.add = () => store.count++;
    return store;
  };

  it('gives flat shading three vertices per face and one colour per face, lit at the centroid', () => {
    const vc = contextOf('flat', 'phong');
    const store = storeOf(vc.S);
    const fn = faceNormals(mesh.positions, mesh.cells);
    const colors = vertexStage(vc, mesh, fn, store);
    expect(store.count).toBe(6);
    // Vertex 3 f + k is mesh vertex cells[3 f + k]: face 1's first is mesh vertex 1 at x = 1.
    const clipX = (x) => x / 2; // orthographic, left -2 .. right 2
    expect(store.data[3 * vc.S]).toBeCloseTo(clipX(1), 12);
    expect(store.data[4 * vc.S]).toBeCloseTo(clipX(1), 12);
    expect(store.data[5 * vc.S]).toBeCloseTo(clipX(0), 12);
    // Face f seen head on, the light behind the camera (n = i = r = +z, no ambient light), lit
    // at its centroid c: kd + ks (r . v)^5 with v = normalize(-c) in eye space.
    const lit = (cx, cy) => 0.5 + 0.5 * (5 / Math.hypot(cx, cy, 5)) ** 5;
    for (let k = 0; k < 3; k++) { expect(colors[k]).toBeCloseTo(lit(1 / 3, 1 / 3), 6); expect(colors[3 + k]).toBeCloseTo(lit(2 / 3, 2 / 3), 6); }
    const c = flatColor(vc, [0, 0, 0], mesh.positions, mesh.cells, fn, 1);
    expect(vc.p.map((x) => +x.toFixed(6))).toEqual([0.666667, 0.666667, -5]);
    expect(c[0]).toBeCloseTo(lit(2 / 3, 2 / 3), 6);
  });

  it('keeps the mesh\'s vertices for Phong, one store entry each', () => {
    const vc = contextOf('phong', 'phong');
    const store = storeOf(vc.S);
    expect(vertexStage(vc, mesh, faceNormals(mesh.positions, mesh.cells), store)).toBeNull();
    expect(store.count).toBe(4);
    expect(Array.from(store.data.subarray(3 * vc.S + 4, 3 * vc.S + 7))).toEqual([1, 1, -5]);
  });
});
