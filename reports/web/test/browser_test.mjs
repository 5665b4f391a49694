// Opens a quadcert report (index.html) in real headless Chromium, as a reader would, and checks:
//  - no console error, no page error, no request other than the page itself and data: URIs;
//  - every plot drew: each .plot holds a uPlot canvas with non-background pixels;
//  - every KaTeX condition was typeset;
//  - each certificate table has one row per check of its certificate*.json (or, in a reproduce
//    directory, the page says "not run" when there is none), and the claims table one row per
//    claim of summary.json (reproduce);
//  - a margins.json (any command) gives one table row per margin, one scan plot per margin and,
//    with motors, six projections of the attainable moment set; a roa.json one plot per slice.
// Works for the run directory of any command (its run.json says which).
// Saves a full-page PNG screenshot.
//
//   node browser_test.mjs RUN_DIR SCREENSHOT.png
// Exit 0 when every check passes; prints "N passed, N failed".
import fs from 'node:fs';
import path from 'node:path';
import { chromium } from 'playwright-core';

const [runDir, shot] = process.argv.slice(2);
if (!runDir || !shot) {
  console.error('usage: node browser_test.mjs RUN_DIR SCREENSHOT.png');
  process.exit(2);
}
const page_path = path.resolve(runDir, 'index.html');
const readJson = (f) => (fs.existsSync(path.join(runDir, f)) ? JSON.parse(fs.readFileSync(path.join(runDir, f), 'utf8')) : null);
const summary = readJson('summary.json');
const reproduce = !!(summary && summary.runs);  // the paper's figures, claims and "not run" notes
const margins = readJson('margins.json');
const roa = readJson('roa.json');
const certFiles = fs.readdirSync(runDir).filter((f) => /^certificate.*\.json$/.test(f)).sort();

let passed = 0, failed = 0;
function check(ok, what) {
  if (ok) { passed++; console.log(`ok   ${what}`); } else { failed++; console.log(`FAIL ${what}`); }
}

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync'],  // playwright adds a fresh temporary profile
});
try {
  const context = await browser.newContext({ viewport: { width: 1400, height: 900 }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const errors = [];
  const requests = [];
  page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') errors.push(`console.${m.type()}: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('request', (r) => requests.push(r.url()));
  page.on('requestfailed', (r) => errors.push(`requestfailed: ${r.url()}`));
  await page.goto(`file://${page_path}`, { waitUntil: 'load' });
  await page.waitForFunction(() => document.body.classList.contains('ready'), null, { timeout: 30000 }).catch(() => {});
  await page.waitForTimeout(300);

  check(await page.evaluate(() => document.body.classList.contains('ready')), 'the report script ran to the end');
  check(errors.length === 0, `no console/page errors${errors.length ? ': ' + errors.slice(0, 5).join(' | ') : ''}`);
  const foreign = requests.filter((u) => u !== `file://${page_path}` && !u.startsWith('data:'));
  check(foreign.length === 0, `no request besides the page itself${foreign.length ? ': ' + foreign.slice(0, 5).join(', ') : ''}`);

  // Every plot: a canvas with pixels that differ from the first one (the background).
  const plots = await page.evaluate(() => [...document.querySelectorAll('.plot')].map((el) => {
    const c = el.querySelector('canvas');
    if (!c || c.width === 0 || c.height === 0) return { id: el.dataset.panel, ok: false, why: 'no canvas' };
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let ink = 0;
    for (let i = 3; i < d.length; i += 4) if (d[i] !== 0) ink++;
    return { id: el.dataset.panel, ok: ink > 500, why: `${ink} painted pixels`, rows: Number(el.dataset.drawn || 0),
      min: Number(el.dataset.minPoints || 100) };
  }));
  if (reproduce) check(plots.length >= 25, `the page has the paper's figure panels (${plots.length} plots)`);
  // Time series have >= 100 points; a few panels (knots of the worst disturbance, Ipopt's
  // iterations) are short by nature and say so in data-min-points.
  for (const p of plots) check(p.ok && p.rows >= p.min, `plot ${p.id} drew (${p.why}, ${p.rows} points, at least ${p.min})`);

  const tex = await page.evaluate(() => {
    const all = [...document.querySelectorAll('.tex')];
    return { n: all.length, typeset: all.filter((e) => e.querySelector('.katex')).length,
      errors: all.filter((e) => e.querySelector('.katex-error')).map((e) => e.getAttribute('data-tex')) };
  });
  check(tex.n === tex.typeset, `every condition typeset by KaTeX (${tex.typeset}/${tex.n})`);
  check(tex.errors.length === 0, `no KaTeX parse error${tex.errors.length ? ': ' + tex.errors.slice(0, 3).join(' | ') : ''}`);

  const certRows = await page.evaluate(() => [...document.querySelectorAll('#certificate .cert')].map((c) => ({
    file: c.dataset.file, rows: c.querySelectorAll('table.certificate tbody tr').length })));
  if (certFiles.length === 0 && reproduce) {
    check(await page.locator('#certificate-not-run').count() === 1, 'no certificate*.json: the page says "not run"');
  } else if (certFiles.length > 0) {
    check(certRows.length === certFiles.length, `one certificate table per certificate*.json (${certRows.length}/${certFiles.length})`);
    for (const f of certFiles) {
      const checks = JSON.parse(fs.readFileSync(path.join(runDir, f), 'utf8')).checks;
      const t = certRows.find((c) => c.file === f);
      check(t && t.rows === checks.length, `${f}: one row per check (${t ? t.rows : 0}/${checks.length})`);
    }
  }
  if (reproduce) {
    const claimRows = await page.locator('table.claims tbody tr').count();
    check(claimRows === summary.claims.length && claimRows > 0, `one claims row per claim (${claimRows}/${summary.claims.length})`);
  }
  const wcPresent = fs.existsSync(path.join(runDir, 'worst_case.json'));
  if (reproduce || wcPresent)
    check((await page.locator('#worst-case-not-run').count()) === (wcPresent ? 0 : 1),
      `worst-case section ${wcPresent ? 'shown' : 'says "not run"'}`);
  if (margins) {
    const rows = await page.locator('#margins table.margins tbody tr').count();
    check(rows === margins.margins.length, `one margins row per margin (${rows}/${margins.margins.length})`);
    const scans = await page.locator('#fig-margin-scans .plot canvas').count();
    check(scans === margins.margins.length, `one scan plot per margin drawn (${scans})`);
    if (margins.motors) {
      const proj = await page.locator('#margins figure.projection svg polygon.attainable').count();
      check(proj === 6, `attainable moment set: 6 projections (${proj})`);
      check(await page.locator('#fig-torque-distance .plot canvas').count() === 1, 'torque-distance plot drawn');
    }
  }
  if (roa) {
    const slices = await page.locator('#roa figure.roa-slice svg').count();
    check(slices === roa.slices.length, `one ROA slice plot per slice (${slices}/${roa.slices.length})`);
  }
  if (wcPresent) {
    const wcPlots = await page.locator('#fig-worst .plot canvas').count();
    check(wcPlots >= 3, `worst-case figure: disturbance, rate, error (and Ipopt progress) drawn (${wcPlots} canvases)`);
  }
  // The page fits the window: nothing forces a horizontal scroll bar on the whole page.
  const widths = await page.evaluate(() => [document.documentElement.scrollWidth, window.innerWidth]);
  check(widths[0] <= widths[1], `no horizontal page overflow (page ${widths[0]} px, window ${widths[1]} px)`);

  // Interaction: hovering a plot shows values in its legend.
  const first = page.locator('.plot .u-over').first();
  const hasPlots = plots.length > 0;  // a certificate or ROA page may have none
  if (hasPlots) await first.scrollIntoViewIfNeeded();
  const box = hasPlots ? await first.boundingBox() : null;
  if (!hasPlots) {
    check(true, 'no uPlot panel on this page: nothing to hover');
  } else if (box) {
    await page.mouse.move(box.x + box.width * 0.3, box.y + box.height * 0.5);
    const legend = await page.locator('.plot').first().locator('.u-legend .u-value').allInnerTexts();
    check(legend.some((v) => /\d/.test(v)), `hovering shows values (${legend.slice(0, 3).join(', ')})`);
  } else {
    check(false, 'the first plot has a hover area');
  }

  await page.screenshot({ path: shot, fullPage: true });
  check(fs.statSync(shot).size > 10000, `screenshot saved: ${shot}`);
} finally {
  await browser.close();
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
