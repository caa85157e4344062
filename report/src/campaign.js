// Draws a marsupial campaign report from the JSON blob embedded in report.html (schema:
// docs/campaigns.md): success rates, box plots of the figures and the failures.
import { drawBoxPlot } from './box_plot.js';
import { addStyle, element, runPage, table } from './dom.js';
import reportCss from './style.css';

const kPalette = [
  '#1f77b4',
  '#d62728',
  '#2ca02c',
  '#9467bd',
  '#ff7f0e',
  '#17becf',
  '#8c564b',
  '#e377c2',
];

// What the page exposes for tests and scripts: the drawn plots by figure name, and any failure.
const state = { ready: false, error: null, plots: {} };
window.marsupialReport = state;

function section(id, title) {
  const node = element('section', { id });
  node.appendChild(element('h2', { text: title }));
  return node;
}

function main() {
  addStyle(reportCss);
  const data = JSON.parse(document.getElementById('marsupial-data').textContent);
  const root = document.getElementById('app');
  root.appendChild(element('h1', { text: data.title || 'marsupial campaign' }));
  if (data.subtitle) root.appendChild(element('p', { class: 'subtitle', text: data.subtitle }));
  const counts = (data.counts || []).map((c) => `${c.count} ${c.status}`).join(', ');
  const failed = (data.failures && data.failures.rows.length) || 0;
  root.appendChild(
    element('p', { class: failed ? 'status failed' : 'status ok', text: `${counts}; ${failed} failures` }),
  );
  for (const note of data.notes || []) root.appendChild(element('p', { class: 'note', text: note }));

  const rates = section('rates', 'Solved and validated, per map and configuration');
  const ratesTable = { class: 'metrics rates', id: 'rates-table' };
  rates.appendChild(table(data.rates.columns, data.rates.rows, ratesTable));
  root.appendChild(rates);

  const colors = {};
  (data.configurations || []).forEach((name, i) => {
    colors[name] = kPalette[i % kPalette.length];
  });
  const plots = section('plots', 'Distributions');
  const note =
    'Per configuration over all maps, then per map: boxes from the first to the third quartile, ' +
    'the median, whiskers to the furthest value within 1.5 interquartile ranges, dots beyond. ' +
    "Tasks without the figure (not solved, not flown) are left out; n is in each box's tooltip.";
  plots.appendChild(element('p', { class: 'note', text: note }));
  const grid = element('div', { class: 'plots' });
  plots.appendChild(grid);
  for (const plot of data.plots || []) {
    const box = element('div', { class: 'plot' });
    box.appendChild(element('h3', { text: `${plot.id}: ${plot.title}` }));
    const groups = plot.groups.map((group) => ({
      label: group.configuration,
      sublabel: group.pooled ? 'all maps' : group.map,
      color: colors[group.configuration] || '#444444',
      values: group.values,
    }));
    const drawn = drawBoxPlot({ id: plot.id, unit: plot.unit, groups });
    box.appendChild(element('div', { class: 'plot-scroll' }, [drawn]));
    grid.appendChild(box);
    state.plots[plot.id] = drawn;
  }
  root.appendChild(plots);

  const failures = section('failures', `Failures (${failed})`);
  if (failed) {
    failures.appendChild(
      table(data.failures.columns, data.failures.rows, { class: 'metrics failures', id: 'failures-table' }),
    );
  } else {
    failures.appendChild(element('p', { class: 'note', text: 'Every task was solved or validated.' }));
  }
  root.appendChild(failures);
  state.ready = true;
}

runPage(main, state, 'marsupial campaign report:');
