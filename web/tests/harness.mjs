// What every browser test file shares (browser.test.mjs, yours.test.mjs, check.test.mjs): the
// paths, tests/Tolerance.h's tolerances, `llum compare`, and the before/after of a file: the
// built site served on a free port, Debian's headless Chromium (SwiftShader's WebGL2), and the
// file's measured figures written to OUT/<measuredFile> at the end.
import { after, before } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { serve } from './server.mjs';

export const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
export const SITE = process.env.LLUM_SITE ?? join(ROOT, 'build-web/site');
export const LLUM = process.env.LLUM_BIN ?? join(ROOT, 'build/llum');
export const OUT = process.env.LLUM_WEB_OUT ?? join(ROOT, 'build-web/test-out');
export const DATA = join(ROOT, 'tests/data/check');

// tests/Tolerance.h, the one place the image tolerances are kept.
export const TOLERANCE = Object.fromEntries(
  [...readFileSync(join(ROOT, 'tests/Tolerance.h'), 'utf8')
    .matchAll(/constexpr \w+ (\w+) = ([\d.]+);/g)].map((m) => [m[1], Number(m[2])]));

// `llum compare`'s figures for two PNGs (its exit status says pass or fail; both are read).
export function compare(a, b, maxDiff = TOLERANCE.IMAGE_MAX_DIFF) {
  const r = spawnSync(LLUM, ['compare', a, b, '--max-diff', String(maxDiff),
    '--max-fraction', String(TOLERANCE.IMAGE_MAX_FRACTION)], { encoding: 'utf8' });
  const figures = Object.fromEntries(r.stdout.trim().split(/\s+/).reduce((pairs, word, i, all) =>
    (i % 2 === 0 ? [...pairs, [word, Number(all[i + 1])]] : pairs), []));
  assert.ok('max_diff' in figures, `llum compare said: ${r.stdout} ${r.stderr}`);
  return figures;
}

// Registers the file's before and after; the object it returns is filled in before the first
// test: `browser`, `url(query)` (the served page with that query), `measured` (figures for
// OUT/<measuredFile>), `consoleErrors` (what pages reported; the file's last test asserts none).
export function usePage(measuredFile) {
  const h = { browser: null, server: null, measured: {}, consoleErrors: [] };
  h.url = (query = '') => `http://127.0.0.1:${h.server.address().port}/${query}`;
  before(async () => {
    mkdirSync(OUT, { recursive: true });
    h.server = await serve(SITE);
    h.browser = await chromium.launch({
      executablePath: process.env.LLUM_CHROMIUM ?? '/usr/bin/chromium',
      args: ['--no-sandbox', '--enable-unsafe-swiftshader', '--headless=new'],
    });
  });
  after(async () => {
    writeFileSync(join(OUT, measuredFile), JSON.stringify(h.measured, null, 2) + '\n');
    console.log('measured:', JSON.stringify(h.measured, null, 2));
    await h.browser?.close();
    h.server?.close();
  });
  return h;
}
