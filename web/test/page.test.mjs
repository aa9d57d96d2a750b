// Browser test of web/dist/index.html, opened from disk in Debian's Chromium (headless) and
// driven by playwright-core: loads without a console error, drags a point and sees the samples
// move, switches rule and method, runs the limits rule, plays frames, shows library errors in the page, adds and
// removes points, downloads CSV and SVG, takes an SVG path, and saves a screenshot.
// Where SPLINEPACE_CLI names the native command, the page's samples are compared with it.
// Usage: node --test page.test.mjs   (SPLINEPACE_SCREENSHOT=FILE to choose the screenshot)
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, '../..');
const pageUrl = pathToFileURL(path.join(root, 'web/dist/index.html')).href;
const screenshot = process.env.SPLINEPACE_SCREENSHOT || path.join(root, 'build/web/page.png');
const nativeCli = process.env.SPLINEPACE_CLI || '';

let browser, context, page;
const problems = [];  // console errors and uncaught exceptions of the page

before(async () => {
  browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    // The machine has no network: without these flags Chromium keeps trying to reach Google.
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync', '--disable-default-apps'],
  });
  context = await browser.newContext({ viewport: { width: 1280, height: 1000 }, acceptDownloads: true });
  page = await context.newPage();
  page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') problems.push(`console ${m.type()}: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  await page.goto(pageUrl);
  await page.evaluate(() => window.splinepacePage.ready.then(() => true));
});

after(async () => { if (browser) await browser.close(); });

const samples = () => page.evaluate(() => window.splinepacePage.state.run ? window.splinepacePage.state.run.samples : []);
const updates = () => page.evaluate(() => window.splinepacePage.state.updates);
const errorText = () => page.evaluate(() => document.getElementById('error').hidden ? '' : document.getElementById('error').textContent);
async function settled(count) {
  await page.waitForFunction((n) => window.splinepacePage.state.updates > n, count, { polling: 20 });
}
async function choose(id, value) {
  const n = await updates();
  await page.selectOption(`#${id}`, value);
  await settled(n);
}
async function fill(id, value) {
  const n = await updates();
  await page.fill(`#${id}`, value);
  await settled(n);
}
/** Every number the drawing carries is finite: no NaN reaches an attribute. */
async function drawingIsFinite() {
  return page.evaluate(() => {
    for (const e of document.querySelectorAll('#drawing *')) {
      for (const a of ['cx', 'cy', 'x', 'y', 'x1', 'y1', 'x2', 'y2', 'd', 'points']) {
        const v = e.getAttribute(a);
        if (v && /NaN|Infinity/.test(v)) return false;
      }
    }
    return true;
  });
}

test('loads the figure-eight with no console error', async () => {
  assert.deepEqual(problems, []);
  assert.equal(await errorText(), '');
  const s = await samples();
  assert.equal(s.length, 41);
  assert.equal(await page.locator('#sample-layer circle').count(), 41);
  assert.equal(await page.locator('#point-layer .point').count(), 20);
  assert.ok((await page.getAttribute('#curve-path', 'd')).length > 1000);
  // Uniform and exact: equal steps of the length, to rounding.
  const L = s[s.length - 1].s;
  for (let k = 1; k < s.length; ++k) assert.ok(Math.abs(s[k].s - s[k - 1].s - L / 40) < 1e-9 * L);
  assert.ok(await drawingIsFinite());
});

test('dragging a data point moves the samples', async () => {
  const beforeSamples = await samples();
  const before = await page.evaluate(() => ({ ...window.splinepacePage.state.points[4], scale: window.splinepacePage.state.view.scale }));
  const point = page.locator('#point-layer .point[data-index="4"]');
  const box = await point.boundingBox();
  const n = await updates();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 30, box.y + box.height / 2 - 40, { steps: 5 });
  await page.mouse.up();
  await settled(n);
  const after = await samples();
  assert.equal(after.length, beforeSamples.length);
  const moved = after.filter((s, i) => Math.hypot(s.x - beforeSamples[i].x, s.y - beforeSamples[i].y) > 1e-6).length;
  assert.ok(moved > 10, `only ${moved} samples moved`);
  // 30 px right and 40 px up on the screen; the drawing's y axis points up.
  const p = await page.evaluate(() => window.splinepacePage.state.points[4]);
  assert.ok(Math.abs(p.x - before.x - 30 / before.scale) < 2 / before.scale, `x ${before.x} -> ${p.x}`);
  assert.ok(Math.abs(p.y - before.y - 40 / before.scale) < 2 / before.scale, `y ${before.y} -> ${p.y}`);
  assert.equal(await page.locator('#point-layer .point').count(), 20);
  assert.equal(await errorText(), '');
});

test('switching rule and method recomputes', async () => {
  await choose('rule', 'curvature');
  let s = await page.evaluate(() => window.splinepacePage.state.run.summary);
  assert.equal(s.rule.name, 'curvature');
  await choose('method', 'paper');
  s = await page.evaluate(() => window.splinepacePage.state.run.summary);
  assert.equal(s.method, 'paper');
  // The error plot shows the paper's spacing error.
  assert.equal(await page.locator('#error-plot polyline').count(), 1);
  await choose('method', 'fast');
  s = await page.evaluate(() => window.splinepacePage.state.run.summary);
  assert.equal(s.method, 'fast');
  await choose('rule', 'speed');
  await fill('speed-expr', '1 + s');
  s = await page.evaluate(() => window.splinepacePage.state.run.summary);
  assert.equal(s.rule.name, 'speed');
  const speeds = (await samples()).map((x) => x.speed);
  assert.ok(speeds[speeds.length - 1] > 1.8 * speeds[0], 'speed 1 + s doubles along the path');
  await choose('rule', 'ease');
  await choose('method', 'exact');
  assert.equal(await errorText(), '');
  assert.equal(await page.locator('#speed-plot polyline').count(), 1);
});

test('the limits rule: its fields, the time it finds, the speed under the limit curve', async () => {
  try {
    await choose('rule', 'limits');
    assert.equal(await page.locator('#count').isHidden(), true, 'the limits give the count');
    assert.equal(await page.locator('#v-max').isVisible(), true);
    await fill('v-max', '3');
    await fill('a-max', '2');
    await fill('a-normal', '0.05');  // the figure-eight's loops (kappa ~ 0.01 to 0.04) bring v under 3
    assert.equal(await errorText(), '');
    const s = await page.evaluate(() => window.splinepacePage.state.run.summary);
    assert.equal(s.rule.name, 'limits');
    assert.ok(s.limits.traversal_time > 0 && s.limits.optimality_gap_rel <= 1e-6);
    const fps = Number(await page.inputValue('#fps'));
    const run = await samples();
    assert.equal(run.length, s.count);
    assert.ok(Math.abs(run[run.length - 1].time - s.limits.traversal_time) <= 1e-12 * s.limits.traversal_time);
    const frames = s.limits.traversal_time * fps;
    assert.equal(run.length, Math.floor(frames) + (Number.isInteger(frames) ? 1 : 2));
    for (const x of run) {
      assert.ok(x.speed <= x.v_limit * (1 + 1e-9) && x.v_limit <= 3 * (1 + 1e-15), `speed ${x.speed} over ${x.v_limit}`);
      assert.ok(x.a_normal <= 0.05 * (1 + 1e-9) && Math.abs(x.accel) <= 2 * (1 + 1e-9));
    }
    assert.ok(run.some((x) => x.v_limit < 2), 'the normal limit shapes the curve');
    // The speed plot: the speed and the limit curve, a vertex per sample each.
    assert.equal(await page.locator('#speed-plot polyline.speed').count(), 1);
    const limit = await page.locator('#speed-plot polyline.limit').getAttribute('points');
    assert.equal(limit.trim().split(/\s+/).length, run.length);
    assert.match(await page.textContent('#summary'), /fastest within the limits: [0-9.]+ s/);
    // A jerk limit: an S-curve that takes longer, its acceleration changing by at most J per
    // second from sample to sample (a difference is an average of the jerk over its step).
    const free = s.limits.traversal_time;
    await fill('j-max', '1');
    assert.equal(await errorText(), '');
    const sj = await page.evaluate(() => window.splinepacePage.state.run.summary);
    assert.ok(sj.limits.traversal_time >= free && sj.limits.free_traversal_time === free);
    const jerky = await samples();
    for (let k = 1; k < jerky.length; k++) {
      const dt = jerky[k].time - jerky[k - 1].time;
      assert.ok(Math.abs(jerky[k].accel - jerky[k - 1].accel) <= 1 * dt * (1 + 1e-9) + 1e-12, `jerk at sample ${k}`);
    }
    assert.match(await page.textContent('#summary'), /within the limits and the jerk limit: [0-9.]+ s \(without it [0-9.]+ s\)/);
    await fill('j-max', '');
    // A bad limit is the library's one-line error, shown in the page.
    await fill('a-max', '-1');
    assert.match(await errorText(), /--a-max/);
  } finally {  // the tests after this one start from the uniform rule
    await fill('a-max', '0.5');
    await fill('a-normal', '');
    await fill('j-max', '');
    await choose('rule', 'uniform');
  }
  assert.equal(await page.locator('#count').isVisible(), true);
  assert.equal(await page.locator('#speed-plot polyline').count(), 1);
  assert.ok(await drawingIsFinite());
});

test('play moves the object one sample per frame', async () => {
  await page.click('#play');
  await page.waitForFunction(() => window.splinepacePage.state.frame >= 5);
  await page.click('#play');
  const frame = await page.evaluate(() => window.splinepacePage.state.frame);
  const s = (await samples())[frame];
  const c = await page.evaluate(() => [Number(document.getElementById('mover').getAttribute('cx')), Number(document.getElementById('mover').getAttribute('cy'))]);
  const expected = await page.evaluate(([x, y]) => {
    const v = window.splinepacePage.state.view;
    return [400 + (x - v.cx) * v.scale, 280 - (y - v.cy) * v.scale];
  }, [s.x, s.y]);
  assert.ok(Math.hypot(c[0] - expected[0], c[1] - expected[1]) < 0.01);
  assert.match(await page.textContent('#frame'), new RegExp(`frame ${frame + 1} / 41`));
});

test('library errors are shown in the page, not as a broken drawing', async () => {
  await fill('count', '1');
  assert.match(await errorText(), /--count 1: need at least 2 samples/);
  assert.equal(await page.locator('#sample-layer circle').count(), 0);
  assert.ok(await drawingIsFinite());
  await fill('count', '41');
  assert.equal(await errorText(), '');

  // Two coincident data points.
  await page.click('#point-layer .point[data-index="7"]');
  const q = await page.evaluate(() => window.splinepacePage.state.points[6]);
  await fill('sel-x', String(q.x));
  await fill('sel-y', String(q.y));
  assert.match(await errorText(), /points 7 and 8 coincide|coincide|duplicate/);
  assert.ok(await drawingIsFinite());
  await fill('sel-x', String(q.x + 5));
  assert.equal(await errorText(), '');

  await choose('rule', 'speed');
  await fill('speed-expr', '1 +');
  assert.match(await errorText(), /--speed-expr/);
  await fill('speed-expr', '1 + s');
  assert.equal(await errorText(), '');
  assert.deepEqual(problems, []);
});

test('a click adds a point and a double click removes it', async () => {
  const count = () => page.locator('#point-layer .point').count();
  const n0 = await count();
  const box = await page.locator('#drawing').boundingBox();
  const n = await updates();
  await page.mouse.click(box.x + 60, box.y + 60);
  await settled(n);
  assert.equal(await count(), n0 + 1);
  const added = await page.evaluate(() => window.splinepacePage.state.selected);
  const p = page.locator(`#point-layer .point[data-index="${added}"]`);
  const m = await updates();
  await p.dblclick();
  await settled(m);
  assert.equal(await count(), n0);
  assert.equal(await errorText(), '');
});

test('downloads the samples as CSV and the picture as SVG', async () => {
  const [csv] = await Promise.all([page.waitForEvent('download'), page.click('#download-csv')]);
  const csvText = fs.readFileSync(await csv.path(), 'utf8');
  const rows = csvText.trim().split('\n');
  assert.match(rows[0], /^k,segment,t,tau,x,y,s,L,time,speed/);
  assert.equal(rows.length, 42);
  const [svg] = await Promise.all([page.waitForEvent('download'), page.click('#download-svg')]);
  const svgText = fs.readFileSync(await svg.path(), 'utf8');
  assert.match(svgText, /^<\?xml/);
  assert.equal((svgText.match(/class="sample"/g) || []).length, 41);
});

test('an SVG path becomes a draggable Bézier path', async () => {
  const n = await updates();
  await page.fill('#svg-path', 'M 0 0 C 10 20, 30 20, 40 0 S 70 -20 80 0 Q 100 20 120 0');
  await page.click('#use-path');
  await settled(n);
  assert.equal(await page.inputValue('#curve'), 'bezier');
  assert.equal(await page.locator('#point-layer .point').count(), 10);
  assert.equal(await errorText(), '');
  await page.fill('#svg-path', 'M 0 0 A 5 5 0 0 1 10 0');
  await page.click('#use-path');
  assert.match(await errorText(), /arc/i);
});

test('a 3D path is drawn in a view that turns, with the moving object\'s frame', async () => {
  let csv = 'x,y,z\n';
  for (let k = 0; k <= 32; ++k) csv += `${Math.cos(k * 0.4)},${Math.sin(k * 0.4)},${0.1 * k}\n`;
  const n = await updates();
  await page.setInputFiles('#file', { name: 'helix.csv', mimeType: 'text/csv', buffer: Buffer.from(csv) });
  await settled(n);
  assert.equal(await errorText(), '');
  assert.equal(await page.evaluate(() => window.splinepacePage.state.dimension), 3);
  const run = await samples();
  assert.ok(run.length > 2 && run.every((s) => Number.isFinite(s.z) && Number.isFinite(s.qw) && Number.isFinite(s.tx)));
  assert.equal(await page.locator('#mover-axes .frame-axis').count(), 3);
  // Dragging the empty canvas turns the view: the curve's drawing changes, the samples do not.
  const before = await page.getAttribute('#curve-path', 'd');
  const box = await page.locator('#drawing').boundingBox();
  await page.mouse.move(box.x + 30, box.y + 30);
  await page.mouse.down();
  await page.mouse.move(box.x + 130, box.y + 60, { steps: 5 });
  await page.mouse.up();
  assert.notEqual(await page.getAttribute('#curve-path', 'd'), before);
  assert.ok(await drawingIsFinite());
  assert.deepEqual(problems, []);
  // Back to the figure-eight (2D) for the tests that follow.
  const m = await updates();
  await page.click('#reset');
  await settled(m);
  assert.equal(await page.evaluate(() => window.splinepacePage.state.dimension), 2);
  assert.equal(await page.locator('#mover-axes .frame-axis').count(), 0);
});

test('the page computes what the native command computes', { skip: !nativeCli && 'SPLINEPACE_CLI not set' }, async () => {
  // The same points, curve, rule and method through the page and through the native binary.
  const n = await updates();
  await page.fill('#svg-path', 'M 10 10 C 40 80, 90 -30, 120 40 S 200 90, 240 10 L 260 -20');
  await page.click('#use-path');
  await settled(n);
  await choose('rule', 'uniform');
  await fill('count', '101');
  assert.equal(await page.inputValue('#extra'), 'reflect');  // an SVG path gets a run-out for the paper's method
  for (const method of ['exact', 'paper', 'fast']) {
    await choose('method', method);
    const csv = await page.evaluate(() => window.splinepacePage.samplesCsv());
    const native = execFileSync(nativeCli, ['sample', '--svg-path', 'M 10 10 C 40 80, 90 -30, 120 40 S 200 90, 240 10 L 260 -20',
                                            '--extra', 'reflect', '--rule', 'uniform', '--count', '101', '--duration', String(100 / 24), '--fps', '24',
                                            '--method', method, '--threads', '1'], { encoding: 'utf8' });
    const parse = (text) => text.trim().split('\n').slice(1).map((r) => r.split(',').map(Number));
    const a = parse(csv), b = parse(native);
    assert.equal(a.length, b.length);
    // Same algorithm, another compiler and libm: agreement to a few ulps of the length.
    const L = b[b.length - 1][6];
    for (let i = 0; i < a.length; ++i)
      for (let c = 2; c < 8; ++c) assert.ok(Math.abs(a[i][c] - b[i][c]) <= 1e-12 * Math.max(L, Math.abs(b[i][c])), `${method} row ${i} col ${c}: ${a[i][c]} vs ${b[i][c]}`);
  }
});

test('a spacing replaces the count, and the CSV keeps the columns asked for', { skip: !nativeCli && 'SPLINEPACE_CLI not set' }, async () => {
  const n = await updates();
  await page.fill('#svg-path', 'M 0 0 C 30 60, 70 60, 100 0');
  await page.click('#use-path');
  await settled(n);
  await choose('rule', 'uniform');
  await fill('spacing', '7');
  await page.fill('#csv-columns', 'time,x,y');  // read by the download only: no recomputation
  const csv = await page.evaluate(() => window.splinepacePage.samplesCsv());
  const native = execFileSync(nativeCli, ['sample', '--svg-path', 'M 0 0 C 30 60, 70 60, 100 0', '--extra', 'reflect',
                                          '--spacing', '7', '--fps', '24', '--columns', 'time,x,y', '--threads', '1'],
                              { encoding: 'utf8' });
  const lines = csv.trim().split('\n');
  assert.equal(lines[0], 'time,x,y');
  assert.equal(lines.length, native.trim().split('\n').length);
  assert.equal(await page.locator('#sample-layer circle').count(), lines.length - 1);
  await fill('spacing', '');
  await page.fill('#csv-columns', '');
});

test('screenshot', async () => {
  await page.click('#reset');
  await page.waitForFunction(() => window.splinepacePage.state.points.length === 20);
  await choose('rule', 'curvature');
  await choose('method', 'paper');
  await fill('count', '41');
  await page.evaluate(() => { window.splinepacePage.state.frame = 14; });
  await page.click('#play');
  await page.click('#play');
  fs.mkdirSync(path.dirname(screenshot), { recursive: true });
  await page.screenshot({ path: screenshot, fullPage: true });
  assert.ok(fs.statSync(screenshot).size > 20000);
  assert.deepEqual(problems, []);
});
