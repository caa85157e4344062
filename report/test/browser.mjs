// Opens a report.html in headless Chromium (Debian's /usr/bin/chromium through puppeteer-core), with
// every network request refused and every console or page error recorded as a problem.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import process from 'node:process';
import { pathToFileURL } from 'node:url';

import puppeteer from 'puppeteer-core';

// Calls `inspect(page)` once the report has set window.marsupialReport.ready or .error; returns
// its result. `problems` collects console errors, page errors and network requests.
export async function withReport(report, problems, inspect) {
  const executablePath = process.env.MARSUPIAL_CHROMIUM || '/usr/bin/chromium';
  if (!fs.existsSync(executablePath)) throw new Error(`${executablePath} not found: run scripts/setup`);
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'marsupial-chromium-'));
  const browser = await puppeteer.launch({
    executablePath,
    headless: true,
    userDataDir: profile,
    args: [
      '--headless',
      '--no-sandbox',
      '--disable-gpu',
      '--enable-unsafe-swiftshader',
      '--disable-background-networking',
      '--disable-component-update',
      '--disable-sync',
      '--no-first-run',
    ],
  });
  try {
    const page = await browser.newPage();
    await page.setViewport({ width: 1400, height: 1000 });
    page.on('console', (message) => {
      if (message.type() === 'error') problems.push(`console error: ${message.text()}`);
    });
    page.on('pageerror', (error) => problems.push(`page error: ${error.message}`));
    await page.setRequestInterception(true);
    page.on('request', (request) => {
      const url = request.url();
      if (url.startsWith('file:') || url.startsWith('data:') || url.startsWith('blob:')) {
        request.continue();
      } else {
        problems.push(`network request: ${url}`);
        request.abort();
      }
    });
    await page.goto(pathToFileURL(path.resolve(report)).href, { waitUntil: 'load' });
    await page.waitForFunction(
      () => window.marsupialReport && (window.marsupialReport.ready || window.marsupialReport.error),
      { timeout: 120000 },
    );
    return await inspect(page);
  } finally {
    await browser.close();
    fs.rmSync(profile, { recursive: true, force: true });
  }
}
