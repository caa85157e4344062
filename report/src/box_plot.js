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
  return Math.abs(v) >= 1e4 || (Math.abs(v) < 1e-3 && v !== 0) ? v.toExponential(1) : String(+v.toPrecision(4));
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
    root.appendChild(
      svg('line', { x1: margin.left, x2: width - margin.right, y1: y(v), y2: y(v), stroke: '#e3e6ea' }),
    );
    root.appendChild(
      svg('text', { x: margin.left - 6, y: y(v) + 4, 'text-anchor': 'end', class: 'tick' }, formatTick(v)),
    );
  }
  root.appendChild(
    svg('line', { x1: margin.left, x2: margin.left, y1: margin.top, y2: height - margin.bottom, stroke: '#9aa1ab' }),
  );
  const yLabel = plot.unit ? `${plot.id} [${plot.unit}]` : plot.id;
  root.appendChild(
    svg(
      'text',
      { x: 14, y: margin.top + plotHeight / 2, transform: `rotate(-90 14 ${margin.top + plotHeight / 2})`, 'text-anchor': 'middle', class: 'axis-label' },
      yLabel,
    ),
  );

  plot.groups.forEach((group, i) => {
    const cx = margin.left + slot * (i + 0.5);
    // A rule between groups of different sublabels (maps).
    if (i > 0 && group.sublabel !== plot.groups[i - 1].sublabel) {
      const x = margin.left + slot * i;
      root.appendChild(svg('line', { x1: x, x2: x, y1: margin.top, y2: height - margin.bottom + 30, stroke: '#c4c9d0', 'stroke-dasharray': '3 3' }));
    }
    const label = svg('text', { x: cx, y: height - margin.bottom + 16, 'text-anchor': 'middle', class: 'group-label' });
    label.appendChild(svg('tspan', { x: cx, dy: 0, fill: group.color }, group.label));
    if (group.sublabel) label.appendChild(svg('tspan', { x: cx, dy: 14 }, group.sublabel));
    root.appendChild(label);
    const s = stats[i];
    if (!s) {
      root.appendChild(svg('text', { x: cx, y: margin.top + plotHeight / 2, 'text-anchor': 'middle', class: 'tick' }, '-'));
      return;
    }
    const half = slot * 0.3;
    const g = svg('g', { class: 'group' });
    g.appendChild(svg('title', {}, `${group.label} ${group.sublabel || ''}: n ${s.n}, median ${s.median}, quartiles ${s.q1} to ${s.q3}`));
    // Whiskers and their caps.
    for (const [from, to] of [[s.q1, s.low], [s.q3, s.high]]) {
      g.appendChild(svg('line', { x1: cx, x2: cx, y1: y(from), y2: y(to), stroke: group.color, 'stroke-width': 1.5 }));
      g.appendChild(svg('line', { x1: cx - half / 2, x2: cx + half / 2, y1: y(to), y2: y(to), stroke: group.color, 'stroke-width': 1.5 }));
    }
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
    g.appendChild(
      svg('line', { class: 'median', x1: cx - half, x2: cx + half, y1: y(s.median), y2: y(s.median), stroke: group.color, 'stroke-width': 3 }),
    );
    for (const v of s.outliers) {
      g.appendChild(svg('circle', { cx, cy: y(v), r: 2.5, fill: 'none', stroke: group.color }));
    }
    root.appendChild(g);
  });
  return root;
}
