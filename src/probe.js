// The pixel probe: at the surface point under a pixel, what the lecture's equation sees and
// gives, term by term, for the current shading mode. Everything in world space (the renderer
// works in eye space; a rigid view does not change angles or lengths). The terms come from the
// JS twin of the shaders (src/lighting.js), so the probe and the GPU compute the same thing.
import { mat3, mat4, vec3 } from 'gl-matrix';
import { modelMatrix } from './transform.js';
import { pickTriangle } from './pick.js';
import { incidence, halfway, phongReflection, lighting, clamp01 } from './lighting.js';

const ZERO = [0, 0, 0];
const scaled = (I, f) => I.map((x) => f * x);

function transformNormal(N, n) {
  return vec3.normalize([], vec3.transformMat3([], n, N));
}

/** Each light's i, r or h, and its ambient, diffuse and specular terms at p. */
export function lightTerms(scene, p, n, v) {
  const m = scene.material;
  return scene.lights.map((L) => {
    if (L.type === 'ambient') return { type: 'ambient', ambient: m.ka.map((k, c) => k * L.Ia[c]), diffuse: ZERO, specular: ZERO };
    const { i, f } = incidence(L, p);
    const h = halfway([], i, v);
    const costheta = vec3.dot(i, n);
    const r = vec3.sub([], vec3.scale([], n, 2 * costheta), i);
    const Ia = L.type === 'directional' ? ZERO : scaled(L.Ia, f);
    return {
      type: L.type, i, r, h, costheta, attenuation: f,
      ambient: phongReflection([], n, i, v, h, Ia, ZERO, ZERO, m),
      diffuse: phongReflection([], n, i, v, h, ZERO, scaled(L.Id, f), ZERO, m),
      specular: phongReflection([], n, i, v, h, ZERO, ZERO, scaled(L.Is, f), m),
    };
  });
}

/**
 * Probe the scene along a world-space ray: { point, normal, view, lights: lightTerms,
 * color, vertexColors (Gouraud: the three colours being interpolated, and their weights) },
 * or null when the ray misses. `normals` are the mesh's vertex normals (object space).
 */
export function probe(scene, mesh, normals, faceNormals, ray, mode = scene.shading) {
  const M = modelMatrix(mat4.create(), scene.transform);
  const hit = pickTriangle(mesh, M, ray);
  if (!hit) return null;
  const N = mat3.normalFromMat4(mat3.create(), M);
  const eye = scene.camera.eye;
  const viewAt = (q) => vec3.normalize([], vec3.sub([], eye, q));
  const color = (q, n) => clamp01([], lighting([], scene.lights, scene.material, q, n, viewAt(q)));
  const out = { mode, point: hit.point, triangle: hit.triangle, barycentric: hit.barycentric };
  if (mode === 'flat') {
    // Lit once, at the face's centroid, with the face normal.
    const world = hit.vertices.map((v) => vec3.transformMat4([], mesh.positions.subarray(v * 3, v * 3 + 3), M));
    const c = [0, 1, 2].map((k) => (world[0][k] + world[1][k] + world[2][k]) / 3);
    out.evaluatedAt = c;
    out.normal = transformNormal(N, faceNormals.subarray(hit.triangle * 3, hit.triangle * 3 + 3));
  } else if (mode === 'gouraud') {
    const world = hit.vertices.map((v) => vec3.transformMat4([], mesh.positions.subarray(v * 3, v * 3 + 3), M));
    const vn = hit.vertices.map((v) => transformNormal(N, normals.subarray(v * 3, v * 3 + 3)));
    out.vertexColors = world.map((q, k) => color(q, vn[k]));
    out.color = [0, 1, 2].map((c) => hit.barycentric.reduce((s, l, k) => s + l * out.vertexColors[k][c], 0));
    out.evaluatedAt = hit.point;
    out.normal = transformNormal(N, [0, 1, 2].map((c) => hit.barycentric.reduce((s, l, k) => s + l * normals[hit.vertices[k] * 3 + c], 0)));
  } else {
    out.evaluatedAt = hit.point;
    out.normal = transformNormal(N, [0, 1, 2].map((c) => hit.barycentric.reduce((s, l, k) => s + l * normals[hit.vertices[k] * 3 + c], 0)));
  }
  out.view = viewAt(out.evaluatedAt);
  out.lights = lightTerms(scene, out.evaluatedAt, out.normal, out.view);
  if (!out.color) out.color = color(out.evaluatedAt, out.normal);
  return out;
}
