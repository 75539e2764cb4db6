// The page's language (headless Chromium, as browser.test.mjs): the browser's language picks
// it (navigator.languages: ca, es, else en), the #lang switch changes it and is remembered in
// localStorage, and every word marked data-msg is llum's catalogue's (llum/Messages.h, read
// through the module's messages(LANG)) with none of its English left.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { serve } from './server.mjs';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const SITE = process.env.LLUM_SITE ?? join(ROOT, 'build-web/site');
const OUT = process.env.LLUM_WEB_OUT ?? join(ROOT, 'build-web/test-out');

let server, browser;
const errors = [];

before(async () => {
  server = await serve(SITE);
  browser = await chromium.launch({
    executablePath: process.env.LLUM_CHROMIUM ?? '/usr/bin/chromium',
    args: ['--no-sandbox', '--enable-unsafe-swiftshader', '--headless=new'],
  });
});

after(async () => {
  await browser?.close();
  server?.close();
});

// A page in a browser whose languages are `locale`'s (a context of its own: its own storage).
async function open(locale, query = '?renderer=cpu&size=160x120') {
  const context = await browser.newContext({ locale, viewport: { width: 1366, height: 768 } });
  const page = await context.newPage();
  page.on('pageerror', (e) => errors.push(`${locale}: ${e.message}`));
  await page.goto(`http://127.0.0.1:${server.address().port}/${query}`);
  await page.evaluate(() => window.llumReady);
  return { context, page };
}

// Each data-msg element's id and text, and the catalogue in `code` and in English.
async function words(page, code) {
  return page.evaluate((c) => ({
    shown: [...document.querySelectorAll('[data-msg]')].map((e) => [e.dataset.msg, e.textContent]),
    catalogue: JSON.parse(window.llumModule().messages(c)),
    english: JSON.parse(window.llumModule().messages('en')),
    lang: document.documentElement.lang,
    switch: document.getElementById('lang').value,
    status: document.getElementById('status').textContent,
  }), code);
}

function assertAllIn(w, code) {
  assert.equal(w.lang, code);
  assert.equal(w.switch, code);
  assert.ok(w.shown.length >= 40, `only ${w.shown.length} words marked`);
  for (const [id, text] of w.shown) {
    assert.ok(id in w.catalogue, `${id}: not in the catalogue`);
    assert.equal(text, w.catalogue[id], `${id} in ${code}`);
    if (code !== 'en' && w.english[id] !== w.catalogue[id])
      assert.notEqual(text, w.english[id], `${id}: still English`);
  }
}

test('a Catalan browser gets the page in Catalan, the status line and the split labels too', async () => {
  const { context, page } = await open('ca-ES');
  const w = await words(page, 'ca');
  assertAllIn(w, 'ca');
  assert.equal(await page.textContent('legend[data-msg="lab.shading"]'), 'Ombrejat');
  assert.match(w.status, /^160x120, phong: dibuixat en .* ms per la referència de CPU$/);
  await page.check('#split');
  assert.match(await page.textContent('#views'),
    /^0: gouraud, normals per vèrtex, phong R\.v\n1: phong, normals per vèrtex, phong R\.v\n2: diferència \|esquerra - dreta\|\nmapa de calor: diferència màxima \d+\/255$/);
  assert.match(await page.textContent('#status'), / cada vista, /);
  mkdirSync(OUT, { recursive: true });
  await page.screenshot({ path: join(OUT, 'page-ca.png') }); // docs/images/web-page-ca.png
  await context.close();
});

test('Spanish and English browsers get theirs, any other language English', async () => {
  for (const [locale, code, legend] of [['es-ES', 'es', 'Sombreado'], ['en-GB', 'en', 'Shading'],
    ['fr-FR', 'en', 'Shading'], ['de', 'en', 'Shading']]) {
    const { context, page } = await open(locale);
    assertAllIn(await words(page, code), code);
    assert.equal(await page.textContent('legend[data-msg="lab.shading"]'), legend, locale);
    await context.close();
  }
});

test('the switch changes every word at once and is remembered on the next visit', async () => {
  const { context, page } = await open('ca-ES');
  await page.selectOption('#lang', 'es');
  const w = await words(page, 'es');
  assertAllIn(w, 'es');
  assert.match(w.status, /dibujado en .* ms por la referencia de CPU$/);
  assert.equal(await page.evaluate(() => localStorage.getItem('llum-lang')), 'es');
  // The light and object lists are numbered in the language too.
  assert.equal(await page.textContent('#light-index option'), 'foco 0');
  await page.reload();
  await page.evaluate(() => window.llumReady);
  assertAllIn(await words(page, 'es'), 'es'); // a Catalan browser, but the choice stays
  await page.selectOption('#lang', 'en');
  assertAllIn(await words(page, 'en'), 'en');
  assert.match((await words(page, 'en')).status, /drawn in .* ms by the CPU reference$/);
  await context.close();
  assert.deepEqual(errors, []);
});
