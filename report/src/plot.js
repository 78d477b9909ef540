// Small canvas line plots, written by hand so that every plot of the report has the same look:
// a title, axes with units, an HTML legend, optional equal aspect (for path projections), shaded
// bands (alarm status), horizontal reference lines (zone thresholds), and a cursor that follows
// the animation without redrawing the data (the data layer is cached in an offscreen canvas).

const AXIS = '#333';
const GRID = '#e3e6ea';
const FONT = '12px system-ui, -apple-system, "Segoe UI", Roboto, sans-serif';

/** Readable tick positions covering [lo, hi], about `count` of them. */
export function niceTicks(lo, hi, count = 5) {
  if (!(hi > lo)) return [lo];
  const raw = (hi - lo) / count;
  const mag = Math.pow(10, Math.floor(Math.log10(raw)));
  const norm = raw / mag;
  const step = (norm < 1.5 ? 1 : norm < 3 ? 2 : norm < 7 ? 5 : 10) * mag;
  const out = [];
  for (let v = Math.ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) {
    out.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  }
  return out;
}

function tickLabel(v, ticks) {
  const step = ticks.length > 1 ? Math.abs(ticks[1] - ticks[0]) : Math.abs(v) || 1;
  const digits = Math.max(0, Math.min(6, -Math.floor(Math.log10(step) + 1e-9)));
  return v.toFixed(digits);
}

function finiteRange(series, key) {
  let lo = Infinity;
  let hi = -Infinity;
  for (const s of series) {
    for (const v of s[key]) {
      if (v === null || v === undefined || !Number.isFinite(v)) continue;
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
  }
  return [lo, hi];
}

/**
 * Creates a plot inside `container`.
 * opts: {title, xLabel, yLabel, series: [{label, color, x: [], y: [], dash?, width?, step?}],
 *        equalAspect?, xRange?, yRange?, yTicks?: [{v, label}], bands?: [{x0, x1, color}],
 *        hlines?: [{y, label, color}], segments?: [{a: [x, y], b: [x, y], color, label}],
 *        events?: [{x, y, color, label}], cursor?: 'vline' | 'points', height?,
 *        rangePoints?: {x: [], y: []} (included in the axis ranges, not drawn),
 *        onPick?: (xValue) => void (click or drag on the plot)}
 * Returns {canvas, setCursor(xValue, index), redraw()}.
 */
export function createPlot(container, opts) {
  const box = document.createElement('figure');
  box.className = 'plot';
  const title = document.createElement('figcaption');
  title.className = 'plot-title';
  title.textContent = opts.title;
  box.appendChild(title);
  const legend = document.createElement('div');
  legend.className = 'plot-legend';
  const legendItems = [...opts.series.filter((s) => s.label)];
  for (const h of opts.hlines || []) if (h.label) legendItems.push({ label: h.label, color: h.color, dash: [6, 4] });
  for (const g of opts.segments || []) if (g.label) legendItems.push({ label: g.label, color: g.color, width: 4 });
  for (const b of opts.bandLegend || []) legendItems.push({ label: b.label, color: b.color, band: true });
  for (const it of legendItems) {
    const item = document.createElement('span');
    item.className = 'legend-item';
    const sw = document.createElement('span');
    sw.className = it.band ? 'legend-band' : 'legend-swatch';
    if (it.band) sw.style.background = it.color;
    else sw.style.borderTop = `${it.width || 2}px ${it.dash ? 'dashed' : 'solid'} ${it.color}`;
    item.appendChild(sw);
    item.appendChild(document.createTextNode(it.label));
    legend.appendChild(item);
  }
  box.appendChild(legend);
  const canvas = document.createElement('canvas');
  canvas.className = 'plot-canvas';
  canvas.dataset.plot = opts.title;
  canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', `${opts.title}: ${opts.yLabel} against ${opts.xLabel}`);
  box.appendChild(canvas);
  container.appendChild(box);

  const height = opts.height || 240;
  const margin = { left: opts.yTicks ? 78 : 62, right: 14, top: 10, bottom: 44 };
  let cache = null;
  let cursor = null;
  let geom = null;

  function computeGeometry(width) {
    const ranged = opts.rangePoints ? [...opts.series, opts.rangePoints] : opts.series;
    let [x0, x1] = opts.xRange || finiteRange(ranged, 'x');
    let [y0, y1] = opts.yRange || finiteRange(ranged, 'y');
    for (const h of opts.hlines || []) { y0 = Math.min(y0, h.y); y1 = Math.max(y1, h.y); }
    if (!Number.isFinite(x0)) { x0 = 0; x1 = 1; }
    if (!Number.isFinite(y0)) { y0 = 0; y1 = 1; }
    if (x1 - x0 < 1e-9) { x0 -= 0.5; x1 += 0.5; }
    if (y1 - y0 < 1e-9) { y0 -= 0.5; y1 += 0.5; }
    if (!opts.yRange) { const p = 0.06 * (y1 - y0); y0 -= p; y1 += p; }
    if (!opts.xRange && opts.equalAspect) { const p = 0.06 * (x1 - x0); x0 -= p; x1 += p; }
    const pw = width - margin.left - margin.right;
    const ph = height - margin.top - margin.bottom;
    if (opts.equalAspect) {
      // Same metres per pixel on both axes, so a path's shape is not distorted.
      const s = Math.max((x1 - x0) / pw, (y1 - y0) / ph);
      const cx = (x0 + x1) / 2;
      const cy = (y0 + y1) / 2;
      x0 = cx - (s * pw) / 2; x1 = cx + (s * pw) / 2;
      y0 = cy - (s * ph) / 2; y1 = cy + (s * ph) / 2;
    }
    return {
      width, x0, x1, y0, y1, pw, ph,
      sx: (v) => margin.left + ((v - x0) / (x1 - x0)) * pw,
      sy: (v) => margin.top + (1 - (v - y0) / (y1 - y0)) * ph,
    };
  }

  function drawData() {
    const width = Math.max(200, Math.floor(box.clientWidth || container.clientWidth || 480));
    const dpr = window.devicePixelRatio || 1;
    canvas.width = Math.round(width * dpr);
    canvas.height = Math.round(height * dpr);
    canvas.style.width = `${width}px`;
    canvas.style.height = `${height}px`;
    geom = computeGeometry(width);
    const g = geom;
    cache = document.createElement('canvas');
    cache.width = canvas.width;
    cache.height = canvas.height;
    const c = cache.getContext('2d');
    c.scale(dpr, dpr);
    c.fillStyle = '#fff';
    c.fillRect(0, 0, width, height);
    c.font = FONT;

    const xt = niceTicks(g.x0, g.x1, Math.max(3, Math.floor(g.pw / 80)));
    const yt = opts.yTicks ? opts.yTicks.map((t) => t.v) : niceTicks(g.y0, g.y1, Math.max(3, Math.floor(g.ph / 40)));
    // Bands behind everything (e.g. caution/stop intervals).
    for (const b of opts.bands || []) {
      c.fillStyle = b.color;
      const a = g.sx(Math.max(b.x0, g.x0));
      const e = g.sx(Math.min(b.x1, g.x1));
      if (e > a) c.fillRect(a, margin.top, Math.max(1, e - a), g.ph);
    }
    c.strokeStyle = GRID;
    c.lineWidth = 1;
    c.beginPath();
    for (const v of xt) { const x = Math.round(g.sx(v)) + 0.5; c.moveTo(x, margin.top); c.lineTo(x, margin.top + g.ph); }
    for (const v of yt) { const y = Math.round(g.sy(v)) + 0.5; c.moveTo(margin.left, y); c.lineTo(margin.left + g.pw, y); }
    c.stroke();

    c.save();
    c.beginPath();
    c.rect(margin.left, margin.top, g.pw, g.ph);
    c.clip();
    for (const h of opts.hlines || []) {
      c.strokeStyle = h.color;
      c.lineWidth = 1.5;
      c.setLineDash([6, 4]);
      c.beginPath();
      c.moveTo(margin.left, g.sy(h.y));
      c.lineTo(margin.left + g.pw, g.sy(h.y));
      c.stroke();
    }
    c.setLineDash([]);
    for (const s of opts.segments || []) {
      c.strokeStyle = s.color;
      c.lineWidth = 4;
      c.beginPath();
      c.moveTo(g.sx(s.a[0]), g.sy(s.a[1]));
      c.lineTo(g.sx(s.b[0]), g.sy(s.b[1]));
      c.stroke();
    }
    for (const s of opts.series) {
      c.strokeStyle = s.color;
      c.lineWidth = s.width || 1.8;
      c.setLineDash(s.dash || []);
      c.beginPath();
      let pen = false;
      let prevY = null;
      for (let i = 0; i < s.x.length; i++) {
        const xv = s.x[i];
        const yv = s.y[i];
        if (yv === null || yv === undefined || !Number.isFinite(yv) || !Number.isFinite(xv)) { pen = false; continue; }
        const px = g.sx(xv);
        const py = g.sy(yv);
        if (!pen) c.moveTo(px, py);
        else if (s.step) { c.lineTo(px, prevY); c.lineTo(px, py); }
        else c.lineTo(px, py);
        pen = true;
        prevY = py;
      }
      c.stroke();
    }
    c.setLineDash([]);
    // Start of a path: a ring, so that the direction of travel can be read with the cursor dot.
    for (const s of opts.series) {
      if (!s.marker) continue;
      const i = s.y.findIndex((v, k) => Number.isFinite(v) && Number.isFinite(s.x[k]));
      if (i < 0) continue;
      c.strokeStyle = s.color;
      c.lineWidth = 2;
      c.beginPath();
      c.arc(g.sx(s.x[i]), g.sy(s.y[i]), 6, 0, 2 * Math.PI);
      c.stroke();
    }
    for (const e of opts.events || []) {
      const px = g.sx(e.x);
      const py = g.sy(e.y);
      c.fillStyle = e.color;
      c.beginPath();
      c.moveTo(px, py - 7); c.lineTo(px - 5, py + 2); c.lineTo(px + 5, py + 2);
      c.closePath();
      c.fill();
    }
    c.restore();

    // Axes, ticks and labels.
    c.strokeStyle = AXIS;
    c.lineWidth = 1;
    c.strokeRect(margin.left + 0.5, margin.top + 0.5, g.pw, g.ph);
    c.fillStyle = AXIS;
    c.textAlign = 'center';
    c.textBaseline = 'top';
    for (const v of xt) c.fillText(tickLabel(v, xt), g.sx(v), margin.top + g.ph + 4);
    c.textAlign = 'right';
    c.textBaseline = 'middle';
    if (opts.yTicks) for (const t of opts.yTicks) c.fillText(t.label, margin.left - 5, g.sy(t.v));
    else for (const v of yt) c.fillText(tickLabel(v, yt), margin.left - 5, g.sy(v));
    c.textAlign = 'center';
    c.textBaseline = 'bottom';
    c.fillText(opts.xLabel, margin.left + g.pw / 2, height - 4);
    c.save();
    c.translate(13, margin.top + g.ph / 2);
    c.rotate(-Math.PI / 2);
    c.textBaseline = 'middle';
    c.fillText(opts.yLabel, 0, 0);
    c.restore();
    blit();
  }

  function blit() {
    const c = canvas.getContext('2d');
    c.setTransform(1, 0, 0, 1, 0, 0);
    c.drawImage(cache, 0, 0);
    if (!cursor) return;
    const dpr = window.devicePixelRatio || 1;
    c.scale(dpr, dpr);
    const g = geom;
    if (opts.cursor === 'points') {
      for (const s of opts.series) {
        if (!s.marker) continue;
        const i = Math.min(cursor.index, s.x.length - 1);
        const xv = s.x[i];
        const yv = s.y[i];
        if (!Number.isFinite(xv) || !Number.isFinite(yv)) continue;
        c.fillStyle = s.color;
        c.strokeStyle = '#fff';
        c.lineWidth = 2;
        c.beginPath();
        c.arc(g.sx(xv), g.sy(yv), 5.5, 0, 2 * Math.PI);
        c.fill();
        c.stroke();
      }
    } else if (Number.isFinite(cursor.x)) {
      const x = Math.round(g.sx(cursor.x)) + 0.5;
      c.strokeStyle = 'rgba(0,0,0,0.55)';
      c.lineWidth = 1;
      c.beginPath();
      c.moveTo(x, margin.top);
      c.lineTo(x, margin.top + g.ph);
      c.stroke();
    }
  }

  if (opts.onPick) {
    // Click or drag on a time plot to move the animation there.
    canvas.style.cursor = 'crosshair';
    const pick = (e) => {
      if (!geom) return;
      const r = canvas.getBoundingClientRect();
      const x = geom.x0 + ((e.clientX - r.left - margin.left) / geom.pw) * (geom.x1 - geom.x0);
      if (x >= geom.x0 && x <= geom.x1) opts.onPick(x);
    };
    canvas.addEventListener('pointerdown', (e) => { pick(e); canvas.setPointerCapture(e.pointerId); });
    canvas.addEventListener('pointermove', (e) => { if (e.buttons & 1) pick(e); });
  }

  drawData();
  return {
    canvas,
    element: box,
    setCursor(x, index) { cursor = { x, index }; blit(); },
    redraw: drawData,
  };
}
