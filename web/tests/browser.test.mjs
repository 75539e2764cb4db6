// The page in headless Chromium (Debian's, driven by playwright-core) against the native
// `llum` (scripts/web.sh --test runs it): the page loads clean, renders what
// `llum render --backend cpu` renders, explains a pixel as `llum explain` does, and shows a
// malformed scene's error as the command line does while keeping the last scene, renders a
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
function compare(a, b) {
  const r = spawnSync(LLUM, ['compare', a, b, '--max-diff', String(TOLERANCE.IMAGE_MAX_DIFF),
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

test('the page loads with no console error', async () => {
  const page = await open('');
  measured.firstFrameMs = await page.evaluate(() => window.llumFirstFrameMs);
  assert.match(await page.textContent('#status'), /512x512, phong/);
  await page.close();
  assert.deepEqual(consoleErrors, []);
});

for (const mode of ['none', 'flat', 'gouraud', 'phong']) {
  test(`${mode}: the default scene as the native llum render --backend cpu`, async () => {
    const page = await open(`?shading=${mode}&size=${SIZE}`);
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
  const page = await open(`?scene=floor&shading=gouraud&size=${SIZE}`);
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
  const page = await open(`?size=${SIZE}`);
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
  await page.goto(`http://127.0.0.1:${server.address().port}/?scene=elsewhere/floor.json&size=${SIZE}`);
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

test('the bunny at 800x600, phong: frames per second', async () => {
  const page = await open('?scene=bunny&size=800x600&shading=phong');
  measured.bunnyFps = await page.evaluate(() => {
    const lab = window.llumLab();
    const start = performance.now();
    const frames = 5;
    for (let i = 0; i < frames; ++i) lab.render();
    return frames * 1000 / (performance.now() - start);
  });
  assert.ok(measured.bunnyFps > 0);
  await page.close();
});

test('a screenshot of the page (docs/web.md)', async () => {
  const page = await open('?shading=phong');
  await clickPixel(page, 260, 340);
  await page.screenshot({ path: join(OUT, 'page.png'), fullPage: true });
  await page.close();
  assert.deepEqual(consoleErrors, []);
});
