// An independent reference for the package tests: piecewise cubics in power form, their arc
// length by composite Gauss–Legendre quadrature (nodes found here by Newton's method on the
// Legendre polynomial) and its inverse by bisection. Nothing of splinepace is used.

/** Nodes and weights of the n-point Gauss–Legendre rule on [0, 1]. */
function gaussLegendre(n) {
  const nodes = [], weights = [];
  for (let i = 1; i <= n; ++i) {
    let x = Math.cos((Math.PI * (i - 0.25)) / (n + 0.5));
    let dp = 0;
    for (let it = 0; it < 100; ++it) {
      let p0 = 1, p1 = x;
      for (let k = 2; k <= n; ++k) [p0, p1] = [p1, ((2 * k - 1) * x * p1 - (k - 1) * p0) / k];
      dp = (n * (x * p1 - p0)) / (x * x - 1);
      const dx = p1 / dp;
      x -= dx;
      if (Math.abs(dx) < 1e-16) break;
    }
    nodes.push((1 - x) / 2);
    weights.push(1 / ((1 - x * x) * dp * dp));  // 2 / ((1 - x^2) P'^2), halved for [0, 1]
  }
  return { nodes, weights };
}

const RULE = gaussLegendre(10);
const PANELS = 64;

/** A cubic c[k][d] t^k on [0, 1] per coordinate d. */
export function cubicFromBezier(p0, p1, p2, p3) {
  return p0.map((_, d) => [p0[d], 3 * (p1[d] - p0[d]), 3 * (p0[d] - 2 * p1[d] + p2[d]), p3[d] - p0[d] + 3 * (p1[d] - p2[d])]);
}

/** The Hermite cubic on [0, 1] from p0 to p1 with end derivatives m0, m1. */
export function cubicFromHermite(p0, p1, m0, m1) {
  return p0.map((_, d) => [p0[d], m0[d], 3 * (p1[d] - p0[d]) - 2 * m0[d] - m1[d], 2 * (p0[d] - p1[d]) + m0[d] + m1[d]]);
}

/** The segments of a centripetal/chordal Catmull–Rom through `points` (arrays), written from
 *  the Barry–Goldman tangent m_i = (h_i a + h_{i-1} b)/(h_{i-1} + h_i), a and b the one-sided
 *  slopes, h = |ΔP|^alpha, each segment on [0, 1] (tangents times h_i); open curves reflect
 *  the end points (2 P_1 - P_2), closed ones wrap. */
export function catmullRomCubics(points, alpha, closed) {
  const n = points.length;
  const sub = (a, b) => a.map((v, d) => v - b[d]);
  const dist = (a, b) => Math.hypot(...sub(a, b));
  const at = (i) => {
    if (closed) return points[((i % n) + n) % n];
    if (i < 0) return points[0].map((v, d) => 2 * v - points[1][d]);
    if (i >= n) return points[n - 1].map((v, d) => 2 * v - points[n - 2][d]);
    return points[i];
  };
  const segments = closed ? n : n - 1;
  const cubics = [];
  for (let i = 0; i < segments; ++i) {
    const q = [at(i - 1), at(i), at(i + 1), at(i + 2)];
    const h = [0, 1, 2].map((k) => dist(q[k + 1], q[k]) ** alpha);
    const slope = (k) => sub(q[k + 1], q[k]).map((v) => v / h[k]);
    const tangent = (k) => slope(k - 1).map((a, d) => (h[k] * a + h[k - 1] * slope(k)[d]) / (h[k - 1] + h[k]));
    const m0 = tangent(1).map((v) => v * h[1]), m1 = tangent(2).map((v) => v * h[1]);
    cubics.push(cubicFromHermite(q[1], q[2], m0, m1));
  }
  return cubics;
}

export function evaluate(c, t) {
  return c.map(([a0, a1, a2, a3]) => ((a3 * t + a2) * t + a1) * t + a0);
}

function speed(c, t) {
  let s2 = 0;
  for (const [, a1, a2, a3] of c) {
    const v = (3 * a3 * t + 2 * a2) * t + a1;
    s2 += v * v;
  }
  return Math.sqrt(s2);
}

/** Arc length of cubic c over [a, b], Gauss–Legendre on `panels` equal panels. */
function lengthOver(c, a, b, panels = PANELS) {
  let total = 0;
  const w = (b - a) / panels;
  for (let p = 0; p < panels; ++p) {
    const lo = a + p * w;
    let sum = 0;
    for (let k = 0; k < RULE.nodes.length; ++k) sum += RULE.weights[k] * speed(c, lo + w * RULE.nodes[k]);
    total += sum * w;
  }
  return total;
}

/** Arc length along a list of cubics: length, and the point at arc length s. */
export class ReferencePath {
  constructor(cubics) {
    this.cubics = cubics;
    this.knotLength = [0];
    for (const c of cubics) this.knotLength.push(this.knotLength.at(-1) + lengthOver(c, 0, 1));
    this.length = this.knotLength.at(-1);
  }

  /** Segment and local t at arc length s (bisection on the segment's own length). */
  locate(s) {
    let i = 0;
    while (i < this.cubics.length - 1 && this.knotLength[i + 1] <= s) ++i;
    const c = this.cubics[i], want = s - this.knotLength[i];
    let lo = 0, hi = 1;
    for (let it = 0; it < 60; ++it) {
      const mid = (lo + hi) / 2;
      if (lengthOver(c, 0, mid) < want) lo = mid; else hi = mid;
    }
    return { segment: i, t: (lo + hi) / 2 };
  }

  pointAt(s) {
    const { segment, t } = this.locate(s);
    return evaluate(this.cubics[segment], t);
  }
}
