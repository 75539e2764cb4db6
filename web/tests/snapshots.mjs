// The page's snapshots, dumped for a before/after comparison of a change that should change
// nothing a user sees (not a test: node --test runs *.test.mjs only):
//
//   node web/tests/snapshots.mjs OUT_DIR        # then: diff -r BEFORE AFTER
//
// Each step drives the page's controls as a user does and writes, per step, the rendered
// image (llumSnapshot), the scene file, the views' labels, the explanation, the vectors, the
// error line and every control's value; the status line is left out (it holds the frame time).
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { serve } from './server.mjs';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const SITE = process.env.LLUM_SITE ?? join(ROOT, 'build-web/site');
const OUT = process.argv[2];
if (!OUT) throw new Error('usage: node web/tests/snapshots.mjs OUT_DIR');
mkdirSync(OUT, { recursive: true });

const server = await serve(SITE);
const browser = await chromium.launch({
  executablePath: process.env.LLUM_CHROMIUM ?? '/usr/bin/chromium',
  args: ['--no-sandbox', '--enable-unsafe-swiftshader', '--headless=new'],
});

async function setInput(page, selector, value, event = 'change') {
  await page.$eval(selector, (e, [value, event]) => {
    e.value = value;
    e.dispatchEvent(new Event(event, { bubbles: true }));
  }, [value, event]);
}

// A pointer at image pixel (x, y) of the picture, in CSS pixels of the page.
async function at(page, x, y) {
  return page.evaluate(([x, y]) => {
    const c = document.getElementById('picture');
    const r = c.getBoundingClientRect();
    return [r.left + c.clientLeft + (x + 0.5) * c.clientWidth / c.width,
      r.top + c.clientTop + (y + 0.5) * c.clientHeight / c.height];
  }, [x, y]);
}

async function dump(page, name) {
  const state = await page.evaluate(() => ({
    scene: window.llumSceneJson(),
    renderer: window.llumRenderer(),
    views: document.getElementById('views').textContent,
    explain: document.getElementById('explain').textContent,
    error: document.getElementById('error').hidden ? '' : document.getElementById('error').textContent,
    note: document.getElementById('note').textContent,
    vectors: window.llumVectors(),
    controls: [...document.querySelectorAll('input, select')].map((e) =>
      `${e.id || e.name}=${e.type === 'radio' || e.type === 'checkbox' ? e.checked : e.value}` +
      `${e.disabled ? ' (off)' : ''}`),
  }));
  const url = await page.evaluate(() => window.llumSnapshot());
  writeFileSync(join(OUT, `${name}.png`), Buffer.from(url.split(',')[1], 'base64'));
  writeFileSync(join(OUT, `${name}.json`), JSON.stringify(state, null, 1) + '\n');
}

async function open(query) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  await page.goto(`http://127.0.0.1:${server.address().port}/${query}`);
  await page.evaluate(() => window.llumReady);
  return page;
}

for (const renderer of ['cpu', 'gpu']) {
  const page = await open(`?renderer=${renderer}&size=256x192`);
  const step = (name) => dump(page, `${renderer}-${name}`);
  await step('00-default');
  for (const mode of ['none', 'flat', 'gouraud', 'phong']) {
    await page.check(`input[name=shading][value=${mode}]`);
    await step(`01-shading-${mode}`);
  }
  await page.check('input[name=specular][value=blinn]');
  await step('02-blinn');
  await page.selectOption('#weighting', 'area');
  await step('03-weighting-area');
  await setInput(page, '#subdivisions', '8');
  await step('04-subdivisions-8');
  await setInput(page, '#subdivisions', '100000');
  await step('05-subdivisions-bad');
  await page.check('input[name=normals][value=face]');
  await step('06-normals-face');
  await page.check('input[name=normals][value=vertex]');
  await setInput(page, '#lc', '#ff8000', 'input');
  await step('07-light-colour');
  await page.check('input[name=space][value=eye]');
  await step('08-light-eye');
  await setInput(page, '#lx', '-1.5', 'input');
  await step('09-light-slider');
  await page.selectOption('#object-index', '1');
  await setInput(page, '#kd', '#00ff00', 'input');
  await setInput(page, '#n', '40', 'input');
  await step('10-material');
  const [x, y] = await at(page, 120, 100);
  await page.mouse.click(x, y);
  await step('11-explain');
  await page.keyboard.down('Shift');
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 30, y - 20, { steps: 3 });
  await page.mouse.up();
  await page.keyboard.up('Shift');
  await step('12-drag');
  await page.check('#split');
  await step('13-split');
  await page.check('#heat');
  await page.selectOption('#left', 'flat');
  await step('14-split-heat');
  const [x2, y2] = await at(page, 256 + 120, 100);
  await page.mouse.click(x2, y2);
  await step('15-split-explain');
  await page.uncheck('#split');
  await page.selectOption('#scene', 'lecture/vs-limitation-gouraud');
  await step('16-lecture');
  await page.selectOption('#scene', 'square');
  await step('17-square');
  await setInput(page, '#size', '9x9x');
  await step('18-size-bad');
  await page.close();
}
const bad = await open('?renderer=cpu&shading=bogus');
await dump(bad, 'cpu-19-url-shading-bogus');
await bad.close();
await browser.close();
server.close();
console.log(`snapshots.mjs: wrote ${OUT}`);
