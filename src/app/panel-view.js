// The panel's View folder (layouts, the difference map, markers, the GLSL, the plots and their
// fold button, the background, PNG, help, picture-only) and its Auto folder (the cheapest mode
// within an error budget, measured).
import { VIEW_LAYOUTS, DIFFERENCES } from './state.js';

export function viewFolder({ store, gui, model, actions, commitScene, commitView }) {
  const V = model.view;
  const folder = gui.addFolder('View');
  folder.add(V, 'layout', Object.keys(VIEW_LAYOUTS)).name('views').onChange((v) => commitView({ layout: v }, 'layout'));
  folder.add(V, 'difference', DIFFERENCES).name('difference map').onChange((v) => commitView({ difference: v }, 'difference'));
  folder.add(V, 'markers').name('light markers').onChange((v) => commitView({ markers: v }, 'markers'));
  folder.add(V, 'glsl').name('show generated GLSL').onChange((v) => commitView({ glsl: v }, 'glsl'));
  folder.add(V, 'plots').name('falloff plots').onChange((v) => commitView({ plots: v }, 'plots'));
  // The plots fold away from where they are (on a phone they fill much of the sheet).
  const plotsToggle = document.createElement('button');
  plotsToggle.type = 'button';
  plotsToggle.id = 'plots-toggle';
  plotsToggle.setAttribute('aria-controls', 'plots');
  plotsToggle.addEventListener('click', () => commitView({ plots: !store.state.view.plots }, 'plots'));
  document.getElementById('plots')?.before(plotsToggle);
  folder.addColor(model.scene, 'background').name('background').onChange(() => commitScene({ background: [...model.scene.background] }, 'background'));
  folder.add({ save: () => actions.screenshot() }, 'save').name('save PNG (s)');
  folder.add({ help: () => commitView({ help: !store.state.view.help }, 'help') }, 'help').name('keyboard shortcuts (?)');
  folder.add({ hide: () => commitView({ chrome: false }, 'chrome') }, 'hide').name('picture only, for projecting (f)');

  const auto = gui.addFolder('Auto');
  auto.add(V, 'budget', 0.5, 20, 0.5).name('error budget (/255, p99)').onChange((v) => commitView({ budget: v }, 'budget'));
  auto.add({ choose: () => actions.runAuto() }, 'choose').name('choose the cheapest');
  auto.close();

  return {
    sync(state) {
      plotsToggle.textContent = state.view.plots ? '▾ Falloff plots (hide)' : '▸ Falloff plots (show)';
      plotsToggle.setAttribute('aria-expanded', String(state.view.plots));
    },
  };
}
