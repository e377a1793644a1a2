// The panel's Scenes folder: the presets that teach one thing each (with the one-line lesson of
// the one on screen, while the scene is still it) and scene files.
import { PRESETS } from './presets.js';

const NO_PRESET = '(choose a scene)';

export function scenesFolder({ gui, ui, actions }) {
  ui.preset = NO_PRESET;
  let shownPreset = null; // the preset whose note is shown, while the scene is still it
  const folder = gui.addFolder('Scenes');
  folder.add(ui, 'preset', [NO_PRESET, ...PRESETS.map((p) => p.name)]).name('scene').onChange((name) => {
    const p = PRESETS.find((x) => x.name === name);
    if (p) actions.loadPreset(p.id);
  });
  const teaches = document.createElement('p');
  teaches.className = 'lil-note';
  teaches.id = 'preset-note';
  folder.$children.append(teaches);
  folder.add({ open: () => actions.pickSceneFile() }, 'open').name('open scene file…');
  folder.add({ save: () => actions.saveSceneFile() }, 'save').name('save scene file');

  function showPreset(preset) {
    shownPreset = preset;
    ui.preset = preset ? preset.name : NO_PRESET;
    teaches.textContent = preset ? preset.teaches : '';
    teaches.hidden = !preset;
    gui.controllersRecursive().forEach((c) => c.updateDisplay());
  }
  return {
    showPreset,
    sync() { if (shownPreset && !actions.isPreset(shownPreset)) showPreset(null); },
  };
}
