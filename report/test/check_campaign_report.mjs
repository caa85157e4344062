// Opens a campaign's report.html in headless Chromium and checks it against the campaign's
// results.csv, computed here independently: no console error or network request; one rates row per
// map and configuration (and per configuration over all maps) with its solved and validated
// counts; per figure one drawn box per group with values, with that group's count and median; a
// failure table with one row per task that is neither solved nor validated. Saves a screenshot.
// Usage: node check_campaign_report.mjs REPORT.html RESULTS.csv SCREENSHOT.png --plots id,id,...
import fs from 'node:fs';
import process from 'node:process';

import { withReport } from './browser.mjs';

function parseArguments(argv) {
  const options = { plots: [], positional: [] };
  for (let i = 0; i < argv.length; ++i) {
    if (argv[i] === '--plots') options.plots = argv[++i].split(',').filter(Boolean);
    else options.positional.push(argv[i]);
  }
  if (options.positional.length !== 3) {
    throw new Error('usage: check_campaign_report.mjs REPORT.html RESULTS.csv SCREENSHOT.png --plots ids');
  }
  [options.report, options.csv, options.screenshot] = options.positional;
  return options;
}

// RFC 4180 rows without embedded line breaks (results.csv writes none).
function parseCsv(text) {
  const split = (line) => {
    const fields = [''];
    let quoted = false;
    for (let i = 0; i < line.length; ++i) {
      const c = line[i];
      if (quoted && c === '"' && line[i + 1] === '"') {
        fields[fields.length - 1] += '"';
        ++i;
      } else if (c === '"') quoted = !quoted;
      else if (c === ',' && !quoted) fields.push('');
      else if (c !== '\r') fields[fields.length - 1] += c;
    }
    return fields;
  };
  const lines = text.split('\n').filter((line) => line.length > 0);
  const header = split(lines[0]);
  return lines.slice(1).map((line) => Object.fromEntries(split(line).map((v, i) => [header[i], v])));
}

function median(values) {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = (sorted.length - 1) / 2;
  return (sorted[Math.floor(mid)] + sorted[Math.ceil(mid)]) / 2;
}

function close(a, b) {
  return Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(b));
}

function unique(values) {
  return [...new Set(values)];
}

// What the page must show, from the CSV alone.
function expectations(rows, plots) {
  const maps = unique(rows.map((r) => r.map));
  const configurations = unique(rows.map((r) => r.configuration));
  const groups = [];
  for (const map of maps) {
    for (const configuration of configurations) {
      const tasks = rows.filter((r) => r.map === map && r.configuration === configuration);
      if (tasks.length) groups.push({ map, configuration, tasks });
    }
  }
  if (maps.length > 1) {
    for (const configuration of configurations) {
      const tasks = rows.filter((r) => r.configuration === configuration);
      groups.push({ map: 'all maps', configuration, tasks });
    }
  }
  const rates = groups.map((g) => ({
    key: `${g.map}/${g.configuration}`,
    tasks: g.tasks.length,
    solved: g.tasks.filter((r) => r.solved === '1').length,
    validated: g.tasks.filter((r) => r.status === 'validated').length,
  }));
  const boxes = {};
  for (const id of plots) {
    boxes[id] = {};
    for (const g of groups) {
      const values = g.tasks.filter((r) => r[id] !== '' && r[id] !== undefined).map((r) => Number(r[id]));
      if (values.length) {
        boxes[id][`${g.configuration}/${g.map}`] = { n: values.length, median: median(values) };
      }
    }
  }
  const failures = rows.filter((r) => r.status !== 'solved' && r.status !== 'validated').map((r) => r.key);
  return { rates, boxes, failures };
}

// Runs in the page: the rates and failure tables' cells, and per plot its boxes and the coloured
// pixels of the SVG drawn into a canvas (axes, grid and labels are grey or black).
async function measurePage() {
  const report = window.marsupialReport;
  const cells = (id) =>
    [...document.querySelectorAll(`#${id} tbody tr`)].map((tr) =>
      [...tr.children].map((td) => td.textContent),
    );
  const colouredPixels = async (svgNode) => {
    const image = new Image();
    const text = new XMLSerializer().serializeToString(svgNode);
    image.src = `data:image/svg+xml;charset=utf-8,${encodeURIComponent(text)}`;
    await image.decode();
    const canvas = document.createElement('canvas');
    canvas.width = image.width;
    canvas.height = image.height;
    const ctx = canvas.getContext('2d');
    ctx.drawImage(image, 0, 0);
    const pixels = ctx.getImageData(0, 0, canvas.width, canvas.height).data;
    let drawn = 0;
    for (let i = 0; i < pixels.length; i += 4) {
      const [r, g, b, a] = [pixels[i], pixels[i + 1], pixels[i + 2], pixels[i + 3]];
      if (a > 0 && Math.max(r, g, b) - Math.min(r, g, b) > 60) ++drawn;
    }
    return drawn;
  };
  const plots = {};
  for (const [id, svgNode] of Object.entries(report.plots || {})) {
    const boxes = [...svgNode.querySelectorAll('rect.box')].map((rect) => ({
      group: rect.getAttribute('data-group'),
      n: Number(rect.getAttribute('data-n')),
      median: Number(rect.getAttribute('data-median')),
      width: rect.getBBox().width,
    }));
    plots[id] = { boxes, drawn: await colouredPixels(svgNode) };
  }
  return {
    error: report.error,
    rates: cells('rates-table'),
    failures: cells('failures-table'),
    plots,
  };
}

function compare(measured, expected, problems) {
  // Rates: map, configuration, tasks, solved, solved %, flown, validated, validated %, failures.
  if (measured.rates.length !== expected.rates.length) {
    const [got, want] = [measured.rates.length, expected.rates.length];
    problems.push(`rates table has ${got} rows, results.csv gives ${want}`);
  }
  for (const want of expected.rates) {
    const row = measured.rates.find((r) => `${r[0]}/${r[1]}` === want.key);
    if (!row) problems.push(`rates table lacks ${want.key}`);
    else if (
      Number(row[2]) !== want.tasks ||
      Number(row[3]) !== want.solved ||
      Number(row[6]) !== want.validated
    ) {
      problems.push(`rates of ${want.key}: ${row.join(' | ')}; results.csv gives ${JSON.stringify(want)}`);
    }
  }
  for (const [id, groups] of Object.entries(expected.boxes)) {
    const plot = measured.plots[id];
    const want = Object.keys(groups).length;
    if (!plot) {
      if (want > 0) problems.push(`plot ${id} missing (results.csv has ${want} groups with values)`);
      continue;
    }
    if (plot.boxes.length !== want) {
      problems.push(`plot ${id} has ${plot.boxes.length} boxes, results.csv gives ${want}`);
    }
    if (plot.drawn < 50 * want) {
      problems.push(`plot ${id} blank (${plot.drawn} coloured pixels for ${want} boxes)`);
    }
    for (const box of plot.boxes) {
      const group = groups[box.group];
      if (!group) problems.push(`plot ${id}: box ${box.group} has no values in results.csv`);
      else if (box.n !== group.n || !close(box.median, group.median)) {
        const csv = `n ${group.n}, median ${group.median}`;
        problems.push(`plot ${id}, ${box.group}: n ${box.n}, median ${box.median}; results.csv: ${csv}`);
      } else if (!(box.width > 0)) problems.push(`plot ${id}, ${box.group}: box of width ${box.width}`);
    }
  }
  if (measured.failures.length !== expected.failures.length) {
    const [got, want] = [measured.failures.length, expected.failures.length];
    problems.push(`failure table has ${got} rows, results.csv has ${want} failures`);
  }
  const listed = new Set(measured.failures.map((row) => row[1]));
  for (const key of expected.failures) {
    if (!listed.has(key)) problems.push(`failure table lacks ${key}`);
  }
}

async function main() {
  const options = parseArguments(process.argv.slice(2));
  const expected = expectations(parseCsv(fs.readFileSync(options.csv, 'utf8')), options.plots);
  const problems = [];
  const started = Date.now();
  const measured = await withReport(options.report, problems, async (page) => {
    const result = await page.evaluate(measurePage);
    await page.screenshot({ path: options.screenshot, fullPage: true });
    return result;
  });
  if (measured.error) problems.push(`report failed: ${measured.error}`);
  compare(measured, expected, problems);
  const boxes = Object.fromEntries(Object.entries(measured.plots).map(([id, p]) => [id, p.boxes.length]));
  console.log(
    JSON.stringify(
      {
        seconds: (Date.now() - started) / 1000,
        rates: measured.rates.length,
        failures: measured.failures.length,
        boxes,
        problems,
      },
      null,
      1,
    ),
  );
  if (problems.length) {
    for (const problem of problems) console.error(`check_campaign_report: ${problem}`);
    process.exit(1);
  }
}

main().catch((error) => {
  console.error(`check_campaign_report: ${error.message}`);
  process.exit(1);
});
