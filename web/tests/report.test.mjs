// The class report of `llum check --batch` (docs/teachers.md, "Read the report") in headless
// Chromium (Debian's, driven by playwright-core), opened from its folder as a teacher opens it
// (file://, nothing online): the counts and the histogram are the class's, the table sorts by
// a click on a header and filters by its text box and boxes, a student's page opens with each
// probe's images side by side and its mistakes' lines, and no console error. Needs only the
// native `llum` (LLUM_BIN), not the site. Its screenshots (LLUM_WEB_OUT) are the ones in
// docs/teachers.md.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { cpSync, mkdirSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const LLUM = process.env.LLUM_BIN ?? join(ROOT, 'build/llum');
const OUT = process.env.LLUM_WEB_OUT ?? join(ROOT, 'build-web/test-out');

// The class: which pair of tests/data/check each submission is, and its category as the
// pairs' own tests know them (tests/cli/CliCheckTest.cpp: phong and gouraud pass,
// normal-matrix and three-mistakes fail, compile-error does not compile).
const CLASS = {
  'Laia Serra_100001_assignsubmission_file': ['phong', 'pass'],
  'Pau Ferrer_100002_assignsubmission_file': ['gouraud', 'pass'],
  'Marta Vidal_100003_assignsubmission_file': ['normal-matrix', 'fail'],
  'Jordi Puig_100004_assignsubmission_file': ['three-mistakes', 'fail'],
  'Anna Soler_100005_assignsubmission_file': ['compile-error', 'error'],
  'Joan Riba_100006_assignsubmission_file': [null, 'no-pair'],
};

let browser, dir, out, csv;
const consoleErrors = [];

// RFC 4180 as report.csv writes it: quoted fields with "" inside.
function parseCsv(text) {
  const rows = [];
  let row = [], field = '', quoted = false;
  for (let i = 0; i < text.length; ++i) {
    const c = text[i];
    if (quoted) {
      if (c === '"' && text[i + 1] === '"') { field += '"'; ++i; }
      else if (c === '"') quoted = false;
      else field += c;
    } else if (c === '"') quoted = true;
    else if (c === ',') { row.push(field); field = ''; }
    else if (c === '\n') { row.push(field); rows.push(row); row = []; field = ''; }
    else field += c;
  }
  const [head, ...body] = rows;
  return body.map((r) => Object.fromEntries(head.map((h, i) => [h, r[i]])));
}

before(async () => {
  mkdirSync(OUT, { recursive: true });
  dir = mkdtempSync(join(tmpdir(), 'llum-report-test-'));
  for (const [folder, [pair]] of Object.entries(CLASS)) {
    mkdirSync(join(dir, 'class', folder), { recursive: true });
    if (pair)
      for (const f of ['student.vert', 'student.frag'])
        cpSync(join(ROOT, 'tests/data/check', pair, f), join(dir, 'class', folder, f));
  }
  out = join(dir, 'out');
  const r = spawnSync(LLUM, ['check', '--batch', join(dir, 'class'), '--out', out],
    { encoding: 'utf8' });
  assert.equal(r.status, 1, r.stdout + r.stderr); // some fail
  csv = parseCsv(readFileSync(join(out, 'report.csv'), 'utf8'));
  assert.equal(csv.length, Object.keys(CLASS).length);
  browser = await chromium.launch({
    executablePath: process.env.LLUM_CHROMIUM ?? '/usr/bin/chromium',
    args: ['--no-sandbox', '--headless=new'],
  });
});

after(async () => {
  await browser?.close();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

async function open(path) {
  const page = await browser.newPage({ viewport: { width: 1366, height: 768 } });
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(`${path}: ${m.text()}`); });
  page.on('pageerror', (e) => consoleErrors.push(`${path}: ${e.message}`));
  page.on('requestfailed', (q) => consoleErrors.push(`${path}: ${q.url()} failed`));
  await page.goto(pathToFileURL(join(out, path)).href);
  return page;
}

// The visible rows of the table, top to bottom: [name, grade, category].
async function visibleRows(page) {
  return page.$$eval('#students tbody tr', (rows) => rows.filter((r) => !r.hidden).map((r) =>
    [r.cells[0].querySelector('a').textContent, r.cells[1].textContent, r.dataset.category]));
}

const fullName = (student) => student.split('_')[0];
const gradeOf = (row) => (row.grade === '' ? null : Number(row.grade));

test('report: the class at a glance is the class', async () => {
  const page = await open('report.html');
  const counts = Object.fromEntries(await page.$$eval('#counts .count', (cs) =>
    cs.map((c) => [c.dataset.category, Number(c.querySelector('b').textContent)])));
  const expected = {};
  for (const [, category] of Object.values(CLASS)) expected[category] = (expected[category] ?? 0) + 1;
  for (const [category, n] of Object.entries(expected)) assert.equal(counts[category], n, category);
  // The histogram's bars: the grades of report.csv in tenths of 10, 10 in the last.
  const bars = Object.fromEntries(await page.$$eval('#hist > div', (ds) =>
    ds.map((d) => [d.dataset.range, Number(d.dataset.count)])));
  const bins = Array(10).fill(0);
  let none = 0;
  for (const row of csv) {
    const g = gradeOf(row);
    if (g === null) ++none; else ++bins[Math.min(9, Math.floor(g))];
  }
  bins.forEach((n, i) => assert.equal(bars[`${i}-${i + 1}`], n, `bin ${i}`));
  assert.equal(bars.none, none);
  assert.equal(none, 1); // the submission without a pair: no grade, not 0
  // Each mistake's count: the students whose diagnoses in report.csv name it.
  const mistakes = await page.$$eval('#mistakes li', (ls) =>
    ls.map((l) => [l.querySelector('a').dataset.mistake, Number(l.textContent.split(': ').pop())]));
  assert.ok(mistakes.length >= 3, JSON.stringify(mistakes));
  for (const [id, n] of mistakes)
    assert.equal(n, csv.filter((r) => r.diagnoses.split('; ').some((d) => d.startsWith(id + ' '))).length, id);
  const width = await page.evaluate(() => document.scrollingElement.scrollWidth);
  assert.ok(width <= 1366, `the page is ${width} px wide`);
  await page.screenshot({ path: join(OUT, 'report-1366.png') });
  await page.close();
});

test('report: a click on a header sorts, the box and the checkboxes filter', async () => {
  const page = await open('report.html');
  const byGrade = csv.map((r) => [fullName(r.student), gradeOf(r)]);
  const graded = byGrade.filter((r) => r[1] !== null).map((r) => r[1]).sort((a, b) => a - b);
  await page.click('#students th:nth-child(2)');
  let rows = await visibleRows(page);
  assert.deepEqual(rows.slice(0, graded.length).map((r) => Number(r[1])), graded);
  assert.equal(rows.at(-1)[1], ''); // no grade last
  await page.click('#students th:nth-child(2)');
  rows = await visibleRows(page);
  assert.deepEqual(rows.slice(0, graded.length).map((r) => Number(r[1])), [...graded].reverse());
  assert.equal(await page.getAttribute('#students th:nth-child(2)', 'aria-sort'), 'descending');
  await page.click('#students th:nth-child(1)');
  rows = await visibleRows(page);
  assert.deepEqual(rows.map((r) => r[0]), byGrade.map((r) => r[0]).sort((a, b) => a.localeCompare(b)));

  // The text box: the rows whose mistakes name wrong-formula (report.csv's diagnoses).
  await page.fill('#filter', 'wrong-formula');
  rows = await visibleRows(page);
  const wrong = csv.filter((r) => r.diagnoses.includes('wrong-formula')).map((r) => fullName(r.student));
  assert.ok(wrong.length > 0);
  assert.deepEqual(rows.map((r) => r[0]).sort(), wrong.sort());
  assert.equal(await page.textContent('#shown'), `${wrong.length} of ${csv.length} shown`);
  await page.fill('#filter', 'marta');
  assert.deepEqual((await visibleRows(page)).map((r) => r[0]), ['Marta Vidal']);
  await page.fill('#filter', '');
  await page.uncheck('input[name=category][value=pass]');
  rows = await visibleRows(page);
  assert.equal(rows.length, csv.filter((r) => r.verdict !== 'pass').length);
  assert.ok(rows.every((r) => r[2] !== 'pass'));
  await page.uncheck('input[name=category][value=fail]');
  assert.deepEqual((await visibleRows(page)).map((r) => r[2]).sort(), ['error', 'no-pair']);
  // A mistake of the glance filters by it, every category on again.
  await page.click('#mistakes a[data-mistake="normal-not-renormalized"]');
  rows = await visibleRows(page);
  assert.deepEqual(rows.map((r) => r[0]),
    csv.filter((r) => r.diagnoses.includes('normal-not-renormalized')).map((r) => fullName(r.student)));
  await page.close();
});

test('report: a student page opens, with the images side by side and the lines', async () => {
  const page = await open('report.html');
  await page.click('#students a:text("Jordi Puig")');
  await page.waitForLoadState('load');
  assert.match(page.url(), /\/students\/[^/]+\/index\.html$/);
  const row = csv.find((r) => r.student.startsWith('Jordi Puig'));
  assert.equal(await page.textContent('#grade'), row.grade);
  // Each probe that ran: three images (student, reference, difference), each loaded.
  const probes = await page.$$eval('section.probe', (ss) => ss.map((s) => ({
    id: s.id,
    images: Array.from(s.querySelectorAll('img')).map((i) =>
      [i.closest('figure').textContent, i.complete && i.naturalWidth]),
  })));
  assert.ok(probes.length >= 5, JSON.stringify(probes));
  for (const p of probes)
    assert.deepEqual(p.images.map((i) => i[0]), ['student', 'reference', 'difference'], p.id);
  // Lazy images load once in view: each scrolled to, then its size (all the probes' size).
  const widths = new Set();
  for (const img of await page.$$('section.probe img')) {
    await img.scrollIntoViewIfNeeded();
    const width = await img.evaluate((i) => (i.complete ? i.naturalWidth : new Promise((r) => {
      i.onload = () => r(i.naturalWidth);
      i.onerror = () => r(0);
    })));
    assert.ok(width > 0, await img.getAttribute('src'));
    widths.add(width);
  }
  assert.equal(widths.size, 1, [...widths].join(' '));
  await page.evaluate(() => window.scrollTo(0, 0));
  // The probes that fail are report.csv's failed_probes.
  const failing = await page.$$eval('section.probe', (ss) =>
    ss.filter((s) => s.querySelector('h3 .v-fail')).map((s) => s.id.replace('probe-', '')));
  assert.deepEqual(failing.sort(), row.failed_probes.split(' ').sort());
  // Each failing probe's card links to the trace at its worst pixel (the worker's
  // <probe>-trace.json beside its images): the pixel, the first value off the reference
  // marked, under the statement line the trace names.
  for (const probe of row.failed_probes.split(' ')) {
    const trace = JSON.parse(readFileSync(join(out, row.images, `${probe}-trace.json`), 'utf8'));
    await page.click(`#probe-${probe} a[href="#trace-${probe}"]`);
    const section = page.locator(`#trace-${probe}`);
    assert.ok(await section.isVisible(), probe);
    assert.match(await section.textContent(), new RegExp(`Pixel \\(${trace.pixel[0]}, ${trace.pixel[1]}\\)\\.`));
    const dep = trace.trace.departure;
    const where = `${dep.file === 'vertex' ? 'vert' : 'frag'}:${dep.line}`;
    assert.ok((await section.textContent()).includes(`leaves the reference: ${dep.name} at ${where}.`), probe);
    const marked = await section.locator('.dep').evaluateAll((ds) => ds.map((d) => {
      let s = d.previousElementSibling;
      while (s && !s.classList.contains('st')) s = s.previousElementSibling;
      return [d.textContent.trim().split(' ')[0], s ? s.querySelector('.n').textContent : null];
    }));
    assert.deepEqual(marked, [[dep.name, where]], probe);
  }
  await page.evaluate(() => window.scrollTo(0, 0));
  // Every mistake of report.csv listed; one with a line links to it, marked in the source.
  const listed = await page.$$eval('#mistakes li b', (bs) => bs.map((b) => b.textContent));
  const named = row.diagnoses.split('; ').map((d) => d.split(' ')[0])
    .filter((id) => !['per-vertex', 'per-fragment', 'stage-unknown'].includes(id));
  assert.deepEqual(listed.sort(), named.sort());
  const links = await page.$$eval('#mistakes a', (as) => as.map((a) =>
    [a.textContent, a.getAttribute('href')]));
  assert.ok(links.length >= 1);
  for (const [text, href] of links) {
    const line = Number(text.split(':').pop());
    assert.equal(href, `#${text.includes('.vert') ? 'vertex' : 'fragment'}-${line}`);
    assert.equal(await page.getAttribute(href, 'class'), 'hit', href);
  }
  await page.screenshot({ path: join(OUT, 'report-student-1366.png') });
  await page.click('#back');
  await page.waitForLoadState('load');
  assert.match(page.url(), /\/report\.html$/);
  await page.close();

  // A compile error is shown once; a submission without a pair says why and has no grade.
  const broken = await open('report.html');
  await broken.click('#students a:text("Anna Soler")');
  await broken.waitForLoadState('load');
  const text = await broken.textContent('body');
  const first = readFileSync(join(out, 'report.csv'), 'utf8').match(/student\.frag:\d+:\d+: error[^"\n]*/)[0];
  assert.equal(text.split(first).length - 1, 1, first);
  await broken.goto(pathToFileURL(join(out, 'report.html')).href);
  await broken.click('#students a:text("Joan Riba")');
  await broken.waitForLoadState('load');
  assert.equal(await broken.textContent('#grade'), 'no grade');
  assert.match(await broken.textContent('#error'), /expected one \.vert and one \.frag/);
  await broken.close();
  assert.deepEqual(consoleErrors, []);
});
