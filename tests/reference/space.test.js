// frameInverses against gl-matrix: each inverse times the frame's own matrix is the identity,
// and the inverse modelview takes the eye-space origin back to the camera's world position.
import { describe, it, expect } from 'vitest';
import { mat4, vec3 } from 'gl-matrix';
import { frameInverses } from '../../src/reference/space.js';
import { frameOf } from '../../src/shading/frame.js';
import { readScene } from '../../src/scene/scene.js';

describe('frameInverses', () => {
  const scene = readScene({
    transform: { scale: [2, 1, 0.5], rotate: [10, 20, 30], translate: [0.5, -1, 0] },
    camera: { eye: [1, 2, 5], at: [0, 0, 0], up: [0, 1, 0], projection: { type: 'perspective', fovy: 50, near: 0.1, far: 20 } },
  });
  const frame = frameOf(scene, { width: 64, height: 48 });

  it('inverts the modelview and the projection the frame holds', () => {
    const { inverseModelView, inverseProjection } = frameInverses(frame);
    const I = mat4.create();
    const a = mat4.multiply(new Float64Array(16), inverseModelView, Float64Array.from(frame.modelView));
    const b = mat4.multiply(new Float64Array(16), Float64Array.from(frame.projection), inverseProjection);
    for (let k = 0; k < 16; k++) { expect(a[k]).toBeCloseTo(I[k], 9); expect(b[k]).toBeCloseTo(I[k], 9); }
  });

  it('takes the eye-space origin back to the camera, in object space', () => {
    const { inverseModelView } = frameInverses(frame);
    // The camera's world position in the model's object space: M^-1 eye, M = T Rz Ry Rx S.
    const M = mat4.fromTranslation(mat4.create(), [0.5, -1, 0]);
    mat4.rotateZ(M, M, (30 * Math.PI) / 180); mat4.rotateY(M, M, (20 * Math.PI) / 180); mat4.rotateX(M, M, (10 * Math.PI) / 180);
    mat4.scale(M, M, [2, 1, 0.5]);
    const want = vec3.transformMat4([], [1, 2, 5], mat4.invert(mat4.create(), M));
    const got = vec3.transformMat4([], [0, 0, 0], inverseModelView);
    for (let k = 0; k < 3; k++) expect(got[k]).toBeCloseTo(want[k], 4);
  });

  it('refuses a singular modelview', () => {
    expect(() => frameInverses({ modelView: new Float32Array(16), projection: mat4.create() })).toThrow(RangeError);
  });
});
