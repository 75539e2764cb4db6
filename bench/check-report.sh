#!/usr/bin/env bash
# report.html of a batch in headless Chromium (Debian's, driven by web/'s playwright-core), as
# a teacher opens it from its folder: the time to load it (DOMContentLoaded and load), how
# many of its images were fetched at load (lazy-loaded: the first screen's only), the time a
# click on a header takes to sort the rows and a word in the filter box to filter them, and the
# page's size. RUNS times each; the median.
#
#   bench/check-report.sh OUT     # OUT: a batch's --out folder (bench/check-class.sh KEEP=OUT)
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(realpath "${1:?usage: bench/check-report.sh OUT (a llum check --batch --out folder)}")
RUNS=${RUNS:-5}
[ -f "$out/report.html" ] || { echo "check-report.sh: $out/report.html: no such file" >&2; exit 2; }
echo "report.html of $out: $(grep -c '<tr data-category' "$out/report.html") rows, $(du -k "$out/report.html" | cut -f1) KiB; load $(cut -d' ' -f1-3 /proc/loadavg)"
cd web
REPORT="$out/report.html" RUNS="$RUNS" node --input-type=module -e '
import { chromium } from "playwright-core";
import { pathToFileURL } from "node:url";
const browser = await chromium.launch({
  executablePath: process.env.LLUM_CHROMIUM ?? "/usr/bin/chromium",
  args: ["--no-sandbox", "--headless=new"],
});
const runs = [];
for (let r = 0; r < Number(process.env.RUNS); ++r) {
  const page = await browser.newPage({ viewport: { width: 1366, height: 768 } });
  const errors = [];
  page.on("pageerror", (e) => errors.push(e.message));
  let images = 0;
  page.on("request", (q) => { if (q.url().endsWith(".png")) ++images; });
  await page.goto(pathToFileURL(process.env.REPORT).href, { waitUntil: "load" });
  const t = await page.evaluate(() => {
    const n = performance.getEntriesByType("navigation")[0];
    return { dom: n.domContentLoadedEventEnd, load: n.loadEventEnd };
  });
  const atLoad = images;
  const total = await page.$$eval("img", (is) => is.length);
  // One click and one word, timed in the page (the handlers are synchronous), each followed
  // by a frame so that the time includes the layout it costs.
  const sort = await page.evaluate(() => new Promise((done) => {
    const th = document.querySelector("#students th:nth-child(2)");
    const t0 = performance.now();
    th.click();
    requestAnimationFrame(() => done(performance.now() - t0));
  }));
  const filter = await page.evaluate(() => new Promise((done) => {
    const box = document.getElementById("filter");
    const t0 = performance.now();
    box.value = "normal";
    box.dispatchEvent(new Event("input"));
    requestAnimationFrame(() => done(performance.now() - t0));
  }));
  const shown = await page.textContent("#shown");
  runs.push({ ...t, sort, filter, atLoad, total, shown, errors: errors.length });
  await page.close();
}
await browser.close();
const median = (k) => runs.map((x) => x[k]).sort((a, b) => a - b)[Math.floor(runs.length / 2)];
for (const [i, x] of runs.entries())
  console.log(`run ${i + 1}: DOMContentLoaded ${x.dom.toFixed(0)} ms, load ${x.load.toFixed(0)} ms, ` +
    `${x.atLoad} of ${x.total} images fetched at load, sort ${x.sort.toFixed(1)} ms, ` +
    `filter ${x.filter.toFixed(1)} ms (${x.shown}), ${x.errors} page errors`);
console.log(`median: DOMContentLoaded ${median("dom").toFixed(0)} ms, load ${median("load").toFixed(0)} ms, ` +
  `sort ${median("sort").toFixed(1)} ms, filter ${median("filter").toFixed(1)} ms`);
'
