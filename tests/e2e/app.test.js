// End to end: the real page on the Vite dev server, in Debian's Chromium (SwiftShader WebGL),
// driven by puppeteer-core. Its Phong image is held against headless-gl's for the same scene.
// Each test starts from the app freshly loaded (beforeEach), so one failure never fails the next.
import { describe, it, expect, beforeAll, afterAll, beforeEach, afterEach } from 'vitest';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { startApp, ROOT } from '../helpers/app-page.js';
import { createHeadlessContext, destroyHeadless } from '../../src/headless/headless-gl.js';
import { renderScene } from '../../src/headless/render-figure.js';
import { readScene } from '../../src/scene/scene.js';

const root = ROOT;
let app, page;
const problems = [];
const navigations = [];

beforeAll(async () => {
  app = await startApp({ width: 900, height: 650 });
  page = app.page;
  page.on('requestfailed', (r) => problems.push(`request failed: ${r.url()}`));
  page.on('framenavigated', (f) => { if (f === page.mainFrame()) navigations.push(f.url()); });
});

beforeEach(async () => {
  await app.reset();
  navigations.length = 0;
});

// The app never leaves its page: pushState (the scene in the URL) counts as a navigation too,
// so only the path may not change.
afterEach(() => {
  const path = new URL(app.url).pathname;
  expect(navigations.map((u) => new URL(u).pathname).filter((p) => p !== path)).toEqual([]);
});

afterAll(async () => {
  await app?.close();
});

const snapshot = () => page.evaluate(() => {
  const { width, height, data } = window.lab.snapshot();
  return { width, height, data: Array.from(data) };
});
const nextFrame = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
// Mesh loads and the difference map (computed in a worker) finish, then a frame is drawn.
const settled = () => page.evaluate(() => window.lab.settled());
const differing = (a, b) => {
  let n = 0;
  for (let i = 0; i < a.data.length; i += 4) if (Math.abs(a.data[i] - b.data[i]) + Math.abs(a.data[i + 1] - b.data[i + 1]) + Math.abs(a.data[i + 2] - b.data[i + 2]) > 6) n++;
  return n;
};

// The lil-gui controller whose label is `name`, as an element handle on its <select>/<input>.
async function control(name, selector = 'select') {
  const h = await page.evaluateHandle((label, sel) => {
    const c = [...document.querySelectorAll('.lil-controller')].find((el) => el.querySelector('.lil-name')?.textContent === label);
    return c?.querySelector(sel) ?? null;
  }, name, selector);
  const el = h.asElement();
  if (!el) throw new Error(`no "${name}" control in the panel`);
  return el;
}

// Open a closed panel folder by its title (lil-gui hides a closed folder's controls).
async function openFolder(title) {
  await page.evaluate((t) => {
    const el = [...document.querySelectorAll('.lil-title')].find((e) => e.textContent === t);
    if (!el) throw new Error(`no folder "${t}" (there are: ${[...document.querySelectorAll('.lil-title')].map((e) => e.textContent).join(', ')})`);
    if (el.closest('.lil-gui').classList.contains('lil-closed')) el.click();
  }, title);
  await new Promise((r) => setTimeout(r, 350)); // lil-gui's open transition
}

describe('the app in Chromium', () => {
  it('starts on the lit teapot: the canvas is not blank', async () => {
    const img = await snapshot();
    expect(await page.evaluate(() => window.lab.scene.mesh.shape)).toBe('teapot');
    let lit = 0;
    for (let i = 0; i < img.data.length; i += 4) if (img.data[i] + img.data[i + 1] + img.data[i + 2] > 30) lit++;
    expect(lit / (img.width * img.height)).toBeGreaterThan(0.1);
    expect(await page.$eval('#mode-name', (el) => el.textContent)).toBe('Phong:');
  });

  it('changes the pixels when the shading control is switched, and back', async () => {
    const phong = await snapshot();
    const select = await control('shading');
    await select.select('gouraud');
    await nextFrame();
    const gouraud = await snapshot();
    expect(differing(phong, gouraud)).toBeGreaterThan(500);
    expect(await page.$eval('#mode-name', (el) => el.textContent)).toBe('Gouraud:');
    await select.select('flat');
    await nextFrame();
    expect(differing(gouraud, await snapshot())).toBeGreaterThan(500);
    await select.select('phong');
    await nextFrame();
    expect(differing(phong, await snapshot())).toBe(0);
  });

  it('orbits with a mouse drag and zooms with the wheel', async () => {
    const before = await snapshot();
    const eye0 = await page.evaluate(() => [...window.lab.scene.camera.eye]);
    await page.mouse.move(300, 300);
    await page.mouse.down();
    await page.mouse.move(380, 320, { steps: 5 });
    await page.mouse.up();
    await nextFrame();
    const eye1 = await page.evaluate(() => [...window.lab.scene.camera.eye]);
    expect(eye1).not.toEqual(eye0);
    const at = await page.evaluate(() => window.lab.scene.camera.at);
    const dist = (e) => Math.hypot(e[0] - at[0], e[1] - at[1], e[2] - at[2]);
    expect(dist(eye1)).toBeCloseTo(dist(eye0), 4); // an orbit keeps the distance
    expect(differing(before, await snapshot())).toBeGreaterThan(500);
    await page.mouse.move(300, 300);
    await page.mouse.wheel({ deltaY: 300 });
    await nextFrame();
    const eye2 = await page.evaluate(() => [...window.lab.scene.camera.eye]);
    expect(dist(eye2)).toBeGreaterThan(dist(eye1) * 1.2);
  });

  it('reloads the mesh from the panel: the sphere and its segments control', async () => {
    const before = await snapshot();
    await (await control('mesh')).select('sphere');
    await page.waitForFunction(() => window.lab.scene.mesh.shape === 'sphere');
    await nextFrame();
    // A UV sphere has 2 * segments * (rings - 1) triangles and 2 + (rings - 1) * segments vertices.
    expect(await page.$eval('#stats', (el) => el.textContent)).toMatch(new RegExp(`^${2 * 32 * 15} triangles, ${2 + 15 * 32} vertices \\(unweighted normals off the true one: [0-9.]+° mean, [0-9.]+° max at the vertices, [0-9.]+° max across the faces\\) · frame [0-9.]+ ms$`));
    expect(differing(before, await snapshot())).toBeGreaterThan(500);
    const segments = await control('segments', 'input');
    await segments.click({ count: 3 });
    await segments.type('8');
    await segments.press('Enter');
    await page.waitForFunction(() => window.lab.scene.mesh.segments === 8);
    await nextFrame();
    expect(await page.$eval('#stats', (el) => el.textContent)).toMatch(new RegExp(`^${2 * 8 * 15} triangles, ${2 + 15 * 8} vertices`));
  });

  it('adds a light from the panel, edits it, and removes it again', async () => {
    await (await control('mesh')).select('teapot');
    await page.waitForFunction(() => window.lab.scene.mesh.shape === 'teapot');
    await nextFrame();
    const before = await snapshot();
    await (await control('new light type')).select('directional');
    await (await control('add light', 'button')).click();
    await nextFrame();
    expect(await page.evaluate(() => window.lab.scene.lights.map((l) => l.type))).toEqual(['point', 'directional']);
    const withTwo = await snapshot();
    expect(differing(before, withTwo)).toBeGreaterThan(500);
    // Its folder's controls: the direction of travel.
    const dirX = await control('direction of travel.x', 'input');
    await dirX.click({ count: 3 });
    await dirX.type('1');
    await dirX.press('Enter');
    await page.waitForFunction(() => window.lab.scene.lights[1].direction[0] === 1);
    await nextFrame();
    expect(differing(withTwo, await snapshot())).toBeGreaterThan(100);
    const removes = await page.$$eval('.lil-controller button', (bs) => bs.filter((b) => b.textContent === 'remove this light').length);
    expect(removes).toBe(2);
    await page.evaluate(() => [...document.querySelectorAll('.lil-controller button')].filter((b) => b.textContent === 'remove this light')[1].click());
    await nextFrame();
    expect(await page.evaluate(() => window.lab.scene.lights.length)).toBe(1);
    expect(differing(before, await snapshot())).toBe(0);
  });

  it('switches the specular model and shows the generated GLSL of the current program', async () => {
    const phong = await snapshot();
    await (await control('specular model')).select('blinn-phong');
    await nextFrame();
    expect(differing(phong, await snapshot())).toBeGreaterThan(200);
    await (await control('show generated GLSL', 'input')).click();
    await nextFrame();
    expect(await page.$eval('#program', (el) => el.hidden)).toBe(false);
    const fragment = await page.$eval('#glsl-fragment', (el) => el.textContent);
    expect(fragment).toMatch(/#define BLINN_PHONG 1/);
    expect(fragment).toMatch(/PointLight/);
    expect(fragment).not.toMatch(/SpotLight|DirectionalLight/);
    expect(await page.$eval('#program-summary', (el) => el.textContent)).toMatch(/\d+ programs? compiled so far/);
    await (await control('show generated GLSL', 'input')).click();
    await (await control('specular model')).select('phong');
    await nextFrame();
    expect(differing(phong, await snapshot())).toBe(0);
  });

  it('draws Phong and Blinn-Phong side by side, and flat | Gouraud | Phong with one camera', async () => {
    const single = await snapshot();
    const layout = await control('views');
    await layout.select('Phong | Blinn-Phong (4α)');
    await nextFrame();
    const split = await snapshot();
    expect(differing(single, split)).toBeGreaterThan(1000);
    // One caption per pane, each naming its own specular term.
    const captions = await page.$$eval('#captions .pane-caption', (els) => els.map((e) => e.textContent));
    expect(captions).toHaveLength(2);
    expect(captions[0]).toMatch(/^Phong shading, specular r·v \(Phong\):.*\(r·v\)\^10/);
    expect(captions[1]).toMatch(/^Phong shading, specular n·h \(Blinn-Phong, 4α\):.*\(n·h\)\^40/);
    // And their whole formulas, in the panel's "What each pane draws".

    expect(await page.$$eval('#formulas .formula-entry', (els) => els.map((e) => e.textContent))).toEqual([expect.stringMatching(/^Phong shading, specular r·v \(Phong\):.*max\(r·v, 0\)\^10/), expect.stringMatching(/max\(n·h, 0\)\^40.*h = \(i \+ v\)\/\|i \+ v\|/)]);
    await layout.select('flat | Gouraud | Phong');
    await nextFrame();
    const labels = await page.$$eval('#captions .pane-name', (els) => els.map((e) => e.textContent.split(':')[0]));
    expect(labels).toEqual(['Flat', 'Gouraud', 'Phong']);
    const three = await snapshot();
    // The right third is the Phong view of the same camera: it differs from the flat third.
    const third = Math.floor(three.width / 3);
    let diff = 0;
    for (let y = 0; y < three.height; y++) for (let x = 0; x < third; x++) {
      const a = (y * three.width + x) * 4, b = (y * three.width + x + 2 * third) * 4;
      if (Math.abs(three.data[a] - three.data[b]) > 6) diff++;
    }
    expect(diff).toBeGreaterThan(500);
    await layout.select('single');
    await nextFrame();
    expect(differing(single, await snapshot())).toBe(0);
  });

  it('shows a difference map with its scale, all zero for a mode against itself', async () => {
    await (await control('difference map')).select('Gouraud vs Phong');
    await settled();
    const heat = await page.evaluate(() => window.lab.heat);
    expect(heat.max).toBeGreaterThan(5);
    expect(await page.$eval('#heat-text', (el) => el.textContent)).toMatch(/^\|gouraud − phong\|: max \d+\/255/);
    // The legend is a colour bar with numbers from 0 to the map's scale.
    const ticks = await page.$$eval('#heat-ticks span', (els) => els.map((e) => e.textContent));
    expect(ticks).toHaveLength(4);
    expect([ticks[0], ticks[3]]).toEqual(['0', `${heat.scale}/255`]);
    expect(Number(ticks[1])).toBeCloseTo(heat.scale / 3, 0);
    // "with pitfalls vs without" with no pitfall on: a mode against itself.
    await (await control('difference map')).select('with pitfalls vs without');
    await settled();
    expect(await page.evaluate(() => window.lab.heat.max)).toBe(0);
    // Each pitfall then shows up in the map.
    await openFolder('Pitfalls');
    for (const name of ['no renormalization (Phong)', 'no max(cos θ, 0)']) {
      await (await control(name, 'input')).click();
      await settled();
      expect(await page.evaluate(() => window.lab.heat.max), name).toBeGreaterThan(3);
      await (await control(name, 'input')).click();
    }
    await (await control('difference map')).select('off');
    await nextFrame();
    expect(await page.$eval('#heat', (el) => el.hidden)).toBe(true);
  });

  it('shows M vs M^-T once the scale is non-uniform', async () => {
    await openFolder('Pitfalls');
    await openFolder('Transform');
    const before = await snapshot();
    await (await control('normals by M, not M^-T', 'input')).click();
    await nextFrame();
    expect(differing(before, await snapshot())).toBe(0); // uniform scale: M and M^-T agree
    const sy = await control('scale.y', 'input');
    await sy.click({ count: 3 });
    await sy.type('0.4');
    await sy.press('Enter');
    await page.waitForFunction(() => window.lab.scene.transform.scale[1] === 0.4);
    await nextFrame();
    const wrong = await snapshot();
    await (await control('normals by M, not M^-T', 'input')).click();
    await nextFrame();
    expect(differing(wrong, await snapshot())).toBeGreaterThan(500);
    await sy.click({ count: 3 });
    await sy.type('1');
    await sy.press('Enter');
    await page.waitForFunction(() => window.lab.scene.transform.scale[1] === 1);
    await nextFrame();
  });

  it('probes a pixel on click: n, v, i, cos θ = i·n, r and each term, in the lecture\'s letters', async () => {
    const box = await page.$eval('#view', (el) => { const r = el.getBoundingClientRect(); return { x: r.left + r.width / 2, y: r.top + r.height / 2 }; });
    await page.mouse.click(box.x, box.y);
    await page.waitForFunction(() => !document.getElementById('probe').hidden);
    const text = await page.$eval('#probe-text', (el) => el.textContent);
    expect(text).toMatch(/^Phong, triangle \d+/);
    expect(text).toMatch(/\nn = \(.*v = \(/);
    expect(text).toMatch(/light 1 \(point\): i = \(.*cos θ = i·n = [-0-9.]+ {2}r = \(/);
    expect(text).not.toMatch(/\b[NLVRH] = /);
    expect(text).toMatch(/ambient \(.*diffuse \(.*specular \(/);
    // The probe's colour is the JS twin's; the canvas pixel under the click is the GPU's.
    const r = await page.evaluate(({ x, y }) => window.lab.probeAt(x, y), box);
    const img = await snapshot();
    const px = Math.floor(img.width / 2), py = Math.floor(img.height / 2);
    const o = (py * img.width + px) * 4;
    for (let c = 0; c < 3; c++) expect(Math.abs(img.data[o + c] - r.color[c] * 255)).toBeLessThanOrEqual(3);
    await page.click('#probe-close');
  });

  it('draws the same Phong image as headless-gl for a reference scene (within 2/255 inside the silhouette)', async () => {
    const sceneJSON = JSON.parse(readFileSync(path.join(root, 'tests', 'scenes', 'sphere-coarse.json'), 'utf8'));
    sceneJSON.shading = 'phong';
    // Light markers off: they are the app's, not the renderer's.
    await page.evaluate(async (json) => { window.lab.commit({ view: { markers: false } }); await window.lab.loadScene(json); window.lab.setSize(256, 256); }, sceneJSON);
    const browserImg = await snapshot();
    const gl = createHeadlessContext(256, 256);
    let nodeImg;
    try {
      nodeImg = await renderScene(readScene(sceneJSON), { width: 256, height: 256, gl });
    } finally {
      destroyHeadless(gl);
    }
    // Compare pixels whose 5x5 neighbourhood is all surface in the headless image: the
    // browser's canvas is antialiased at the silhouette, headless-gl's is not.
    const bg = nodeImg.data.slice(0, 3);
    const isBg = (x, y) => { const o = (y * 256 + x) * 4; return nodeImg.data[o] === bg[0] && nodeImg.data[o + 1] === bg[1] && nodeImg.data[o + 2] === bg[2]; };
    let compared = 0, over = 0, worst = 0;
    for (let y = 2; y < 254; y++) {
      for (let x = 2; x < 254; x++) {
        let inside = true;
        for (let dy = -2; dy <= 2 && inside; dy++) for (let dx = -2; dx <= 2 && inside; dx++) inside = !isBg(x + dx, y + dy);
        if (!inside) continue;
        compared++;
        const o = (y * 256 + x) * 4;
        const d = Math.max(...[0, 1, 2].map((k) => Math.abs(browserImg.data[o + k] - nodeImg.data[o + k])));
        worst = Math.max(worst, d);
        if (d > 2) over++;
      }
    }
    console.log(`browser vs headless-gl Phong: ${compared} interior pixels, worst ${worst}/255, ${over} over 2/255`);
    expect(compared).toBeGreaterThan(20000);
    expect(over / compared).toBeLessThanOrEqual(0.001);
  });

  it('maps a mode against the exact reference: Phong close to it, Gouraud further', async () => {
    await page.evaluate(async () => {
      window.lab.commit({ view: { markers: false } });
      await window.lab.loadScene({ mesh: { shape: 'sphere', segments: 16, rings: 8 }, material: { ka: [0.3, 0.3, 0.3], kd: [0.5, 0.5, 0.5], ks: [0.8, 0.8, 0.8], alpha: 32 }, lights: [{ type: 'point', position: [1, 1, 2], Ia: [0.1, 0.1, 0.1], Id: [0.8, 0.8, 0.8], Is: [0.8, 0.8, 0.8], attenuation: [1, 0, 0] }] });
      window.lab.setSize(200, 200);
    });
    await (await control('difference map')).select('mode vs exact reference');
    await settled();
    const phong = await page.evaluate(() => window.lab.heat);
    expect(await page.$eval('#heat-text', (el) => el.textContent)).toMatch(/^\|phong − exact\|/);
    await page.evaluate(() => window.lab.commit({ scene: { shading: 'gouraud' } }));
    await settled();
    const gouraud = await page.evaluate(() => window.lab.heat);
    expect(gouraud.mean).toBeGreaterThan(2 * phong.mean);
    expect(gouraud.max).toBeGreaterThan(40); // the lost highlight
    await (await control('difference map')).select('off');
    await page.evaluate(() => window.lab.commit({ scene: { shading: 'phong' } }));
  });

  it('chooses the cheapest mode and tessellation within the error budget, and says why', async () => {
    await page.evaluate(async () => {
      window.lab.commit({ view: { markers: false } });
      await window.lab.loadScene({ mesh: { shape: 'sphere', segments: 16, rings: 8 }, material: { ka: [0.3, 0.3, 0.3], kd: [0.5, 0.5, 0.5], ks: [0.8, 0.8, 0.8], alpha: 32 }, lights: [{ type: 'point', position: [1, 1, 2], Ia: [0.1, 0.1, 0.1], Id: [0.8, 0.8, 0.8], Is: [0.8, 0.8, 0.8], attenuation: [1, 0, 0] }] });
      window.lab.setSize(200, 200);
    });
    await openFolder('Auto');
    const budget = await control('error budget (/255, p99)', 'input');
    await budget.click({ count: 3 });
    await budget.type('3');
    await budget.press('Enter');
    await (await control('choose the cheapest', 'button')).click();
    await page.waitForFunction(() => /^Auto: /.test(document.getElementById('auto-text').textContent), { timeout: 60000 });
    const result = await page.evaluate(() => window.lab.runAuto());
    expect(result.budget).toBe(3);
    expect(result.rows).toHaveLength(15); // 3 modes x 5 tessellations
    expect(result.choice).not.toBe(null);
    expect(result.choice.p99).toBeLessThanOrEqual(3);
    // The choice is applied: its mode and tessellation are now the scene's.
    expect(await page.evaluate(() => [window.lab.scene.shading, window.lab.scene.mesh.segments])).toEqual([result.choice.mode, result.choice.segments]);
    // Flat never meets a 3/255 budget on a curved surface; 8 segments of anything neither.
    expect(result.rows.filter((r) => r.mode === 'flat').every((r) => r.p99 > 3)).toBe(true);
    expect(await page.$eval('#auto-text', (el) => el.textContent)).toMatch(/the cheapest of \d+ that meet the budget/);
  });

  it('logged no console error and no failed request in the whole run', () => {
    expect([...problems, ...app.problems]).toEqual([]);
  });
});
