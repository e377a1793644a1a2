import { describe, it, expect } from 'vitest';
import { readScene, SceneError, DEFAULT_SCENE, defaultScene } from '../../src/index.js';
import { litScene } from '../../src/scene/scene.js';

const errorOf = (input, opts) => {
  try { readScene(input, opts); } catch (e) { return e; }
  throw new Error('expected a SceneError');
};

describe('readScene', () => {
  it('fills every absent key with its documented default', () => {
    const s = readScene({});
    expect(s.mesh).toEqual({ shape: 'sphere', segments: 32, rings: 16, radius: 1, fit: false });
    expect(s.transform).toEqual({ scale: [1, 1, 1], rotate: [0, 0, 0], translate: [0, 0, 0] });
    expect(s.camera).toEqual({ eye: [0, 0, 3], at: [0, 0, 0], up: [0, 1, 0], projection: { type: 'perspective', fovy: 45, near: 0.1, far: 100 } });
    expect(s.material).toEqual({ ka: [0.5, 0.5, 0.5], kd: [0.5, 0.5, 0.5], ks: [1, 1, 1], alpha: 10, specular: 'phong', twoSided: false });
    expect(s.lights).toHaveLength(1);
    expect(s.lights[0].space).toBe('world');
    expect(s.shading).toBe('phong');
    expect(s.background).toEqual([0, 0, 0]);
    expect(s.normals).toEqual({ source: 'computed', weighting: 'unweighted', creaseAngle: null });
    expect(s.pitfalls).toEqual({ noRenormalize: false, modelMatrixNormals: false, noMax: false, noSpecularGuard: false });
    expect(s.gouraud).toEqual({ clampVertexColor: true });
  });

  it('fits models by default and keeps built-in shapes in world units', () => {
    expect(readScene({ mesh: { shape: 'teapot' } }).mesh.fit).toBe(true);
    expect(readScene({ mesh: { obj: 'models/x.obj' } }).mesh.fit).toBe(true);
    expect(readScene({ mesh: { obj: 'models/x.obj', fit: false } }).mesh.fit).toBe(false);
    expect(readScene({ mesh: { shape: 'cube' } }).mesh.fit).toBe(false);
  });

  it('keeps the lecture\'s values in the default scene', () => {
    const s = defaultScene();
    expect(s.mesh.shape).toBe('teapot');
    expect(s.material).toEqual({ ka: [0.5, 0.5, 0.5], kd: [0.5, 0.5, 0.5], ks: [1, 1, 1], alpha: 10, specular: 'phong', twoSided: false });
    expect(s.lights).toEqual([{ type: 'point', space: 'world', position: [0, 0, 0.6], Ia: [0.1, 0.1, 0.1], Id: [0.8, 0.8, 0.8], Is: [0.8, 0.8, 0.8], attenuation: [0, 0, 1] }]);
  });

  it('reads the analytic shapes, the teapot\'s tessellation and the normals entry', () => {
    expect(readScene({ mesh: { shape: 'torus' } }).mesh).toEqual({ shape: 'torus', radius: 1, tube: 0.25, segments: 48, sides: 24, fit: false });
    expect(readScene({ mesh: { shape: 'ellipsoid' } }).mesh).toEqual({ shape: 'ellipsoid', radii: [1, 0.75, 0.5], segments: 32, rings: 16, fit: false });
    expect(readScene({ mesh: { shape: 'teapot', tessellation: 6 } }).mesh).toEqual({ shape: 'teapot', tessellation: 6, fit: true });
    expect(readScene({}).normals).toEqual({ source: 'computed', weighting: 'unweighted', creaseAngle: null });
    expect(readScene({ normals: { weighting: 'angle', creaseAngle: 30 } }).normals).toEqual({ source: 'computed', weighting: 'angle', creaseAngle: 30 });
  });

  it('reads every light type with its defaults', () => {
    const s = readScene({ lights: [
      { type: 'ambient' },
      { type: 'point', position: [1, 2, 3] },
      { type: 'spot', position: [0, 2, 0], direction: [0, -1, 0] },
      { type: 'directional', direction: [0, -1, 0] },
    ] });
    expect(s.lights).toEqual([
      { type: 'ambient', Ia: [0.1, 0.1, 0.1] },
      { type: 'point', space: 'world', position: [1, 2, 3], Ia: [0, 0, 0], Id: [1, 1, 1], Is: [1, 1, 1], attenuation: [1, 0, 0] },
      { type: 'spot', space: 'world', position: [0, 2, 0], direction: [0, -1, 0], exponent: 1, cutoff: 180, Ia: [0, 0, 0], Id: [1, 1, 1], Is: [1, 1, 1], attenuation: [1, 0, 0] },
      { type: 'directional', space: 'world', direction: [0, -1, 0], Id: [1, 1, 1], Is: [1, 1, 1] },
    ]);
  });

  it('reads an orthographic projection with its box', () => {
    const s = readScene({ camera: { projection: { type: 'orthographic', left: -2, right: 2, bottom: -1, top: 1, near: 0, far: 10 } } });
    expect(s.camera.projection).toEqual({ type: 'orthographic', left: -2, right: 2, bottom: -1, top: 1, near: 0, far: 10 });
  });

  it('never mutates its input and returns fresh arrays', () => {
    const input = structuredClone(DEFAULT_SCENE);
    const copy = structuredClone(input);
    const s = readScene(input);
    s.material.ka[0] = 99;
    expect(input).toEqual(copy);
    expect(readScene(input).material.ka[0]).toBe(0.5);
  });

  it.each([
    [{ mesh: { shape: 'klein bottle' } }, 'mesh.shape', /one of "sphere", "cube", "torus", "ellipsoid", "teapot", "bunny"/],
    [{ mesh: { shape: 'torus', radius: 1, tube: 1.5 } }, 'mesh.tube', /less than the radius/],
    [{ mesh: { shape: 'ellipsoid', radii: [1, 0, 1] } }, 'mesh.radii[1]', /> 0/],
    [{ mesh: { shape: 'teapot', tessellation: 0 } }, 'mesh.tessellation', />= 1/],
    [{ normals: { weighting: 'cotangent' } }, 'normals.weighting', /"unweighted", "area", "angle", "max"/],
    [{ normals: { creaseAngle: 200 } }, 'normals.creaseAngle', /<= 180/],
    [{ mesh: { shape: 'sphere', segments: 2 } }, 'mesh.segments', />= 3/],
    [{ mesh: { shape: 'sphere', rings: 3.5 } }, 'mesh.rings', /integer/],
    [{ mesh: { obj: '' } }, 'mesh.obj', /path/],
    [{ mesh: {} }, 'mesh', /"shape".*or "obj"/],
    [{ transform: { scale: [1, 0, 1] } }, 'transform.scale[1]', /zero scale/],
    [{ transform: { rotate: [0, 0] } }, 'transform.rotate', /array of 3 numbers/],
    [{ camera: { eye: [1, 1, 1], at: [1, 1, 1] } }, 'camera.eye', /same point/],
    [{ camera: { up: [0, 0, 0] } }, 'camera.up', /zero vector/],
    [{ camera: { eye: [0, 5, 0], up: [0, 1, 0] } }, 'camera.up', /parallel/],
    [{ camera: { projection: { type: 'fisheye' } } }, 'camera.projection.type', /perspective/],
    [{ camera: { projection: { fovy: 180 } } }, 'camera.projection.fovy', /<= 179/],
    [{ camera: { projection: { near: 0 } } }, 'camera.projection.near', /> 0/],
    [{ camera: { projection: { near: 5, far: 1 } } }, 'camera.projection.far', /greater than near/],
    [{ material: { ka: 'red' } }, 'material.ka', /array of 3 numbers, got "red"/],
    [{ material: { kd: [0.5, -1, 0.5] } }, 'material.kd[1]', />= 0/],
    [{ material: { alpha: null } }, 'material.alpha', /finite number, got null/],
    [{ material: { Ka: [1, 1, 1] } }, 'material.Ka', /did you mean "ka"/],
    [{ lights: {} }, 'lights', /array of lights/],
    [{ lights: [{ type: 'laser', position: [0, 0, 0] }] }, 'lights[0].type', /"ambient", "point", "spot", "directional"/],
    [{ lights: [{ type: 'spot', position: [0, 0, 1] }] }, 'lights[0].direction', /needs a direction/],
    [{ lights: [{ type: 'spot', position: [0, 0, 1], direction: [0, 0, -1], cutoff: 190 }] }, 'lights[0].cutoff', /<= 180/],
    [{ lights: [{ type: 'spot', position: [0, 0, 1], direction: [0, 0, -1], exponent: -1 }] }, 'lights[0].exponent', />= 0/],
    [{ lights: [{ type: 'directional', direction: [0, 0, 0] }] }, 'lights[0].direction', /zero vector/],
    [{ lights: [{ type: 'directional', direction: [0, 0, -1], Ia: [1, 1, 1] }] }, 'lights[0].Ia', /no ambient part/],
    [{ lights: [{ type: 'directional', direction: [0, 0, -1], attenuation: [1, 0, 0] }] }, 'lights[0].attenuation', /unknown key/],
    [{ lights: [{ type: 'ambient', position: [0, 0, 0] }] }, 'lights[0].position', /unknown key/],
    [{ material: { specular: 'cook-torrance' } }, 'material.specular', /"phong", "blinn-phong"/],
    [{ lights: [{ type: 'point' }] }, 'lights[0].position', /needs a position/],
    [{ lights: [{ type: 'point', position: [0, 0, 1], attenuation: [0, 0, 0] }] }, 'lights[0].attenuation', /divides by zero/],
    [{ lights: [{ type: 'point', position: [0, 0, 1], Id: [1, 'x', 1] }] }, 'lights[0].Id[1]', /finite number/],
    [{ shading: 'toon' }, 'shading', /"flat", "gouraud", "phong"/],
    [{ background: [2, 0, 0] }, 'background[0]', /<= 1/],
    [{ meshes: {} }, 'meshes', /unknown key/],
    [{ mesh: { shape: 'sphere' }, normals: { source: 'file' } }, 'normals.source', /"file" needs an OBJ file/],
    [{ mesh: { shape: 'teapot' }, normals: { source: 'analytic' } }, 'normals.source', /closed-form normal .* not the teapot/],
    [{ mesh: { obj: 'a.obj' }, normals: { source: 'analytic' } }, 'normals.source', /not an OBJ file: use "computed" or "file"/],
    [{ normals: { source: 'vn' } }, 'normals.source', /"file", "computed", "analytic"/],
    [{ normals: { Source: 'file' } }, 'normals.Source', /did you mean "source"/],
    [{ material: { twoSided: 'yes' } }, 'material.twoSided', /true or false, got "yes"/],
    [{ material: { twosided: true } }, 'material.twosided', /did you mean "twoSided"/],
    [{ lights: [{ type: 'point', position: [0, 0, 1], space: 'camera' }] }, 'lights[0].space', /"world", "eye"/],
    [{ lights: [{ type: 'ambient', space: 'eye' }] }, 'lights[0].space', /unknown key/],
    [{ lights: [{ type: 'point', space: 'eye' }] }, 'lights[0].position', /needs a position \(eye space\)/],
    [{ pitfalls: { noMax: 1 } }, 'pitfalls.noMax', /true or false, got 1/],
    [{ pitfalls: { noRenormalise: true } }, 'pitfalls.noRenormalise', /did you mean "noRenormalize"/],
    [{ pitfalls: { debugNaN: true } }, 'pitfalls.debugNaN', /unknown key; allowed: noRenormalize, modelMatrixNormals, noMax, noSpecularGuard/],
    [{ pitfalls: [] }, 'pitfalls', /expected an object/],
    [{ gouraud: { clampVertexColour: false } }, 'gouraud.clampVertexColour', /did you mean "clampVertexColor"/],
    [{ gouraud: { clampVertexColor: 'no' } }, 'gouraud.clampVertexColor', /true or false/],
    [{ $schema: 42 }, '$schema', /a string/],
    [{ shadng: 'flat' }, 'shadng', /did you mean "shading"/],
  ])('names the bad field in %j', (input, field, reason) => {
    const err = errorOf(input, { source: 'scene.json' });
    expect(err).toBeInstanceOf(SceneError);
    expect(err.field).toBe(field);
    expect(err.reason).toMatch(reason);
    expect(err.message).toBe(`scene.json: ${field}: ${err.reason}`);
  });

  it('says on which line the JSON breaks', () => {
    const err = errorOf('{\n  "mesh": { "shape": "cube" },\n  "shading": phong\n}', { source: 'broken.json' });
    expect(err).toBeInstanceOf(SceneError);
    expect(err.line).toBe(3);
    expect(err.message).toMatch(/^broken\.json: line 3: not valid JSON/);
  });

  it('reads the switches of issue 13: normals.source, mesh.winding, twoSided, light spaces, pitfalls, gouraud', () => {
    // An OBJ file: its own normals, else smooth by angle with a 30-degree crease (a modeller's default).
    expect(readScene({ mesh: { obj: 'a.obj' } }).normals).toEqual({ source: 'file', weighting: 'angle', creaseAngle: 30 });
    // The lecture's plain average is one key away from it.
    expect(readScene({ mesh: { obj: 'a.obj' }, normals: { source: 'computed', weighting: 'unweighted', creaseAngle: null } }).normals)
      .toEqual({ source: 'computed', weighting: 'unweighted', creaseAngle: null });
    expect(readScene({ mesh: { shape: 'torus' }, normals: { source: 'analytic' } }).normals.source).toBe('analytic');
    expect(readScene({ material: { twoSided: true } }).material.twoSided).toBe(true);
    const eye = readScene({ lights: [{ type: 'directional', space: 'eye', direction: [0, 0, -1] }, { type: 'spot', space: 'eye', position: [0, 0, 0], direction: [0, 0, -1] }] });
    expect(eye.lights.map((l) => l.space)).toEqual(['eye', 'eye']);
    expect(readScene({ pitfalls: { noMax: true } }).pitfalls).toEqual({ noRenormalize: false, modelMatrixNormals: false, noMax: true, noSpecularGuard: false });
    expect(readScene({ gouraud: { clampVertexColor: false } }).gouraud).toEqual({ clampVertexColor: false });
    expect(readScene({ gouraud: {} }).gouraud).toEqual({ clampVertexColor: true });
  });

  it('accepts a $schema address for editors and leaves it out of the scene', () => {
    const s = readScene({ $schema: '../../docs/scene.schema.json', shading: 'flat' });
    expect(s.shading).toBe('flat');
    expect('$schema' in s).toBe(false);
  });

  it('reads its own output back unchanged', () => {
    for (const input of [{}, DEFAULT_SCENE, { mesh: { obj: 'a.obj', winding: 'cw' }, lights: [{ type: 'spot', space: 'eye', position: [0, 0, 0], direction: [0, 0, -1] }], pitfalls: { noMax: true } }]) {
      const s = readScene(input);
      expect(readScene(s)).toEqual(s);
    }
  });

  it('rejects a scene that is not an object', () => {
    expect(errorOf('[1, 2]').reason).toMatch(/expected an object/);
  });
});

describe('readScene: what a saved scene carries (issue 18)', () => {
  it('carries an OBJ file\'s text in mesh.text, checked and size-limited', () => {
    const s = readScene({ mesh: { obj: 'mymesh.obj', text: 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' } });
    expect(s.mesh).toEqual({ obj: 'mymesh.obj', fit: true, winding: 'auto', text: 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' });
    expect(readScene(s)).toEqual(s);
    expect(errorOf({ mesh: { obj: 'a.obj', text: 3 } }).field).toBe('mesh.text');
    expect(errorOf({ mesh: { obj: 'a.obj', text: ' \n' } }).message).toMatch(/mesh\.text: .*empty/);
    const big = errorOf({ mesh: { obj: 'a.obj', text: 'v 0 0 0\n'.repeat(8 * 1024 * 1024 + 1) } });
    expect(big.field).toBe('mesh.text');
    expect(big.reason).toMatch(/at most 64 MB/);
    expect(errorOf({ mesh: { shape: 'cube', text: 'v 0 0 0' } }).field).toBe('mesh.text');
  });

  it('aims a spot at the mesh\'s centre or a point: the axis is the unit vector towards it', () => {
    const s = readScene({ transform: { translate: [0, 0, -1] }, lights: [
      { type: 'spot', position: [2, 0, -1], aim: 'center' },
      { type: 'spot', position: [0, 3, 0], direction: [1, 0, 0], aim: [0, 1, 0] },
    ] });
    expect(s.lights[0]).toMatchObject({ aim: 'center', direction: [-1, 0, 0] });
    expect(s.lights[1]).toMatchObject({ aim: [0, 1, 0], direction: [0, -1, 0] }); // the aim wins over a stale direction
    expect(readScene(s)).toEqual(s);
    expect(errorOf({ lights: [{ type: 'spot', position: [0, 0, 0], aim: 'centre' }] }).message).toMatch(/lights\[0\]\.aim: expected "center" .* or a point/);
    expect(errorOf({ lights: [{ type: 'spot', position: [0, 0, 0], aim: 'center' }] }).message).toMatch(/lights\[0\]\.aim: .*own position/);
    expect(errorOf({ lights: [{ type: 'spot', space: 'eye', position: [0, 0, 0], aim: [0, 0, -1] }] }).field).toBe('lights[0].aim');
    expect(errorOf({ lights: [{ type: 'point', position: [0, 0, 1], aim: 'center' }] }).field).toBe('lights[0].aim');
    expect(errorOf({ lights: [{ type: 'spot', position: [0, 0, 1] }] }).message).toMatch(/lights\[0\]\.direction: .*or an aim/);
  });

  it('reads the view a scene is shown in: lights switched off, wireframe, markers, layout', () => {
    const s = readScene({ lights: [{ type: 'point', position: [0, 0, 1] }, { type: 'ambient' }], view: { lightsOff: [1, 1], wireframe: 'edges', markers: false, layout: 'Gouraud | Phong' } });
    expect(s.view).toEqual({ layout: 'Gouraud | Phong', difference: 'off', lightsOff: [1], markers: false, wireframe: 'edges', normalLines: 'none' });
    expect(readScene(s)).toEqual(s);
    expect('view' in readScene({})).toBe(false);
    expect(errorOf({ view: { lightsOff: [1] } }).message).toMatch(/view\.lightsOff: expected a list of light indices from 0 to 0/);
    expect(errorOf({ view: { wireframe: true } }).field).toBe('view.wireframe');
    expect(errorOf({ view: { probe: 1 } }).message).toMatch(/view\.probe: unknown key/);
    expect(errorOf({ view: { pitfalls: ['noMax'] } }).field).toBe('view.pitfalls'); // the file's pitfalls are its own key
  });

  it('draws headless without the lights its view switches off', () => {
    const s = readScene({ lights: [{ type: 'point', position: [0, 0, 1] }, { type: 'ambient' }], view: { lightsOff: [0] } });
    expect(litScene(s).lights).toEqual([{ type: 'ambient', Ia: [0.1, 0.1, 0.1] }]);
    expect('view' in litScene(s)).toBe(false);
    const plain = readScene({});
    expect(litScene(plain)).toBe(plain);
  });
});
