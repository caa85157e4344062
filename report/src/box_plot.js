// Box plots as SVG: per group a box from the first to the third quartile, the median, whiskers to
// the furthest values within 1.5 interquartile ranges (Tukey 1977) and the values beyond as dots.

const kSvg = 'http://www.w3.org/2000/svg';

function svg(tag, attributes = {}, text = null) {
  const node = document.createElementNS(kSvg, tag);
  for (const [key, value] of Object.entries(attributes)) node.setAttribute(key, String(value));
  if (text !== null) node.textContent = text;
  return node;
}

// The p-quantile of sorted values, linearly interpolated (Hyndman and Fan 1996, type 7).
export function quantile(sorted, p) {
  const at = (sorted.length - 1) * p;
  const lo = Math.floor(at);
  const hi = Math.min(lo + 1, sorted.length - 1);
  return sorted[lo] + (at - lo) * (sorted[hi] - sorted[lo]);
}

// The five figures of a box and its outliers; null for no values.
export function boxStats(values) {
  const sorted = values.filter(Number.isFinite).sort((a, b) => a - b);
  if (sorted.length === 0) return null;
  const q1 = quantile(sorted, 0.25);
  const median = quantile(sorted, 0.5);
  const q3 = quantile(sorted, 0.75);
  const reach = 1.5 * (q3 - q1);
  const inside = sorted.filter((v) => v >= q1 - reach && v <= q3 + reach);
  return {
    n: sorted.length,
    q1,
    median,
    q3,
    low: inside[0],
    high: inside[inside.length - 1],
    outliers: sorted.filter((v) => v < q1 - reach || v > q3 + reach),
  };
}

// About `count` round tick values covering [lo, hi].
function ticks(lo, hi, count) {
  const step0 = (hi - lo) / Math.max(count, 1);
  const magnitude = 10 ** Math.floor(Math.log10(step0));
  const step = [1, 2, 5, 10].map((m) => m * magnitude).find((s) => s >= step0) || step0;
  const out = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) out.push(v);
  return out;
}

function formatTick(v) {
  const exponential = Math.abs(v) >= 1e4 || (Math.abs(v) < 1e-3 && v !== 0);
  return exponential ? v.toExponential(1) : String(+v.toPrecision(4));
}

function line(x1, y1, x2, y2, stroke, attributes = {}) {
  return svg('line', { x1, y1, x2, y2, stroke, ...attributes });
}

function text(x, y, content, attributes = {}) {
  return svg('text', { x, y, 'text-anchor': 'middle', ...attributes }, content);
}

// One SVG of `plot` = {id, title, unit, groups: [{label, sublabel, color, values}]}. Each drawn box
// is a rect.box carrying data-group, data-n and data-median; a group without values gets a dash.
export function drawBoxPlot(plot) {
  const stats = plot.groups.map((group) => boxStats(group.values));
  const slot = 56;
  const margin = { left: 64, right: 16, top: 12, bottom: 64 };
  const height = 300;
  const width = Math.max(margin.left + margin.right + slot * plot.groups.length, 360);
  const plotHeight = height - margin.top - margin.bottom;
  const bottom = height - margin.bottom;

  const drawn = stats.filter(Boolean);
  let lo = Math.min(...drawn.map((s) => Math.min(s.low, ...s.outliers)));
  let hi = Math.max(...drawn.map((s) => Math.max(s.high, ...s.outliers)));
  if (!Number.isFinite(lo)) [lo, hi] = [0, 1];
  if (hi - lo < 1e-12) {
    const pad = Math.max(Math.abs(lo) * 0.1, 1e-3);
    [lo, hi] = [lo - pad, hi + pad];
  }
  const pad = 0.06 * (hi - lo);
  [lo, hi] = [lo - pad, hi + pad];
  const y = (v) => margin.top + plotHeight * (1 - (v - lo) / (hi - lo));

  const root = svg('svg', {
    width,
    height,
    viewBox: `0 0 ${width} ${height}`,
    class: 'box-plot',
    id: `plot-${plot.id}`,
  });
  root.appendChild(svg('rect', { x: 0, y: 0, width, height, fill: '#ffffff' }));
  // Axis, grid and tick labels (grey, so that only the boxes carry colour).
  for (const v of ticks(lo, hi, 5)) {
    root.appendChild(line(margin.left, y(v), width - margin.right, y(v), '#e3e6ea'));
    const label = { 'text-anchor': 'end', class: 'tick' };
    root.appendChild(text(margin.left - 6, y(v) + 4, formatTick(v), label));
  }
  root.appendChild(line(margin.left, margin.top, margin.left, bottom, '#9aa1ab'));
  const middle = margin.top + plotHeight / 2;
  const yLabel = plot.unit ? `${plot.id} [${plot.unit}]` : plot.id;
  root.appendChild(text(14, middle, yLabel, { transform: `rotate(-90 14 ${middle})`, class: 'axis-label' }));

  plot.groups.forEach((group, i) => {
    const cx = margin.left + slot * (i + 0.5);
    // A rule between groups of different sublabels (maps).
    if (i > 0 && group.sublabel !== plot.groups[i - 1].sublabel) {
      const x = margin.left + slot * i;
      root.appendChild(line(x, margin.top, x, bottom + 30, '#c4c9d0', { 'stroke-dasharray': '3 3' }));
    }
    const label = text(cx, bottom + 16, null, { class: 'group-label' });
    label.appendChild(svg('tspan', { x: cx, dy: 0, fill: group.color }, group.label));
    if (group.sublabel) label.appendChild(svg('tspan', { x: cx, dy: 14 }, group.sublabel));
    root.appendChild(label);
    const s = stats[i];
    if (!s) {
      root.appendChild(text(cx, middle, '-', { class: 'tick' }));
      return;
    }
    const half = slot * 0.3;
    const stroke = { 'stroke-width': 1.5 };
    const g = svg('g', { class: 'group' });
    const name = `${group.label} ${group.sublabel || ''}`;
    g.appendChild(svg('title', {}, `${name}: n ${s.n}, median ${s.median}, quartiles ${s.q1} to ${s.q3}`));
    // Whiskers and their caps.
    for (const [from, to] of [
      [s.q1, s.low],
      [s.q3, s.high],
    ]) {
      g.appendChild(line(cx, y(from), cx, y(to), group.color, stroke));
      g.appendChild(line(cx - half / 2, y(to), cx + half / 2, y(to), group.color, stroke));
    }
    // The box, at least 2 px high so that equal quartiles still show.
    const top = y(s.q3);
    const boxHeight = Math.max(y(s.q1) - top, 2);
    g.appendChild(
      svg('rect', {
        class: 'box',
        x: cx - half,
        y: top - (boxHeight - (y(s.q1) - top)) / 2,
        width: 2 * half,
        height: boxHeight,
        fill: group.color,
        'fill-opacity': 0.35,
        stroke: group.color,
        'stroke-width': 1.5,
        'data-group': `${group.label}/${group.sublabel || ''}`,
        'data-n': s.n,
        'data-median': s.median,
      }),
    );
    const median = { class: 'median', 'stroke-width': 3 };
    g.appendChild(line(cx - half, y(s.median), cx + half, y(s.median), group.color, median));
    for (const v of s.outliers) {
      g.appendChild(svg('circle', { cx, cy: y(v), r: 2.5, fill: 'none', stroke: group.color }));
    }
    root.appendChild(g);
  });
  return root;
}
