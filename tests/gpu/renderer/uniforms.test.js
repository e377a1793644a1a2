// The renderer uploads the frame, nothing else: a recording wrapper around the GL context notes
// every uniform set, by name, and each must equal the value in frameOf's frame — for seeded
// random scenes, every mode and every pitfall. Every active uniform of the program must have
// been set (none left at a stale value from an earlier draw).
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { createHeadlessContext, destroyHeadless } from '../../../src/headless/headless-gl.js';
import { createRenderer } from '../../../src/gpu/renderer.js';
import { frameOf } from '../../../src/shading/frame.js';
import { NO_PITFALLS, PITFALL_NAMES, SHADING_MODES } from '../../../src/shading/program-features.js';
import { sphere } from '../../../src/mesh/sphere.js';
import { readScene } from '../../../src/scene/scene.js';
import { rng } from '../../helpers/rng.js';
import { randomScene } from '../../helpers/scenes.js';

const W = 48, H = 40;
const GENERIC_TYPE = { ambient: 0, point: 1, spot: 2, directional: 3 };

// Wrap `gl`: getUniformLocation remembers each location's name; uniform* calls record
// name -> the values as uploaded (Float32, as the GPU stores them).
function recording(gl) {
  const names = new Map();
  const set = new Map();
  const wrapped = new Proxy(gl, {
    get(target, prop) {
      const value = target[prop];
      if (typeof value !== 'function') return value;
      if (prop === 'getUniformLocation') {
        return (program, name) => {
          const loc = target.getUniformLocation(program, name);
          if (loc) names.set(loc, name);
          return loc;
        };
      }
      if (/^uniform(Matrix)?[1-4][fi]v?$/.test(prop)) {
        return (loc, ...args) => {
          if (loc) {
            const values = prop.startsWith('uniformMatrix') ? Array.from(args[1]) : args.length === 1 && typeof args[0] === 'object' ? Array.from(args[0]) : args;
            set.set(names.get(loc), Array.from(Float32Array.from(values)));
          }
          return value.call(target, loc, ...args);
        };
      }
      return value.bind(target);
    },
  });
  return { gl: wrapped, set };
}

// What the frame says each uniform of the program must be, by name. Worked out here from the
// frame's documented fields, not by the renderer's upload code.
function expectedUniforms(frame) {
  const f32 = (a) => Array.from(Float32Array.from(a));
  const want = new Map();
  want.set('u_modelView', f32(frame.modelView));
  want.set('u_projection', f32(frame.projection));
  want.set('u_normalMatrix', f32(frame.normalMatrix));
  const m = frame.material;
  want.set('u_material.ka', f32(m.ka)); want.set('u_material.kd', f32(m.kd)); want.set('u_material.ks', f32(m.ks));
  want.set('u_material.alpha', f32([m.alpha]));
  const d = frame.program.defines;
  const Ls = frame.lights;
  const put = (prefix, L, fields) => { for (const k of fields) want.set(`${prefix}.${k}`, f32(k === 'type' ? [GENERIC_TYPE[L.type]] : typeof L[k] === 'number' ? [L[k]] : L[k])); };
  if (d.GENERIC_LIGHTS) {
    want.set('u_lightCount', [Ls.list.length]);
    want.set('u_blinnPhong', [m.specular === 'blinn-phong' ? 1 : 0]);
    Ls.list.forEach((L, k) => put(`u_lights[${k}]`, L, ['type', 'position', 'direction', 'exponent', 'cosCutoff', 'Ia', 'Id', 'Is', 'attenuation']));
    return want;
  }
  if (d.HAS_AMBIENT_LIGHT) want.set('u_ambient', f32(Ls.ambient));
  const falloff = d.ATTENUATION ? ['attenuation'] : [];
  Ls.point.forEach((L, k) => put(`u_pointLights[${k}]`, L, ['position', 'Ia', 'Id', 'Is', ...falloff]));
  Ls.spot.forEach((L, k) => put(`u_spotLights[${k}]`, L, ['position', 'direction', 'exponent', 'cosCutoff', 'Ia', 'Id', 'Is', ...falloff]));
  Ls.directional.forEach((L, k) => put(`u_directionalLights[${k}]`, L, ['direction', 'Id', 'Is']));
  for (let k = 0; k < d.HALFWAY_VARYINGS; k++) want.set(`u_halfwayLights[${k}]`, f32(Ls.sources.subarray(4 * k, 4 * k + 4)));
  for (let k = 0; k < d.LIGHT_DIR_VARYINGS; k++) want.set(`u_lightDirSources[${k}]`, f32(Ls.sources.subarray(4 * k, 4 * k + 4)));
  return want;
}

describe('the renderer uploads the frame', () => {
  let base, rec, renderer, gpu;
  beforeAll(() => {
    base = createHeadlessContext(W, H);
    rec = recording(base);
    renderer = createRenderer(rec.gl);
    gpu = renderer.upload(sphere({ segments: 8, rings: 4 }));
  });
  afterAll(() => { renderer.dispose(); destroyHeadless(base); });

  const PITFALL_SETS = [NO_PITFALLS, ...PITFALL_NAMES.map((name) => ({ ...NO_PITFALLS, [name]: true }))];

  it('sets every uniform to the frame\'s value: 20 seeded scenes x 3 modes x each pitfall (and the generic program)', () => {
    const rand = rng(2024);
    let draws = 0, uniforms = 0;
    for (let s = 0; s < 20; s++) {
      const scene = randomScene(rand);
      for (const mode of SHADING_MODES) {
        for (const pitfalls of PITFALL_SETS) {
          for (const generic of s % 6 === 0 ? [false, true] : [false]) {
            rec.set.clear();
            renderer.draw(gpu, scene, { width: W, height: H, mode, pitfalls, generic });
            const frame = frameOf(scene, { width: W, height: H, mode, pitfalls, generic, closed: gpu.closed });
            const want = expectedUniforms(frame);
            const what = `scene ${s} ${mode} ${JSON.stringify(pitfalls)}${generic ? ' generic' : ''}`;
            for (const [name, value] of want) {
              expect(rec.set.get(name), `${what}: ${name}`).toEqual(value);
              uniforms++;
            }
            // Every active uniform of the linked program was set by this draw.
            const program = base.getParameter(base.CURRENT_PROGRAM);
            const count = base.getProgramParameter(program, base.ACTIVE_UNIFORMS);
            for (let k = 0; k < count; k++) {
              const info = base.getActiveUniform(program, k);
              const name = info.name; // an array reports its first element, "u_x[0]"
              const elements = info.name.endsWith('[0]') ? Array.from({ length: info.size }, (_, e) => info.name.replace(/\[0\]$/, `[${e}]`)) : [name];
              // The generic program's loop stops at u_lightCount: slots past it are never read.
              const slot = /^u_lights\[(\d+)\]/.exec(name);
              if (generic && slot && Number(slot[1]) >= frame.lights.list.length) continue;
              for (const element of elements) expect(rec.set.has(element), `${what}: active uniform ${element} was not set`).toBe(true);
            }
            draws++;
          }
        }
      }
    }
    expect(draws).toBeGreaterThanOrEqual(20 * 3 * 5);
    expect(uniforms).toBeGreaterThan(draws * 8);
  }, 300_000); // a few hundred programs to compile: minutes on a loaded 2-core machine

  it('culls and winds as the frame says: the front face turns clockwise under a mirror', () => {
    const scene = readScene({ transform: { scale: [-1, 1, 1] } });
    renderer.draw(gpu, scene, { width: W, height: H });
    expect(base.isEnabled(base.CULL_FACE)).toBe(true);
    expect(base.getParameter(base.FRONT_FACE)).toBe(base.CW);
    renderer.draw(gpu, readScene({}), { width: W, height: H });
    expect(base.getParameter(base.FRONT_FACE)).toBe(base.CCW);
  });
});
