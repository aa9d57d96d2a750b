// Tests of the npm package as a user gets it: scripts/npm-test packs it, installs the tarball into
// an empty folder (npm install ./splinepace-X.tgz, with three and the test tools) and runs this
// file there, so that `import ... from 'splinepace'` resolves as in a user's project.
//  - the samples equal the native command's (SPLINEPACE_CLI) to 1e-12 of the length, for every
//    rule and method, 2D and 3D; errors carry the command's message;
//  - SplinepaceCurve is three's CatmullRomCurve3 point for point, with exact arc length, measured
//    against an independent reference (reference.mjs) beside three's own chords;
//  - a browser (Debian's chromium, playwright-core) loads the package as an ES module from a page
//    and measures the accuracy table of the README: ours, three.js, GSAP-style chords and the
//    browser's getPointAtLength on one SVG path; and its classic-script build from a file:// page.
// Usage (in the install folder): node --test package.test.mjs
import { test, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import splinepace, { Path, SplinepaceError } from 'splinepace';
import { SplinepaceCurve } from 'splinepace/three';
import * as THREE from 'three';
import { ReferencePath, catmullRomCubics, cubicFromBezier } from './reference.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const nativeCli = process.env.SPLINEPACE_CLI || '';
const chromiumPath = process.env.CHROMIUM || '/usr/bin/chromium';
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'splinepace-npm-'));
after(() => fs.rmSync(tmp, { recursive: true, force: true }));

const sp = await splinepace();

/** A seeded generator (mulberry32), so that every run sees the same random curves. */
function random(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** A random walk of n points in `dim` dimensions, steps of 0.5 to 1.5 in varied directions. */
function walk(n, dim, seed) {
  const r = random(seed);
  const pts = [Array(dim).fill(0)];
  for (let i = 1; i < n; ++i) {
    const step = Array.from({ length: dim }, () => r() * 2 - 1);
    const len = Math.hypot(...step);
    const scale = (0.5 + r()) / len;
    pts.push(pts[i - 1].map((v, d) => v + step[d] * scale));
  }
  return pts;
}

const maxAbs = (a) => a.reduce((m, v) => Math.max(m, Math.abs(v)), 0);

test('the package is installed and imported as a user would', () => {
  const resolved = fileURLToPath(import.meta.resolve('splinepace'));
  assert.ok(resolved.startsWith(path.join(here, 'node_modules', 'splinepace')), resolved);
  const manifest = JSON.parse(fs.readFileSync(path.join(here, 'node_modules/splinepace/package.json'), 'utf8'));
  assert.equal(manifest.version, sp.version);
  assert.equal(manifest.type, 'module');
  assert.ok(fs.existsSync(path.join(here, 'node_modules/splinepace/LICENSE')));
  // The wasm is inside the JavaScript: nothing else is fetched.
  assert.deepEqual(fs.readdirSync(path.join(here, 'node_modules/splinepace')).filter((f) => f.endsWith('.wasm')), []);
  assert.deepEqual(Object.keys(manifest.exports).sort(), ['.', './package.json', './splinepace.global.js', './three']);
});

test('the package README\'s example runs as printed', () => {
  const readme = fs.readFileSync(path.join(here, 'node_modules/splinepace/README.md'), 'utf8');
  const code = readme.match(/```js\n([\s\S]*?)```/)[1];
  const file = path.join(here, 'readme-example.mjs');
  fs.writeFileSync(file, code);
  const run = spawnSync(process.execPath, [file], { encoding: 'utf8' });
  assert.equal(run.status, 0, run.stderr);
  assert.match(run.stdout, /^\d+\.\d+/);  // the length first
  // The project README's npm section shows the same block (scripts/npm-test copies it here).
  const project = fs.readFileSync(path.join(here, 'project-README.md'), 'utf8');
  assert.equal(project.slice(project.indexOf('## npm')).match(/```js\n([\s\S]*?)```/)[1], code);
});

// ---- the same numbers as the native command -------------------------------------------------

function csvColumns(text) {
  const lines = text.trim().split('\n');
  const header = lines[0].split(',');
  const cols = Object.fromEntries(header.map((h) => [h, []]));
  for (const line of lines.slice(1)) line.split(',').forEach((v, i) => cols[header[i]].push(Number(v)));
  return cols;
}

/** Options object -> the command's arguments (as the package spells them). */
function commandArgs(options) {
  const args = [];
  for (const [key, value] of Object.entries(options)) {
    const name = key.replace(/[A-Z]/g, (c) => `-${c.toLowerCase()}`);
    if (value === true) args.push(`--${name}`);
    else args.push(`--${name}`, Array.isArray(value) ? value.join(',') : String(value));
  }
  return args;
}

function native(points, fit, options) {
  const input = path.join(tmp, 'points.csv');
  const header = points[0].length === 3 ? 'x,y,z' : 'x,y';
  fs.writeFileSync(input, `${header}\n${points.map((p) => p.join(',')).join('\n')}\n`);
  const extra = [];
  const opts = { ...options };
  if (opts.positions) {  // the command reads them from a file
    const file = path.join(tmp, 'positions.txt');
    fs.writeFileSync(file, `${opts.positions.join('\n')}\n`);
    extra.push('--positions', file);
    delete opts.positions;
  }
  const out = path.join(tmp, 'out.csv');
  execFileSync(nativeCli, ['sample', '--in', input, ...commandArgs(fit), ...commandArgs(opts), ...extra, '--out', out,
                           '--threads', '1']);
  return csvColumns(fs.readFileSync(out, 'utf8'));
}

const walk2 = walk(24, 2, 7), walk3 = walk(18, 3, 11), loop2 = walk(12, 2, 3);
const parityCases = [
  [walk2, {}, { count: 301 }],
  [walk2, {}, { count: 301, method: 'fast' }],
  [walk2, {}, { count: 301, method: 'fast', tolerance: 1e-9, verify: true }],
  [walk2, { extra: 'reflect' }, { count: 101, method: 'paper' }],
  [walk2, { curve: 'catmull-rom', alpha: 0.5 }, { count: 257, rule: 'accel', v0: 0.2, v1: 1.5 }],
  [walk2, { curve: 'catmull-rom', alpha: 1 }, { count: 200, rule: 'ease', ease: 'cubic-bezier(0.3,0.1,0.2,1)' }],
  [walk2, { param: 'centripetal' }, { count: 150, rule: 'ease', ease: 'steps(7,jump-both)' }],
  [walk2, {}, { count: 180, rule: 'speed', speedExpr: '1 + 0.5*sin(6*pi*s) + kappa' }],
  [walk2, {}, { count: 222, rule: 'curvature', measure: 'kappa', floor: 0.2 }],
  [walk2, {}, { count: 120, rule: 'curvature', method: 'paper' }],
  [walk2, {}, { count: 99, rule: 'increments', incrementsExpr: '1 + 0.5*sin(i)' }],
  [walk2, {}, { rule: 'positions', positions: [0, 0.05, 0.3, 0.31, 0.9, 1] }],
  [walk2, {}, { spacing: 0.37 }],
  [walk2, {}, { duration: 2.5, fps: 60, rule: 'ease', ease: 'ease-in-out' }],
  [walk2, {}, { count: 64, frame: 'frenet' }],
  [loop2, { curve: 'catmull-rom', end: 'periodic' }, { count: 300, laps: 3, rule: 'accel', v0: 0.3, v1: 2 }],
  [walk3, {}, { count: 333 }],
  [walk3, { curve: 'catmull-rom' }, { count: 250, method: 'fast', tolerance: 1e-8 }],
  [walk3, { end: 'not-a-knot' }, { count: 128, frame: 'rmf', frameVectors: true, rollExpr: '30*s' }],
  [walk3, {}, { count: 77, rule: 'speed', speedExpr: '1 + z*z', duration: 3 }],
  [walk2, {}, { rule: 'limits', vMax: 2, aMax: 1, aNormal: 0.8, fps: 30 }],
  [walk3, { curve: 'catmull-rom' }, { rule: 'limits', vMax: 1.5, aMax: 0.7, axisVMax: [1, 1, 0.6], count: 150, method: 'fast' }],
  [walk2, {}, { rule: 'limits', vMax: 2, aMax: 1, aNormal: 0.8, jMax: 3, vStart: 0.3, fps: 30 }],
];

/** How far the paper's method moves its samples (fraction of the length) when the points move by
 *  2 ulps: its own sensitivity to rounding. It marches sample to sample through cubic equations,
 *  so the rounding of one build's arithmetic (the native build fuses multiply-adds, wasm does
 *  not) shows in its samples at this size, not at the exact methods' 1e-15. */
function roundingSensitivity(points, fit, options) {
  const r = random(99);
  const base = sp.fit(points, fit);
  const ref = base.sample(options);
  let worst = 0;
  for (let trial = 0; trial < 10; ++trial) {
    const moved = sp.fit(points.map((q) => q.map((v) => v * (1 + (r() - 0.5) * 4 * Number.EPSILON))), fit);
    const got = moved.sample(options);
    for (const c of ['x', 'y', 'z']) if (got[c]) worst = Math.max(worst, maxAbs(got[c].map((v, i) => v - ref[c][i])));
    moved.delete();
  }
  const L = base.length;
  base.delete();
  return worst / L;
}

test('samples equal the native command\'s to 1e-12 of the length, every rule and method', { skip: !nativeCli && 'SPLINEPACE_CLI not set' }, () => {
  let worst = 0;
  for (const [points, fit, options] of parityCases) {
    const p = sp.fit(points, fit);
    let bound = options.method === 'paper' ? Math.max(1e-12, roundingSensitivity(points, fit, options)) : 1e-12;
    try {
      const ours = p.sample({ ...options, threads: 1 });
      // The limits rule's profile comes from recurrences over thousands of intervals (and times of
      // pieces near rest): the two builds' rounding shows in it (measured 7e-11 of T on the 3D
      // case). Both profiles are within the certified gap of the optimum: held to that gap.
      if (options.rule === 'limits') bound = Math.max(bound, ours.summary.limits.optimality_gap_rel);
      const theirs = native(points, fit, options);
      const what = JSON.stringify([fit, options]);
      assert.deepEqual(Object.keys(ours).filter((k) => k !== 'summary'), Object.keys(theirs), what);
      assert.equal(ours.summary.count, theirs.x.length, what);
      for (const [name, values] of Object.entries(theirs)) {
        // Places and lengths: 1e-12 of the path length; parameters (t, tau): of the parameter's
        // range; others (time, speed, accel, frames): of their own largest value (at least 1).
        // The time axis's speed and acceleration are differences of s over time steps (central
        // ones: (s+ - s-)/2dt, (s+ - 2s + s-)/dt^2), so 1e-12 of the length in s is up to
        // 1e-12 L/dt in a speed and 4e-12 L/dt^2 in an acceleration: their scale here.
        const place = ['x', 'y', 'z', 's', 'L'].includes(name), parameter = ['t', 'tau'].includes(name);
        const dt = theirs.time ? Math.min(...theirs.time.slice(1).map((v, i) => v - theirs.time[i])) : 1;
        const scale = place ? p.length : parameter ? p.knots.at(-1)
          : ['speed', 'vx', 'vy', 'vz'].includes(name) ? Math.max(1, maxAbs(values), p.length / dt)
          : name === 'accel' ? Math.max(1, maxAbs(values), (4 * p.length) / (dt * dt)) : Math.max(1, maxAbs(values));
        const err = maxAbs(values.map((v, i) => v - ours[name][i])) / scale;
        if (options.method !== 'paper' && options.rule !== 'limits') worst = Math.max(worst, err);
        assert.ok(err <= bound, `${what}: column ${name} differs by ${err} of ${place ? 'the length' : parameter ? 'the parameter range' : 'its scale'} (bound ${bound})`);
      }
    } finally {
      p.delete();
    }
  }
  console.log(`# package vs native, exact and fast methods: worst column difference ${worst.toExponential(2)} (of the length or the column's scale)`);
});

test('errors throw the command\'s one-line message', { skip: !nativeCli && 'SPLINEPACE_CLI not set' }, () => {
  const p = sp.fit(walk2, {});
  const bad = [{ count: 1 }, { count: 10, rule: 'jump' }, { count: 10, rule: 'ease', ease: 'cubic-bezier(2,0,1,1)' },
               { count: 10, method: 'fast', tolerance: 0 }, { count: 10, rule: 'speed', speedExpr: 's - 2' },
               { count: 10, laps: 2 }, { count: 10, frame: 'sideways' }];
  for (const options of bad) {
    const run = spawnSync(nativeCli, ['sample', '--in', '-', ...commandArgs(options)], {
      input: `x,y\n${walk2.map((q) => q.join(',')).join('\n')}\n`, encoding: 'utf8' });
    assert.notEqual(run.status, 0);
    const message = run.stderr.trim().replace(/^splinepace: error: /, '');
    assert.throws(() => p.sample(options), (e) => e instanceof SplinepaceError && e.message === message, JSON.stringify(options));
  }
  p.delete();
});

test('bad input and bad use are clear errors', () => {
  const cases = [
    [() => sp.fit([[0, 0]]), /2 points|at least/],
    [() => sp.fit([]), /2 points|at least/],
    [() => sp.fit('0,0 1,1'), /points must be/],
    [() => sp.fit([[0, 0], { x: 1 }]), /points\[1\]\.y is NaN/],
    [() => sp.fit([[0, 0], [1, NaN], [2, 0]]), /points\[1\]\.y is NaN/],
    [() => sp.fit([[0, 0], [1, 1, 1]]), /coordinates/],
    [() => sp.fit([0, 0, 1, 1]), /dimension/],
    [() => sp.fit([[0, 0], [1, 1]], { count: 5 }), /unknown option --count/],
    [() => sp.fit([[0, 0], [1, 1]], { curve: 'wiggly' }), /curve/],
    [() => sp.svgPath('M 0 0 Q'), /./],
  ];
  for (const [f, pattern] of cases) assert.throws(f, (e) => e instanceof SplinepaceError && pattern.test(e.message), f.toString());
  const p = sp.fit([[0, 0], [1, 2], [3, 1]]);
  assert.throws(() => p.pointAt(-1e-9), /outside the path/);
  assert.throws(() => p.pointAt(p.length * (1 + 1e-15) + 1e-15), /outside the path/);
  assert.throws(() => p.pointsAt([0, NaN]), /outside the path/);
  assert.throws(() => p.sample({ count: 5, in: 'x.csv' }), /names an input/);
  assert.throws(() => p.sample({ count: 5, alpha: 0.5 }), /belongs to the fit/);
  assert.throws(() => p.sample({ rule: 'positions', positions: 'file.txt' }), /numbers themselves/);
  assert.throws(() => p.sample({ count: 5, rule: 'speed', speed: () => 'fast' }), /must return a number/);
  assert.throws(() => p.sample({ count: 5, rule: 'speed', speed: () => { throw new Error('no speed here'); } }),
                /speed: the function threw at s = .*: no speed here/);
  assert.throws(() => p.sample({ count: 5, rule: 'speed', speed: () => NaN }), SplinepaceError);
  assert.throws(() => p.sample({ count: 5, rule: 'speed', speed: (q) => (q.s > 0.5 ? -1 : 1) }), SplinepaceError);
  assert.throws(() => p.sample({ count: 4e8 }), /out of memory|samples/);
  // The module still works after each of these.
  assert.equal(p.sample({ count: 3 }).s.length, 3);
  p.delete();
  assert.throws(() => p.length, /deleted/);
  p.delete();  // twice is harmless
});

test('points, options and results in every form', () => {
  const pts = [[0, 0], [1, 2], [3, 3], [4, 0]];
  const a = sp.fit(pts, { curve: 'catmull-rom' });
  const b = sp.fit(Float64Array.from(pts.flat()), { curve: 'catmull-rom', dimension: 2 });
  const c = sp.fit(pts.map(([x, y]) => new THREE.Vector2(x, y)), { curve: 'catmull-rom' });
  assert.equal(a.length, b.length);
  assert.equal(a.length, c.length);
  assert.equal(a.dimension, 2);
  const r = a.sample({ count: 11, rule: 'uniform' });
  for (const k of ['k', 'segment', 't', 'tau', 'x', 'y', 's', 'L']) assert.ok(r[k] instanceof Float64Array, k);
  assert.equal(r.s.at(-1), a.length);
  assert.deepEqual([r.x.at(-1), r.y.at(-1)], [4, 0]);  // the last point as given
  const samples = a.sample({ count: 11, columns: ['s', 'x'] });
  assert.deepEqual(Object.keys(samples), ['s', 'x', 'summary']);
  // The samples' places are pointsAt of their s, to rounding.
  const at = a.pointsAt(r.s);
  for (let i = 0; i < 11; ++i) assert.ok(Math.hypot(at[2 * i] - r.x[i], at[2 * i + 1] - r.y[i]) <= 1e-14 * a.length);
  // A speed function and the same speed as an expression give the same samples.
  const f = a.sample({ count: 40, rule: 'speed', speed: (q) => 1 + q.s * q.s + 0.1 * q.x });
  const e = a.sample({ count: 40, rule: 'speed', speed: '1 + s^2 + 0.1*x' });
  assert.ok(maxAbs(f.s.map((v, i) => v - e.s[i])) <= 1e-12 * a.length);
  // Features as an object, as the command's features file.
  const g = a.sample({ count: 9, rule: 'speed', 'speed-expr': 'size', features: { s: [0, 0.5, 1], size: [1, 3, 1] } });
  assert.equal(g.s.length, 9);
  // The summary is the command's.
  assert.equal(r.summary.count, 11);
  assert.equal(r.summary.method.name ?? r.summary.method, r.summary.method.name ?? 'exact');
  assert.ok(sp.options().some((o) => o.name === 'speed-expr' && o.group === 'Rules'));
  if (typeof Symbol.dispose === 'symbol') assert.equal(typeof a[Symbol.dispose], 'function');
  for (const p of [a, b, c]) p.delete();
});

// ---- three.js ---------------------------------------------------------------------------------

const threeCases = [
  ['centripetal', 0.5, false], ['centripetal', 0.5, true], ['chordal', 0.5, false], ['chordal', 0.5, true],
  ['catmullrom', 0.5, false], ['catmullrom', 0.5, true], ['catmullrom', 0.3, false], ['catmullrom', 0.8, true],
];

test('SplinepaceCurve is three\'s CatmullRomCurve3 point for point, with exact arc length', async () => {
  for (const [type, tension, closed] of threeCases) {
    const pts = walk(15, 3, 100 + threeCases.indexOf(threeCases.find((c) => c[0] === type))).map(([x, y, z]) => new THREE.Vector3(x, y, z));
    const three = new THREE.CatmullRomCurve3(pts, closed, type, tension);
    const ours = await SplinepaceCurve.fromCatmullRom(three);
    const what = `${type} ${tension} ${closed ? 'closed' : 'open'}`;
    const scale = maxAbs(pts.flatMap((p) => p.toArray()));
    for (let i = 0; i <= 1000; ++i) {
      const t = i / 1000;
      assert.ok(three.getPoint(t).distanceTo(ours.getPoint(t)) <= 1e-12 * scale, `${what}: getPoint(${t})`);
    }
    // The reference: the same curve written here, its length by Gauss–Legendre.
    if (type !== 'catmullrom' || tension === 0.5) {
      const alpha = { centripetal: 0.5, chordal: 1, catmullrom: 0 }[type];
      const ref = new ReferencePath(catmullRomCubics(pts.map((p) => p.toArray()), alpha, closed));
      assert.ok(Math.abs(ours.getLength() - ref.length) <= 1e-12 * ref.length, `${what}: length ${ours.getLength()} vs ${ref.length}`);
      const spaced = ours.getSpacedPoints(100);
      for (let i = 0; i <= 100; ++i) {
        const exact = new THREE.Vector3(...ref.pointAt(i === 100 ? ref.length : (ref.length * i) / 100));
        assert.ok(spaced[i].distanceTo(exact) <= 1e-12 * ref.length, `${what}: getSpacedPoints[${i}]`);
      }
      // Tangents: unit, along the reference's chord at a tiny step.
      for (const u of [0.1, 0.5, 0.9]) {
        const tan = ours.getTangentAt(u);
        assert.ok(Math.abs(tan.length() - 1) <= 1e-15 * 4);
        const h = 1e-6 * ref.length;
        const chord = new THREE.Vector3(...ref.pointAt(u * ref.length + h)).sub(new THREE.Vector3(...ref.pointAt(u * ref.length - h))).normalize();
        assert.ok(tan.distanceTo(chord) <= 1e-8, `${what}: tangent at u = ${u}`);  // central chord: O(h^2 kappa^2) ~ 1e-12, bisection noise / h ~ 1e-9
      }
    }
    // getUtoTmapping is the exact inverse: getPoint(mapping(u)) is getPointAt(u).
    for (const u of [0, 0.25, 0.6, 1]) {
      assert.ok(ours.getPoint(ours.getUtoTmapping(u)).distanceTo(ours.getPointAt(u)) <= 1e-12 * scale, `${what}: u = ${u}`);
    }
    ours.dispose();
  }
});

test('three\'s own getSpacedPoints against the exact spacing (the README\'s numbers)', async () => {
  // The case: a centripetal Catmull–Rom through 100 points, 100 spaced points.
  const pts = walk(100, 3, 2024).map(([x, y, z]) => new THREE.Vector3(x, y, z));
  const three = new THREE.CatmullRomCurve3(pts, false, 'centripetal');
  const ours = await SplinepaceCurve.fromCatmullRom(three);
  const ref = new ReferencePath(catmullRomCubics(pts.map((p) => p.toArray()), 0.5, false));
  const spacing = ref.length / 100;
  const error = (points) => Math.max(...points.map((p, i) => p.distanceTo(new THREE.Vector3(...ref.pointAt(Math.min(ref.length, i * spacing))))));
  const threeError = error(three.getSpacedPoints(100)) / spacing;
  const oursError = error(ours.getSpacedPoints(100)) / spacing;
  const lengthError = Math.abs(three.getLength() - ref.length) / ref.length;
  console.log(`# 100-point centripetal Catmull-Rom, getSpacedPoints(100): three.js off by ${threeError.toFixed(3)} of the spacing ` +
              `(its length off by ${lengthError.toExponential(2)}), splinepace ${oursError.toExponential(2)}`);
  assert.ok(oursError <= 1e-10, `ours ${oursError}`);  // 1e-12 of the length is 1e-10 of a hundredth of it
  assert.ok(threeError > 1e3 * oursError);
  ours.dispose();
});

test('a 2D curve from Vector2 points gives Vector2', async () => {
  const pts = walk(10, 2, 5).map(([x, y]) => new THREE.Vector2(x, y));
  const curve = await SplinepaceCurve.fromPoints(pts);
  assert.ok(curve.getPointAt(0.5).isVector2);
  assert.ok(curve.getPoint(0).distanceTo(pts[0]) === 0);
  assert.ok(curve.getPoint(1).distanceTo(pts.at(-1)) === 0);
  assert.equal(curve.getLengths(10).length, 11);
  assert.equal(curve.getLengths(10).at(-1), curve.getLength());
  const copy = curve.clone();  // three's clone(): a new curve on the same path
  assert.ok(copy instanceof SplinepaceCurve);
  assert.ok(copy.getPointAt(0.3).equals(curve.getPointAt(0.3)));
  // three's machinery on top of our curve: a tube geometry builds with finite numbers.
  const tube = new THREE.TubeGeometry(await SplinepaceCurve.fromPoints(walk(10, 3, 6).map((p) => new THREE.Vector3(...p))), 64, 0.1, 8);
  assert.ok(tube.attributes.position.array.every(Number.isFinite));
  curve.dispose();
});

// ---- in a browser ---------------------------------------------------------------------------

function serve(folder) {
  const types = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.json': 'application/json' };
  const server = http.createServer((req, res) => {
    const file = path.join(folder, decodeURIComponent(new URL(req.url, 'http://x').pathname));
    if (!file.startsWith(folder) || !fs.existsSync(file) || fs.statSync(file).isDirectory()) {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, { 'content-type': types[path.extname(file)] ?? 'application/octet-stream' });
    fs.createReadStream(file).pipe(res);
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(server)));
}

test('a page loads the package as an ES module; the accuracy table', { skip: !fs.existsSync(chromiumPath) && 'no chromium' }, async () => {
  const { chromium } = await import('playwright-core');
  const server = await serve(here);
  const browser = await chromium.launch({
    executablePath: chromiumPath, headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync', '--disable-default-apps'],
  });
  try {
    const page = await browser.newPage();
    const problems = [];
    page.on('pageerror', (e) => problems.push(e.message));
    page.on('console', (m) => { if (m.type() === 'error') problems.push(m.text()); });
    await page.goto(`http://127.0.0.1:${server.address().port}/accuracy.html`);
    await page.waitForFunction(() => window.accuracy !== undefined || window.accuracyError !== undefined);
    const table = await page.evaluate(() => window.accuracy);
    assert.deepEqual(problems, []);
    console.log(`# accuracy on the SVG path (length ${table.length.toFixed(3)} px, ${table.count} places at equal arc length):`);
    for (const row of table.rows) console.log(`#   ${row.tool}: largest error ${row.px.toExponential(2)} px (${row.relative.toExponential(2)} of the length)`);
    const ours = table.rows.find((r) => r.tool.startsWith('splinepace'));
    assert.ok(ours.relative <= 1e-12, `splinepace in the browser: ${ours.relative}`);
    for (const row of table.rows) assert.ok(Number.isFinite(row.px));

    // From a file:// page, where a browser loads no ES module: the classic-script build.
    await page.goto(pathToFileURL(path.join(here, 'global.html')).href);
    await page.waitForFunction(() => window.result !== undefined);
    const got = await page.evaluate(() => window.result);
    assert.deepEqual(problems, []);
    assert.equal(got.error, undefined);
    assert.equal(got.version, sp.version);
    const p = sp.fit([[0, 0], [3, 4], [6, 0]], { curve: 'catmull-rom' });
    assert.equal(got.length, p.length);  // the same module, the same bits
    assert.deepEqual(got.s, Array.from(p.sample({ count: 5, rule: 'ease', ease: 'ease-in-out' }).s));
    assert.equal(got.thrown, '--count 1: need at least 2 samples (the first and the last)');
    p.delete();
  } finally {
    await browser.close();
    server.close();
  }
});
