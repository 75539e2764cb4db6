// Your shaders on the page (web/site/editor.js, web/src/StudentPair.h), in headless Chromium
// against the native `llum` (scripts/web.sh --test): the editors' contents survive a reload;
// a correct pair of tests/data/check draws beside the reference of its stage, the heat map all
// but black, and its own side as the native render of the same scene; a compile error is shown
// at the line native `llum check` gives; a construct GLSL ES 3.00 lacks is named at its line;
// a 10 MB paste and a binary file are one message each; an endless loop is refused after a
// trial and the page goes on.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { compare, DATA, LLUM, OUT, TOLERANCE, usePage } from './harness.mjs';

const SIZE = '256x192';

const harness = usePage('measured-yours.json');
const { measured, consoleErrors } = harness;

const pair = (name) => ({
  vertex: readFileSync(join(DATA, name, 'student.vert'), 'utf8'),
  fragment: readFileSync(join(DATA, name, 'student.frag'), 'utf8'),
});

// A page of a browser context of its own (its own storage), the editors ready.
async function open(query = `?size=${SIZE}`, context = null) {
  const c = context ?? await harness.browser.newContext({ viewport: { width: 1280, height: 900 } });
  const page = await c.newPage();
  page.on('pageerror', (e) => consoleErrors.push(`${query}: ${e.message}`));
  await page.goto(`http://127.0.0.1:${harness.server.address().port}/${query}`);
  await page.evaluate(() => window.llumReady);
  await page.waitForFunction(() => window.llumYoursReady);
  return page;
}

// The pair in the editors, compiled and drawn; the compile's result.
async function drawPair(page, p) {
  if (!await page.isChecked('#yours-on')) await page.check('#yours-on');
  await page.fill('#vertex-text', p.vertex);
  await page.fill('#fragment-text', p.fragment);
  await page.click('#yours-draw');
  return page.evaluate(() => window.llumYoursCompiled);
}

// View `view` (0 yours, 1 the reference) of the picture as a PNG file.
async function viewPng(page, view, name) {
  const url = await page.evaluate((view) => {
    const c = document.getElementById('picture');
    const w = c.width / 3, out = document.createElement('canvas');
    out.width = w;
    out.height = c.height;
    out.getContext('2d').drawImage(c, view * w, 0, w, c.height, 0, 0, w, c.height);
    return out.toDataURL('image/png');
  }, view);
  const file = join(OUT, `${name}.png`);
  writeFileSync(file, Buffer.from(url.split(',')[1], 'base64'));
  return file;
}

test('the editors start with the course\'s interface and keep what is typed over a reload', async () => {
  const context = await harness.browser.newContext({ viewport: { width: 1280, height: 900 } });
  const page = await open(`?size=${SIZE}`, context);
  assert.equal(await page.isHidden('#yours'), true); // until "your shaders" is ticked
  await page.check('#yours-on');
  const start = await page.inputValue('#vertex-text');
  for (const line of ['#version 330 core', 'in vec3 vertex;', 'in vec3 normal;', 'in vec3 matdiff;',
    'in float matshin;', 'uniform mat4 proj;', 'uniform mat4 view;', 'uniform mat4 TG;', 'uniform vec3 posFocus;'])
    assert.ok(start.includes(line), `the starting vertex shader lacks ${line}`);
  assert.match(await page.inputValue('#fragment-text'), /out vec4 FragColor;\s+void main\(\)\s*\{/);
  // Typed, not filled: the input events a student's keys give.
  await page.click('#fragment-text');
  await page.keyboard.press('Control+End');
  await page.keyboard.type('// la meva llum\n');
  const typed = await page.inputValue('#fragment-text');
  assert.ok(typed.endsWith('// la meva llum\n'));
  const phong = pair('phong');
  await page.fill('#vertex-text', phong.vertex);
  await page.reload();
  await page.evaluate(() => window.llumReady);
  await page.waitForFunction(() => window.llumYoursReady);
  assert.equal(await page.inputValue('#vertex-text'), phong.vertex);
  assert.equal(await page.inputValue('#fragment-text'), typed);
  assert.equal(await page.isChecked('#yours-on'), true);
  assert.equal(await page.isHidden('#yours'), false);
  // The line numbers follow the text: one per line.
  const lines = await page.$$eval('#vertex-lines span', (s) => s.length);
  assert.equal(lines, phong.vertex.split('\n').length);
  await context.close();
});

for (const [name, stage] of [['phong', 'phong'], ['gouraud', 'gouraud']]) {
  test(`tests/data/check/${name}: drawn beside the ${stage} reference, the heat map all but black`, async () => {
    const page = await open();
    const result = await drawPair(page, pair(name));
    assert.equal(result.ok, true, result.message);
    assert.equal(await page.isHidden('#yours-message'), true, await page.textContent('#yours-message'));
    const got = await page.evaluate(() => {
      const p = window.llumStudentPair();
      return { reference: p.referenceShading(), heat: p.heatMapMax(), width: p.width(),
        pairMs: p.pairMs(), trialMs: p.trialMs(), device: p.deviceName() };
    });
    // auto: the stage llum check reads in the program.
    assert.equal(await page.evaluate(() => window.llumStudentPair().stage()), stage === 'phong' ? 'per-fragment' : 'per-vertex');
    assert.equal(got.reference, stage);
    assert.equal(got.width, 3 * 256);
    assert.match(await page.textContent('#views'), new RegExp(`^0: yours\\n1: reference, ${stage}\\n`));
    // The same lighting computed by the student's GLSL and by llum's on one WebGL2: at most
    // IMAGE_MAX_DIFF apart anywhere (0 was measured for both pairs).
    assert.ok(got.heat <= TOLERANCE.IMAGE_MAX_DIFF, JSON.stringify(got));
    measured[`yours-${name}`] = got;
    // Yours as the native render of the same scene with that shading (llvmpipe, another
    // rasteriser: tests/Tolerance.h's fraction, as browser.test.mjs's GPU tests).
    const scene = join(OUT, `yours-${name}.json`);
    const json = JSON.parse(await page.evaluate(() => window.llumSceneJson()));
    json.shading = stage;
    writeFileSync(scene, JSON.stringify(json, null, 2));
    const native = join(OUT, `native-yours-${name}.png`);
    execFileSync(LLUM, ['render', scene, '-o', native, '--backend', 'cpu', '--quiet']);
    const figures = compare(await viewPng(page, 0, `page-yours-${name}`), native);
    measured[`yours-${name}-vs-native`] = figures;
    assert.ok(figures.fraction_over <= TOLERANCE.IMAGE_MAX_FRACTION, JSON.stringify(figures));
    await page.context().close();
  });
}

// The mean channel difference of view 0 (yours) and view 1 (the reference) of the last draw,
// from the pixels themselves.
const meanOfViews = (page) => page.evaluate(() => {
  const p = window.llumStudentPair(), px = p.pixels(), w = p.width() / 3, h = p.height();
  let sum = 0;
  for (let y = 0; y < h; ++y)
    for (let x = 0; x < w; ++x)
      for (let k = 0; k < 3; ++k) sum += Math.abs(px[(y * 3 * w + x) * 4 + k] - px[(y * 3 * w + x + w) * 4 + k]);
  return sum / (w * h * 3);
});

test('the reference follows the program\'s stage as llum check reads it, not the nearer picture', async () => {
  const page = await open();
  // Per vertex, with the light left in SCA: on this scene phong's picture is the nearer.
  const name = 'gouraud-light-not-in-eye-space';
  const p = pair(name);
  const nearer = {};
  for (const reference of ['gouraud', 'phong']) {
    await page.selectOption('#yours-reference', reference);
    const result = await drawPair(page, p);
    assert.equal(result.ok, true, result.message);
    nearer[reference] = await meanOfViews(page);
  }
  measured['yours-stage-not-nearer'] = nearer;
  assert.ok(nearer.phong < nearer.gouraud, JSON.stringify(nearer)); // the pair is what it claims
  await page.selectOption('#yours-reference', 'auto');
  const result = await drawPair(page, p);
  // Native llum check reads the same stage in the same program.
  const native = JSON.parse(spawnSync(LLUM, ['check', join(DATA, name, 'student.vert'),
    join(DATA, name, 'student.frag'), '--json'], { encoding: 'utf8' }).stdout);
  assert.equal(native.program.stage, 'per-vertex');
  assert.equal(result.ok, true);
  assert.equal(await page.evaluate(() => window.llumStudentPair().stage()), native.program.stage);
  assert.equal(await page.evaluate(() => window.llumStudentPair().referenceShading()), 'gouraud');
  assert.match(await page.textContent('#yours-notes'),
    /llum read your program: the lighting is computed per-vertex, so the reference is gouraud$/);
  await page.context().close();
});

test('a click on yours: the trace of that pixel, as native llum explain --shaders writes it', async () => {
  const page = await open();
  const name = 'two-mistakes';
  assert.equal((await drawPair(page, pair(name))).ok, true);
  const text = await page.evaluate(() => window.llumStudentPair().trace(window.llumLab(), 128, 96));
  measured['yours-trace-ms'] = await page.evaluate(() => window.llumStudentPair().traceMs());
  // Native, on the page's scene: the same triangle, and the same variables traced in the same
  // order (their values are each rasteriser's).
  const scene = join(OUT, 'yours-trace.json');
  writeFileSync(scene, await page.evaluate(() => window.llumSceneJson()));
  const native = execFileSync(LLUM, ['explain', scene, '--pixel', '128,96', '--shaders',
    join(DATA, name, 'student.vert'), join(DATA, name, 'student.frag')], { encoding: 'utf8' });
  const header = (t) => /^trace of pixel .*$/m.exec(t)?.[0];
  const names = (t) => [...t.matchAll(/^ {6}\|   (\S+) = /gm)].map((m) => m[1]);
  assert.ok(header(text), text);
  assert.equal(header(text), header(native));
  assert.ok(names(text).length > 10, text);
  assert.deepEqual(names(text), names(native).slice(0, names(text).length));
  await page.context().close();
});

test('a compile error is shown at the line native llum check gives, in the list and the gutter', async () => {
  const page = await open();
  const p = pair('compile-error');
  const result = await drawPair(page, p);
  assert.equal(result.ok, false);
  const native = spawnSync(LLUM, ['check', join(DATA, 'compile-error/student.vert'),
    join(DATA, 'compile-error/student.frag'), '--json'], { encoding: 'utf8' });
  const nativeLine = Number(/student\.frag:(\d+)/.exec(JSON.parse(native.stdout).compile_error)[1]);
  assert.equal(nativeLine, 13); // `uniform vec3 If` lacks its ';': the next token, line 13
  const errors = result.diagnostics.filter((d) => d.stage === 'fragment');
  assert.ok(errors.length >= 1, JSON.stringify(result));
  assert.equal(errors[0].line, nativeLine, JSON.stringify(result));
  assert.match(await page.textContent('#yours-message'), /fragment:13: /);
  assert.match(await page.textContent('#fragment-errors li'), /fragment:13: /);
  assert.deepEqual(await page.$$eval('#fragment-lines span.bad', (s) => s.map((e) => e.textContent)), ['13']);
  // A click on the error selects its line.
  await page.click('#fragment-errors li');
  const selected = await page.$eval('#fragment-text', (a) => a.value.slice(a.selectionStart, a.selectionEnd));
  assert.equal(selected, p.fragment.split('\n')[12]);
  // Nothing of yours is drawn: the picture is the lab's.
  assert.match(await page.textContent('#status'), /by the GPU \(WebGL2\)$/);
  await page.context().close();
});

test('a link error names the declarations at the student\'s lines (a comment above #version)', async () => {
  const page = await open();
  const result = await drawPair(page, pair('link-error'));
  assert.equal(result.ok, false);
  // fcolor: vec3 out of the vertex shader (its line 19), vec4 into the fragment shader (line
  // 4, under a comment and the version line).
  assert.match(result.message, /does not link/);
  assert.match(result.message, /vertex:19: out vec3 fcolor;/);
  assert.match(result.message, /fragment:4: in vec4 fcolor;/);
  await page.context().close();
});

test('a construct GLSL ES 3.00 lacks is named at its line', async () => {
  const page = await open();
  const p = pair('phong');
  const lines = p.fragment.split('\n');
  const at = lines.indexOf('in vec3 NSCO;');
  assert.ok(at > 0);
  lines[at] = 'noperspective in vec3 NSCO;';
  const result = await drawPair(page, { vertex: p.vertex.replace('out vec3 NSCO;', 'noperspective out vec3 NSCO;'), fragment: lines.join('\n') });
  assert.equal(result.ok, false);
  const vLine = p.vertex.split('\n').indexOf('out vec3 NSCO;') + 1;
  assert.equal(await page.textContent('#yours-message'),
    `vertex:${vLine}: cannot be translated to WebGL2's GLSL ES 3.00: noperspective: GLSL ES 3.00 interpolates every varying with perspective\n` +
    `fragment:${at + 1}: cannot be translated to WebGL2's GLSL ES 3.00: noperspective: GLSL ES 3.00 interpolates every varying with perspective`);
  assert.deepEqual(await page.$$eval('#fragment-lines span.bad', (s) => s.map((e) => e.textContent)), [String(at + 1)]);
  await page.context().close();
});

test('a 10 MB paste and a binary file: one message each, the editor unchanged', async () => {
  const page = await open();
  const before = await page.inputValue('#fragment-text');
  const pasted = await page.evaluate(() => {
    const area = document.getElementById('fragment-text');
    area.focus();
    const data = new DataTransfer();
    data.setData('text/plain', 'x'.repeat(10 * 1024 * 1024));
    // false: the page cancelled it, so the browser inserts nothing.
    return area.dispatchEvent(new ClipboardEvent('paste', { clipboardData: data, bubbles: true, cancelable: true }));
  });
  assert.equal(pasted, false);
  assert.equal(await page.textContent('#yours-message'),
    'the paste is 10485760 bytes: too big for a shader (at most 1048576); the fragment shader is unchanged');
  assert.equal(await page.inputValue('#fragment-text'), before);
  // An insertion no paste event saw (a text dropped on it): put back as it was.
  await page.evaluate(() => {
    const area = document.getElementById('fragment-text');
    area.value += 'y'.repeat(2 * 1024 * 1024);
    area.dispatchEvent(new Event('input'));
  });
  assert.equal(await page.inputValue('#fragment-text'), before);
  assert.equal(await page.textContent('#yours-message'),
    'the fragment shader would be over 1048576 bytes: too big for a shader; it is unchanged');
  // A binary file opened, and one dropped: llum check's message for it, naming it.
  const binary = Buffer.from([0x23, 0x76, 0x65, 0x72, 0x00, 0x01, 0xff, 0x10]);
  await page.setInputFiles('#fragment-file', { name: 'dibuix.png', mimeType: 'image/png', buffer: binary });
  await page.waitForFunction(() => /dibuix/.test(document.getElementById('yours-message').textContent));
  assert.equal(await page.textContent('#yours-message'), 'dibuix.png: byte 4 is 0: a binary file, not a shader');
  assert.equal(await page.inputValue('#fragment-text'), before);
  await page.evaluate(() => {
    const data = new DataTransfer();
    data.items.add(new File([new Uint8Array([0x76, 0x00])], 'shader.o'));
    document.getElementById('vertex-text').dispatchEvent(new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true }));
  });
  await page.waitForFunction(() => /shader\.o/.test(document.getElementById('yours-message').textContent));
  assert.equal(await page.textContent('#yours-message'), 'shader.o: byte 1 is 0: a binary file, not a shader');
  // A shader file opened: its text in the editor, a Latin-1 comment read as such.
  const latin1 = Buffer.concat([Buffer.from(pair('phong').fragment.replace('#version 330 core\n', '#version 330 core\n// ')), Buffer.from([0x6c, 0xb7, 0x6c, 0x0a])]);
  await page.setInputFiles('#fragment-file', { name: 'llum.frag', mimeType: 'text/plain', buffer: latin1 });
  await page.waitForFunction(() => document.getElementById('fragment-text').value.includes('l\u00b7l'));
  assert.equal(await page.isHidden('#yours-message'), true);
  await page.context().close();
});

test('an endless loop: refused after a small trial, one message, and the page goes on', async () => {
  const page = await open();
  const start = Date.now();
  const result = await drawPair(page, pair('infinite-loop'));
  measured['yours-loop-ms'] = Date.now() - start;
  assert.equal(result.ok, true, result.message); // it compiles: its loop is capped
  assert.equal(result.loops, 1);
  const message = await page.textContent('#yours-message');
  assert.match(message, /^your shader took too long: 32x32 took \d+ ms, so 256x192 would take about \d+ s \(an endless loop\? on the page each vertex and fragment stops after 256 turns of its loops\); fix it, or make the picture smaller$/);
  measured['yours-loop-trial'] = await page.evaluate(() => ({
    trialMs: window.llumStudentPair().trialMs(), predictedMs: window.llumStudentPair().predictedMs() }));
  // The page goes on: the lab's picture, then a fixed pair drawn.
  assert.match(await page.textContent('#status'), /by the GPU \(WebGL2\)$/);
  const fixed = await drawPair(page, pair('phong'));
  assert.equal(fixed.ok, true);
  assert.equal(await page.isHidden('#yours-message'), true);
  assert.match(await page.textContent('#views'), /^0: yours\n1: reference, phong/);
  await page.context().close();
});

test('a lost context of your pair: one message, a new context, and your pair draws again', async () => {
  const page = await open();
  assert.equal((await drawPair(page, pair('phong'))).ok, true);
  await page.evaluate(() => document.getElementById('student-canvas').getContext('webgl2')
    .getExtension('WEBGL_lose_context').loseContext());
  await page.waitForFunction(() => window.llumYoursLost === 1);
  assert.equal(await page.textContent('#yours-message'),
    'your shader took too long: the browser stopped it and lost its WebGL2 context (an endless loop?); fix it and compile again');
  // The page's own renderer is on another context: still the GPU's.
  assert.match(await page.textContent('#status'), /by the GPU \(WebGL2\)$/);
  assert.equal(await page.isHidden('#note'), true);
  const again = await drawPair(page, pair('phong'));
  assert.equal(again.ok, true, again.message);
  assert.equal(await page.isHidden('#yours-message'), true);
  assert.equal(await page.evaluate(() => window.llumStudentPair().heatMapMax()), 0);
  await page.context().close();
});

test('every pair of tests/data/check: compiled and drawn in the page where native llum check compiles it', async () => {
  const page = await open('?size=128x96');
  const pairs = readdirSync(DATA).filter((n) => existsSync(join(DATA, n, 'student.frag'))).sort();
  const figures = {};
  const failed = [];
  for (const name of pairs) {
    const result = await drawPair(page, pair(name));
    const message = await page.textContent('#yours-message');
    if (!result.ok) {
      failed.push(name);
      figures[name] = { compiled: false, line: result.diagnostics[0]?.line ?? 0 };
      continue;
    }
    const drawn = message === '';
    figures[name] = drawn ? await page.evaluate(() => {
      const p = window.llumStudentPair();
      return { reference: p.referenceShading(), heat: p.heatMapMax() };
    }) : { refused: message.split(':')[0] };
  }
  measured['yours-every-pair'] = figures;
  // What native llum check does not compile either, and nothing else.
  for (const name of failed) {
    const native = spawnSync(LLUM, ['check', join(DATA, name, 'student.vert'), join(DATA, name, 'student.frag'), '--json'],
      { encoding: 'utf8' });
    assert.equal(JSON.parse(native.stdout).compiled, false, `${name} compiles natively, not in the page: ${JSON.stringify(figures[name])}`);
  }
  assert.deepEqual(failed, ['compile-error', 'compile-error-both', 'link-error']);
  // The endless loop alone is refused; the correct pairs draw as their references.
  assert.deepEqual(pairs.filter((n) => figures[n].refused), ['infinite-loop']);
  // The pairs that differ from the course's only in their names, numbering or scale draw
  // as the reference (at most IMAGE_MAX_DIFF anywhere); a mistake that this scene shows
  // does not (over IMAGE_HARD_MAX_DIFF somewhere).
  for (const name of ['phong', 'gouraud', 'names', 'names-by-use', 'names-sco', 'numbered-lights',
    'numbered-llum', 'phong-lights', 'scaling-uniforms'])
    assert.ok(figures[name].heat <= TOLERANCE.IMAGE_MAX_DIFF, `${name}: ${JSON.stringify(figures[name])}`);
  for (const name of ['light-not-in-eye-space', 'two-mistakes', 'wrong-formula', 'lambert-plus-phong'])
    assert.ok(figures[name].heat > TOLERANCE.IMAGE_HARD_MAX_DIFF, `${name}: ${JSON.stringify(figures[name])}`);
  assert.equal(figures.gouraud.reference, 'gouraud');
  assert.equal(figures.phong.reference, 'phong');
  await page.context().close();
});

test('a screenshot of your shaders beside the reference (docs/web.md)', async () => {
  const page = await open('?size=320x240');
  const result = await drawPair(page, pair('phong'));
  assert.equal(result.ok, true);
  await page.screenshot({ path: join(OUT, 'page-yours.png') });
  await page.context().close();
  assert.deepEqual(consoleErrors, []);
});
