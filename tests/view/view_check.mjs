// Drives Debian's chromium (headless, software WebGL2 through SwiftShader) over a page of
// `hanimkit view`, from disk (file://, no server):
//   node view_check.mjs PAGE.html SHOTS_DIR [--edit PLANE,DISTANCE]
// Prints one JSON object: console errors, what the page reports (info), the canvas pixel
// statistics per view, hover results, motion samples, and with --edit the live segmentation
// before/after moving PLANE by DISTANCE metres along its normal and the saved override file
// (SHOTS_DIR/planes.yaml, through the page's Save button and the browser's download), and the
// orange pixels (this script's own reading of the canvas) in the scan and fallback colours.
// Screenshots go to SHOTS_DIR/*.png. The Python driver (check_view.py) asserts on all this.
import { chromium } from 'playwright-core';
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const [page_path, shots] = process.argv.slice(2);
const ei = process.argv.indexOf('--edit');
const edit = ei > 0 ? process.argv[ei + 1].split(',') : null;
fs.mkdirSync(shots, { recursive: true });
const out = { console_errors: [], page_errors: [] };

const browser = await chromium.launch({
  executablePath: process.env.HANIMKIT_CHROMIUM || '/usr/bin/chromium',
  args: ['--headless', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
try {
  const ctx = await browser.newContext({ viewport: { width: 1000, height: 800 }, acceptDownloads: true });
  const page = await ctx.newPage();
  page.on('console', (m) => { if (m.type() === 'error') out.console_errors.push(m.text()); });
  page.on('pageerror', (e) => out.page_errors.push(e.message));
  await page.goto(pathToFileURL(path.resolve(page_path)).href);
  await page.waitForFunction(() => window.hanimkit && (window.hanimkit.ready || window.hanimkit.error),
    null, { timeout: 120000 });
  out.error = await page.evaluate(() => window.hanimkit.error);
  if (out.error) throw new Error(out.error);
  out.info = await page.evaluate(() => window.hanimkit.info());
  const frames = (n) => page.evaluate((k) => new Promise((res) => {
    const step = () => (k-- > 0 ? requestAnimationFrame(step) : res());
    step();
  }), n);
  const shot = async (name) => {
    await frames(3);
    const px = await page.evaluate(() => window.hanimkit.pixels());
    await page.screenshot({ path: path.join(shots, name + '.png') });
    return px;
  };
  out.pixels = {};
  for (const v of ['front', 'side', 'back']) {
    await page.evaluate((n) => window.hanimkit.view(n), v);
    out.pixels[v] = await shot(v);
  }
  await page.evaluate(() => window.hanimkit.view('front'));
  await frames(2);

  // hover: a landmark on the front, a joint, and a landmark on the back seen from the front
  out.hover = {};
  const hoverOn = async (name) => {
    const p = await page.evaluate((n) => window.hanimkit.screenPosition(n), name);
    await page.mouse.move(p.x, p.y);
    await frames(3);
    return { at: p, tip: await page.evaluate(() => window.hanimkit.tooltip()) };
  };
  for (const n of ['Sellion', 'Substernale', 'l_elbow', 'Cervicale'])
    out.hover[n] = await hoverOn(n);
  await page.evaluate(() => window.hanimkit.view('back'));
  await frames(2);
  out.hover['Cervicale from the back'] = await hoverOn('Cervicale');
  await page.evaluate(() => window.hanimkit.view('front'));
  await frames(2);
  await page.mouse.move(990, 790);
  await frames(3);
  out.hover.nothing = await page.evaluate(() => window.hanimkit.tooltip());
  await hoverOn('Sellion');
  await page.screenshot({ path: path.join(shots, 'hover.png') });
  await page.mouse.move(990, 790);

  // orange as render.preview's fallback colour (255, 120, 0) under any light: red well above
  // green, little blue; skin, hair, the grey of the rest, the markers and the joints are not
  const orange = () => page.evaluate(() => {
    const c = document.getElementById('hk-canvas'), t = document.createElement('canvas');
    t.width = c.width; t.height = c.height;
    const x = t.getContext('2d');
    x.drawImage(c, 0, 0);
    const d = x.getImageData(0, 0, t.width, t.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) {
      const r = d[i], g = d[i + 1], b = d[i + 2];
      if (r >= 90 && g >= 0.3 * r && g <= 0.62 * r && b <= 0.25 * r) n++;
    }
    return n;
  });
  out.orange = { scan: await orange() };
  if (out.info.fallbackVertices !== null) {
    await page.evaluate(() => window.hanimkit.setColour('fallback'));
    out.pixels.fallback = await shot('fallback');
    out.orange.fallback = await orange();
    await page.evaluate(() => window.hanimkit.view('back'));
    out.pixels.fallback_back = await shot('fallback_back');
    out.orange.fallback_back = await orange();
    await page.evaluate(() => window.hanimkit.view('front'));
    await page.evaluate(() => window.hanimkit.setColour('scan'));
  }
  await page.evaluate(() => window.hanimkit.setColour('weights', 'l_shoulder'));
  out.pixels.weights = await shot('weights_l_shoulder');
  await page.evaluate(() => window.hanimkit.setColour('segments'));
  out.pixels.segments = await shot('segments');

  if (out.info.animations) {
    out.motion = [];
    const d = out.info.duration;
    for (const t of [0, d * 0.25, d * 0.5, d * 0.75]) {
      await page.evaluate((x) => window.hanimkit.setTime(x), t);
      await frames(2);
      out.motion.push({
        t,
        root: await page.evaluate(() => window.hanimkit.rootPosition()),
        pixels: await page.evaluate(() => window.hanimkit.pixels()),
      });
    }
    await page.screenshot({ path: path.join(shots, 'motion.png') });
    await page.evaluate(() => window.hanimkit.setTime(0));
    await page.evaluate(() => window.hanimkit.view('front'));
  }

  if (edit && out.info.rules) {
    const [name, dist] = [edit[0], Number(edit[1])];
    await page.evaluate(() => window.hanimkit.setColour('planes'));
    out.live_before = await page.evaluate(() => window.hanimkit.liveSegments());
    out.counts_before = await page.evaluate(() => window.hanimkit.segmentCounts());
    const pl = (await page.evaluate(() => window.hanimkit.planes())).find((p) => p.name === name);
    const moved = pl.point.map((x, k) => x + dist * pl.normal[k]);
    out.moved = await page.evaluate(([n, p]) => window.hanimkit.movePlane(n, p, null), [name, moved]);
    await page.evaluate((n) => window.hanimkit.selectPlane(n), name);
    out.live_after = await page.evaluate(() => window.hanimkit.liveSegments());
    out.counts_after = await page.evaluate(() => window.hanimkit.segmentCounts());
    out.pixels.planes = await shot('planes');
    const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#hk-save')]);
    out.download_name = dl.suggestedFilename();
    await dl.saveAs(path.join(shots, 'planes.yaml'));
  }
} catch (e) {
  out.exception = String(e && e.stack || e);
} finally {
  await browser.close();
}
process.stdout.write(JSON.stringify(out) + '\n');
