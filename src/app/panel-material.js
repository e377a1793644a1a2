// The panel's Transform folder (a non-uniform scale is what makes M^-T differ from M) and its
// Material folder (the coefficients, the shininess, the specular model with its note).
import { SPECULAR_MODELS } from '../scene/scene.js';
import { specularChange, layoutFixesSpecular } from './state.js';
import { showNote, noteAfter } from './panel-model.js';

export function transformFolder({ gui, model, commitScene }) {
  const tf = gui.addFolder('Transform');
  const T = model.scene.transform;
  ['x', 'y', 'z'].forEach((axis, i) => tf.add(T.scale, String(i), 0.1, 3, 0.01).name(`scale.${axis}`).onChange(() => commitScene({ transform: { scale: [...T.scale] } }, 'scale')));
  ['x', 'y', 'z'].forEach((axis, i) => tf.add(T.rotate, String(i), -180, 180, 1).name(`rotate.${axis} (deg)`).onChange(() => commitScene({ transform: { rotate: [...T.rotate] } }, 'rotate')));
  tf.close();
}

export function materialFolder({ store, gui, model, commitScene }) {
  const mat = gui.addFolder('Material');
  const M = model.scene.material;
  mat.addColor(M, 'ka').name('ka (ambient)').onChange(() => commitScene({ material: { ka: [...M.ka] } }, 'ka'));
  mat.addColor(M, 'kd').name('kd (diffuse)').onChange(() => commitScene({ material: { kd: [...M.kd] } }, 'kd'));
  mat.addColor(M, 'ks').name('ks (specular)').onChange(() => commitScene({ material: { ks: [...M.ks] } }, 'ks'));
  mat.add(M, 'alpha', 0.5, 1024, 0.5).name('α (shininess)').onChange((v) => commitScene({ material: { alpha: v } }, 'alpha'));
  const specularCtl = mat.add(M, 'specular', SPECULAR_MODELS).name('specular model').onChange((v) => store.commit(specularChange(store.state, v), { source: 'panel:specular' }));
  const specularNote = noteAfter(specularCtl, 'specular-note');
  // Blinn-Phong's n.h falls off about half as fast as Phong's r.v: 4α gives a similar highlight.
  mat.add({ x4: () => commitScene({ material: { alpha: Math.min(1024, store.state.scene.material.alpha * 4) } }, 'x4') }, 'x4').name('α × 4 (Phong α → Blinn-Phong)');
  mat.add({ d4: () => commitScene({ material: { alpha: Math.max(0.5, store.state.scene.material.alpha / 4) } }, 'd4') }, 'd4').name('α ÷ 4 (Blinn-Phong → Phong α)');
  return {
    sync(state) {
      const { layout } = state.view;
      showNote(specularNote, layoutFixesSpecular(layout) ? `The ${layout} views each draw their own specular model; choosing one shows it alone.` : '');
    },
  };
}
