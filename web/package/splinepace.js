// splinepace for JavaScript: the C++ job layer compiled to WebAssembly (splinepace-core.js, the
// wasm inside), with exact arc length. This file only translates: options become the command's
// option text (camelCase or the command's own spelling), the core's columns come back as
// Float64Arrays, and the core's {error} becomes a thrown Error with the library's message.
import createSplinepaceCore from './splinepace-core.js';

/** The library's errors: bad input, bad options, a curve that cannot be sampled. */
export class SplinepaceError extends Error {
  constructor(message) {
    super(message);
    this.name = 'SplinepaceError';
  }
}

function unwrap(result) {
  if (result.error !== undefined) throw new SplinepaceError(result.error);
  return result.value;
}

/** speedExpr -> speed-expr; the command's spelling passes through. */
function optionName(key) {
  return key.replace(/[A-Z]/g, (c) => `-${c.toLowerCase()}`).replace(/_/g, '-');
}

function optionText(name, value) {
  if (typeof value === 'boolean') return value ? 'true' : 'false';
  if (typeof value === 'number') return String(value);  // the shortest text that reads back the same double
  if (typeof value === 'string') return value;
  if (Array.isArray(value) || ArrayBuffer.isView(value)) {
    const items = Array.from(value);
    if (items.every((v) => typeof v === 'number')) return items.map(String).join(',');
    if (items.every((v) => typeof v === 'string')) return items.join(',');
  }
  throw new SplinepaceError(`${name}: cannot use ${value === null ? 'null' : typeof value} as its value`);
}

/** Options object -> [[name, text], ...], with what text cannot carry taken out. */
function optionPairs(options, special = {}) {
  const pairs = [];
  for (const [key, value] of Object.entries(options ?? {})) {
    if (value === undefined || value === null) continue;
    const name = optionName(key);
    if (name in special) {
      special[name](value);
      continue;
    }
    pairs.push([name, optionText(name, value)]);
  }
  return pairs;
}

function isPoint(p) {
  return Array.isArray(p) || (p !== null && typeof p === 'object' && typeof p.x === 'number');
}

/** Points as a flat Float64Array and a dimension: [[x, y(, z)], ...], [{x, y(, z)}, ...]
 *  (three.js vectors), or a flat array with options.dimension. */
function flatPoints(points, dimension) {
  if (ArrayBuffer.isView(points) || (Array.isArray(points) && points.length && typeof points[0] === 'number')) {
    if (dimension !== 2 && dimension !== 3) throw new SplinepaceError('points: a flat array needs {dimension: 2 or 3}');
    return { coords: Float64Array.from(points), dimension };
  }
  if (Array.isArray(points) && points.length === 0) return { coords: new Float64Array(0), dimension: dimension ?? 2 };
  if (!Array.isArray(points) || !points.every(isPoint)) {
    throw new SplinepaceError('points must be an array of [x, y(, z)] or {x, y(, z)}, or a flat array with a dimension');
  }
  const dim = dimension ?? (Array.isArray(points[0]) ? points[0].length : (typeof points[0].z === 'number' && !points[0].isVector2 ? 3 : 2));
  if (dim !== 2 && dim !== 3) throw new SplinepaceError('points: each point needs 2 or 3 coordinates');
  const coords = new Float64Array(points.length * dim);
  points.forEach((p, i) => {
    const c = Array.isArray(p) ? p : dim === 3 ? [p.x, p.y, p.z] : [p.x, p.y];
    if (c.length !== dim) throw new SplinepaceError(`points[${i}]: ${c.length} coordinates where the first point has ${dim}`);
    for (let k = 0; k < dim; ++k) coords[i * dim + k] = c[k];
  });
  return { coords, dimension: dim };
}

function numbers(name, values) {
  if (!(Array.isArray(values) || ArrayBuffer.isView(values))) throw new SplinepaceError(`${name}: expected an array of numbers`);
  return Float64Array.from(values);
}

/** A fitted curve with its exact arc-length table. Call delete() when done (wasm memory). */
export class Path {
  #handle;
  #knots;

  /** Made by Splinepace.fit() and svgPath(). */
  constructor(handle) {
    this.#handle = handle;
  }

  #live() {
    if (!this.#handle) throw new SplinepaceError('this path was deleted');
    return this.#handle;
  }

  /** 2 or 3. */
  get dimension() { return this.#live().dimension(); }
  /** Exact arc length from the first point to the last (to rounding). */
  get length() { return this.#live().length(); }
  get closed() { return this.#live().closed(); }
  /** Global parameter tau at each knot, first to last point. */
  get knots() { return (this.#knots ??= this.#live().knots()); }
  /** What a run's summary says of the fit: input, curve, end, segments, ... */
  get summary() { return JSON.parse(this.#live().summary()); }

  /** Samples by a rule and a method, every option of `splinepace sample` (camelCase or as
   *  the command spells it): {x, y, (z,) s, t, tau, ..., summary}, columns as Float64Arrays. */
  sample(options = {}) {
    const arrays = {};
    let features, speed, speedExpr;
    const pairs = optionPairs(options, {
      positions: (v) => (typeof v === 'string' ? arrays.file = v : (arrays.positions = numbers('positions', v))),
      increments: (v) => (typeof v === 'string' ? arrays.file = v : (arrays.increments = numbers('increments', v))),
      features: (v) => {
        if (typeof v !== 'object' || ArrayBuffer.isView(v)) throw new SplinepaceError('features: expected {s: [...], name: [...]}');
        const names = Object.keys(v);
        features = { names, columns: names.map((n) => numbers(`features.${n}`, v[n])) };
      },
      speed: (v) => {
        // A JavaScript throw must not cross the C++ frames (it would skip their destructors).
        if (typeof v === 'function') {
          speed = (point) => {
            try {
              return v(point);
            } catch (e) {
              return { thrown: String(e?.message ?? e) };
            }
          };
        } else {
          speedExpr = optionText('speed', v);
        }
      },
    });
    if (speedExpr !== undefined) pairs.push(['speed-expr', speedExpr]);
    if (arrays.file !== undefined) throw new SplinepaceError('positions and increments take the numbers themselves, not a file name');
    const result = unwrap(this.#live().sample(pairs, arrays, features, speed));
    const out = { ...result.columns };
    out.summary = JSON.parse(result.summary);
    return out;
  }

  /** The point at arc length s from the first point (0 <= s <= length). */
  pointAt(s) { return Array.from(this.pointsAt([s])); }
  /** The points at many arc lengths: dimension numbers each, in one Float64Array. */
  pointsAt(lengths) { return unwrap(this.#live().pointsAt(numbers('lengths', lengths))); }
  /** The unit tangent at arc length s, and at many. */
  tangentAt(s) { return Array.from(this.tangentsAt([s])); }
  tangentsAt(lengths) { return unwrap(this.#live().tangentsAt(numbers('lengths', lengths))); }
  /** Points and unit tangents at global parameters tau (knots[0] <= tau <= knots[last]). */
  pointsAtParameter(taus) { return unwrap(this.#live().pointsAtParameter(numbers('taus', taus))); }
  tangentsAtParameter(taus) { return unwrap(this.#live().tangentsAtParameter(numbers('taus', taus))); }
  /** Arc length s(tau), and its inverse tau(s). */
  lengthsAtParameter(taus) { return unwrap(this.#live().lengthsAtParameter(numbers('taus', taus))); }
  parametersAt(lengths) { return unwrap(this.#live().parametersAt(numbers('lengths', lengths))); }

  /** Frees the path's wasm memory; the path cannot be used afterwards. */
  delete() {
    if (this.#handle) this.#handle.delete();
    this.#handle = null;
  }
}
if (typeof Symbol.dispose === 'symbol') Path.prototype[Symbol.dispose] = Path.prototype.delete;

/** One instance of the WebAssembly module. */
export class Splinepace {
  #core;

  constructor(core) {
    this.#core = core;
    /** The library version. */
    this.version = core.version();
  }

  /** Fits a curve through points with the command's curve options: {curve: "catmull-rom",
   *  alpha: 0.5, end: "periodic", ...}; {dimension} for a flat array; {tcb: [[t, c, b], ...]}. */
  fit(points, options = {}) {
    let dimension, tcb;
    const pairs = optionPairs(options, {
      dimension: (v) => (dimension = v),
      tcb: (v) => (tcb = Float64Array.from(Array.from(v).flatMap((row) => Array.from(row)))),
    });
    const flat = flatPoints(points, dimension);
    return new Path(unwrap(this.#core.fit(flat.coords, flat.dimension, pairs, tcb)));
  }

  /** A path from SVG path data (M L H V C S Q T A Z), with the curve options ({subpath}). */
  svgPath(d, options = {}) {
    if (typeof d !== 'string') throw new SplinepaceError('svgPath: expected the path data as a string');
    return new Path(unwrap(this.#core.svgPath([['svg-path', d], ...optionPairs(options)])));
  }

  /** The options of fit() and sample(): [{name, value, group, help}], as the command lists them. */
  options() { return this.#core.optionTable(); }

  /** Runs the `splinepace` command line on the in-memory files of `fs`:
   *  command(["sample", "--in", "/p.csv", "--count", "5"]) -> {status, stdout, stderr}. */
  command(args) { return this.#core.run(args); }
  /** Emscripten's in-memory file system that command() reads and writes. */
  get fs() { return this.#core.FS; }
  /** The points of an input as the command reads them (for editors such as the page). */
  readInput(source) { return this.#core.readInput(source); }
  /** The bundled figure-eight of the paper, as CSV text. */
  figureEightCsv() { return this.#core.figureEightCsv(); }
}

/** Loads the module: `const sp = await splinepace();`. Options go to Emscripten (print, printErr). */
export default async function splinepace(moduleOptions = {}) {
  return new Splinepace(await createSplinepaceCore(moduleOptions));
}
