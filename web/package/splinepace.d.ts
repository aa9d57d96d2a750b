// Types of the splinepace package (splinepace.js).

/** Points: [[x, y(, z)], ...], [{x, y(, z)}, ...] (three.js vectors), or a flat array with {dimension}. */
export type Points = ReadonlyArray<ReadonlyArray<number>> | ReadonlyArray<{ x: number; y: number; z?: number }>
  | Float64Array | ReadonlyArray<number>;

/** An option's value: the command's option text, or what becomes it (numbers, flags, lists). */
export type OptionValue = string | number | boolean | ReadonlyArray<number> | ReadonlyArray<string> | undefined;

/** The curve options of `splinepace measure` (camelCase or the command's spelling). */
export interface FitOptions {
  curve?: 'natural' | 'catmull-rom' | 'kochanek-bartels' | 'bezier' | string;
  alpha?: number;
  end?: 'natural' | 'clamped' | 'periodic' | 'not-a-knot' | string;
  param?: string;
  extra?: string;
  startTangent?: ReadonlyArray<number>;
  endTangent?: ReadonlyArray<number>;
  /** For a flat array of coordinates. */
  dimension?: 2 | 3;
  /** kochanek-bartels: [tension, continuity, bias] per point. */
  tcb?: ReadonlyArray<ReadonlyArray<number>>;
  subpath?: number;
  [option: string]: OptionValue | ReadonlyArray<ReadonlyArray<number>>;
}

/** What the speed function of the speed rule sees at a place on the path. */
export interface SpeedPoint {
  /** arc length as a fraction 0..1 */ s: number;
  /** arc length */ S: number;
  K: number;
  kappa: number;
  x: number;
  y: number;
  z: number;
}

/** Every option of `splinepace sample` (camelCase or the command's spelling), with arrays where the
 *  command takes a file and a function for the speed. */
export interface SampleOptions {
  count?: number;
  rule?: string;
  ease?: string;
  method?: 'exact' | 'fast' | 'paper' | string;
  fps?: number;
  duration?: number;
  spacing?: number;
  columns?: ReadonlyArray<string> | string;
  speed?: string | ((p: SpeedPoint) => number);
  positions?: ArrayLike<number>;
  increments?: ArrayLike<number>;
  features?: Record<string, ArrayLike<number>>;
  [option: string]: OptionValue | ArrayLike<number> | Record<string, ArrayLike<number>> | ((p: SpeedPoint) => number);
}

/** The run's summary, as the command's --summary-only prints it. */
export interface Summary {
  count: number;
  length: number;
  warnings?: string[];
  [key: string]: unknown;
}

/** The samples: one Float64Array per column (x, y, z, s, t, tau, time, speed, ... as the run has
 *  them) and the summary. */
export interface Samples {
  x: Float64Array;
  y: Float64Array;
  z?: Float64Array;
  s?: Float64Array;
  t?: Float64Array;
  tau?: Float64Array;
  time?: Float64Array;
  speed?: Float64Array;
  summary: Summary;
  [column: string]: Float64Array | Summary | undefined;
}

export class SplinepaceError extends Error {}

export interface OptionInfo { name: string; value: string; group: string; help: string }

export class Path {
  readonly dimension: 2 | 3;
  /** Exact arc length from the first point to the last. */
  readonly length: number;
  readonly closed: boolean;
  readonly knots: Float64Array;
  readonly summary: Record<string, unknown>;
  sample(options?: SampleOptions): Samples;
  pointAt(s: number): number[];
  pointsAt(lengths: ArrayLike<number>): Float64Array;
  tangentAt(s: number): number[];
  tangentsAt(lengths: ArrayLike<number>): Float64Array;
  pointsAtParameter(taus: ArrayLike<number>): Float64Array;
  tangentsAtParameter(taus: ArrayLike<number>): Float64Array;
  lengthsAtParameter(taus: ArrayLike<number>): Float64Array;
  parametersAt(lengths: ArrayLike<number>): Float64Array;
  delete(): void;
  [Symbol.dispose](): void;
}

export interface CommandResult { status: number; stdout: string; stderr: string }

export class Splinepace {
  readonly version: string;
  fit(points: Points, options?: FitOptions): Path;
  svgPath(d: string, options?: FitOptions): Path;
  options(): OptionInfo[];
  command(args: ReadonlyArray<string>): CommandResult;
  readonly fs: unknown;
  readInput(source: { in?: string; svgPath?: string; pathId?: string; subpath?: number }): unknown;
  figureEightCsv(): string;
}

export default function splinepace(moduleOptions?: { print?: (text: string) => void; printErr?: (text: string) => void }): Promise<Splinepace>;
