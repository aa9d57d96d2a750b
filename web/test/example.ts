// The README's examples, type-checked by `tsc --noEmit` against the package's declarations.
import splinepace, { Path, Samples, SplinepaceError } from 'splinepace';
import { SplinepaceCurve } from 'splinepace/three';
import * as THREE from 'three';

const sp = await splinepace();
const path: Path = sp.fit([[0, 0], [1, 2], [3, 3], [4, 0]], { curve: 'catmull-rom', alpha: 0.5 });
const run: Samples = path.sample({ count: 60, rule: 'ease', ease: 'ease-in-out' });
const xs: Float64Array = run.x;
const count: number = run.summary.count;
const p: number[] = path.pointAt(path.length / 2);
const slow = path.sample({ count: 30, rule: 'speed', speed: (q) => 1 + q.kappa });
console.log(xs.length, count, p, slow.s?.length);
try {
  path.sample({ count: 1 });
} catch (e) {
  if (e instanceof SplinepaceError) console.log(e.message);
}
path.delete();

const points = [new THREE.Vector3(0, 0, 0), new THREE.Vector3(1, 2, 0), new THREE.Vector3(3, 3, 1)];
const curve = await SplinepaceCurve.fromCatmullRom(new THREE.CatmullRomCurve3(points, false, 'centripetal'));
const spaced: THREE.Vector3[] = curve.getSpacedPoints(100);
const tangent: THREE.Vector3 = curve.getTangentAt(0.5);
const tube = new THREE.TubeGeometry(curve, 64, 0.1, 8);
console.log(spaced.length, tangent, tube.type, curve.getLength());
curve.dispose();
