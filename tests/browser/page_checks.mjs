// What the browser tests share: launching Debian's Chromium headless on this closed network, and
// pixel counting in a page's canvases.

// Headless Chromium as root, WebGL through SwiftShader, no background connections (the machine
// has no network beyond the package registries), a fresh profile.
export function launchChromium(chromium, userData, chromiumPath) {
  return chromium.launchPersistentContext(userData, {
    executablePath: chromiumPath,
    headless: true,
    viewport: { width: 1400, height: 900 },
    deviceScaleFactor: 1,
    args: [
      '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
      '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run',
      '--disable-default-apps', '--disable-extensions',
    ],
  });
}

// Pixel counting in the page: copy a canvas (the WebGL one keeps its buffer) into a 2D canvas.
export const PIXELS = `(() => {
  window.__px = (canvas, x0, x1, pred) => {
    const c = document.createElement('canvas');
    c.width = canvas.width; c.height = canvas.height;
    const g = c.getContext('2d');
    g.drawImage(canvas, 0, 0);
    const w = Math.max(1, Math.floor((x1 - x0) * canvas.width));
    const d = g.getImageData(Math.floor(x0 * canvas.width), 0, w, canvas.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (pred(d[i], d[i + 1], d[i + 2])) n++;
    return n;
  };
  window.__human = (r, g, b) => r > g && g > b && r - b > 60;          // orange arm / hand path
  window.__slave = (r, g, b) => b > r + 40 && b > g;                      // blue arm / ee path
  window.__red = (r, g, b) => r > 170 && g < 90 && b < 90;                // fired sensors
  window.__blind = (r, g, b) => r > 130 && b > 150 && g < 90;           // blind regions (purple)
  window.__ink = (r, g, b) => Math.max(r, g, b) - Math.min(r, g, b) > 80; // coloured data series
})()`;

export async function nextFrames(page) {
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

export async function viewPixels(page) {
  await nextFrames(page);
  return page.evaluate(() => {
    const c = document.querySelector('.arm-canvas');
    return { human: window.__px(c, 0, 0.5, window.__human), slave: window.__px(c, 0.5, 1, window.__slave), red: window.__px(c, 0.5, 1, window.__red),
      blind: window.__px(c, 0.5, 1, window.__blind) };
  });
}

