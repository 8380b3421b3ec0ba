// hanimkit library at scale: a batch folder of N bodies (default 5000) made from a real batch's
// bodies (each new body folder hard-links one real body's files; summary.json repeats their rows
// with new ids), then the time of `hanimkit library` (first run, and again with nothing changed)
// and, in headless Chromium from disk, the time until the index shows its first page with the
// thumbnails on screen loaded, and of a sort by stature.
// usage: node bench/library/bench_library.mjs HANIMKIT RUNDIR [N] [WORK]
//   RUNDIR: a finished batch, e.g. build/tests/library/work/run (test_library_browser leaves it)
import { spawnSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";

const [hanimkit, src, nArg, workArg] = process.argv.slice(2);
const N = parseInt(nArg || "5000", 10);
const here = path.dirname(fileURLToPath(import.meta.url));
const { chromium } = await import(path.join(here, "../../tests/library/node_modules/playwright-core/index.mjs"));
const work = workArg || fs.mkdtempSync(path.join(os.tmpdir(), "hk-library-bench-"));
const run = path.join(work, "run"), site = path.join(run, "library");
fs.rmSync(run, { recursive: true, force: true });
fs.mkdirSync(run, { recursive: true });

const summary = JSON.parse(fs.readFileSync(path.join(src, "summary.json"), "utf8"));
const real = summary.bodies;
const bodies = [];
for (let i = 0; i < N; i++) {
  const r = real[i % real.length];
  const id = `body${String(i + 1).padStart(5, "0")}_${r.id}`;
  const dir = path.join(run, id);
  fs.mkdirSync(dir);
  for (const f of fs.readdirSync(path.join(src, r.id)))
    if (fs.statSync(path.join(src, r.id, f)).isFile()) fs.linkSync(path.join(src, r.id, f), path.join(dir, f));
  bodies.push({ ...r, id });
}
fs.writeFileSync(path.join(run, "summary.json"), JSON.stringify({ ...summary, bodies, all_ids: bodies.map((b) => b.id) }));

function timed(args) {
  const t = process.hrtime.bigint();
  const r = spawnSync(hanimkit, args, { encoding: "utf8" });
  const s = Number(process.hrtime.bigint() - t) / 1e9;
  if (r.status !== 0) throw new Error(r.stderr);
  return [s, r.stderr.trim()];
}
const [t1, m1] = timed(["library", run, "-o", site]);
const [t2, m2] = timed(["library", run, "-o", site]);
const dataKb = fs.statSync(path.join(site, "data/index.js")).size / 1024;

const browser = await chromium.launch({
  executablePath: "/usr/bin/chromium",
  args: ["--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--no-sandbox"],
});
const page = await browser.newPage({ viewport: { width: 1500, height: 900 } });
const ready = [];
for (let k = 0; k < 3; k++) {
  const t = Date.now();
  await page.goto(pathToFileURL(path.join(site, "index.html")).href);
  await page.waitForSelector("#bodies tbody tr");
  const first = Date.now() - t;
  // lazy thumbnails load as they scroll into view: the ones in the first screen
  await page.waitForFunction(() => [...document.querySelectorAll("td.thumb img")]
    .filter((i) => i.getBoundingClientRect().top < innerHeight).every((i) => i.complete && i.naturalWidth > 0));
  ready.push([first, Date.now() - t]);
}
const rows = await page.$$eval("#bodies tbody tr", (t) => t.length);
const ts = Date.now();
await page.locator("#bodies thead th", { hasText: "Stature (mm)" }).locator("button").first().click();
await page.waitForSelector("#bodies thead th[aria-sort]");
const sortMs = Date.now() - ts;
await browser.close();
console.log(`bodies ${N}; library first run ${t1.toFixed(2)} s (${m1.replace(/^hanimkit: /, "")})`);
console.log(`library again ${t2.toFixed(2)} s (${m2.replace(/^hanimkit: /, "")})`);
console.log(`data/index.js ${dataKb.toFixed(0)} kB; rows on the first page ${rows}`);
console.log(`index: first rows after ${ready.map((r) => r[0]).join(", ")} ms; thumbnails on screen loaded after ${ready.map((r) => r[1]).join(", ")} ms`);
console.log(`sort by stature over ${N} bodies: ${sortMs} ms`);
console.log(`load average ${os.loadavg().map((l) => l.toFixed(1)).join(" ")}`);
if (!workArg) fs.rmSync(work, { recursive: true, force: true });
