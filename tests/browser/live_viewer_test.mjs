// The live viewer of the real `teleomap serve --viewer`, in a real browser: the server replays
// the kite motion against the kitchen scene; the page must connect, receive frames, draw the 3D
// view, and log no console error. A screenshot goes to --out DIR.
//
// usage: node live_viewer_test.mjs --cli PATH/teleomap --out DIR [--chromium /usr/bin/chromium]
import { spawn } from 'node:child_process';
import { mkdirSync, rmSync } from 'node:fs';
import { createServer } from 'node:net';
import { createRequire } from 'node:module';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchChromium } from './page_checks.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, '..', '..');
const require = createRequire(join(root, 'report', 'package.json'));
const { chromium } = require('playwright-core');
const args = process.argv.slice(2);
const opt = (name, dflt) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : dflt; };
const cli = opt('--cli');
const out = resolve(opt('--out', '.'));
const chromiumPath = opt('--chromium', '/usr/bin/chromium');
mkdirSync(join(out, 'screenshots'), { recursive: true });

let passed = 0, failed = 0;
const check = (ok, what) => { if (ok) { passed++; } else { failed++; console.log(`FAIL ${what}`); } };

const port = await new Promise((res) => { const s = createServer().listen(0, '127.0.0.1', () => { const p = s.address().port; s.close(() => res(p)); }); });
const server = spawn(cli, ['serve', 'kite', '--speed', '0.25', '--no-send', '--rate', '200', '--scene', 'kitchen', '--viewer', String(port), '--duration', '60'],
  { stdio: ['ignore', 'pipe', 'pipe'] });
let serverOut = '';
server.stdout.on('data', (d) => { serverOut += d; });
server.stderr.on('data', (d) => { serverOut += d; });
const deadline = Date.now() + 10000;
while (!serverOut.includes('live viewer:') && Date.now() < deadline) await new Promise((r) => setTimeout(r, 100));
check(serverOut.includes('live viewer:'), `server started (${serverOut.trim()})`);

const userData = join(out, 'chromium-profile-live');
rmSync(userData, { recursive: true, force: true });
const browser = await launchChromium(chromium, userData, chromiumPath);
try {
  const page = await browser.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(`http://127.0.0.1:${port}/index.html`);
  await page.waitForFunction(() => (window.TELEOMAP_LIVE_FRAMES || 0) > 20, null, { timeout: 30000 }).catch(() => {});
  const frames = await page.evaluate(() => window.TELEOMAP_LIVE_FRAMES || 0);
  check(frames > 20, `live frames received (${frames})`);
  const chip = await page.textContent('#live-connection').catch(() => '');
  check(chip === 'live', `connection chip says live (${chip})`);
  // The 3D canvas drew more than its background: sample its pixels.
  const drawn = await page.evaluate(() => {
    const c = document.querySelector('#view3d canvas');
    if (!c) return 0;
    const probe = document.createElement('canvas');
    probe.width = 200; probe.height = 100;
    const g = probe.getContext('2d');
    g.drawImage(c, 0, 0, 200, 100);
    const d = g.getImageData(0, 0, 200, 100).data;
    const colours = new Set();
    for (let i = 0; i < d.length; i += 16) colours.add(`${d[i] >> 4},${d[i + 1] >> 4},${d[i + 2] >> 4}`);
    return colours.size;
  });
  check(drawn > 8, `3D view drew the arms and the scene (${drawn} colour classes)`);
  await page.screenshot({ path: join(out, 'screenshots', 'live_viewer.png') });
  check(errors.length === 0, `no console or page errors (${errors.join(' | ')})`);
} finally {
  await browser.close();
  server.kill('SIGINT');
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
