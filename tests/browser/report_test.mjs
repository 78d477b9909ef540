// Real-browser test of the report page (data/report/), driven with playwright-core and Debian's
// /usr/bin/chromium (no browser download). Checks, in this order:
//  1. data/report/ is exactly what report/ builds (the committed bundle is not stale);
//  2. the page with a realistic fixture (report/tools/make-fixture.mjs) opens from file:// with no
//     console error and no page error, for every scenario: the 3D view drew both arms, every plot
//     drew its data, fired sensors show up in the kite-against-a-wall scenario, play and scrub work;
//  3. an interrupted run (complete: false) shows the banner; a folder without data.js says so;
//  4. served over HTTP without data.js, the page is the live viewer: a stand-in for
//     `teleomap serve --viewer` (GET config, server-sent events) feeds it and the 3D view draws.
// Screenshots go to --out DIR (the build dir). Exit 0 when all checks pass.
//
// usage: node report_test.mjs --out DIR [--chromium /usr/bin/chromium]
import { spawnSync } from 'node:child_process';
import { PIXELS, launchChromium, nextFrames, viewPixels } from './page_checks.mjs';
import { createServer } from 'node:http';
import { copyFileSync, existsSync, mkdirSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const started = Date.now();
const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, '..', '..');
const args = process.argv.slice(2);
const opt = (name, dflt) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : dflt; };
const out = resolve(opt('--out', join(root, 'build', 'tests', 'browser')));
const chromiumPath = opt('--chromium', process.env.TELEOMAP_CHROMIUM || '/usr/bin/chromium');
const shots = join(out, 'screenshots');
mkdirSync(shots, { recursive: true });

let passed = 0;
let failed = 0;
function check(ok, what) {
  const t = `[${((Date.now() - started) / 1000).toFixed(1)} s]`;
  if (ok) { passed++; console.log(`ok   ${what} ${t}`); } else { failed++; console.log(`FAIL ${what} ${t}`); }
  return ok;
}
function finish() {
  console.log(`report browser test: ${((Date.now() - started) / 1000).toFixed(1)} s, screenshots in ${shots}`);
  console.log(`${passed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
}
function fatal(msg) { console.log(`FAIL ${msg}`); failed++; finish(); }
process.on('uncaughtException', (e) => fatal(`test script error: ${e.stack || e}`));

// ---- dependencies: installed by scripts/install-deps.sh (npm ci in report/, Debian chromium)
const require = createRequire(join(root, 'report', 'package.json'));
let chromium;
try { ({ chromium } = require('playwright-core')); } catch {
  fatal('playwright-core is not installed in report/node_modules: run scripts/install-deps.sh (it runs npm ci in report/)');
}
if (!existsSync(chromiumPath)) fatal(`no browser at ${chromiumPath}: run scripts/install-deps.sh (Debian package chromium)`);

// ---- 1. the committed bundle is what the sources build
const fresh = join(out, 'report_fresh_build');
rmSync(fresh, { recursive: true, force: true });
const build = spawnSync(process.execPath, [join(root, 'report', 'build.mjs'), '--outdir', fresh], { encoding: 'utf8' });
if (!check(build.status === 0, 'report/ builds with esbuild')) { console.log(build.stdout, build.stderr); finish(); }
const committed = join(root, 'data', 'report');
for (const f of readdirSync(fresh)) {
  const same = existsSync(join(committed, f)) && readFileSync(join(committed, f)).equals(readFileSync(join(fresh, f)));
  check(same, `data/report/${f} is up to date with report/src (else: cd report && npm run build, and commit)`);
}

// ---- report folders: built page + fixture data
function folder(name, fixtureArgs) {
  const dir = join(out, name);
  rmSync(dir, { recursive: true, force: true });
  mkdirSync(dir, { recursive: true });
  for (const f of readdirSync(committed)) copyFileSync(join(committed, f), join(dir, f));
  if (fixtureArgs) {
    const r = spawnSync(process.execPath, [join(root, 'report', 'tools', 'make-fixture.mjs'), '--out', join(dir, 'data.js'), ...fixtureArgs], { encoding: 'utf8' });
    if (r.status !== 0) fatal(`fixture generator failed: ${r.stderr}`);
  }
  return pathToFileURL(join(dir, 'index.html')).href;
}
const fullUrl = folder('report_fixture', []);
const incompleteUrl = folder('report_incomplete', ['--incomplete', '--minimal']);
const emptyUrl = folder('report_no_data', null);

// ---- browser
const userData = join(out, 'chromium-profile');
rmSync(userData, { recursive: true, force: true });
const browser = await launchChromium(chromium, userData, chromiumPath);

async function openPage(url, allowed = []) {
  const page = await browser.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error' && !allowed.some((a) => m.text().includes(a))) errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  page.on('requestfailed', (r) => { if (!allowed.some((a) => r.url().endsWith(a))) errors.push(`request failed: ${r.url()}`); });
  await page.goto(url);
  await page.waitForFunction(() => window.TELEOMAP_READY === true, null, { timeout: 20000 });
  return { page, errors };
}

// ---- 2. the full fixture
{
  const { page, errors } = await openPage(fullUrl);
  await page.evaluate(PIXELS);
  const scenarios = await page.evaluate(() => window.TELEOMAP_REPORT.scenarios.map((s) => ({
    name: s.name, n: s.time.length, safety: !!s.safety, scaleOk: !!s.safety && s.safety.scale.length === s.time.length,
    firedFrame: s.safety?.fired ? s.safety.fired.reduce((best, f, k, all) => (f.length > (all[best]?.length || 0) ? k : best), -1) : -1,
  })));
  check(scenarios.length >= 5, `fixture has several scenarios (${scenarios.length})`);
  const rows = await page.locator('#summary tbody tr').count();
  check(rows > 0, `summary table has rows (${rows})`);
  check(await page.locator('#incomplete-banner').count() === 0, 'no incomplete banner on a complete report');
  for (let i = 0; i < scenarios.length; i++) {
    const s = scenarios[i];
    await page.evaluate((k) => window.TELEOMAP_PICK(k), i);
    await page.evaluate((k) => window.TELEOMAP_VIEW.show(k), Math.floor(s.n / 2));
    const px = await viewPixels(page);
    check(px.human > 200 && px.slave > 200, `${s.name}: 3D view drew the operator's arm (${px.human} px) and the slave arm (${px.slave} px)`);
    const plots = await page.evaluate(() => [...document.querySelectorAll('canvas.plot-canvas')].map((c) => ({ name: c.dataset.plot, ink: window.__px(c, 0, 1, window.__ink) })));
    // 3 path projections, 2 joint plots, and with safety: distance, scale, status (scale left out
    // when its length is wrong, as in kite_wall_sparse).
    const expected = 3 + 2 + (s.safety ? 2 + (s.scaleOk ? 1 : 0) : 0);
    check(plots.length >= expected, `${s.name}: ${plots.length} plots (expected at least ${expected})`);
    const blank = plots.filter((p) => p.ink < 40);
    check(blank.length === 0, `${s.name}: every plot drew its data${blank.length ? `; blank: ${blank.map((p) => p.name).join(', ')}` : ''}`);
    if (s.name === 'kite_wall_blind') {
      // Partly blind and blind are levels of the status plot with bands of their own (purple), not gaps.
      const purple = await page.evaluate(() => {
        const c = [...document.querySelectorAll('canvas.plot-canvas')].find((x) => x.dataset.plot.startsWith('Safety status'));
        return c ? window.__px(c, 0, 1, (r, g, b) => b - g > 25 && r - g > 8 && b > r) : -1;
      });
      check(purple > 500, `${s.name}: the status plot shades the blind stretches (${purple} purple px)`);
    }
    if (s.name === 'kite_wall_sparse') {
      const note = await page.locator('.dropped').textContent().catch(() => '');
      check(/safety\.scale/.test(note), `${s.name}: the page names the part it left out (${note})`);
    }
    if (s.firedFrame >= 0) {
      await page.evaluate((k) => window.TELEOMAP_VIEW.show(k), s.firedFrame);
      const f = await viewPixels(page);
      check(f.red > 50, `${s.name}: fired sensors drawn in the 3D view (${f.red} red px at frame ${s.firedFrame})`);
      if (s.name.startsWith('kite_wall_table')) {
        await page.locator('#view3d').screenshot({ path: join(shots, `view3d_${s.name}.png`) });
      }
    }
    if (['wrist_wrestling_table', 'kite_free_table', 'kite_wall_table', 'bare_minimum'].includes(s.name)) {
      await page.screenshot({ path: join(shots, `report_${s.name}.png`), fullPage: true });
    }
  }
  // Scrub and play on the first scenario.
  await page.evaluate(() => window.TELEOMAP_PICK(0));
  await page.locator('#scrub').fill('60');
  const clock = await page.locator('#clock').textContent();
  check(/t = 1\.20 s/.test(clock), `scrubbing to frame 60 moves the clock (${clock})`);
  // A click in the middle of a time plot's axes seeks there (4 s scenario: t = 2 s).
  const plot = page.locator('canvas[data-plot="Operator joint angles"]');
  const box = await plot.boundingBox();
  await plot.click({ position: { x: 62 + (box.width - 76) / 2, y: box.height / 2 } });
  const seekClock = await page.locator('#clock').textContent();
  const seekT = Number((/t = ([0-9.]+)/.exec(seekClock) || [])[1]);
  check(Math.abs(seekT - 2) < 0.1, `a click on a time plot seeks the animation (${seekClock})`);
  await page.locator('#play').click();
  // Under load the animation may stutter: wait (up to 10 s) for it to move rather than a fixed time.
  await page.waitForFunction(() => Number(document.querySelector('#scrub').value) > 70, null, { timeout: 10000 }).catch(() => {});
  const after = Number(await page.locator('#scrub').inputValue());
  check(after > 60, `play advances the animation (frame 60 -> ${after})`);
  await page.locator('#play').click();
  // Selecting by the drop-down works too.
  const last = scenarios.length - 1;
  await page.selectOption('#scenario-select', String(last));
  const title = await page.locator('#scenario h2').first().textContent();
  check(title === scenarios[last].name, `scenario selector shows ${scenarios[last].name} (${title})`);
  check(errors.length === 0, `no console or page errors on the full report${errors.length ? `:\n  ${errors.join('\n  ')}` : ''}`);
  await page.close();
}

// ---- 3. an interrupted run, and a folder without data.js
{
  const { page, errors } = await openPage(incompleteUrl);
  const banner = await page.locator('#incomplete-banner').count();
  check(banner === 1 && await page.locator('#incomplete-banner').isVisible(), 'complete: false shows the INCOMPLETE banner');
  await page.screenshot({ path: join(shots, 'report_incomplete.png') });
  check(errors.length === 0, `no console or page errors on the incomplete report${errors.length ? `:\n  ${errors.join('\n  ')}` : ''}`);
  await page.close();
}
{
  const { page, errors } = await openPage(emptyUrl, ['data.js', 'ERR_FILE_NOT_FOUND']);
  const text = await page.locator('.banner.error').textContent();
  check(/data\.js is missing/.test(text || ''), 'a folder without data.js says so');
  check(errors.length === 0, `no other errors without data.js${errors.length ? `:\n  ${errors.join('\n  ')}` : ''}`);
  await page.close();
}

// ---- 4. the live viewer over HTTP (a stand-in for the runtime's server, same protocol)
{
  const holder = {};
  new Function('window', readFileSync(join(out, 'report_fixture', 'data.js'), 'utf8'))(holder);
  const sc = holder.TELEOMAP_REPORT.scenarios.find((x) => x.name === 'kite_wall_table');
  const types = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css' };
  const timers = new Set();
  const server = createServer((req, res) => {
    const url = new URL(req.url, 'http://x');
    if (url.pathname === '/config') {
      res.writeHead(200, { 'content-type': 'application/json' });
      res.end(JSON.stringify({ human_points: sc.human.points, slave_points: sc.slave.points, slave_radius: sc.slave.radius, scene: sc.scene }));
    } else if (url.pathname === '/events') {
      res.writeHead(200, { 'content-type': 'text/event-stream', 'cache-control': 'no-cache' });
      let k = 0;
      const timer = setInterval(() => {
        const f = k++ % sc.time.length;
        res.write(`data: ${JSON.stringify({ t: sc.time[f], state: 'teleoperating', human: sc.human.frames[f], slave: sc.slave.frames[f], q_human: sc.joints.human[f], q_command: sc.joints.slave_command[f], safety: sc.safety.status[f], min_distance: sc.safety.min_distance[f], fired: sc.safety.fired[f], fired_positions: sc.safety.fired_positions[f] })}\n\n`);
      }, 20);
      timers.add(timer);
      req.on('close', () => { clearInterval(timer); timers.delete(timer); });
    } else {
      const file = join(committed, url.pathname === '/' ? 'index.html' : url.pathname.slice(1));
      if (!file.startsWith(committed) || !existsSync(file)) { res.writeHead(404); res.end(); return; }
      res.writeHead(200, { 'content-type': types[file.slice(file.lastIndexOf('.'))] || 'application/octet-stream' });
      res.end(readFileSync(file));
    }
  });
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  const url = `http://127.0.0.1:${server.address().port}/`;
  // data.js is absent in live mode: its 404 is expected, nothing else is.
  const { page, errors } = await openPage(url, ['data.js', '404 (Not Found)']);
  await page.evaluate(PIXELS);
  const got = await page.waitForFunction(() => (window.TELEOMAP_LIVE_FRAMES || 0) > 40, null, { timeout: 15000 }).then(() => true, () => false);
  check(got, `live viewer received frames over server-sent events (${await page.evaluate(() => window.TELEOMAP_LIVE_FRAMES || 0)})`);
  check((await page.locator('#live-connection').textContent()) === 'live', 'live viewer says it is connected');
  const px = await viewPixels(page);
  check(px.human > 200 && px.slave > 200, `live 3D view drew both arms (${px.human} px, ${px.slave} px)`);
  await page.locator('#view3d').screenshot({ path: join(shots, 'live_viewer.png') });
  check(errors.length === 0, `no console or page errors in the live viewer${errors.length ? `:\n  ${errors.join('\n  ')}` : ''}`);
  await page.close();
  for (const t of timers) clearInterval(t);
  server.closeAllConnections?.();
  server.close();
}
await browser.close();
finish();
