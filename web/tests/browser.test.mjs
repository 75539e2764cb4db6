// The page in headless Chromium (Debian's, driven by playwright-core) against the native
// `llum` (scripts/web.sh --test runs it): the page loads clean on the GPU renderer (llum's
// GlRenderer on WebGL2, SwiftShader here) and draws what the native `llum render` draws on
// llvmpipe, falls back to the CPU reference without WebGL2; with the CPU reference it renders
// what `llum render --backend cpu` renders, explains a pixel as `llum explain` does, and shows
// a malformed scene's error as the command line does while keeping the last scene, renders a
// dropped model (OBJ, PLY, OFF, STL) as the command line does, and reads a scene file from a
// URL.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { serve } from './server.mjs';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const SITE = process.env.LLUM_SITE ?? join(ROOT, 'build-web/site');
const LLUM = process.env.LLUM_BIN ?? join(ROOT, 'build/llum');
const OUT = process.env.LLUM_WEB_OUT ?? join(ROOT, 'build-web/test-out');
const SIZE = '256x192';

// tests/Tolerance.h, the one place the image tolerances are kept.
const TOLERANCE = Object.fromEntries(
  [...readFileSync(join(ROOT, 'tests/Tolerance.h'), 'utf8')
    .matchAll(/constexpr \w+ (\w+) = ([\d.]+);/g)].map((m) => [m[1], Number(m[2])]));

let server, browser;
const consoleErrors = [];
const measured = {};

before(async () => {
  mkdirSync(OUT, { recursive: true });
  server = await serve(SITE);
  browser = await chromium.launch({
    executablePath: process.env.LLUM_CHROMIUM ?? '/usr/bin/chromium',
    args: ['--no-sandbox', '--enable-unsafe-swiftshader', '--headless=new'],
  });
});

after(async () => {
  writeFileSync(join(OUT, 'measured.json'), JSON.stringify(measured, null, 2) + '\n');
  console.log('measured:', JSON.stringify(measured, null, 2));
  await browser?.close();
  server?.close();
});

async function open(query) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(`${query}: ${m.text()}`); });
  page.on('pageerror', (e) => consoleErrors.push(`${query}: ${e.message}`));
  await page.goto(`http://127.0.0.1:${server.address().port}/${query}`);
  await page.evaluate(() => window.llumReady);
  return page;
}

async function snapshot(page, name) {
  const url = await page.evaluate(() => window.llumSnapshot());
  const file = join(OUT, `${name}.png`);
  writeFileSync(file, Buffer.from(url.split(',')[1], 'base64'));
  return file;
}

// A click on the centre of image pixel (x, y), wherever the canvas is and however it is scaled.
async function clickPixel(page, x, y) {
  const at = await page.evaluate(([x, y]) => {
    const c = document.getElementById('picture');
    const r = c.getBoundingClientRect();
    return [r.left + c.clientLeft + (x + 0.5) * c.clientWidth / c.width,
      r.top + c.clientTop + (y + 0.5) * c.clientHeight / c.height];
  }, [x, y]);
  await page.mouse.click(at[0], at[1]);
}

function llum(args, options = {}) {
  return execFileSync(LLUM, args, { encoding: 'utf8', ...options });
}

// `llum compare`'s figures for two PNGs (its exit status says pass or fail; both are read).
function compare(a, b, maxDiff = TOLERANCE.IMAGE_MAX_DIFF) {
  const r = spawnSync(LLUM, ['compare', a, b, '--max-diff', String(maxDiff),
    '--max-fraction', String(TOLERANCE.IMAGE_MAX_FRACTION)], { encoding: 'utf8' });
  const figures = Object.fromEntries(r.stdout.trim().split(/\s+/).reduce((pairs, word, i, all) =>
    (i % 2 === 0 ? [...pairs, [word, Number(all[i + 1])]] : pairs), []));
  assert.ok('max_diff' in figures, `llum compare said: ${r.stdout} ${r.stderr}`);
  return figures;
}

function expectSame(page, native, name) {
  const figures = compare(page, native);
  measured[name] = { max_diff: figures.max_diff, fraction_over: figures.fraction_over };
  assert.ok(figures.max_diff <= TOLERANCE.IMAGE_HARD_MAX_DIFF, `${name}: ${JSON.stringify(figures)}`);
  assert.ok(figures.fraction_over <= TOLERANCE.IMAGE_MAX_FRACTION, `${name}: ${JSON.stringify(figures)}`);
}

// The page's GPU renderer (SwiftShader) against the native one (llvmpipe): tests/Tolerance.h's
// IMAGE_MAX_DIFF and IMAGE_MAX_FRACTION, as for any two renderers. Not IMAGE_HARD_MAX_DIFF:
// it holds where coverage is bit-exact (llvmpipe and the CPU reference share their fixed-point
// edges), and SwiftShader's edges are its own, so a pixel whose centre lies within a subpixel
// of an edge can belong to the other triangle there (a silhouette pixel shows the floor, a flat
// pixel its neighbour's colour). The pixels over it are counted in measured.json instead.
function expectSameAcrossRasterisers(page, native, name) {
  const figures = compare(page, native);
  const hard = compare(page, native, TOLERANCE.IMAGE_HARD_MAX_DIFF);
  measured[name] = { max_diff: figures.max_diff, fraction_over: figures.fraction_over,
    pixels_over: figures.pixels_over, pixels_over_hard_max: hard.pixels_over };
  assert.ok(figures.fraction_over <= TOLERANCE.IMAGE_MAX_FRACTION, `${name}: ${JSON.stringify(figures)}`);
}

test('the page loads with no console error, drawing with the GPU renderer', async () => {
  const page = await open('');
  measured.firstFrameMs = await page.evaluate(() => window.llumFirstFrameMs);
  assert.equal(await page.evaluate(() => window.llumRenderer()), 'gpu');
  measured.webglDevice = await page.evaluate(() => window.llumLab().deviceName());
  assert.match(await page.textContent('#status'), /512x512, phong: .* by the GPU \(WebGL2\)$/);
  assert.equal(await page.isHidden('#note'), true);
  assert.equal(await page.inputValue('#renderer'), 'gpu');
  await page.close();
  const cpu = await open('?renderer=cpu');
  measured.firstFrameMsCpu = await cpu.evaluate(() => window.llumFirstFrameMs);
  assert.match(await cpu.textContent('#status'), /512x512, phong: .* by the CPU reference$/);
  await cpu.close();
  assert.deepEqual(consoleErrors, []);
});

test('the renderer select switches between the GPU and the CPU reference', async () => {
  const page = await open(`?size=${SIZE}`);
  const gpu = await page.evaluate(() => window.llumSnapshot());
  await page.selectOption('#renderer', 'cpu');
  assert.equal(await page.evaluate(() => window.llumRenderer()), 'cpu');
  assert.match(await page.textContent('#status'), /by the CPU reference$/);
  const cpu = await snapshot(page, 'page-select-cpu');
  const native = join(OUT, 'native-select-cpu.png');
  const scene = join(OUT, 'select.json');
  writeFileSync(scene, await page.evaluate(() => window.llumSceneJson()));
  llum(['render', scene, '-o', native, '--backend', 'cpu', '--quiet']);
  expectSame(cpu, native, 'select-cpu');
  await page.selectOption('#renderer', 'gpu');
  assert.equal(await page.evaluate(() => window.llumRenderer()), 'gpu');
  assert.match(await page.textContent('#status'), /by the GPU \(WebGL2\)$/);
  assert.equal(await page.evaluate(() => window.llumSnapshot()), gpu);
  // The light's slider moved on the GPU (uniforms only, the meshes stay uploaded): the
  // native render of the moved light, to the cross-rasteriser tolerance.
  await page.$eval('#lx', (e) => { e.value = '-1'; e.dispatchEvent(new Event('input')); });
  const moved = await snapshot(page, 'page-select-gpu-moved');
  assert.notEqual(await page.evaluate(() => window.llumSnapshot()), gpu);
  const movedScene = join(OUT, 'select-moved.json');
  writeFileSync(movedScene, await page.evaluate(() => window.llumSceneJson()));
  const movedNative = join(OUT, 'native-select-gpu-moved.png');
  llum(['render', movedScene, '-o', movedNative, '--backend', 'gl', '--quiet']);
  expectSameAcrossRasterisers(moved, movedNative, 'select-gpu-moved');
  await page.close();
});

test('without WebGL2 the page draws with the CPU reference and says so', async () => {
  const page = await browser.newPage();
  page.on('pageerror', (e) => consoleErrors.push(`no WebGL2: ${e.message}`));
  await page.addInitScript(() => {
    const getContext = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
      return type === 'webgl2' ? null : getContext.call(this, type, ...rest);
    };
  });
  await page.goto(`http://127.0.0.1:${server.address().port}/?size=${SIZE}`);
  await page.evaluate(() => window.llumReady);
  assert.equal(await page.evaluate(() => window.llumRenderer()), 'cpu');
  assert.equal(await page.isHidden('#note'), false);
  assert.match(await page.textContent('#note'), /^WebGL2 is not available here .*the CPU reference$/);
  assert.equal(await page.inputValue('#renderer'), 'cpu');
  await page.close();
});

// The GPU renderer (SwiftShader's WebGL2) against the native GPU renderer (llvmpipe): two
// rasterisers, so tests/Tolerance.h's tolerances, not byte equality.
for (const mode of ['none', 'flat', 'gouraud', 'phong']) {
  test(`${mode}, GPU: the default scene as the native llum render (OpenGL, llvmpipe)`, async () => {
    const page = await open(`?renderer=gpu&shading=${mode}&size=${SIZE}`);
    assert.equal(await page.evaluate(() => window.llumRenderer()), 'gpu');
    const scene = join(OUT, `gpu-default-${mode}.json`);
    writeFileSync(scene, await page.evaluate(() => window.llumSceneJson()));
    const mine = await snapshot(page, `page-gpu-default-${mode}`);
    const native = join(OUT, `native-gpu-default-${mode}.png`);
    llum(['render', scene, '-o', native, '--backend', 'gl', '--quiet']);
    expectSameAcrossRasterisers(mine, native, `gpu-default-${mode}`);
    await page.close();
  });
}

test('flat from the first vertex, which WebGL2 cannot: drawn by the CPU reference, with a note', async () => {
  const page = await open(`?renderer=gpu&shading=flat&size=${SIZE}`);
  const scene = JSON.parse(await page.evaluate(() => window.llumSceneJson()));
  scene.provoking_vertex = 'first';
  const file = join(OUT, 'first-vertex.json');
  writeFileSync(file, JSON.stringify(scene, null, 2));
  await page.setInputFiles('#file', file);
  await page.waitForSelector('#note:not([hidden])');
  assert.match(await page.textContent('#note'), /first vertex, which WebGL2 cannot: drawn with the CPU reference/);
  assert.equal(await page.evaluate(() => window.llumRenderer()), 'cpu');
  assert.equal(await page.inputValue('#renderer'), 'gpu');
  const mine = await snapshot(page, 'page-first-vertex');
  const native = join(OUT, 'native-first-vertex.png');
  llum(['render', file, '-o', native, '--backend', 'cpu', '--quiet']);
  expectSame(mine, native, 'first-vertex-flat');
  await page.close();
});

// Multisampling on WebGL2: RenderTarget's multisampled renderbuffers resolved by
// glBlitFramebuffer. Against native llvmpipe the figures are recorded, not checked: where the
// samples of a pixel lie is each implementation's own (OpenGL and OpenGL ES leave it to them),
// so every edge pixel may resolve to another blend.
test('4 samples on the GPU renderer: multisampled, the figures against native llvmpipe recorded', async () => {
  const page = await open(`?renderer=gpu&shading=phong&size=${SIZE}`);
  const single = await page.evaluate(() => window.llumSnapshot());
  const scene = JSON.parse(await page.evaluate(() => window.llumSceneJson()));
  scene.image.samples = 4;
  const file = join(OUT, 'samples4.json');
  writeFileSync(file, JSON.stringify(scene, null, 2));
  await page.setInputFiles('#file', file);
  await page.waitForFunction((single) => window.llumSnapshot() !== single ||
    !document.getElementById('error').hidden, single, { polling: 100 });
  assert.equal(await page.isHidden('#error'), true, await page.textContent('#error'));
  assert.equal(await page.evaluate(() => window.llumRenderer()), 'gpu');
  const mine = await snapshot(page, 'page-gpu-samples4');
  const native = join(OUT, 'native-gpu-samples4.png');
  llum(['render', file, '-o', native, '--backend', 'gl', '--quiet']);
  const figures = compare(mine, native);
  const hard = compare(mine, native, TOLERANCE.IMAGE_HARD_MAX_DIFF);
  measured['gpu-samples4-phong'] = { max_diff: figures.max_diff, fraction_over: figures.fraction_over,
    pixels_over: figures.pixels_over, pixels_over_hard_max: hard.pixels_over };
  await page.close();
});

for (const mode of ['none', 'flat', 'gouraud', 'phong']) {
  test(`${mode}: the default scene as the native llum render --backend cpu`, async () => {
    const page = await open(`?renderer=cpu&shading=${mode}&size=${SIZE}`);
    const scene = join(OUT, `default-${mode}.json`);
    writeFileSync(scene, await page.evaluate(() => window.llumSceneJson()));
    const mine = await snapshot(page, `page-default-${mode}`);
    const native = join(OUT, `native-default-${mode}.png`);
    llum(['render', scene, '-o', native, '--backend', 'cpu', '--quiet']);
    expectSame(mine, native, `default-${mode}`);
    await page.close();
  });
}

test('a scene file of docs/scenes as the native render of the same file', async () => {
  const page = await open(`?renderer=cpu&scene=floor&shading=gouraud&size=${SIZE}`);
  const mine = await snapshot(page, 'page-floor-gouraud');
  const native = join(OUT, 'native-floor-gouraud.png');
  const [w, h] = SIZE.split('x');
  llum(['render', join(ROOT, 'docs/scenes/floor.json'), '-o', native, '--backend', 'cpu',
    '--shading', 'gouraud', '--width', w, '--height', h, '--quiet']);
  expectSame(mine, native, 'floor-gouraud');
  await page.close();
});

test('a click explains the pixel as llum explain does', async () => {
  const page = await open(`?size=${SIZE}`);
  const scene = join(OUT, 'default-explain.json');
  writeFileSync(scene, await page.evaluate(() => window.llumSceneJson()));
  for (const [x, y] of [[100, 90], [20, 170]]) {
    await clickPixel(page, x, y);
    const text = await page.textContent('#explain');
    assert.equal(text, llum(['explain', scene, '--pixel', `${x},${y}`, '--no-gpu']));
  }
  await page.close();
});

test('a malformed scene file shows its error as the command line and keeps the scene', async () => {
  const page = await open(`?size=${SIZE}`);
  const before = await page.evaluate(() => window.llumSnapshot());
  const text = '{\n  "camera": { "eye": [0, 0, 2] },\n  "lights": [ { "position": [0, 1, ] } ]\n}\n';
  writeFileSync(join(OUT, 'bad.json'), text);
  const cli = spawnSync(LLUM, ['render', 'bad.json', '-o', 'bad.png', '--backend', 'cpu'],
    { cwd: OUT, encoding: 'utf8' });
  assert.equal(cli.status, 1);
  const expected = cli.stderr.trim().replace(/^llum: error: /, '');
  assert.match(expected, /^bad\.json:3:\d+: /);
  await page.setInputFiles('#file', { name: 'bad.json', mimeType: 'application/json', buffer: Buffer.from(text) });
  await page.waitForSelector('#error:not([hidden])');
  assert.equal(await page.textContent('#error'), expected);
  assert.equal(await page.evaluate(() => window.llumSnapshot()), before);
  // The page still works: a good file after the bad one is drawn.
  await page.setInputFiles('#file', join(ROOT, 'docs/scenes/close-light.json'));
  await page.waitForSelector('#error', { state: 'hidden' });
  assert.notEqual(await page.evaluate(() => window.llumSnapshot()), before);
  await page.close();
});

// A File dropped on the picture, as a user drops one from the desktop.
async function drop(page, name, bytes) {
  const transfer = await page.evaluateHandle(([name, bytes]) => {
    const t = new DataTransfer();
    t.items.add(new File([new Uint8Array(bytes)], name));
    return t;
  }, [name, [...bytes]]);
  await page.dispatchEvent('#picture', 'drop', { dataTransfer: transfer });
}

// Drops a model file and waits for the picture it makes (a new snapshot, or the error line).
async function dropModel(page, name, bytes) {
  const before = await page.evaluate(() => window.llumSnapshot());
  await drop(page, name, bytes);
  await page.waitForFunction((before) => !document.getElementById('error').hidden ||
    window.llumSnapshot() !== before, before, { polling: 100 });
  assert.equal(await page.isHidden('#error'), true, await page.textContent('#error'));
}

test('a dropped model renders as llum render renders it; an unsupported one says why', async () => {
  const page = await open(`?renderer=cpu&size=${SIZE}`);
  const model = readFileSync(join(ROOT, 'tests/data/teapot-patches.obj'));
  writeFileSync(join(OUT, 'dropped.obj'), model);
  await drop(page, 'dropped.obj', model);
  await page.waitForFunction(() => document.getElementById('picture').width === 512);
  const mine = await snapshot(page, 'page-dropped');
  const native = join(OUT, 'native-dropped.png');
  llum(['render', 'dropped.obj', '-o', native, '--backend', 'cpu', '--quiet'], { cwd: OUT });
  expectSame(mine, native, 'dropped-teapot-patches');

  // PLY, OFF and STL: llum's own readers on the page, Assimp's natively (docs/web.md).
  for (const file of ['tests/data/pyramid.ply', '/usr/share/assimp/models/PLY/Wuson.ply',
    '/usr/share/assimp/models/PLY/cube_binary.ply', 'tests/data/tetra.off',
    '/usr/share/assimp/models/STL/Spider_binary.stl']) {
    const path = file.startsWith('/') ? file : join(ROOT, file);
    const name = path.split('/').pop();
    const bytes = readFileSync(path);
    writeFileSync(join(OUT, `dropped-${name}`), bytes);
    await dropModel(page, `dropped-${name}`, bytes);
    const shot = await snapshot(page, `page-dropped-${name}`);
    const reference = join(OUT, `native-dropped-${name}.png`);
    llum(['render', `dropped-${name}`, '-o', reference, '--backend', 'cpu', '--quiet'], { cwd: OUT });
    expectSame(shot, reference, `dropped-${name}`);
  }

  const before = await page.evaluate(() => window.llumSnapshot());
  await drop(page, 'colored.gltf', readFileSync(join(ROOT, 'tests/data/colored.gltf')));
  await page.waitForSelector('#error:not([hidden])');
  assert.match(await page.textContent('#error'),
    /^colored\.gltf: the page reads OBJ, PLY, OFF and STL models \(\.gltf needs Assimp/);
  assert.equal(await page.evaluate(() => window.llumSnapshot()), before);
  await page.close();
});

test('?scene=URL loads a scene file from a server', async () => {
  const page = await browser.newPage();
  page.on('pageerror', (e) => consoleErrors.push(`scene=URL: ${e.message}`));
  await page.route('**/elsewhere/floor.json', (route) =>
    route.fulfill({ body: readFileSync(join(ROOT, 'docs/scenes/floor.json')), contentType: 'application/json' }));
  await page.goto(`http://127.0.0.1:${server.address().port}/?renderer=cpu&scene=elsewhere/floor.json&size=${SIZE}`);
  await page.evaluate(() => window.llumReady);
  assert.equal(await page.isHidden('#error'), true, await page.textContent('#error'));
  const mine = await snapshot(page, 'page-url-floor');
  const native = join(OUT, 'native-url-floor.png');
  const [w, h] = SIZE.split('x');
  llum(['render', join(ROOT, 'docs/scenes/floor.json'), '-o', native, '--backend', 'cpu',
    '--width', w, '--height', h, '--quiet']);
  expectSame(mine, native, 'url-floor');
  await page.close();
});

test('the bunny at 800x600, phong: frames per second, GPU and CPU', async () => {
  for (const renderer of ['gpu', 'cpu']) {
    const page = await open(`?renderer=${renderer}&scene=bunny&size=800x600&shading=phong`);
    assert.equal(await page.evaluate(() => window.llumRenderer()), renderer);
    const fps = await page.evaluate(() => {
      const lab = window.llumLab();
      lab.render(); // the GPU's first frame after a load uploads the meshes
      const start = performance.now();
      const frames = 5;
      for (let i = 0; i < frames; ++i) lab.render();
      return frames * 1000 / (performance.now() - start);
    });
    measured[renderer === 'gpu' ? 'bunnyFpsGpu' : 'bunnyFps'] = fps;
    assert.ok(fps > 0);
    await page.close();
  }
});

test('a screenshot of the page (docs/web.md)', async () => {
  const page = await open('?shading=phong');
  await clickPixel(page, 260, 340);
  await page.screenshot({ path: join(OUT, 'page.png'), fullPage: true });
  await page.close();
  assert.deepEqual(consoleErrors, []);
});
