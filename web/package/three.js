// A three.js Curve with exact arc length: getPointAt, getSpacedPoints, getLength and
// getTangentAt place points by the library's arc length (to rounding) instead of three's
// polyline of arcLengthDivisions (200) chords. getPoint(t) follows three's own convention for
// a curve through points (t spread evenly over the segments), so a curve made from a
// CatmullRomCurve3 is the same curve, point for point.
import { Curve, Vector2, Vector3 } from 'three';
import splinepace, { SplinepaceError } from './splinepace.js';

let shared = null;
/** The module instance the curves share (loaded on first use). */
function instance() {
  shared ??= splinepace();
  return shared;
}

const clamp01 = (u) => Math.min(1, Math.max(0, u));

export class SplinepaceCurve extends Curve {
  /** A curve through THREE.Vector3 or Vector2 points (or [x, y(, z)]) with the fit options of
   *  splinepace's fit(): {curve: "catmull-rom", alpha: 0.5} unless you say otherwise. */
  static async fromPoints(points, options = {}) {
    const sp = await instance();
    return new SplinepaceCurve(sp.fit(points, { curve: 'catmull-rom', alpha: 0.5, ...options }));
  }

  /** The same curve as a THREE.CatmullRomCurve3: its points, closed flag, curveType
   *  (centripetal, chordal, catmullrom) and tension (catmullrom only; 0.5 is Catmull–Rom). */
  static async fromCatmullRom(curve) {
    const points = curve.points;
    const end = curve.closed ? { end: 'periodic' } : {};
    let options;
    if (curve.curveType === 'centripetal') options = { curve: 'catmull-rom', alpha: 0.5, ...end };
    else if (curve.curveType === 'chordal') options = { curve: 'catmull-rom', alpha: 1, ...end };
    else if (curve.curveType === 'catmullrom') {
      // three's tangent tension (P_{i+1} - P_{i-1}) is Kochanek–Bartels' (1 - T)/2 with T = 1 - 2 tension.
      const tension = curve.tension ?? 0.5;
      options = tension === 0.5
        ? { curve: 'catmull-rom', alpha: 0, ...end }
        : { curve: 'kochanek-bartels', alpha: 0, tcb: points.map(() => [1 - 2 * tension, 0, 0]), ...end };
    } else {
      throw new SplinepaceError(`fromCatmullRom: unknown curveType ${curve.curveType}`);
    }
    const sp = await instance();
    return new SplinepaceCurve(sp.fit(points.map((p) => [p.x, p.y, p.z]), options), { vector: Vector3 });
  }

  /** A curve on a path of the package (sp.fit or sp.svgPath); the curve owns it (dispose()).
   *  Clones (three's clone()) share the path: dispose of it once, when none is used any more. */
  constructor(path, { vector } = {}) {
    super();
    this.type = 'SplinepaceCurve';
    if (!path) return;  // three's clone(): copy() fills it in
    this.path = path;
    this.Vector = vector ?? (path.dimension === 3 ? Vector3 : Vector2);
    const knots = path.knots;
    this.segments = knots.length - 1;
    this.knots = knots;
  }

  #vector(c, i, target) {
    const v = target ?? new this.Vector();
    const d = this.path.dimension;
    if (v.isVector3) v.set(c[i * d], c[i * d + 1], d === 3 ? c[i * d + 2] : 0);
    else v.set(c[i * d], c[i * d + 1]);
    return v;
  }

  /** tau of three's t: segment floor(t n), at the same fraction of its parameter interval. */
  parameterOf(t) {
    const n = this.segments;
    const p = clamp01(t) * n;
    const i = Math.min(Math.floor(p), n - 1);
    const k = this.knots;
    return i === n - 1 && p >= n ? k[n] : k[i] + (p - i) * (k[i + 1] - k[i]);
  }

  getPoint(t, target) { return this.#vector(this.path.pointsAtParameter([this.parameterOf(t)]), 0, target); }
  getPointAt(u, target) { return this.#vector(this.path.pointsAt([clamp01(u) * this.path.length]), 0, target); }
  getTangent(t, target) { return this.#vector(this.path.tangentsAtParameter([this.parameterOf(t)]), 0, target); }
  getTangentAt(u, target) { return this.#vector(this.path.tangentsAt([clamp01(u) * this.path.length]), 0, target); }

  /** divisions + 1 points at equal arc length, exactly. */
  getSpacedPoints(divisions = 5) {
    const L = this.path.length;
    const s = Float64Array.from({ length: divisions + 1 }, (_, i) => (i === divisions ? L : (L * i) / divisions));
    const c = this.path.pointsAt(s);
    return Array.from({ length: divisions + 1 }, (_, i) => this.#vector(c, i));
  }

  /** divisions + 1 points at equal steps of t (three's getPoints). */
  getPoints(divisions = 5) {
    const taus = Float64Array.from({ length: divisions + 1 }, (_, i) => this.parameterOf(i / divisions));
    const c = this.path.pointsAtParameter(taus);
    return Array.from({ length: divisions + 1 }, (_, i) => this.#vector(c, i));
  }

  getLength() { return this.path.length; }

  /** Exact arc lengths at t = i / divisions (three's table, here without chords). */
  getLengths(divisions = this.arcLengthDivisions) {
    const taus = Float64Array.from({ length: divisions + 1 }, (_, i) => this.parameterOf(i / divisions));
    return Array.from(this.path.lengthsAtParameter(taus));
  }

  updateArcLengths() {}  // nothing cached: the lengths are exact

  /** three's t at arc-length fraction u (or at `distance`), by the exact inverse. */
  getUtoTmapping(u, distance) {
    const L = this.path.length;
    const s = distance !== undefined && distance !== null ? Math.min(L, Math.max(0, distance)) : clamp01(u) * L;
    const tau = this.path.parametersAt([s])[0];
    const k = this.knots, n = this.segments;
    let i = 0, hi = n - 1;
    while (i < hi) {  // the segment whose knot interval holds tau
      const mid = (i + hi + 1) >> 1;
      if (k[mid] <= tau) i = mid; else hi = mid - 1;
    }
    return (i + (tau - k[i]) / (k[i + 1] - k[i])) / n;
  }

  copy(source) {
    super.copy(source);
    this.path = source.path;
    this.Vector = source.Vector;
    this.knots = source.knots;
    this.segments = source.segments;
    return this;
  }

  /** Frees the path's wasm memory. */
  dispose() { this.path.delete(); }
}
if (typeof Symbol.dispose === 'symbol') SplinepaceCurve.prototype[Symbol.dispose] = SplinepaceCurve.prototype.dispose;

export { splinepace };
