// npm run bench -- reference [--before=REF] [--runs=N] [--quick] [--no-browser]
// The JS reference (src/reference/reference.js referenceImage, mode 'exact') of the default
// scene (the lecture's teapot) at 1280x800: a given commit ("before", default beacd73, the last
// commit before the frame work) against the working tree ("after"), side by side in one run.
//
// "before" is `git archive REF` unpacked into a temporary folder with node_modules symlinked to
// ours; each version runs in its own child Node process, which loads its own src/ (scene, mesh,
// normals, reference) once and then renders when told to. The parent alternates them (B A, A B,
// B A, ...), one at a time, so machine noise lands on both alike and neither competes with the
// other for a core; it reports the medians, the speed-up (before / after), and how far the two
// images are apart: a speed-up that changes the picture shows here. The temporary folder is
// removed at the end (also on error or Ctrl-C).
//
// Each timed render gets a fresh scene object (defaultScene() returns a new copy), as the app
// passes a new scene after every change; the mesh is the same object throughout, as in the app
// (loadMesh, then withNormals: the CPU mesh the app keeps). Loading and preparing the mesh is not
// timed.
//
// Then the same two versions in Chromium (what the app's worker runs), unless --no-browser: a
// Vite server per tree, a page each in one browser, renders alternating as above, no forced
// collection (a page cannot force one).
//
// The same file is the child: `reference.bench.mjs --worker=TREE` (started by the parent).
import { fork, spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, symlinkSync, existsSync, mkdirSync } from 'node:fs';
import { tmpdir, loadavg, cpus } from 'node:os';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const WIDTH = 1280;
const HEIGHT = 800;
const DEFAULT_BEFORE = 'beacd73';

const here = fileURLToPath(import.meta.url);

function option(name, fallback) {
  const args = process.argv.slice(2);
  for (let k = 0; k < args.length; k++) {
    if (args[k].startsWith(`--${name}=`)) return args[k].slice(name.length + 3);
    if (args[k] === `--${name}` && args[k + 1] !== undefined && !args[k + 1].startsWith('--')) return args[k + 1];
  }
  return fallback;
}

// ---- the child: one version's reference, rendering on request --------------------------------
async function worker(tree) {
  // A file's path in this tree: the folders moved (src/scene.js became src/scene/scene.js).
  const load = async (files, names) => {
    const file = files.find((f) => existsSync(path.join(tree, f)));
    const mod = await import(pathToFileURL(path.join(tree, file ?? files[0])).href);
    for (const n of names) if (typeof mod[n] !== 'function') throw new Error(`${path.join(tree, file)} has no export ${n}()`);
    return mod;
  };
  const { defaultScene } = await load(['src/scene/scene.js', 'src/scene.js'], ['defaultScene']);
  const { loadMesh } = await load(['src/mesh/load.js'], ['loadMesh']);
  const { withNormals } = await load(['src/mesh/prepare.js'], ['withNormals']);
  const { referenceImage } = await load(['src/reference/reference.js'], ['referenceImage']);
  const first = defaultScene();
  const mesh = withNormals(await loadMesh(first.mesh), first.normals);
  let last = null;
  process.on('message', async (msg) => {
    try {
      if (msg.cmd === 'render') {
        const scene = defaultScene();
        last = null;
        globalThis.gc?.();
        const t0 = performance.now();
        let image = referenceImage(scene, mesh, { width: WIDTH, height: HEIGHT, mode: 'exact' });
        if (typeof image?.then === 'function') image = await image; // should it become async
        const ms = performance.now() - t0;
        if (!(image?.data?.length === WIDTH * HEIGHT * 4)) throw new Error(`referenceImage gave no ${WIDTH}x${HEIGHT} RGBA image`);
        last = image;
        process.send({ ms, method: image.method });
      } else if (msg.cmd === 'image') {
        process.send({ data: last.data, color: last.color ?? null, coverage: last.coverage ?? null, width: last.width, height: last.height });
      } else if (msg.cmd === 'exit') {
        process.exit(0);
      }
    } catch (err) {
      process.send({ error: err.stack ?? String(err) });
    }
  });
  process.send({ ready: true, triangles: mesh.cells.length / 3, vertices: mesh.positions.length / 3 });
}

// ---- the parent ---------------------------------------------------------------------------
function git(args, cwd) {
  const r = spawnSync('git', args, { cwd, encoding: 'utf8', maxBuffer: 1 << 26 });
  if (r.status !== 0) throw new Error(`git ${args.join(' ')}: ${(r.stderr || r.stdout).trim()}`);
  return r.stdout.trim();
}

function startWorker(tree, root) {
  // The tree's own ?raw hooks when it has them (older trees do), else ours.
  const own = path.join(tree, 'scripts', 'register-raw.mjs');
  const hooks = existsSync(own) ? own : path.join(root, 'scripts', 'register-raw.mjs');
  const child = fork(here, [`--worker=${tree}`], {
    cwd: tree,
    execArgv: ['--expose-gc', '--import', pathToFileURL(hooks).href],
    serialization: 'advanced', // typed arrays cross intact
    stdio: ['ignore', 'inherit', 'inherit', 'ipc'],
  });
  const waiting = [];
  child.on('message', (m) => waiting.shift()?.resolve(m));
  child.on('exit', (code) => { for (const w of waiting.splice(0)) w.reject(new Error(`the ${tree} child exited (code ${code})`)); });
  const next = () => new Promise((resolve, reject) => waiting.push({ resolve, reject })).then((m) => {
    if (m.error) throw new Error(`in ${tree}:\n${m.error}`);
    return m;
  });
  return {
    child,
    ready: next(),
    ask(cmd) { const p = next(); child.send({ cmd }); return p; },
    stop() { if (child.exitCode === null) child.send({ cmd: 'exit' }); },
  };
}

const median = (xs) => { const s = [...xs].sort((a, b) => a - b); return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2; };

/** How far apart two reference images are: 8-bit RGB over all pixels, the float colour, coverage. */
export function agreement(a, b) {
  if (a.width !== b.width || a.height !== b.height) return { sameSize: false };
  const n = a.width * a.height;
  let maxByte = 0, pixelsDiffering = 0;
  for (let k = 0; k < n; k++) {
    let d = 0;
    for (let c = 0; c < 4; c++) d = Math.max(d, Math.abs(a.data[k * 4 + c] - b.data[k * 4 + c]));
    if (d > 0) pixelsDiffering++;
    if (d > maxByte) maxByte = d;
  }
  let maxColor = null;
  if (a.color && b.color && a.color.length === b.color.length) {
    maxColor = 0;
    for (let k = 0; k < a.color.length; k++) maxColor = Math.max(maxColor, Math.abs(a.color[k] - b.color[k]));
  }
  let coverageDiffering = null;
  if (a.coverage && b.coverage && a.coverage.length === b.coverage.length) {
    coverageDiffering = 0;
    for (let k = 0; k < n; k++) if (a.coverage[k] !== b.coverage[k]) coverageDiffering++;
  }
  return { sameSize: true, pixels: n, maxAbsDeltaBytes: maxByte, pixelsDiffering, maxAbsDeltaColor: maxColor, coverageDiffering };
}

// The two trees' references in Chromium: a page per tree, each importing its own src/ from its
// own Vite server; renders alternate as in Node. Returns the times per version.
async function inChromium(trees, runs) {
  const { createServer } = await import('vite');
  const { launchBrowser } = await import('../tests/helpers/browser.js');
  const servers = [];
  const { browser, close } = await launchBrowser();
  try {
    const pages = {};
    for (const [name, root] of Object.entries(trees)) {
      const server = await createServer({ root, configFile: path.join(root, 'vite.config.js'), logLevel: 'error', server: { port: 0, strictPort: false, host: '127.0.0.1', hmr: false } });
      await server.listen();
      servers.push(server);
      const page = await browser.newPage();
      await page.goto(`${server.resolvedUrls.local[0]}index.html`, { waitUntil: 'load' });
      // A string, so the page's own module loader does the imports.
      await page.evaluate(`(async () => {
        const { referenceImage } = await import('/src/reference/reference.js');
        const { defaultScene } = await import('/src/scene/scene.js').catch(() => import('/src/scene.js'));
        const { loadMesh } = await import('/src/mesh/load.js');
        const { withNormals } = await import('/src/mesh/prepare.js');
        const first = defaultScene();
        const mesh = withNormals(await loadMesh(first.mesh), first.normals);
        window.benchRender = () => {
          const t0 = performance.now();
          const image = referenceImage(defaultScene(), mesh, { width: ${WIDTH}, height: ${HEIGHT}, mode: 'exact' });
          const ms = performance.now() - t0;
          let covered = 0;
          for (let k = 0; k < image.coverage.length; k++) covered += image.coverage[k];
          return { ms, covered };
        };
      })()`);
      pages[name] = page;
    }
    const times = { before: [], after: [] }, covered = {};
    for (const name of ['before', 'after']) await pages[name].evaluate(() => window.benchRender()); // warm-up
    for (let k = 0; k < runs; k++) {
      for (const name of k % 2 ? ['after', 'before'] : ['before', 'after']) {
        const r = await pages[name].evaluate(() => window.benchRender());
        times[name].push(r.ms);
        covered[name] = r.covered;
      }
    }
    return { times, covered, version: await browser.version() };
  } finally {
    await close();
    for (const s of servers) await s.close();
  }
}

async function main() {
  const { ROOT, writeResult, table } = await import('./lib.mjs');
  const beforeRef = option('before', DEFAULT_BEFORE);
  const runs = Number(option('runs', process.argv.includes('--quick') ? '3' : '9'));
  if (!(Number.isInteger(runs) && runs >= 1)) throw new Error(`--runs must be a positive integer, got ${option('runs')}`);
  let beforeSha;
  try {
    beforeSha = git(['rev-parse', '--verify', '--quiet', `${beforeRef}^{commit}`], ROOT);
  } catch {
    throw new Error(`--before=${beforeRef}: not a commit of this repository`);
  }
  const head = git(['rev-parse', 'HEAD'], ROOT);
  const dirty = git(['status', '--porcelain', '--untracked-files=no', '--', 'src', 'shaders'], ROOT) !== '';
  const beforeSubject = git(['log', '-1', '--format=%s', beforeSha], ROOT);

  const loadBefore = loadavg();
  const tmp = mkdtempSync(path.join(tmpdir(), 'shading-lab-bench-reference-'));
  const workers = [];
  const cleanup = () => {
    for (const w of workers) { try { w.stop(); w.child.kill(); } catch { /* already gone */ } }
    rmSync(tmp, { recursive: true, force: true });
  };
  const onSignal = () => { cleanup(); process.exit(130); };
  process.once('SIGINT', onSignal);
  process.once('SIGTERM', onSignal);
  try {
    const tree = path.join(tmp, 'before');
    mkdirSync(tree);
    const tar = spawnSync('sh', ['-c', `git archive --format=tar ${beforeSha} | tar -x -C "${tree}"`], { cwd: ROOT, encoding: 'utf8' });
    if (tar.status !== 0) throw new Error(`git archive ${beforeSha}: ${tar.stderr.trim()}`);
    symlinkSync(path.join(ROOT, 'node_modules'), path.join(tree, 'node_modules'), 'dir');

    const versions = { before: startWorker(tree, ROOT), after: startWorker(ROOT, ROOT) };
    workers.push(versions.before, versions.after);
    const info = { before: await versions.before.ready, after: await versions.after.ready };
    process.stdout.write(`  default scene (teapot, ${info.after.triangles} triangles), ${WIDTH}x${HEIGHT}, mode 'exact'\n`);
    process.stdout.write(`  before: ${beforeSha.slice(0, 7)} "${beforeSubject}"\n  after:  the working tree (HEAD ${head.slice(0, 7)}${dirty ? ', with uncommitted changes in src/ or shaders/' : ''})\n`);

    // One untimed render each (JIT, lazy tables), then `runs` rounds, alternating who goes first.
    const warm = { before: (await versions.before.ask('render')).ms, after: (await versions.after.ask('render')).ms };
    const times = { before: [], after: [] };
    let method = null;
    for (let k = 0; k < runs; k++) {
      for (const name of k % 2 ? ['after', 'before'] : ['before', 'after']) {
        const r = await versions[name].ask('render');
        times[name].push(r.ms);
        method ??= r.method;
        process.stdout.write(`  round ${k + 1}: ${name.padEnd(6)} ${r.ms.toFixed(0)} ms\n`);
      }
    }
    const images = { before: await versions.before.ask('image'), after: await versions.after.ask('image') };
    const agree = agreement(images.before, images.after);
    const med = { before: median(times.before), after: median(times.after) };
    const speedup = med.before / med.after;
    // Minima too: on a shared machine other work only ever adds time.
    const speedupOfMinima = Math.min(...times.before) / Math.min(...times.after);
    const load = loadavg();

    const rows = ['before', 'after'].map((n) => ({
      version: n === 'before' ? `before (${beforeSha.slice(0, 7)})` : 'after (working tree)',
      'median ms': med[n].toFixed(0),
      'min ms': Math.min(...times[n]).toFixed(0),
      'max ms': Math.max(...times[n]).toFixed(0),
      'warm-up ms': warm[n].toFixed(0),
    }));
    process.stdout.write(`\nJS reference, default teapot at ${WIDTH}x${HEIGHT} ('exact', ${method}), medians of ${runs} alternating renders each:\n${table(rows, Object.keys(rows[0]))}\n`);
    process.stdout.write(`speed-up (before / after): ${speedup.toFixed(2)}x of the medians, ${speedupOfMinima.toFixed(2)}x of the minima   (goal: at least 3.5x)\n`);
    process.stdout.write(agree.sameSize
      ? `pixel agreement: max |delta| ${agree.maxAbsDeltaBytes}/255 over all ${agree.pixels} pixels (${agree.pixelsDiffering} differ)` +
        `${agree.maxAbsDeltaColor === null ? '' : `, float colour max |delta| ${agree.maxAbsDeltaColor.toExponential(2)}`}` +
        `${agree.coverageDiffering === null ? '' : `, coverage differs at ${agree.coverageDiffering} pixels`}\n`
      : `pixel agreement: the images differ in size (${images.before.width}x${images.before.height} against ${images.after.width}x${images.after.height})\n`);
    process.stdout.write(`load average (1, 5, 15 min): ${loadBefore.map((x) => x.toFixed(2)).join(', ')} at the start, ${load.map((x) => x.toFixed(2)).join(', ')} at the end (${cpus().length} cores)\n`);
    let chromium = null;
    if (!process.argv.includes('--no-browser')) {
      process.stdout.write('\nthe same in Chromium (a page per version, no forced collection):\n');
      const c = await inChromium({ before: tree, after: ROOT }, runs);
      const cm = { before: median(c.times.before), after: median(c.times.after) };
      const crow = ['before', 'after'].map((n) => ({
        version: n === 'before' ? `before (${beforeSha.slice(0, 7)})` : 'after (working tree)',
        'median ms': cm[n].toFixed(0),
        'min ms': Math.min(...c.times[n]).toFixed(0),
        'max ms': Math.max(...c.times[n]).toFixed(0),
        'covered pixels': String(c.covered[n]),
      }));
      process.stdout.write(`${c.version}, medians of ${runs} alternating renders each:\n${table(crow, Object.keys(crow[0]))}\n`);
      process.stdout.write(`speed-up in Chromium (before / after): ${(cm.before / cm.after).toFixed(2)}x of the medians, ${(Math.min(...c.times.before) / Math.min(...c.times.after)).toFixed(2)}x of the minima\n`);
      chromium = { browser: c.version, timesMs: c.times, medianMs: cm, speedup: cm.before / cm.after, covered: c.covered };
    }
    const file = writeResult('reference', {
      scene: 'defaultScene() (teapot)', width: WIDTH, height: HEIGHT, mode: 'exact', method, triangles: info.after.triangles,
      before: { ref: beforeRef, sha: beforeSha, subject: beforeSubject },
      after: { head, uncommittedChanges: dirty },
      runs, warmupMs: warm, timesMs: times, medianMs: med, speedup, speedupOfMinima, agreement: agree, chromium,
      loadavg: { start: loadBefore, end: load }, cores: cpus().length, cpu: cpus()[0]?.model,
    });
    process.stdout.write(`results: ${path.relative(ROOT, file)}\n`);
  } finally {
    cleanup();
  }
}

const workerTree = option('worker', null);
if (workerTree) {
  worker(workerTree).catch((err) => {
    if (process.send) process.send({ error: err.stack ?? String(err) }, () => process.exit(1));
    else { process.stderr.write(`${err.stack ?? err}\n`); process.exit(1); }
  });
} else {
  main().catch((err) => { process.stderr.write(`bench reference: ${err.message ?? err}\n`); process.exit(1); });
}
