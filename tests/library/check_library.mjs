// `hanimkit library` in a real browser: a batch of pipelines/paper.yaml over the six shared
// bodies plus one broken scan, its site opened from disk in headless Chromium (playwright-core,
// /usr/bin/chromium). Every expected value comes from the batch's own summary.csv, the PNG files'
// headers and the generator's params.json, parsed here, never from the site's data.
// usage: node check_library.mjs HANIMKIT PIPELINES_DIR SHARED_DATA_DIR WORK_DIR
// Exit 0 pass, 1 fail, 77 skip (no shared data, no playwright-core or no Chromium).
import { spawnSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";

const [hanimkit, pipelines, shared, work] = process.argv.slice(2);
const CHROMIUM = "/usr/bin/chromium";
const here = path.dirname(fileURLToPath(import.meta.url));
const skip = (why) => { console.log(`SKIP: ${why}`); process.exit(77); };
let failures = 0;
const check = (ok, what) => {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (!ok) failures++;
};

if (!fs.existsSync(path.join(shared, "bodies"))) skip(`no shared bodies in ${shared}`);
if (!fs.existsSync(CHROMIUM)) skip(`no ${CHROMIUM} (Debian package chromium)`);
let chromium;
try {
  ({ chromium } = await import(path.join(here, "node_modules/playwright-core/index.mjs")));
} catch (e) {
  skip("no tests/library/node_modules/playwright-core (run sh scripts/setup-node.sh)");
}

function run(args, expect, what) {
  const r = spawnSync(hanimkit, args, { encoding: "utf8", env: { ...process.env, HANIMKIT_PLUGIN_PATH: "" } });
  check(r.status === expect, `${what}: exit ${r.status} (expected ${expect})`);
  if (r.status !== expect) console.log(r.stdout + r.stderr);
  return r;
}

// RFC 4180 CSV, as hk_batch_summary.c writes it (quotes around fields with , " or newlines).
function parseCsv(text) {
  const rows = [];
  let row = [], f = "", q = false;
  for (let i = 0; i < text.length; i++) {
    const c = text[i];
    if (q) {
      if (c === '"' && text[i + 1] === '"') { f += '"'; i++; }
      else if (c === '"') q = false;
      else f += c;
    } else if (c === '"') q = true;
    else if (c === ",") { row.push(f); f = ""; }
    else if (c === "\n") { row.push(f); rows.push(row); row = []; f = ""; }
    else f += c;
  }
  const head = rows.shift();
  return rows.map((r) => Object.fromEntries(head.map((h, k) => [h, r[k]])));
}

function pngWidth(file) {
  const b = fs.readFileSync(file);
  if (b.toString("latin1", 1, 4) !== "PNG" || b.toString("latin1", 12, 16) !== "IHDR") return -1;
  return b.readUInt32BE(16);
}

fs.rmSync(work, { recursive: true, force: true });
fs.mkdirSync(work, { recursive: true });
const bodies = fs.readdirSync(path.join(shared, "bodies")).sort();
const broken = path.join(work, "broken.ply");
fs.writeFileSync(broken, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1\n");
let manifest = "id\tmesh\tlandmarks\n";
for (const b of bodies)
  manifest += `${b}\t${shared}/bodies/${b}/scan.ply\t${shared}/bodies/${b}/scan.lnd\n`;
manifest += `broken_scan\t${broken}\t${shared}/bodies/${bodies[0]}/scan.lnd\n`;
fs.writeFileSync(path.join(work, "bodies.tsv"), manifest);
const rundir = path.join(work, "run"), site = path.join(work, "site");
run(["-q", "batch", path.join(pipelines, "paper.yaml"), "--manifest", path.join(work, "bodies.tsv"),
     "-o", rundir, "-j", "2"], 1, "batch of the shared bodies and one broken scan");

const summary = parseCsv(fs.readFileSync(path.join(rundir, "summary.csv"), "utf8"));
const STATURE = "metrics.anthropometry.stature_mm";
const okRows = summary.filter((r) => r.status === "ok");
check(okRows.length === bodies.length && summary.length === bodies.length + 1,
      `summary.csv: ${okRows.length} ok of ${summary.length}`);
check(okRows.every((r) => Number.isFinite(parseFloat(r[STATURE]))),
      "paper.yaml reports metrics.anthropometry.stature_mm for every ok body");

// Targets: the generator's stature of each body (params.json), in mm.
let targets = "# the generator's stature\nid\tstature_mm\n";
const target = {};
for (const b of bodies) {
  const p = JSON.parse(fs.readFileSync(path.join(shared, "bodies", b, "params.json"), "utf8"));
  target[b] = p.stats.stature_m * 1000;
  targets += `${b}\t${target[b]}\n`;
}
fs.writeFileSync(path.join(work, "targets.tsv"), targets);

// Errors: exact exit codes and messages.
let r = run(["library", rundir], 2, "library without -o");
check(/missing -o SITEDIR/.test(r.stderr), "names the missing -o");
r = run(["library", path.join(work, "nope"), "-o", site], 1, "library of a missing folder");
check(r.stderr.includes(`${path.join(work, "nope")}: not a folder`), "names the missing folder");
r = run(["library", work, "-o", site], 1, "library of a folder without summary.json");
check(r.stderr.includes(`${work}/summary.json: cannot read it`), "names summary.json");
for (const [name, text, msg] of [
  ["badjson", '{"bodies": [', "summary.json: not valid JSON: offset 13: expected a value"],
  ["noid", '{"bodies": [{"status": "ok"}]}', "summary.json: body 1: expected an 'id' naming a folder inside RUNDIR"]]) {
  fs.mkdirSync(path.join(work, name));
  fs.writeFileSync(path.join(work, name, "summary.json"), text + "\n");
  r = run(["library", path.join(work, name), "-o", path.join(work, name, "site")], 1, `library of a ${name} summary`);
  check(r.stderr.includes(`${path.join(work, name)}/${msg}`), `names the file and the problem (${name})`);
  check(!fs.existsSync(path.join(work, name, "site")), `writes nothing (${name})`);
}
fs.writeFileSync(path.join(work, "bad.tsv"), "id\tstature_mm\navg_male\t17x0\n");
r = run(["library", rundir, "-o", site, "--targets", path.join(work, "bad.tsv")], 1, "bad targets");
check(r.stderr.includes("bad.tsv:2: column 2: expected a number, got '17x0'"), "names line and column");
fs.writeFileSync(path.join(work, "bad2.tsv"), "id\tshoe_size\n");
r = run(["library", rundir, "-o", site, "--targets", path.join(work, "bad2.tsv")], 1, "unknown target");
check(r.stderr.includes("bad2.tsv:1: column 2: 'shoe_size' is no metric of the run"), "names the metric");
check(!fs.existsSync(path.join(site, "index.html")), "a failed library run writes no index");

r = run(["library", rundir, "-o", site, "--targets", path.join(work, "targets.tsv")], 0, "library");
// 11 files (css, js, data/index.js, index.html, 7 body pages), and a viewer page and its stamp
// for each of the 6 ok bodies
check(/library: 7 bodies \(6 ok, 1 not\), 23 files written, 0 unchanged/.test(r.stderr), "first run writes 23 files (7 body pages, 6 viewer pages)");
for (const b of bodies)
  check(fs.existsSync(path.join(site, "view", `${b}.html`)), `viewer page of ${b} written`);
check(!fs.existsSync(path.join(site, "view", "broken_scan.html")), "no viewer page for the failed body");
const mtimes = () => fs.readdirSync(site, { recursive: true }).sort()
  .filter((f) => fs.statSync(path.join(site, f)).isFile())
  .map((f) => [f, fs.statSync(path.join(site, f)).mtimeMs]);
const before = JSON.stringify(mtimes());
r = run(["library", rundir, "-o", site, "--targets", path.join(work, "targets.tsv")], 0, "library again");
check(/0 files written, 23 unchanged/.test(r.stderr), "a second run rewrites nothing");
check(JSON.stringify(mtimes()) === before, "a second run leaves every file's mtime");
check(fs.readdirSync(site, { recursive: true }).every((f) => !f.includes(".hk-tmp-")),
      "no temporary left in the site");
// One body's target changes: only its page is rewritten. A page of a body no longer in the run
// is removed.
const pageFile = (id) => path.join(site, "bodies", `${id}.html`);
fs.writeFileSync(path.join(work, "targets2.tsv"), targets.replace(/^avg_male\t.*$/m, "avg_male\t1780"));
fs.writeFileSync(pageFile("gone_body"), "<p>old</p>\n");
const t0s = Object.fromEntries(mtimes());
r = run(["library", rundir, "-o", site, "--targets", path.join(work, "targets2.tsv")], 0, "library with one target changed");
check(/1 files written, 22 unchanged, 1 stale pages removed/.test(r.stderr), "only that body's page is rewritten, the stale page removed");
check(!fs.existsSync(pageFile("gone_body")), "the stale page is gone");
const changed = mtimes().filter(([f, t]) => t0s[f] !== t).map(([f]) => f);
check(JSON.stringify(changed) === JSON.stringify(["bodies/avg_male.html"]), `changed: ${changed.join(" ")}`);
check(fs.readFileSync(pageFile("avg_male"), "utf8").includes("<td class=\"num\">1780.0</td>"), "avg_male's page shows the new target");
run(["library", rundir, "-o", site, "--targets", path.join(work, "targets.tsv")], 0, "library with the targets back");

const browser = await chromium.launch({
  executablePath: CHROMIUM,
  args: ["--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--no-sandbox"],
});
const page = await browser.newPage({ viewport: { width: 1500, height: 900 } });
const errors = [];
page.on("console", (m) => { if (m.type() === "error") errors.push(`console: ${m.text()}`); });
page.on("pageerror", (e) => errors.push(`page error: ${e.message}`));
page.on("requestfailed", (q) => errors.push(`request failed: ${q.url()} ${q.failure()?.errorText}`));

const allThumbsLoaded = () => page.waitForFunction(() =>
  [...document.querySelectorAll("td.thumb img")].every((i) => i.complete), null, { timeout: 30000 });
const rowIds = () => page.$$eval("#bodies tbody tr", (trs) => trs.map((t) => t.querySelector("td.id a").textContent));
// Every link of the open page must name a file that exists.
async function checkLinks(what) {
  const hrefs = await page.$$eval("a[href]", (as) => as.map((a) => a.href));
  const missing = hrefs.filter((h) => !h.startsWith("file:") || !fs.existsSync(fileURLToPath(h.split("#")[0])));
  check(hrefs.length > 0 && missing.length === 0, `${what}: ${hrefs.length} links, all to existing files${missing.length ? " (missing: " + missing.join(", ") + ")" : ""}`);
}

const t0 = Date.now();
await page.goto(pathToFileURL(path.join(site, "index.html")).href);
await page.waitForSelector("#bodies tbody tr");
console.log(`index ready in ${Date.now() - t0} ms`);
check((await rowIds()).length === summary.length, `index: one row per body (${summary.length})`);
await allThumbsLoaded();
const thumbs = await page.$$eval("td.thumb img", (is) => is.map((i) => [i.closest("tr").dataset.id, i.naturalWidth]));
check(thumbs.length === bodies.length, `a thumbnail for each of the ${bodies.length} ok bodies`);
for (const [id, w] of thumbs)
  check(w > 0 && w === pngWidth(path.join(rundir, id, "preview.png")), `thumbnail of ${id} loaded, ${w} px wide as its preview.png`);
const brokenRow = summary.find((s) => s.id === "broken_scan");
const brokenText = await page.$eval('tr[data-id="broken_scan"]', (t) => t.textContent);
check(brokenRow.status === "failed" && brokenText.includes("failed") && brokenText.includes(brokenRow.reason),
      `the broken scan is listed as failed with its reason (${brokenRow.reason})`);
await checkLinks("index");
await page.screenshot({ path: path.join(work, "index.png"), fullPage: true });

// Sort by stature: ascending, then descending; the failed body (no value) last both times.
const byStature = okRows.slice().sort((a, b) => parseFloat(a[STATURE]) - parseFloat(b[STATURE])).map((s) => s.id);
const statureHead = page.locator("#bodies thead th", { hasText: "Stature (mm)" }).locator("button").first();
await statureHead.click();
check(JSON.stringify(await rowIds()) === JSON.stringify([...byStature, "broken_scan"]),
      `sorted by stature ascending: ${(await rowIds()).join(" ")}`);
const cells = await page.$$eval("#bodies tbody tr", (trs, k) => trs.map((t) => {
  const i = [...t.closest("table").tHead.rows[0].cells].findIndex((c) => c.textContent.startsWith(k));
  return t.cells[i].textContent;
}), "Stature");
check(byStature.every((id, k) => cells[k] === parseFloat(okRows.find((s) => s.id === id)[STATURE]).toFixed(1)),
      `stature cells show summary.csv's values: ${cells.join(" ")}`);
await page.locator("#bodies thead th", { hasText: "Stature (mm)" }).locator("button").first().click();
check(JSON.stringify(await rowIds()) === JSON.stringify([...byStature.slice().reverse(), "broken_scan"]),
      "sorted by stature descending");
await page.screenshot({ path: path.join(work, "index-sorted.png"), fullPage: true });

// Search by id and filter by a measurement range.
await page.fill("#search", "avg_");
check(JSON.stringify((await rowIds()).sort()) === JSON.stringify(summary.filter((s) => s.id.includes("avg_")).map((s) => s.id).sort()),
      "search 'avg_' keeps the ids containing it");
await page.fill("#search", "");
await page.selectOption("#filter-col", { label: "Stature (mm)" });
await page.fill("#filter-min", "1700");
const tall = okRows.filter((s) => parseFloat(s[STATURE]) >= 1700).map((s) => s.id).sort();
check(JSON.stringify((await rowIds()).sort()) === JSON.stringify(tall), `stature >= 1700 mm: ${tall.join(" ")}`);
await page.fill("#filter-min", "");
await page.selectOption("#filter-col", "");

// Following a body's link opens its page.
const id = "avg_female";
await page.click(`tr[data-id="${id}"] td.id a`);
await page.waitForLoadState("load");
check((await page.textContent("h1")) === id, `${id}'s page opens from its row`);
await page.waitForFunction(() => [...document.images].every((i) => i.complete));
const previews = await page.$$eval("img.preview", (is) => is.map((i) => i.naturalWidth));
check(previews.length >= 1 && previews.every((w) => w > 0), `${id}: ${previews.length} preview image(s) loaded`);
const row = await page.$eval(`#measures tr[data-key="${STATURE}"]`, (t) => [...t.cells].map((c) => c.textContent));
const measured = parseFloat(okRows.find((s) => s.id === id)[STATURE]);
check(row[1] === measured.toFixed(1) && row[3] === target[id].toFixed(1) &&
      row[4] === (measured - target[id] >= 0 ? "+" : "") + (measured - target[id]).toFixed(1),
      `${id}: stature ${row[1]} mm, target ${row[3]}, difference ${row[4]}`);
const files = await page.$$eval("#files a", (as) => as.map((a) => a.textContent));
for (const f of ["body.glb", "body.x3d", "body.wrl", "landmarks.tsv", "joints.tsv", "preview.png"])
  check(files.includes(f), `${id}: download link to ${f}`);
await checkLinks(`${id}'s page`);
await page.screenshot({ path: path.join(work, "body.png"), fullPage: true });

// The body page and the index card both link the body's viewer.
const viewHref = await page.$eval("a#viewer", (a) => a.href);
check(viewHref === pathToFileURL(path.join(site, "view", `${id}.html`)).href, `${id}'s page links its viewer`);
await page.goBack();
await page.waitForSelector(`tr[data-id="${id}"] a.view`);
const noViewer = await page.$$eval('tr[data-id="broken_scan"] a.view', (as) => as.length);
check(noViewer === 0, "the failed body's card has no viewer link");
// Following a card opens that body's viewer with no error: the humanoid of the body's own
// joints.tsv (independent oracle: the batch's file, not the page), skinned, with the plane
// editor's rules of its segmentation.json.
const errorsBefore = errors.length;
await page.click(`tr[data-id="${id}"] a.view`);
await page.waitForLoadState("load");
check(page.url() === pathToFileURL(path.join(site, "view", `${id}.html`)).href, `the card opens ${id}'s viewer`);
await page.waitForFunction(() => window.hanimkit && (window.hanimkit.ready || window.hanimkit.error), null, { timeout: 120000 });
const vErr = await page.evaluate(() => window.hanimkit.error);
check(!vErr, `${id}'s viewer ready${vErr ? ": " + vErr : ""}`);
if (!vErr) {
  const info = await page.evaluate(() => window.hanimkit.info());
  const joints = fs.readFileSync(path.join(rundir, id, "joints.tsv"), "utf8").split("\n")
    .filter((l) => l && !l.startsWith("#")).map((l) => l.split("\t")[0]).filter((n) => n !== "name" && n !== "joint");
  const missingJ = joints.filter((j) => !info.boneNames.includes(j));
  check(info.skinnedMeshes >= 1 && info.vertices > 0 && joints.length > 0 && missingJ.length === 0,
        `${id}'s viewer: ${info.skinnedMeshes} skinned mesh(es), ${info.vertices} vertices, ${info.bones} bones covering the ${joints.length} joints of joints.tsv${missingJ.length ? " (missing " + missingJ.join(" ") + ")" : ""}`);
  check(info.rules === true, `${id}'s viewer has the plane editor (segmentation.json)`);
  await page.evaluate(() => new Promise((res) => { let k = 5; const s = () => (k-- > 0 ? requestAnimationFrame(s) : res()); s(); }));
  await page.screenshot({ path: path.join(work, "viewer.png") });
}
check(errors.length === errorsBefore, `${id}'s viewer: no console error${errors.length > errorsBefore ? ": " + errors.slice(errorsBefore).join("; ") : ""}`);
await page.goBack();
await page.waitForSelector('tr[data-id="broken_scan"]');
await page.click('tr[data-id="broken_scan"] td.id a');
await page.waitForLoadState("load");
check((await page.textContent(".reason")) === brokenRow.reason, "the broken scan's page gives its reason");
await checkLinks("broken_scan's page");

await browser.close();
check(errors.length === 0, `no console error, page error or failed request${errors.length ? ": " + errors.join("; ") : ""}`);
console.log(failures ? `${failures} checks failed` : "all checks passed");
process.exit(failures ? 1 : 0);
