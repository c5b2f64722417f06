// Browser test of the 3D viewer (asip render ... --out view.html) in Debian's chromium, driven
// by playwright-core from viewer/node_modules. It makes a scene, a plan and a run with asip,
// renders their pages, opens each offline through file://, waits for window.ASIP_READY, fails
// on any console error, page error or request leaving the page, and checks that the
// screenshot is not blank and shows the colours of what it draws.
//
//   node tests/viewer/viewer_test.mjs --asip build/bin/asip [--work DIR] [--keep]
//   node tests/viewer/viewer_test.mjs --page view.html [--page other.html] [--work DIR]
//
// Screenshots are written to the work folder (default: a fresh temporary folder).
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import { createRequire } from 'node:module';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const viewerDir = new URL('../../viewer/', import.meta.url);
const require = createRequire(new URL('package.json', viewerDir));
let chromium;
try {
  ({ chromium } = require('playwright-core'));
} catch (e) {
  console.error('viewer_test: playwright-core is not installed in viewer/node_modules; ' +
                'run scripts/install-deps');
  process.exit(1);
}
const browserPath = process.env.ASIP_CHROMIUM || '/usr/bin/chromium';
if (!fs.existsSync(browserPath)) {
  console.error(`viewer_test: no browser at ${browserPath}; run scripts/install-deps ` +
                '(it installs Debian\'s chromium)');
  process.exit(1);
}

// ---- Arguments ------------------------------------------------------------------------------
const args = { pages: [], asip: null, work: null };
for (let i = 2; i < process.argv.length; ++i) {
  const a = process.argv[i];
  if (a === '--asip') args.asip = process.argv[++i];
  else if (a === '--work') args.work = process.argv[++i];
  else if (a === '--page') args.pages.push(process.argv[++i]);
  else {
    console.error(`viewer_test: unknown argument '${a}'`);
    process.exit(2);
  }
}
if (!args.asip && args.pages.length === 0) {
  console.error('viewer_test: give --asip BIN (to make the pages) or --page FILE');
  process.exit(2);
}
const work = args.work ? path.resolve(args.work) : fs.mkdtempSync(path.join(os.tmpdir(), 'asip-viewer-'));
fs.mkdirSync(work, { recursive: true });

// ---- The pages under test -------------------------------------------------------------------
// Each case: the page and what its screenshot must show (a colour class and a minimum count).
const cases = [];
const asip = (...a) => execFileSync(args.asip, a, { stdio: ['ignore', 'pipe', 'inherit'] });
if (args.asip) {
  const scene = path.join(work, 'scene.json');
  const plan = path.join(work, 'plan.json');
  const run = path.join(work, 'run.json');
  asip('generate', '--config', '5', '--seed', '2', '--obstacles', '4', '--out', scene);
  asip('plan', scene, '--out', plan);
  // A run as another tool would log it: the plan's viewpoints flown in order at 1 m/s.
  const p = JSON.parse(fs.readFileSync(plan, 'utf8'));
  const trajectory = [];
  let t = 0;
  let last = null;
  for (const v of p.viewpoints) {
    if (last) t += Math.hypot(v.p[0] - last[0], v.p[1] - last[1], v.p[2] - last[2]);
    trajectory.push({ t, p: v.p, yaw: v.yaw });
    last = v.p;
  }
  fs.writeFileSync(run, JSON.stringify({ format: 'asip-run/1', settings: p.settings, plan: p,
                                         trajectory }));
  for (const [name, input, expect] of [['scene', null, 'blue'], ['plan', plan, 'green'],
                                       ['run', run, 'green']]) {
    const page = path.join(work, `${name}.html`);
    asip('render', scene, ...(input ? [input] : []), '--out', page);
    cases.push({ name, page, expect, legend: input ? 'coverage' : 'target' });
  }
  // The GSD layer shown at start: a reference of 20 mm/px puts the plan's views (about 4 mm/px)
  // in the finest band, drawn green.
  const gsdPage = path.join(work, 'plan-gsd.html');
  asip('render', scene, plan, '--gsd-mm', '20', '--out', gsdPage);
  cases.push({ name: 'plan-gsd', page: gsdPage, expect: 'green', legend: 'GSD of the best view' });
} else {
  for (const page of args.pages) {
    cases.push({ name: path.basename(page, '.html'), page: path.resolve(page), expect: null });
  }
}

// ---- Checks ---------------------------------------------------------------------------------
// Pixel statistics of a PNG, decoded by the browser itself: distinct colours (5 bits per
// channel), the share differing from the page background, and counts of colour classes.
async function pixelStats(page, png) {
  return page.evaluate(async (b64) => {
    const img = new Image();
    img.src = 'data:image/png;base64,' + b64;
    await img.decode();
    const canvas = document.createElement('canvas');
    canvas.width = img.width;
    canvas.height = img.height;
    const ctx = canvas.getContext('2d');
    ctx.drawImage(img, 0, 0);
    const px = ctx.getImageData(0, 0, img.width, img.height).data;
    const colours = new Set();
    let foreground = 0, green = 0, blue = 0, red = 0, orange = 0;
    for (let i = 0; i < px.length; i += 4) {
      const r = px[i], g = px[i + 1], b = px[i + 2];
      colours.add(((r >> 3) << 10) | ((g >> 3) << 5) | (b >> 3));
      if (Math.abs(r - 0xee) + Math.abs(g - 0xf0) + Math.abs(b - 0xf3) > 24) ++foreground;
      if (g > r + 40 && g > b + 20) ++green;
      if (b > r + 60 && b > g + 20) ++blue;
      if (r > g + 80 && r > b + 80) ++red;
      if (r > 200 && g > 120 && g < 190 && b < 90) ++orange;
    }
    return { width: img.width, height: img.height, colours: colours.size,
             foreground: foreground / (px.length / 4), green, blue, red, orange };
  }, png.toString('base64'));
}

const failures = [];
const browser = await chromium.launch({
  executablePath: browserPath,
  headless: true,
  args: ['--no-sandbox', '--enable-unsafe-swiftshader', '--use-angle=swiftshader'],
});
try {
  for (const c of cases) {
    const problems = [];
    const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
    await context.setOffline(true);
    const page = await context.newPage();
    page.on('console', (m) => {
      if (m.type() === 'error') problems.push(`console error: ${m.text()}`);
    });
    page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
    page.on('request', (r) => {
      if (!/^(file|blob|data):/.test(r.url())) problems.push(`request leaves the page: ${r.url()}`);
    });
    const started = Date.now();
    await page.goto(pathToFileURL(c.page).href);
    try {
      await page.waitForFunction(() => window.ASIP_READY === true, null, { timeout: 60000 });
    } catch (e) {
      problems.push('window.ASIP_READY not set within 60 s');
    }
    const ms = Date.now() - started;
    const info = await page.evaluate(() => window.ASIP_VIEWER || null);
    if (!info || !(info.triangles > 0)) problems.push(`nothing drawn (${JSON.stringify(info)})`);
    const legend = await page.textContent('#legend');
    if (c.legend && !legend.includes(c.legend)) {
      problems.push(`legend lacks '${c.legend}': ${legend}`);
    }
    const shot = path.join(work, `${c.name}.png`);
    const png = await page.screenshot({ path: shot });
    const s = await pixelStats(page, png);
    if (s.colours < 40) problems.push(`screenshot nearly blank: ${s.colours} distinct colours`);
    if (s.foreground < 0.08) {
      problems.push(`screenshot nearly blank: ${(100 * s.foreground).toFixed(1)} % not background`);
    }
    if (c.expect && s[c.expect] < 2000) {
      problems.push(`screenshot has only ${s[c.expect]} ${c.expect} pixels`);
    }
    if (c.name !== 'scene' && c.expect && s.orange < 200) {
      problems.push(`screenshot has only ${s.orange} pixels of the obstacles' orange`);
    }
    await context.close();
    const size = (fs.statSync(c.page).size / 1e6).toFixed(2);
    console.log(`${problems.length ? 'FAIL' : 'ok  '} ${c.name}: ${size} MB page, ready in ${ms} ms, ` +
                `${info ? info.triangles : 0} triangles, ${s.colours} colours, ` +
                `${(100 * s.foreground).toFixed(0)} % drawn, green ${s.green}, blue ${s.blue}, ` +
                `orange ${s.orange}; screenshot ${shot}`);
    for (const p of problems) console.log(`     ${p}`);
    if (problems.length) failures.push(c.name);
  }
} finally {
  await browser.close();
}
console.log(`viewer_test: ${cases.length - failures.length} passed, ${failures.length} failed`);
process.exit(failures.length ? 1 : 0);
