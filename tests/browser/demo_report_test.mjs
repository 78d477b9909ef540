// The report that `teleomap demo` writes, in a real browser: run the demo, open its index.html
// from file://, and for every scenario check that the 3D view drew both arms, that every plot drew
// its data and, where sensors fired, that they are drawn; no console or page error anywhere.
// Screenshots go to --out DIR/screenshots.
//
// usage: node demo_report_test.mjs --cli PATH/teleomap --out DIR [--chromium /usr/bin/chromium]
import { spawnSync } from 'node:child_process';
import { mkdirSync, rmSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { PIXELS, launchChromium, viewPixels } from './page_checks.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, '..', '..');
const require = createRequire(join(root, 'report', 'package.json'));
const { chromium } = require('playwright-core');
const args = process.argv.slice(2);
const opt = (name, dflt) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : dflt; };
const cli = opt('--cli');
const out = resolve(opt('--out', '.'));
const shots = join(out, 'screenshots');
mkdirSync(shots, { recursive: true });
let passed = 0, failed = 0;
const check = (ok, what) => { if (ok) { passed++; } else { failed++; console.log(`FAIL ${what}`); } };

const reportDir = join(out, 'demo-report');
rmSync(reportDir, { recursive: true, force: true });
const demo = spawnSync(cli, ['demo', '--out', reportDir], { encoding: 'utf8', timeout: 120000 });
check(demo.status === 0, `teleomap demo exits 0 (${demo.status}; ${demo.stderr})`);

const userData = join(out, 'chromium-profile-demo');
rmSync(userData, { recursive: true, force: true });
const browser = await launchChromium(chromium, userData, opt('--chromium', '/usr/bin/chromium'));
try {
  const page = await browser.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  page.on('requestfailed', (r) => errors.push(`request failed: ${r.url()}`));
  await page.goto(pathToFileURL(join(reportDir, 'index.html')).href);
  await page.waitForFunction(() => window.TELEOMAP_READY === true, null, { timeout: 30000 });
  await page.evaluate(PIXELS);
  const scenarios = await page.evaluate(() => window.TELEOMAP_REPORT.scenarios.map((s) => ({
    name: s.name, n: s.time.length, safety: !!s.safety,
    firedFrame: s.safety?.fired ? s.safety.fired.reduce((best, f, k, all) => (f.length > (all[best]?.length || 0) ? k : best), -1) : -1,
    coverage: s.coverage ? { links: s.coverage.links.length, seesAll: s.coverage.sees_all, rig: s.coverage.rig,
      spots: s.coverage.links.reduce((a, l) => a + (l.largest >= s.coverage.obstacle_size ? l.spots.length : 0), 0) } : null,
  })));
  check(scenarios.length >= 14, `the demo report has every shipped scenario (${scenarios.length})`);
  const rows = await page.locator('#summary tbody tr').count();
  check(rows === scenarios.length, `summary table has one row per scenario (${rows})`);
  for (let i = 0; i < scenarios.length; i++) {
    const s = scenarios[i];
    await page.evaluate((k) => window.TELEOMAP_PICK(k), i);
    await page.evaluate((k) => window.TELEOMAP_VIEW.show(k), Math.floor(s.n / 2));
    const px = await viewPixels(page);
    check(px.human > 200 && px.slave > 200, `${s.name}: 3D view drew the operator's arm (${px.human} px) and the slave (${px.slave} px)`);
    const plots = await page.evaluate(() => [...document.querySelectorAll('canvas.plot-canvas')].map((c) => ({ name: c.dataset.plot, ink: window.__px(c, 0, 1, window.__ink) })));
    const expected = 3 + 2 + (s.safety ? 3 : 0);
    check(plots.length >= expected, `${s.name}: ${plots.length} plots (expected at least ${expected})`);
    const blank = plots.filter((p) => p.ink < 40);
    check(blank.length === 0, `${s.name}: every plot drew its data${blank.length ? `; blank: ${blank.map((p) => p.name).join(', ')}` : ''}`);
    // The rig's blind regions (sim::analyseCoverage): a card with one row per link, and, where the
    // rig is blind to obstacles of its declared size, purple points on the slave that the toggle
    // hides (spots: the points of those links).
    if (s.safety) {
      check(s.coverage !== null, `${s.name}: the report has the rig's coverage`);
      if (s.coverage) {
        const card = await page.evaluate(() => ({ rows: document.querySelectorAll('#coverage tbody tr').length,
          verdict: document.querySelector('#coverage-verdict')?.textContent || '' }));
        check(card.rows === s.coverage.links, `${s.name}: coverage card has one row per link (${card.rows})`);
        check(card.verdict.includes(s.coverage.seesAll ? 'is seen in time on every link' : 'blind to obstacles'), `${s.name}: coverage verdict (${card.verdict})`);
        if (s.coverage.spots > 0) {
          check(px.blind > 30, `${s.name}: blind regions drawn on the slave (${px.blind} purple px, ${s.coverage.spots} points)`);
          await page.locator('#show-blind').uncheck();
          const off = await viewPixels(page);
          check(off.blind < px.blind / 10, `${s.name}: the toggle hides the blind regions (${off.blind} px left)`);
          if (s.name === 'kite_ur5') {
            await page.locator('#show-blind').check();
            await viewPixels(page);
            await page.locator('#view3d').screenshot({ path: join(shots, `demo_${s.name}_blind_regions.png`) });
            await page.locator('#coverage').screenshot({ path: join(shots, `demo_${s.name}_coverage.png`) });
          }
        } else {
          check(px.blind < 10, `${s.name}: no blind region drawn where the rig sees everything (${px.blind} px)`);
        }
      }
    }
    if (s.name === 'kite_ur5') {
      // UR5's own rig (its profile's rig:), not the Lingxi's; the static analysis still finds spots it cannot see in time.
      check(s.coverage && s.coverage.rig === 'ur5_designed', `${s.name}: the coverage is UR5's own rig (${s.coverage && s.coverage.rig})`);
      check(s.coverage && !s.coverage.seesAll && s.coverage.spots > 0, `${s.name}: the coverage card shows the blind spots of UR5's rig`);
    }
    if (s.name === 'kite_wall_table') {
      check(s.firedFrame >= 0, `${s.name}: sensors fired near the wall`);
      if (s.firedFrame >= 0) {
        await page.evaluate((k) => window.TELEOMAP_VIEW.show(k), s.firedFrame);
        const f = await viewPixels(page);
        check(f.red > 50, `${s.name}: fired sensors drawn (${f.red} red px at frame ${s.firedFrame})`);
      }
    }
    // The import check: the CMU clips' skeleton over the model arm, the arms pointing the same way.
    if (s.name.startsWith('cmu_')) {
      const ov = await page.evaluate(() => {
        const sec = document.querySelector('#import-check');
        if (!sec) return null;
        const cap = document.querySelector('#overlay-caption');
        return { ink: [...sec.querySelectorAll('canvas.overlay-canvas')].map((c) => window.__px(c, 0, 1, window.__ink)),
          ua: Number(cap.dataset.upperArmDeg), fa: Number(cap.dataset.forearmDeg), text: cap.textContent };
      });
      check(ov !== null, `${s.name}: the import-check overlay is shown`);
      if (ov) {
        check(ov.ink.length === 3 && ov.ink.every((v) => v > 40) && ov.ink.reduce((a, b) => a + b, 0) > 600, `${s.name}: the overlay drew three views (${ov.ink.join(', ')} px)`);
        check(ov.ua < 10 && ov.fa < 10, `${s.name}: skeleton and model arm agree at the middle frame (${ov.text})`);
      }
      const grip = await page.evaluate(() => {
        const box = document.querySelector('#gripper-plot');
        if (!box) return null;
        const c = box.querySelector('canvas.plot-canvas');
        return { ink: c ? window.__px(c, 0, 1, window.__ink) : 0, source: document.querySelector('#grip-source')?.textContent || '' };
      });
      check(grip !== null && grip.ink > 40, `${s.name}: the gripper plot drew its data`);
      if (grip && s.name.startsWith('cmu_141_16')) check(grip.source.includes('none'), `${s.name}: says it has no aperture (${grip.source})`);
      if (grip && s.name.startsWith('cmu_13_26')) check(grip.source.includes('RThumb'), `${s.name}: aperture from the thumb (${grip.source})`);
      if (ov && s.name === 'cmu_13_26_table') {
        await page.locator('#import-check').screenshot({ path: join(shots, `demo_${s.name}_import_check.png`) });
        await page.locator('#gripper-plot').screenshot({ path: join(shots, `demo_${s.name}_gripper.png`) });
      }
    }
    if (['wrist_wrestling_table', 'lucky_cat_table', 'kite_table', 'kite_wall_table', 'cmu_13_26_table'].includes(s.name)) {
      await page.screenshot({ path: join(shots, `demo_${s.name}.png`), fullPage: true });
    }
  }
  check(errors.length === 0, `no console, page or request errors (${errors.slice(0, 5).join(' | ')})`);
} finally {
  await browser.close();
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
