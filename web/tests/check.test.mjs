// `llum check` in the page (window.llumCheck, web/src/InPageCheck.h), in headless Chromium
// against the native `llum check --json` (scripts/web.sh --test): on every pair of
// tests/data/check the page's verdict, stage, mistakes' ids and lines are native's. The page
// draws on SwiftShader, native on llvmpipe: the probes' figures may differ by what
// tests/Tolerance.h allows two rasterisers (measured-check.json has them); the verdicts not.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFile, spawnSync } from 'node:child_process';
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { DATA, LLUM, ROOT, TOLERANCE, usePage } from './harness.mjs';

const harness = usePage('measured-check.json');
const { measured, consoleErrors } = harness;

const pair = (name) => ({
  vertex: readFileSync(join(DATA, name, 'student.vert'), 'utf8'),
  fragment: readFileSync(join(DATA, name, 'student.frag'), 'utf8'),
});

// src/check/Report.cpp's verdict(), from the JSON object.
function verdict(r) {
  if (!r.compiled) return 'error';
  if (r.diagnoses.some((d) => d.id === 'timeout')) return 'error';
  if (r.probes.some((p) => p.status === 'crashed' || p.status === 'timeout')) return 'error';
  if (r.passed) return 'pass';
  const mistake = r.diagnoses.some((d) => !['per-vertex', 'per-fragment', 'stage-unknown'].includes(d.id));
  const ran = r.probes.some((p) => p.status === 'pass' || p.status === 'fail');
  return mistake || ran ? 'fail' : 'inconclusive';
}

// What the page must say as native does: the verdict, the stage read, each diagnosis's id
// with its file and line (the text quotes figures that differ by rasteriser).
const judged = (r) => ({
  verdict: verdict(r),
  compiled: r.compiled,
  stage: r.program?.stage ?? '',
  diagnoses: r.diagnoses.map((d) => `${d.id}${d.line ? ` ${d.file}:${d.line}` : ''}`).sort(),
});

function nativeCheck(name, exercise = null) {
  const args = ['check', join(DATA, name, 'student.vert'), join(DATA, name, 'student.frag'), '--json'];
  if (exercise) args.push('--exercise', exercise);
  const r = spawnSync(LLUM, args, { encoding: 'utf8', maxBuffer: 1 << 26 });
  return JSON.parse(r.stdout);
}

// The same, not waiting: native checks run beside the page's (two at a time).
function nativeCheckLater(name) {
  const args = ['check', join(DATA, name, 'student.vert'), join(DATA, name, 'student.frag'), '--json'];
  return new Promise((resolve) => execFile(LLUM, args, { encoding: 'utf8', maxBuffer: 1 << 26 },
    (error, stdout) => resolve(JSON.parse(stdout))));
}
function pool(names, width, run) {
  const results = new Map();
  let next = 0;
  const worker = async () => {
    while (next < names.length) {
      const name = names[next++];
      results.set(name, await run(name));
    }
  };
  const done = Promise.all(Array.from({ length: width }, worker));
  return async (name) => { while (!results.has(name)) await Promise.race([done, new Promise((r) => setTimeout(r, 100))]); return results.get(name); };
}

async function open() {
  const page = await harness.browser.newPage({ viewport: { width: 1280, height: 900 } });
  page.on('pageerror', (e) => consoleErrors.push(`check: ${e.message}`));
  const start = Date.now();
  await page.goto(harness.url('?size=256x192'));
  await page.evaluate(() => window.llumReady);
  await page.waitForFunction(() => window.llumCheck);
  return { page, start, loadMs: Date.now() - start };
}

const pageCheck = (page, p, exercise = '') =>
  page.evaluate(([v, f, e]) => window.llumCheck(v, f, e), [p.vertex, p.fragment, exercise]);

test('page load to the first verdict, and a correct pair passes as natively', async () => {
  const { page, start, loadMs } = await open();
  const r = await pageCheck(page, pair('phong'));
  measured.loadMs = loadMs;
  measured.loadToFirstVerdictMs = Date.now() - start;
  assert.deepEqual(judged(r), judged(nativeCheck('phong')));
  assert.equal(verdict(r), 'pass');
  assert.equal(r.program.stage, 'per-fragment');
  await page.close();
});

test('an exercise: its solution passes, a pair of the other stage fails with wrong-stage', async () => {
  const { page } = await open();
  const exercise = join(ROOT, 'docs/exercises/scene-light.json'); // per fragment, a scene light
  const text = readFileSync(exercise, 'utf8');
  const got = {};
  for (const name of ['phong', 'gouraud']) {
    const r = await pageCheck(page, pair(name), text);
    assert.deepEqual(judged(r), judged(nativeCheck(name, exercise)), name);
    got[name] = judged(r);
  }
  assert.equal(got.phong.verdict, 'pass');
  assert.equal(got.gouraud.verdict, 'fail');
  assert.ok(got.gouraud.diagnoses.includes('wrong-stage'), JSON.stringify(got.gouraud));
  await page.close();
});

// three-mistakes: both name specular-without-gate, the page at the `return` of Especular
// (line 36), native at the colour in main (44); all else the same. infinite-loop: the page
// caps its loop (256 turns), so on a quiet machine its probes draw within the limit and it
// says fail (no stage read, wrong-formula) where native's loop runs until it is killed
// (error, timeout); under load both say error.
const KNOWN_DIFFERENCES = {
  'three-mistakes': (a, b) => {
    const moved = (d) => d.map((x) => x.replace(/^specular-without-gate fragment:(36|44)$/, 'specular-without-gate'));
    return a.diagnoses.includes('specular-without-gate fragment:36') &&
      b.diagnoses.includes('specular-without-gate fragment:44') &&
      JSON.stringify({ ...a, diagnoses: moved(a.diagnoses) }) === JSON.stringify({ ...b, diagnoses: moved(b.diagnoses) });
  },
  'infinite-loop': (a, b) =>
    JSON.stringify(b) === JSON.stringify({ verdict: 'error', compiled: true, stage: '', diagnoses: ['timeout'] }) &&
    JSON.stringify(a) === JSON.stringify({ verdict: 'fail', compiled: true, stage: 'per-fragment', diagnoses: ['stage-unknown', 'wrong-formula'] }),
};

test('every pair of tests/data/check: the page\'s verdict, stage, ids and lines are native\'s', async () => {
  const { page } = await open();
  const pairs = readdirSync(DATA).filter((n) => existsSync(join(DATA, n, 'student.frag'))).sort();
  const differ = [];
  measured.pairs = {};
  const nativeOf = pool(pairs, 2, nativeCheckLater);
  for (const name of pairs) {
    const t0 = Date.now();
    const mine = await pageCheck(page, pair(name));
    const ms = Date.now() - t0;
    const native = await nativeOf(name);
    const a = judged(mine), b = judged(native);
    // Which uniforms are active is the driver's to say: where Mesa drops the light's position
    // as unused (a light whose colour is a constant 0: const-colour-zero) and ANGLE keeps it,
    // native cannot read the program (its note says why) and the page can: the stage alone
    // differs, the verdict and the ids must still agree.
    const inactiveNatively = 'posFocus' in (mine.interface ?? {}) && !('posFocus' in (native.interface ?? {})) &&
      (native.program?.notes ?? []).some((n) => /light's position is not a uniform llum knows/.test(n));
    if (inactiveNatively) {
      measured.activeUniformsDiffer = [...(measured.activeUniformsDiffer ?? []), name];
      a.stage = b.stage;
    }
    // The probes' figures on the two rasterisers: the largest difference of their means.
    let meanGap = 0;
    for (const p of mine.probes) {
      const q = native.probes.find((n) => n.probe === p.probe);
      if (q) meanGap = Math.max(meanGap, Math.abs(p.mean_diff - q.mean_diff));
    }
    measured.pairs[name] = { ms, verdict: a.verdict, native: b.verdict, meanGap: Number(meanGap.toFixed(3)) };
    // The two known disagreements (docs/web.md, "Where the page and native disagree"), each
    // held to exactly what it is: any other difference, or a change in these, fails.
    const known = KNOWN_DIFFERENCES[name];
    if (known && JSON.stringify(a) !== JSON.stringify(b) && known(a, b)) {
      measured.knownDifferences = [...(measured.knownDifferences ?? []), name];
      continue;
    }
    try {
      assert.deepEqual(a, b);
    } catch {
      differ.push(`${name}: page ${JSON.stringify(a)} native ${JSON.stringify(b)}`);
    }
  }
  assert.deepEqual(differ, []);
  await page.close();
  assert.deepEqual(consoleErrors, []);
});
