import { describe, it, expect } from 'vitest';
import { probe } from '../../src/probe.js';
import { pixelRay } from '../../src/rays.js';
import { sphere, faceNormals, vertexNormals, readScene } from '../../src/index.js';

const mesh = sphere({ segments: 64, rings: 32 });
const normals = vertexNormals(mesh.positions, mesh.cells);
const fn = faceNormals(mesh.positions, mesh.cells);

describe('the pixel probe', () => {
  const scene = readScene({
    material: { ka: [0.5, 0.5, 0.5], kd: [0.5, 0.5, 0.5], ks: [1, 1, 1], alpha: 10 },
    lights: [{ type: 'point', position: [0, 0, 3], Ia: [0.2, 0.2, 0.2], Id: [0.8, 0.8, 0.8], Is: [0.4, 0.4, 0.4], attenuation: [1, 0, 0] }],
  });

  it('finds the front of the sphere under the centre pixel, with the lecture\'s terms there', () => {
    const ray = pixelRay(scene, 101, 101, 50, 50); // the centre pixel looks straight down -z
    const r = probe(scene, mesh, normals, fn, ray, 'phong');
    expect(r.point[2]).toBeGreaterThan(0.99);
    expect(r.normal[2]).toBeGreaterThan(0.9999);
    const [L] = r.lights;
    // Light, eye and normal coincide: cos theta = 1, r = v, every term at its full value.
    expect(L.costheta).toBeCloseTo(1, 3);
    expect(L.ambient[0]).toBeCloseTo(0.1, 6);
    expect(L.diffuse[0]).toBeCloseTo(0.4 * L.costheta, 6);
    expect(L.specular[0]).toBeCloseTo(0.4, 2);
    expect(r.color[0]).toBeCloseTo(Math.min(1, L.ambient[0] + L.diffuse[0] + L.specular[0]), 6);
  });

  it('shows Gouraud\'s three vertex colours and blends them with the hit\'s barycentrics', () => {
    const r = probe(scene, mesh, normals, fn, pixelRay(scene, 101, 101, 62, 41), 'gouraud');
    expect(r.vertexColors).toHaveLength(3);
    const sum = r.barycentric.reduce((a, b) => a + b, 0);
    expect(sum).toBeCloseTo(1, 9);
    const blended = [0, 1, 2].map((c) => r.barycentric.reduce((s, l, k) => s + l * r.vertexColors[k][c], 0));
    expect(r.color).toEqual(blended);
  });

  it('lights flat shading at the face centroid with the face normal', () => {
    const r = probe(scene, mesh, normals, fn, pixelRay(scene, 101, 101, 70, 30), 'flat');
    const t = r.triangle * 3;
    expect(r.normal[0]).toBeCloseTo(fn[t], 5);
    expect(r.evaluatedAt).not.toEqual(r.point);
  });

  it('returns null off the surface', () => {
    expect(probe(scene, mesh, normals, fn, pixelRay(scene, 101, 101, 0, 0), 'phong')).toBe(null);
  });
});
