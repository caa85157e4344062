// Opens a report.html in headless Chromium and checks that it draws: no console error, no network
// request, the 3D and top views and every graph not blank; saves a screenshot.
// Usage: node check_report.mjs REPORT.html SCREENSHOT.png [--graphs id,id,...] [--views id,id,...]
import process from 'node:process';

import { withReport } from './browser.mjs';

function parseArguments(argv) {
  const options = { graphs: [], views: ['view3d', 'viewtop'], positional: [] };
  for (let i = 0; i < argv.length; ++i) {
    if (argv[i] === '--graphs') options.graphs = argv[++i].split(',').filter(Boolean);
    else if (argv[i] === '--views') options.views = argv[++i].split(',').filter(Boolean);
    else options.positional.push(argv[i]);
  }
  if (options.positional.length !== 2) {
    throw new Error('usage: check_report.mjs REPORT.html SCREENSHOT.png [--graphs ids] [--views ids]');
  }
  [options.report, options.screenshot] = options.positional;
  return options;
}

// Runs in the page: counts the pixels of each canvas that carry drawing. A view counts pixels that
// differ from its background (top-left corner); a graph counts coloured pixels (axes and grid are
// grey), so an empty plot with axes still counts as blank.
function measureCanvases() {
  const report = window.marsupialReport;
  const count = (canvas, colouredOnly) => {
    const scratch = document.createElement('canvas');
    scratch.width = canvas.width;
    scratch.height = canvas.height;
    const ctx = scratch.getContext('2d');
    ctx.drawImage(canvas, 0, 0);
    const pixels = ctx.getImageData(0, 0, scratch.width, scratch.height).data;
    const [r0, g0, b0] = [pixels[0], pixels[1], pixels[2]];
    let drawn = 0;
    for (let i = 0; i < pixels.length; i += 4) {
      const [r, g, b, a] = [pixels[i], pixels[i + 1], pixels[i + 2], pixels[i + 3]];
      if (colouredOnly) {
        if (a > 0 && Math.max(r, g, b) - Math.min(r, g, b) > 60) ++drawn;
      } else if (Math.abs(r - r0) + Math.abs(g - g0) + Math.abs(b - b0) > 24) {
        ++drawn;
      }
    }
    return { width: canvas.width, height: canvas.height, drawn };
  };
  const views = {};
  for (const [id, canvas] of Object.entries(report.views)) views[id] = count(canvas, false);
  const graphs = {};
  for (const [id, canvas] of Object.entries(report.graphs)) graphs[id] = count(canvas, true);
  return { error: report.error, views, graphs, tables: document.querySelectorAll('table.metrics').length };
}

async function main() {
  const options = parseArguments(process.argv.slice(2));
  const problems = [];
  const started = Date.now();
  const measured = await withReport(options.report, problems, async (page) => {
    const result = await page.evaluate(measureCanvases);
    await page.screenshot({ path: options.screenshot, fullPage: true });
    return result;
  });
  measured.seconds = (Date.now() - started) / 1000;

  if (measured.error) problems.push(`report failed: ${measured.error}`);
  for (const id of options.views) {
    const view = measured.views[id];
    if (!view) problems.push(`view ${id} missing`);
    else if (view.drawn < 500) problems.push(`view ${id} blank (${view.drawn} pixels drawn)`);
  }
  for (const id of options.graphs) {
    const graph = measured.graphs[id];
    if (!graph) problems.push(`graph ${id} missing`);
    else if (graph.drawn < 100) problems.push(`graph ${id} blank (${graph.drawn} coloured pixels)`);
  }
  if (measured.tables < 1) problems.push('no metrics table');
  console.log(JSON.stringify({ ...measured, screenshot: options.screenshot, problems }, null, 1));
  if (problems.length) {
    for (const problem of problems) console.error(`check_report: ${problem}`);
    process.exit(1);
  }
}

main().catch((error) => {
  console.error(`check_report: ${error.message}`);
  process.exit(1);
});
