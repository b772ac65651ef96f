// Drives the page of `sda view` in Debian's headless Chromium (playwright-core): it loads from
// a file:// URL with no console error, draws a non-blank canvas, holds the report's objects, and
// playing it advances time and moves the active object once the gripper has it.
// usage: node view_test.mjs PAGE.html REPORT.json SCREENSHOT.png
import {createRequire} from 'node:module';
import {readFileSync} from 'node:fs';
import {pathToFileURL} from 'node:url';
import path from 'node:path';

const require = createRequire(path.resolve(process.env.SDA_WEB_DIR, "package.json"));
const {chromium} = require('playwright-core');
const [page_file, report_file, screenshot] = process.argv.slice(2);
const report = JSON.parse(readFileSync(report_file, 'utf8'));
let failures = 0;
const check = (name, ok, detail = '') => {
  console.log((ok ? 'ok   ' : 'FAIL ') + name + (ok || !detail ? '' : ': ' + detail));
  if (!ok) failures += 1;
};

const browser = await chromium.launch({
  executablePath: process.env.SDA_CHROMIUM || '/usr/bin/chromium',
  // As root in a sandbox, with the machine's network closed: nothing may try to reach out.
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
         '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
try {
  const page = await browser.newPage({viewport: {width: 1200, height: 800}});
  const errors = [], requests = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('request', (r) => { if (!r.url().startsWith('file:')) requests.push(r.url()); });
  await page.goto(pathToFileURL(path.resolve(page_file)).href);
  await page.waitForFunction(() => window.sdaViewerReady === true, null, {timeout: 20000});
  await page.waitForTimeout(300);

  check('no console error', errors.length === 0, errors.join(' | '));
  check('nothing fetched from the network', requests.length === 0, requests.join(' '));

  // Non-blank: the WebGL canvas, copied to a 2-D canvas, has many distinct colours.
  const colours = await page.evaluate(() => {
    const gl = document.getElementById('view');
    const c = document.createElement('canvas');
    c.width = gl.width; c.height = gl.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(gl, 0, 0);
    const data = ctx.getImageData(0, 0, c.width, c.height).data;
    const seen = new Set();
    for (let i = 0; i < data.length; i += 4 * 97) seen.add((data[i] << 16) | (data[i + 1] << 8) | data[i + 2]);
    return seen.size;
  });
  check('canvas is not blank', colours > 20, colours + ' distinct colours');
  await page.screenshot({path: screenshot});

  const names = (await page.evaluate(() => window.sdaViewer.objectNames())).sort();
  const expected = report.scene.objects.map((o) => o.name).sort();
  check("the page's scene holds the report's objects", JSON.stringify(names) === JSON.stringify(expected), names + ' vs ' + expected);
  const nodes = await page.evaluate(() => window.sdaViewer.treeNodes());
  check('the tree shows every node of the report', nodes === report.tree.length + 1, nodes + ' circles, ' + report.tree.length + ' nodes + root');

  const active = await page.evaluate(() => window.sdaViewer.activeObject());
  const before = await page.evaluate((n) => window.sdaViewer.position(n), active);
  const grasp = await page.evaluate(() => window.sdaViewer.grasp_time());
  await page.click('#play');
  await page.waitForFunction((g) => window.sdaViewer.time() > g + 0.5 || window.sdaViewer.step() > 0, grasp, {timeout: 20000});
  const after = await page.evaluate((n) => window.sdaViewer.position(n), active);
  const moved = Math.hypot(after[0] - before[0], after[1] - before[1], after[2] - before[2]);
  check('play advances time', (await page.evaluate(() => window.sdaViewer.time())) > 0 || (await page.evaluate(() => window.sdaViewer.step())) > 0);
  check('play moves the active object', moved > 0.005, active + ' moved ' + moved.toFixed(4) + ' m');
  check('still no console error', errors.length === 0, errors.join(' | '));

  // A plan of a pile no order empties shows what can be taken out, and why the rest cannot be.
  if (!report.ranked.length && report.partial) {
    const option = await page.evaluate(() => document.querySelector('#sequence option').textContent);
    check('the partial plan is the sequence shown', option.startsWith('the most that can be taken out: '), option);
    const left = await page.evaluate(() => Array.from(document.querySelectorAll('#steps li.left')).map((li) => li.textContent));
    check('every object left is listed with its reason', left.length === report.partial.left.length &&
          left.every((t, i) => t.startsWith(report.partial.left[i].object + ' left: ' + report.partial.left[i].status)), left.join(' | '));
  }
  // A step that lets objects fall out names them, and they are gone from the steps after it.
  const sequence = report.ranked.length ? report.ranked[0] : report.partial;
  const falls = sequence ? sequence.steps.findIndex((st) => st.dropped && st.dropped.length) : -1;
  if (falls >= 0) {
    const text = await page.evaluate((i) => document.querySelectorAll('#steps li')[i].textContent, falls);
    const name = sequence.steps[falls].dropped[0].object;
    check('a fall is named in its step', text.includes('; ' + name + ' fell out ('), text);
    if (falls + 1 < sequence.steps.length) {
      await page.evaluate((i) => document.querySelectorAll('#steps li')[i].click(), falls + 1);
      check('what fell out is gone from the next step', !(await page.evaluate((n) => window.sdaViewer.visible(n), name)), name);
    }
  }
} finally {
  await browser.close();
}
process.exit(failures ? 1 : 0);
