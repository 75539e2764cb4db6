// The page in headless Chromium (Debian's, driven by playwright-core) against the native
// `llum` (scripts/web.sh --test runs it): the page loads clean on the GPU renderer (llum's
// GlRenderer on WebGL2, SwiftShader here) and draws what the native `llum render` draws on
// llvmpipe, falls back to the CPU reference without WebGL2; with the CPU reference it renders
// what `llum render --backend cpu` renders, explains a pixel as `llum explain` does, and shows
// a malformed scene's error as the command line does while keeping the last scene, renders a
// dropped model (OBJ, PLY, OFF, STL) as the command line does, and reads a scene file from a
// URL.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, spawnSync } from 'node:child_process';
import { readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { compare, LLUM, OUT, ROOT, TOLERANCE, usePage } from './harness.mjs';

const SIZE = '256x192';

const harness = usePage('measured.json');
const { measured, consoleErrors } = harness;

async function open(query) {
  const page = await harness.browser.newPage({ viewport: { width: 1280, height: 900 } });
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(`${query}: ${m.text()}`); });
  page.on('pageerror', (e) => consoleErrors.push(`${query}: ${e.message}`));
  await page.goto(`http://127.0.0.1:${harness.server.address().port}/${query}`);
  await page.evaluate(() => window.llumReady);
  return page;
}

async function snapshot(page, name) {
  const url = await page.evaluate(() => window.llumSnapshot());
  const file = join(OUT, `${name}.png`);
  writeFileSync(file, Buffer.from(url.split(',')[1], 'base64'));
  return file;
}

// A click on image pixel (x, y), wherever the canvas is and however it is scaled: at a whole
// CSS pixel inside it (a mouse's position is one), its centre's nearest where that is inside.
async function clickPixel(page, x, y) {
  const at = await page.evaluate(([x, y]) => {
    const c = document.getElementById('picture');
    const r = c.getBoundingClientRect();
    const inside = (origin, i, scale) => {
      const lo = origin + i * scale, hi = origin + (i + 1) * scale;
      const p = Math.round(lo + scale / 2);
      return p >= lo && p < hi ? p : Math.ceil(lo);
    };
    return [inside(r.left + c.clientLeft, x, c.clientWidth / c.width),
      inside(r.top + c.clientTop, y, c.clientHeight / c.height)];
  }, [x, y]);
  await page.mouse.click(at[0], at[1]);
}

function llum(args, options = {}) {
  return execFileSync(LLUM, args, { encoding: 'utf8', ...options });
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
  const page = await harness.browser.newPage();
  page.on('pageerror', (e) => consoleErrors.push(`no WebGL2: ${e.message}`));
  await page.addInitScript(() => {
    const getContext = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
      return type === 'webgl2' ? null : getContext.call(this, type, ...rest);
    };
  });
  await page.goto(`http://127.0.0.1:${harness.server.address().port}/?size=${SIZE}`);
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

test("the lecture's figures' scenes are listed and draw as the native render of their files", async () => {
  // docs/scenes/lecture: llum figures' scene files (FiguresGLTest holds them to it).
  const files = readdirSync(join(ROOT, 'docs/scenes/lecture')).filter((f) => f.endsWith('.json'))
    .map((f) => `lecture/${f.slice(0, -5)}`).sort();
  assert.ok(files.length >= 30, files.join());
  const page = await open(`?renderer=cpu&size=${SIZE}`);
  const listed = await page.evaluate(() =>
    [...document.querySelectorAll('#scene optgroup option')].map((o) => o.value));
  assert.deepEqual(listed, files);
  const [w, h] = SIZE.split('x');
  for (const name of ['lecture/vs-limitation-gouraud', 'lecture/normals-bunny-face']) {
    const p = await open(`?renderer=cpu&scene=${name}&size=${SIZE}`);
    const tag = name.replace('/', '-');
    const mine = await snapshot(p, `page-${tag}`);
    const native = join(OUT, `native-${tag}.png`);
    llum(['render', join(ROOT, 'docs/scenes', `${name}.json`), '-o', native, '--backend', 'cpu',
      '--width', w, '--height', h, '--quiet']);
    expectSame(mine, native, tag);
    assert.equal(measured[tag].max_diff, 0, tag);
    await p.close();
  }
  // Picked in the list: the scene at its own size, as `llum render FILE` draws it.
  await page.selectOption('#scene', 'lecture/final-phong');
  await page.waitForFunction(() => window.llumSceneJson().includes('"width": 320'));
  const mine = await snapshot(page, 'page-lecture-final-phong');
  const native = join(OUT, 'native-lecture-final-phong.png');
  llum(['render', join(ROOT, 'docs/scenes/lecture/final-phong.json'), '-o', native,
    '--backend', 'cpu', '--quiet']);
  expectSame(mine, native, 'lecture-final-phong');
  assert.equal(measured['lecture-final-phong'].max_diff, 0);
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

test('a dropped model is read again when its normals or weighting change', async () => {
  const page = await open(`?renderer=cpu&size=${SIZE}`);
  const model = readFileSync(join(ROOT, 'tests/data/teapot-patches.obj'));
  writeFileSync(join(OUT, 'reread.obj'), model);
  await dropModel(page, 'reread.obj', model);
  const uniform = await page.evaluate(() => window.llumSnapshot());
  await page.selectOption('#weighting', 'area');
  assert.equal(await page.isHidden('#error'), true, await page.textContent('#error'));
  assert.notEqual(await page.evaluate(() => window.llumSnapshot()), uniform);
  const scene = await sceneOf(page);
  assert.equal(scene.objects.length, 1);
  scene.objects[0].mesh = join(OUT, 'reread.obj');
  const mine = await snapshot(page, 'page-reread-area');
  expectSame(mine, renderNative(scene, 'reread-area'), 'reread-area');
  await page.check('input[name=normals][value=face]');
  assert.equal(await page.isHidden('#error'), true, await page.textContent('#error'));
  scene.objects[0].normals = 'face';
  expectSame(await snapshot(page, 'page-reread-face'), renderNative(scene, 'reread-face'), 'reread-face');
  await page.close();
});

test('?scene=URL loads a scene file from a server', async () => {
  const page = await harness.browser.newPage();
  page.on('pageerror', (e) => consoleErrors.push(`scene=URL: ${e.message}`));
  await page.route('**/elsewhere/floor.json', (route) =>
    route.fulfill({ body: readFileSync(join(ROOT, 'docs/scenes/floor.json')), contentType: 'application/json' }));
  await page.goto(`http://127.0.0.1:${harness.server.address().port}/?renderer=cpu&scene=elsewhere/floor.json&size=${SIZE}`);
  await page.evaluate(() => window.llumReady);
  assert.equal(await page.isHidden('#error'), true, await page.textContent('#error'));
  const mine = await snapshot(page, 'page-url-floor');
  const native = join(OUT, 'native-url-floor.png');
  const [width, height] = SIZE.split('x');
  llum(['render', join(ROOT, 'docs/scenes/floor.json'), '-o', native, '--backend', 'cpu',
    '--width', width, '--height', height, '--quiet']);
  expectSame(mine, native, 'url-floor');
  await page.close();
});

// ---- The controls of issue 16's second round: each against the native render of the page's
// scene file edited by hand as SPEC §3 says the setting is written (not the page's own
// llumSceneJson after the change), on the CPU reference: byte-identical (expectSame).

// Sets an input's value as a user does and fires what the page listens to.
async function setInput(page, selector, value, event = 'change') {
  await page.$eval(selector, (e, [value, event]) => {
    e.value = value;
    e.dispatchEvent(new Event(event, { bubbles: true }));
  }, [value, event]);
}

async function sceneOf(page) {
  return JSON.parse(await page.evaluate(() => window.llumSceneJson()));
}

function renderNative(scene, name, backend = 'cpu') {
  const file = join(OUT, `${name}.json`);
  writeFileSync(file, JSON.stringify(scene, null, 2));
  const png = join(OUT, `native-${name}.png`);
  llum(['render', file, '-o', png, '--backend', backend, '--quiet']);
  return png;
}

const CONTROLS = [
  { name: 'weighting-area', shading: 'phong',
    act: (page) => page.selectOption('#weighting', 'area'),
    edit: (s) => { for (const o of s.objects) o.weighting = 'area'; } },
  { name: 'weighting-angle', shading: 'gouraud',
    act: (page) => page.selectOption('#weighting', 'angle'),
    edit: (s) => { for (const o of s.objects) o.weighting = 'angle'; } },
  { name: 'subdivisions-8', shading: 'gouraud',
    act: (page) => setInput(page, '#subdivisions', '8'),
    edit: (s) => { for (const o of s.objects) if (o.primitive === 'quad' || o.primitive === 'icosphere') o.subdivisions = 8; } },
  { name: 'specular-blinn', shading: 'phong',
    act: (page) => page.check('input[name=specular][value=blinn]'),
    edit: (s) => { s.specular = 'blinn'; } },
  { name: 'light-colour', shading: 'phong',
    act: (page) => setInput(page, '#lc', '#ff8000', 'input'),
    edit: (s) => { s.lights[0].color = [1, 128 / 255, 0]; } },
  { name: 'light-space-eye', shading: 'phong',
    act: (page) => page.check('input[name=space][value=eye]'),
    edit: (s) => { s.lights[0].space = 'eye'; } },
];

for (const c of CONTROLS) {
  test(`control ${c.name}: as llum render of the scene file with that setting`, async () => {
    const page = await open(`?renderer=cpu&shading=${c.shading}&size=${SIZE}`);
    const before = await page.evaluate(() => window.llumSnapshot());
    const scene = await sceneOf(page);
    await c.act(page);
    assert.equal(await page.isHidden('#error'), true, await page.textContent('#error'));
    assert.notEqual(await page.evaluate(() => window.llumSnapshot()), before, 'the control changed nothing');
    const mine = await snapshot(page, `page-control-${c.name}`);
    c.edit(scene);
    expectSame(mine, renderNative(scene, `control-${c.name}`), `control-${c.name}`);
    await page.close();
  });
}

test('every light and every object has its controls: the second of each edited as in the scene file', async () => {
  const page = await open(`?renderer=cpu&shading=phong&size=${SIZE}`);
  const scene = await sceneOf(page);
  assert.ok(scene.objects.length >= 2, 'the default scene has two objects or more');
  assert.equal(await page.isDisabled('#light-index'), true); // one light: nothing to choose
  scene.lights.push({ ...scene.lights[0], position: [-2, 3, 1], color: [0.2, 0.4, 1] });
  await page.setInputFiles('#file', { name: 'two-lights.json', mimeType: 'application/json',
    buffer: Buffer.from(JSON.stringify(scene)) });
  await page.waitForFunction(() => JSON.parse(window.llumSceneJson()).lights.length === 2);
  assert.deepEqual(await page.$$eval('#light-index option', (o) => o.map((e) => e.textContent)),
    ['light 0', 'light 1']); // as llum explain and the viewer number them
  await page.selectOption('#light-index', '1');
  assert.equal(Number(await page.inputValue('#lx')), -2); // the controls show light 1
  assert.equal(await page.inputValue('#lc'), '#3366ff');
  const before = await page.evaluate(() => window.llumSnapshot());
  await setInput(page, '#lc', '#ff8000', 'input');
  await page.selectOption('#object-index', '1');
  await setInput(page, '#kd', '#00ff00', 'input');
  assert.equal(await page.isHidden('#error'), true, await page.textContent('#error'));
  assert.notEqual(await page.evaluate(() => window.llumSnapshot()), before);
  const mine = await snapshot(page, 'page-second-light-and-object');
  // As SPEC writes it: light 1's If, object 1's kd; the page sends the object's whole material
  // from its colour inputs, so ka and ks are those of #rrggbb, rounded from the float it
  // holds (0.9 is 0.89999998: #e5, 229) (n unchanged).
  scene.lights[1].color = [1, 128 / 255, 0];
  const m = scene.objects[1].material;
  const byte = (c) => Math.round(Math.min(1, Math.max(0, Math.fround(c))) * 255) / 255;
  scene.objects[1].material = { ambient: m.ambient.map(byte), diffuse: [0, 1, 0],
    specular: m.specular.map(byte), shininess: m.shininess };
  expectSame(mine, renderNative(scene, 'second-light-and-object'), 'second-light-and-object');
  assert.equal(measured['second-light-and-object'].max_diff, 0);
  // Light 0 and object 0 are as they were.
  const now = await sceneOf(page);
  assert.deepEqual(now.lights[0].color, scene.lights[0].color);
  assert.deepEqual(now.objects[0].material, scene.objects[0].material);
  await page.close();
});

test('subdivisions out of range and weighting without vertex normals: one message, nothing changes', async () => {
  const page = await open(`?renderer=cpu&shading=gouraud&size=${SIZE}`);
  const before = await page.evaluate(() => window.llumSnapshot());
  await setInput(page, '#subdivisions', '100000');
  await page.waitForSelector('#error:not([hidden])');
  assert.match(await page.textContent('#error'), /^subdivisions apply to a quad \(\d+\.\.\d+\) or an icosphere \(\d+\.\.\d+\), not 100000$/);
  assert.equal(await page.evaluate(() => window.llumSnapshot()), before);
  await page.check('input[name=normals][value=face]');
  assert.equal(await page.isDisabled('#weighting'), true);
  await page.close();
});

// Where the highlight is, R.v and N.H differ: the brightest pixel of the phong picture (the
// highlight's centre) is another colour with blinn; the background is the same.
test('blinn differs from phong in the highlight, on the CPU and on the GPU (as native gl)', async () => {
  for (const renderer of ['cpu', 'gpu']) {
    const page = await open(`?renderer=${renderer}&shading=phong&size=${SIZE}`);
    assert.equal(await page.evaluate(() => window.llumRenderer()), renderer);
    const pixels = () => page.evaluate(() => {
      const c = document.getElementById('picture');
      return Array.from(c.getContext('2d').getImageData(0, 0, c.width, c.height).data);
    });
    const phong = await pixels();
    const W = Number(SIZE.split('x')[0]);
    const sum = (p, i) => p[i] + p[i + 1] + p[i + 2];
    let top = 0;
    for (let i = 0; i < phong.length; i += 4) top = Math.max(top, sum(phong, i));
    // The highlight: the phong picture's brightest pixels (within 10% of the brightest), and a
    // margin of 8 pixels round their box.
    const box = [Infinity, Infinity, -Infinity, -Infinity];
    for (let i = 0; i < phong.length; i += 4)
      if (sum(phong, i) >= 0.9 * top) {
        const x = (i / 4) % W, y = Math.floor(i / 4 / W);
        box[0] = Math.min(box[0], x - 8); box[1] = Math.min(box[1], y - 8);
        box[2] = Math.max(box[2], x + 8); box[3] = Math.max(box[3], y + 8);
      }
    const scene = await sceneOf(page);
    await page.check('input[name=specular][value=blinn]');
    const blinn = await pixels();
    let inside = 0, outside = 0;
    for (let i = 0; i < phong.length; i += 4) {
      if (Math.max(...[0, 1, 2].map((c) => Math.abs(phong[i + c] - blinn[i + c]))) <= TOLERANCE.IMAGE_MAX_DIFF) continue;
      const x = (i / 4) % W, y = Math.floor(i / 4 / W);
      if (x >= box[0] && x <= box[2] && y >= box[1] && y <= box[3]) ++inside; else ++outside;
    }
    assert.ok(inside > 0 && inside > outside, `pixels over ${TOLERANCE.IMAGE_MAX_DIFF}/255: ${inside} in the highlight ${box}, ${outside} outside`);
    assert.deepEqual(blinn.slice(0, 4), phong.slice(0, 4)); // the background's corner
    measured[`blinn-highlight-${renderer}`] = { box, inside, outside };
    scene.specular = 'blinn';
    const mine = await snapshot(page, `page-blinn-${renderer}`);
    if (renderer === 'cpu') expectSame(mine, renderNative(scene, 'blinn-cpu'), 'blinn-cpu');
    else expectSameAcrossRasterisers(mine, renderNative(scene, 'blinn-gpu', 'gl'), 'blinn-gpu');
    await page.close();
  }
});

// The scene's camera, independently of llum: SPEC §3's lookAt and perspective, to the
// picture's pixels (row 0 at the top).
function toEye(camera, p) {
  const sub = (a, b) => a.map((x, i) => x - b[i]);
  const dot = (a, b) => a.reduce((s, x, i) => s + x * b[i], 0);
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const unit = (a) => a.map((x) => x / Math.hypot(...a));
  const f = unit(sub(camera.target, camera.eye)), s = unit(cross(f, camera.up)), u = cross(s, f);
  const d = sub(p, camera.eye);
  return [dot(s, d), dot(u, d), -dot(f, d)];
}
function eyeToPixel(camera, e, w, h) {
  const t = Math.tan(camera.fovy * Math.PI / 360);
  const x = e[0] / (t * w / h) / -e[2], y = e[1] / t / -e[2];
  return [(x + 1) / 2 * w, (1 - y) / 2 * h];
}
// From image pixels to the page's CSS pixels.
async function pagePoint(page, [x, y]) {
  return page.evaluate(([x, y]) => {
    const c = document.getElementById('picture');
    const r = c.getBoundingClientRect();
    return [r.left + c.clientLeft + x * c.clientWidth / c.width, r.top + c.clientTop + y * c.clientHeight / c.height];
  }, [x, y]);
}

test('shift-drag moves the light in the plane through it parallel to the screen; a click still explains', async () => {
  const page = await open(`?renderer=cpu&shading=phong&size=${SIZE}`);
  const [w, h] = SIZE.split('x').map(Number);
  const before = await sceneOf(page);
  assert.equal(before.lights[0].space, 'world');
  const eye0 = toEye(before.camera, before.lights[0].position);
  const start = eyeToPixel(before.camera, eye0, w, h);
  // Whole CSS pixels, as a mouse gives them: the drag's ends in image pixels are those.
  const from = (await pagePoint(page, start)).map(Math.round);
  const to = [from[0] + 40, from[1] + 25];
  await page.keyboard.down('Shift');
  await page.mouse.move(from[0], from[1]);
  await page.mouse.down();
  await page.mouse.move(to[0], to[1], { steps: 6 });
  await page.mouse.up();
  await page.keyboard.up('Shift');
  assert.equal(await page.textContent('#explain'), 'Click a pixel of the picture.', 'the drag explained');
  const after = await sceneOf(page);
  const eye1 = toEye(after.camera, after.lights[0].position);
  // The same depth, and under the pointer: moved by the drag's (40, 25) CSS pixels.
  assert.ok(Math.abs(eye1[2] - eye0[2]) < 1e-4 * Math.abs(eye0[2]), `depth ${eye0[2]} -> ${eye1[2]}`);
  const p0 = eyeToPixel(before.camera, eye0, w, h), p1 = eyeToPixel(after.camera, eye1, w, h);
  const scale = await page.evaluate(() => { const c = document.getElementById('picture'); return c.width / c.clientWidth; });
  assert.ok(Math.abs(p1[0] - p0[0] - 40 * scale) < 0.01 && Math.abs(p1[1] - p0[1] - 25 * scale) < 0.01,
    `the light projects to ${p1}, from ${p0}`);
  measured['drag-light'] = { from: before.lights[0].position, to: after.lights[0].position, pixels: [p1[0] - p0[0], p1[1] - p0[1]] };
  assert.equal(Number(await page.inputValue('#lx')).toFixed(2), after.lights[0].position[0].toFixed(2));
  const mine = await snapshot(page, 'page-drag-light');
  expectSame(mine, renderNative(after, 'drag-light'), 'drag-light');
  // A plain click explains and moves nothing.
  const file = join(OUT, 'drag-light.json');
  await clickPixel(page, 100, 90);
  assert.equal(await page.textContent('#explain'), llum(['explain', file, '--pixel', '100,90', '--no-gpu']));
  assert.deepEqual((await sceneOf(page)).lights[0].position, after.lights[0].position);
  // With the toggle, a drag without shift moves it too.
  await page.check('#drag-light'); // scrolls the page to the box: the picture moves
  await page.evaluate(() => window.scrollTo(0, 0));
  const again = (await pagePoint(page, p1)).map(Math.round);
  await page.mouse.move(again[0], again[1]);
  await page.mouse.down();
  await page.mouse.move(again[0] - 30, again[1], { steps: 3 });
  await page.mouse.up();
  const third = await sceneOf(page);
  const p2 = eyeToPixel(third.camera, toEye(third.camera, third.lights[0].position), w, h);
  assert.ok(Math.abs(p2[0] - p1[0] + 30 * scale) < 0.01 && Math.abs(p2[1] - p1[1]) < 0.01, `${p2} after ${p1}, started at ${p0}, ${from} ${to}`);
  await page.close();
});

test('from the keyboard: the arrows and Enter explain a pixel, Shift with an arrow moves the light', async () => {
  const page = await open(`?renderer=cpu&shading=phong&size=${SIZE}`);
  const [w, h] = SIZE.split('x').map(Number);
  const file = join(OUT, 'keyboard.json');
  const before = await sceneOf(page);
  writeFileSync(file, JSON.stringify(before, null, 2));
  await page.focus('#picture');
  for (const key of ['ArrowRight', 'ArrowRight', 'ArrowRight', 'ArrowDown', 'ArrowDown', 'Control+ArrowLeft']) await page.keyboard.press(key);
  await page.keyboard.press('Enter');
  const [x, y] = [Math.floor(w / 2) + 3 - 10, Math.floor(h / 2) + 2];
  assert.equal(await page.textContent('#explain'), llum(['explain', file, '--pixel', `${x},${y}`, '--no-gpu']));
  assert.ok((await page.evaluate(() => window.llumVectors())).length > 0);
  await page.keyboard.press('Shift+ArrowLeft');
  const after = await sceneOf(page);
  const e0 = toEye(before.camera, before.lights[0].position), e1 = toEye(after.camera, after.lights[0].position);
  const p0 = eyeToPixel(before.camera, e0, w, h), p1 = eyeToPixel(after.camera, e1, w, h);
  assert.ok(Math.abs(e1[2] - e0[2]) < 1e-4 * Math.abs(e0[2]), `depth ${e0[2]} -> ${e1[2]}`);
  assert.ok(Math.abs(p1[0] - p0[0] + 10) < 0.01 && Math.abs(p1[1] - p0[1]) < 0.01, `${p0} -> ${p1}`);
  await page.close();
});

// RGBA values of a rectangle of a PNG (a data URL or a file), decoded by the browser.
async function pixelsOf(page, png, [x, y, w, h]) {
  const url = png.startsWith('data:') ? png : `data:image/png;base64,${readFileSync(png).toString('base64')}`;
  return page.evaluate(async ([url, x, y, w, h]) => {
    const blob = await (await fetch(url)).blob();
    const bitmap = await createImageBitmap(blob, { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
    const c = new OffscreenCanvas(bitmap.width, bitmap.height);
    const g = c.getContext('2d');
    g.drawImage(bitmap, 0, 0);
    return Array.from(g.getImageData(x, y, w, h).data);
  }, [url, x, y, w, h]);
}

function differingPixels(a, b) {
  const out = [];
  for (let i = 0; i < a.length; i += 4)
    if (a[i] !== b[i] || a[i + 1] !== b[i + 1] || a[i + 2] !== b[i + 2]) out.push(i / 4);
  return out;
}

test('the split view: left | right | heat map, each as the native path makes it', async () => {
  const page = await open(`?renderer=cpu&shading=phong&size=${SIZE}`);
  const [w, h] = SIZE.split('x').map(Number);
  const scene = await sceneOf(page);
  await page.selectOption('#left', 'flat');
  await page.selectOption('#right', 'phong');
  await page.check('#split');
  assert.equal(await page.isHidden('#error'), true, await page.textContent('#error'));
  const composite = await page.evaluate(() => window.llumSnapshot());
  assert.deepEqual(await page.evaluate(() => [document.getElementById('picture').width,
    document.getElementById('picture').height]), [3 * w, h]);
  writeFileSync(join(OUT, 'page-split.png'), Buffer.from(composite.split(',')[1], 'base64'));
  const left = renderNative({ ...scene, shading: 'flat' }, 'split-left');
  const right = renderNative({ ...scene, shading: 'phong' }, 'split-right');
  const all = [0, 0, w, h];
  assert.deepEqual(differingPixels(await pixelsOf(page, composite, [0, 0, w, h]), await pixelsOf(page, left, all)), []);
  assert.deepEqual(differingPixels(await pixelsOf(page, composite, [w, 0, w, h]), await pixelsOf(page, right, all)), []);
  // `llum compare --diff`: the same heat map (compareImages) with the legend below it and a
  // white tick at --max-diff; the viewer and the page draw it over the bottom rows, no tick.
  const diff = join(OUT, 'native-split-diff.png');
  const figures = spawnSync(LLUM, ['compare', left, right, '--max-diff', '2', '--diff', diff], { encoding: 'utf8' });
  const maxDiff = Number(/max_diff (\d+)/.exec(figures.stdout)[1]);
  const L = 28; // HEAT_MAP_LEGEND_HEIGHT
  assert.deepEqual(differingPixels(await pixelsOf(page, composite, [2 * w, 0, w, h - L]),
    await pixelsOf(page, diff, [0, 0, w, h - L])), []);
  const mineLegend = await pixelsOf(page, composite, [2 * w, h - L, w, L]);
  const nativeLegend = await pixelsOf(page, diff, [0, h, w, L]);
  // Drawn over the heat map's bottom rows (the viewer's way), not on black: where the legend
  // wrote (not black in native's), the page has the legend's pixel; elsewhere the heat map's
  // or the legend's black. Only the threshold's white tick (one column) is native's alone.
  const under = await pixelsOf(page, diff, [0, h - L, w, L]);
  const px = (a, p) => a.slice(4 * p, 4 * p + 3).join(' ');
  const off = [];
  for (let p = 0; p < w * L; ++p) {
    const n = px(nativeLegend, p), m = px(mineLegend, p);
    if (n !== '0 0 0' ? m !== n : m !== '0 0 0' && m !== px(under, p)) off.push(p);
  }
  assert.ok(off.length > 0 && off.length <= L, `${off.length} legend pixels differ`);
  assert.match(await page.textContent('#views'),
    new RegExp(`^0: flat, vertex normals, phong R\\.v\\n1: phong, vertex normals, phong R\\.v\\n2: difference \\|left - right\\|\\nheat map: largest difference ${maxDiff}/255$`));
  // A click on the right view explains it with the right's shading.
  await clickPixel(page, w + 100, 90);
  const text = await page.textContent('#explain');
  assert.equal(text, `view 1, pixel (100, 90):\n${llum(['explain', join(OUT, 'split-right.json'), '--pixel', '100,90', '--no-gpu'])}`);
  // Without the heat map: two views.
  await page.uncheck('#heat');
  assert.equal(await page.evaluate(() => document.getElementById('picture').width), 2 * w);
  await page.uncheck('#split');
  assert.equal(await page.evaluate(() => document.getElementById('picture').width), w);
  await page.close();
});

test('the split view on the GPU: the composed image, its sides as native gl', async () => {
  const page = await open(`?renderer=gpu&shading=phong&size=${SIZE}`);
  const [w, h] = SIZE.split('x').map(Number);
  const scene = await sceneOf(page);
  await page.check('#split');
  assert.equal(await page.evaluate(() => window.llumRenderer()), 'gpu');
  const composite = await page.evaluate(() => window.llumSnapshot());
  for (const [i, shading] of [[0, 'gouraud'], [1, 'phong']]) {
    const side = await page.evaluate(async ([url, x, w, h]) => {
      const bitmap = await createImageBitmap(await (await fetch(url)).blob());
      const c = document.createElement('canvas');
      c.width = w; c.height = h;
      c.getContext('2d').drawImage(bitmap, -x, 0);
      return c.toDataURL('image/png');
    }, [composite, i * w, w, h]);
    const file = join(OUT, `page-gpu-split-${i}.png`);
    writeFileSync(file, Buffer.from(side.split(',')[1], 'base64'));
    expectSameAcrossRasterisers(file, renderNative({ ...scene, shading }, `gpu-split-${i}`, 'gl'), `gpu-split-${shading}`);
  }
  await page.close();
});

// Perspective projection is not linear along a line: the arrow's far end is found as the
// projection of P + t d, t the one length shared by every arrow (found from N's by bisection).
function arrowEnd(camera, P, d, t, w, h) {
  const n = Math.hypot(...d);
  return eyeToPixel(camera, P.map((x, i) => x + t * d[i] / n), w, h);
}
function lengthOf(camera, P, d, to, w, h) {
  let lo = 0, hi = 100;
  const dist = (t) => Math.hypot(...arrowEnd(camera, P, d, t, w, h).map((x, i) => x - to[i]));
  for (let i = 0; i < 200; ++i) { // the end's distance along the ray's screen image grows with t
    const m = (lo + hi) / 2;
    const a = Math.hypot(...arrowEnd(camera, P, d, m, w, h).map((x, i) => x - eyeToPixel(camera, P, w, h)[i]));
    const b = Math.hypot(...to.map((x, i) => x - eyeToPixel(camera, P, w, h)[i]));
    if (a < b) lo = m; else hi = m;
  }
  assert.ok(dist(lo) < 0.01, `N's end is off its ray by ${dist(lo)}`);
  return lo;
}

test('the explain vectors: N, v, L0, R0 (H0 with blinn) at the point, as llum explain --json gives them', async () => {
  const page = await open(`?renderer=cpu&shading=phong&size=${SIZE}`);
  const [w, h] = SIZE.split('x').map(Number);
  const file = join(OUT, 'vectors.json');
  const scene = await sceneOf(page);
  writeFileSync(file, JSON.stringify(scene, null, 2));
  assert.deepEqual(await page.evaluate(() => window.llumVectors()), []);
  for (const specular of ['phong', 'blinn']) {
    if (specular === 'blinn') {
      await page.check('input[name=specular][value=blinn]');
      scene.specular = 'blinn';
      writeFileSync(file, JSON.stringify(scene, null, 2));
    }
    await clickPixel(page, 100, 90);
    const e = JSON.parse(llum(['explain', file, '--pixel', '100,90', '--no-gpu', '--json']));
    const f = e.fragment;
    const arrows = await page.evaluate(() => window.llumVectors());
    const r = specular === 'blinn' ? 'H0' : 'R0';
    assert.deepEqual(arrows.map((a) => a.name), ['N', 'v', 'L0', r]);
    const from = eyeToPixel(scene.camera, f.P, w, h);
    for (const a of arrows) assert.ok(Math.hypot(a.from[0] - from[0], a.from[1] - from[1]) < 0.01, `${a.name} from ${a.from}, P at ${from}`);
    const t = lengthOf(scene.camera, f.P, f.N, arrows[0].to, w, h);
    const dirs = { N: f.N, v: f.v, L0: f.lights[0].L, [r]: f.lights[0].R };
    for (const a of arrows) {
      const end = arrowEnd(scene.camera, f.P, dirs[a.name], t, w, h);
      assert.ok(Math.hypot(a.to[0] - end[0], a.to[1] - end[1]) < 0.01, `${a.name} to ${a.to}, expected ${end}`);
    }
    measured[`vectors-${specular}`] = { length: t, arrows };
  }
  // Gouraud: at the triangle's three vertices, where the lighting is computed.
  await page.check('input[name=shading][value=gouraud]');
  scene.shading = 'gouraud';
  writeFileSync(file, JSON.stringify(scene, null, 2));
  await clickPixel(page, 100, 90);
  const e = JSON.parse(llum(['explain', file, '--pixel', '100,90', '--no-gpu', '--json']));
  const arrows = await page.evaluate(() => window.llumVectors());
  assert.equal(arrows.length, 12);
  for (let k = 0; k < 3; ++k) {
    const at = eyeToPixel(scene.camera, e.vertices[k].lighting.P, w, h);
    assert.ok(Math.hypot(arrows[4 * k].from[0] - at[0], arrows[4 * k].from[1] - at[1]) < 0.01);
  }
  // The background has none.
  await clickPixel(page, 2, 2);
  assert.deepEqual(await page.evaluate(() => window.llumVectors()), []);
  await page.close();
});

// ---- Bad input: one message, the picture stays, the page goes on working.

test('a model too big for the page\'s memory: one message, the page keeps working', async () => {
  const page = await open(`?renderer=cpu&size=${SIZE}`);
  const before = await page.evaluate(() => window.llumSnapshot());
  // A binary STL of 5 million distinct triangles (250 MB): its bytes fit, its mesh (15 million
  // vertices with their normals and materials) does not.
  const bytes = await page.evaluate(() => {
    const n = 5_000_000;
    const buffer = new ArrayBuffer(84 + 50 * n);
    const view = new DataView(buffer);
    view.setUint32(80, n, true);
    for (let i = 0; i < n; ++i) {
      const o = 84 + 50 * i + 12;
      for (let k = 0; k < 9; ++k) view.setFloat32(o + 4 * k, i + k * 0.25, true);
    }
    const t = new DataTransfer();
    t.items.add(new File([buffer], 'huge.stl'));
    window.hugeDrop = t;
    return buffer.byteLength;
  });
  measured.hugeModelBytes = bytes;
  const start = Date.now();
  await page.evaluate(() => {
    document.getElementById('picture').dispatchEvent(new DragEvent('drop', { dataTransfer: window.hugeDrop }));
    delete window.hugeDrop;
  });
  await page.waitForSelector('#error:not([hidden])', { timeout: 120000 });
  measured.hugeModelMs = Date.now() - start;
  assert.match(await page.textContent('#error'), /^huge\.stl: the model does not fit in the page's memory \(1 GiB\); the last scene stays$/);
  assert.equal(await page.evaluate(() => window.llumSnapshot()), before);
  // A header that promises more than the file holds: the reader's message, before allocating.
  const ply = Buffer.concat([Buffer.from('ply\nformat binary_little_endian 1.0\nelement vertex 200000000\n' +
    'property float x\nproperty float y\nproperty float z\nelement face 1\n' +
    'property list uchar int vertex_indices\nend_header\n'), Buffer.alloc(64)]);
  await drop(page, 'liar.ply', ply);
  await page.waitForFunction(() => document.getElementById('error').textContent.startsWith('liar.ply'));
  assert.match(await page.textContent('#error'), /^liar\.ply: .*byte/);
  assert.equal(await page.evaluate(() => window.llumSnapshot()), before);
  // And the page still works.
  await dropModel(page, 'pyramid.ply', readFileSync(join(ROOT, 'tests/data/pyramid.ply')));
  await page.close();
});

test('a file that disappears before it is read: one message, the page keeps working', async () => {
  const page = await open(`?renderer=cpu&size=${SIZE}`);
  const before = await page.evaluate(() => window.llumSnapshot());
  // What Chromium's File gives when its file is gone from the disk.
  await page.evaluate(() => {
    window.realArrayBuffer = File.prototype.arrayBuffer;
    File.prototype.arrayBuffer = () => Promise.reject(new DOMException(
      'A requested file or directory could not be found at the time an operation was processed.', 'NotFoundError'));
  });
  await drop(page, 'gone.obj', readFileSync(join(ROOT, 'tests/data/teapot-patches.obj')));
  await page.waitForSelector('#error:not([hidden])');
  assert.equal(await page.textContent('#error'), 'gone.obj: the file could not be read (A requested file or ' +
    'directory could not be found at the time an operation was processed.); the last scene stays');
  assert.equal(await page.evaluate(() => window.llumSnapshot()), before);
  await page.evaluate(() => { File.prototype.arrayBuffer = window.realArrayBuffer; });
  await dropModel(page, 'tetra.off', readFileSync(join(ROOT, 'tests/data/tetra.off')));
  await page.close();
});

test('a lost WebGL2 context: the CPU reference draws from then on, with a note', async () => {
  const page = await open(`?renderer=gpu&shading=phong&size=${SIZE}`);
  assert.equal(await page.evaluate(() => window.llumRenderer()), 'gpu');
  await page.evaluate(() => document.getElementById('gl-canvas').getContext('webgl2')
    .getExtension('WEBGL_lose_context').loseContext());
  await page.waitForSelector('#note:not([hidden])');
  assert.equal(await page.textContent('#note'), 'the WebGL2 context was lost: the page draws with the CPU reference');
  assert.equal(await page.evaluate(() => window.llumRenderer()), 'cpu');
  assert.equal(await page.inputValue('#renderer'), 'cpu');
  assert.equal(await page.$eval('#renderer option[value=gpu]', (o) => o.disabled), true);
  assert.match(await page.textContent('#status'), /by the CPU reference$/);
  // And it goes on: a moved light, drawn by the CPU reference as natively.
  await setInput(page, '#lx', '-1', 'input');
  const mine = await snapshot(page, 'page-context-lost');
  expectSame(mine, renderNative(await sceneOf(page), 'context-lost'), 'context-lost');
  assert.equal(await page.isHidden('#error'), true, await page.textContent('#error'));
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

test('a lab on one laptop screen: 1366x768, nothing scrolls, the picture large, one numbering', async () => {
  const page = await harness.browser.newPage({ viewport: { width: 1366, height: 768 } });
  page.on('pageerror', (e) => consoleErrors.push(`layout: ${e.message}`));
  await page.goto(`http://127.0.0.1:${harness.server.address().port}/?renderer=cpu&shading=phong`);
  await page.evaluate(() => window.llumReady);
  const boxes = async () => page.evaluate(() => {
    const ids = ['picture', 'status', 'explain-box', 'controls'];
    const out = { page: [document.documentElement.scrollWidth, document.documentElement.scrollHeight] };
    for (const id of ids) out[id] = document.getElementById(id).getBoundingClientRect().toJSON();
    out.fieldsets = [...document.querySelectorAll('#controls fieldset')].map((f) => f.getBoundingClientRect().toJSON());
    out.image = [document.getElementById('picture').width, document.getElementById('picture').height];
    return out;
  });
  const within = (b, what) => {
    assert.ok(b.left >= 0 && b.top >= 0 && b.right <= 1366 && b.bottom <= 768,
      `${what} at ${JSON.stringify(b)} is not within 1366x768`);
  };
  const check = async (what) => {
    const b = await boxes();
    assert.ok(b.page[0] <= 1366 && b.page[1] <= 768, `${what}: the page scrolls (${b.page})`);
    for (const id of ['picture', 'status', 'explain-box', 'controls']) within(b[id], `${what}: #${id}`);
    b.fieldsets.forEach((f, i) => within(f, `${what}: fieldset ${i}`));
    // The picture side by side with the explanation, the controls beside them.
    assert.ok(b.controls.right <= b.picture.left && b.picture.right <= b['explain-box'].left, what);
    return b;
  };
  const single = await check('one view');
  // Large: it fills its column's width or the height below it to 85% at least (the default
  // scene is 512x512: drawn some 660 px high, not 512 as before).
  const roomW = single['explain-box'].left - single.controls.right, roomH = 768 - single.picture.top;
  assert.ok(single.picture.width >= 0.85 * roomW || single.picture.height >= 0.85 * roomH,
    `the picture is ${single.picture.width}x${single.picture.height} in ${roomW}x${roomH}`);
  assert.ok(single.picture.width > single.image[0], 'drawn larger than the image');
  measured['layout-1366'] = { picture: [single.picture.width, single.picture.height], image: single.image };
  await page.check('#split');
  const split = await check('split view');
  assert.equal(split.image[0], 3 * single.image[0]);
  // The size box says one view's size in a split view too, as the status does.
  assert.equal(await page.inputValue('#size'), `${single.image[0]}x${single.image[1]}`);
  assert.match(await page.textContent('#status'), new RegExp(`^${single.image[0]}x${single.image[1]} each view, phong: drawn in [0-9.<]+`));
  assert.doesNotMatch(await page.textContent('#status'), /drawn in 0\.0 ms/);
  await page.uncheck('#split');
  // One numbering: the panel's first light and object are 0, as explain's "object 0".
  assert.deepEqual(await page.$$eval('#object-index option', (o) => o.map((e) => e.textContent)).then((t) => t[0]), 'object 0');
  assert.equal(await page.$eval('#light-index option', (o) => o.textContent), 'light 0');
  await clickPixel(page, 200, 200);
  assert.match(await page.textContent('#explain'), /^pixel 200,200 .*\nobject \d+, triangle/);
  await check('after an explanation');
  await page.screenshot({ path: join(OUT, 'page-1366x768.png') });
  await page.close();
});

test('a screenshot of the page (docs/web.md)', async () => {
  const page = await open('?shading=phong');
  await clickPixel(page, 260, 340);
  await page.screenshot({ path: join(OUT, 'page.png'), fullPage: true });
  await page.close();
  assert.deepEqual(consoleErrors, []);
});
