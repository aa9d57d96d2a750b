// Types of splinepace/three (three.js).
import { CatmullRomCurve3, Curve, Vector2, Vector3 } from 'three';
import splinepace, { FitOptions, Path } from './splinepace.js';

export class SplinepaceCurve<T extends Vector2 | Vector3 = Vector3> extends Curve<T> {
  static fromPoints(points: ReadonlyArray<Vector3>, options?: FitOptions): Promise<SplinepaceCurve<Vector3>>;
  static fromPoints(points: ReadonlyArray<Vector2>, options?: FitOptions): Promise<SplinepaceCurve<Vector2>>;
  static fromCatmullRom(curve: CatmullRomCurve3): Promise<SplinepaceCurve<Vector3>>;
  constructor(path: Path, options?: { vector?: typeof Vector2 | typeof Vector3 });
  readonly path: Path;
  readonly segments: number;
  readonly knots: Float64Array;
  /** The global parameter tau of three's t. */
  parameterOf(t: number): number;
  dispose(): void;
}

export { splinepace };
