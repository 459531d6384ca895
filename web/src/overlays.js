// Teaching overlays drawn from what the core computes: the two-link reachable annulus and its solution count, the
// manipulability ellipsoid at an effector, and the sampled reachable and dextrous workspace.
import * as THREE from 'three';

/**
 * The core's planar two-link arm for the scene's first effector: the lengths L1, L2, the annulus' radii, the shoulder
 * position and the plane's normal. Null for any other scene.
 */
export function twoLinkGeometry(scene) {
  const arm = scene.effectors.length ? scene.twoLinkArm(0) : null;
  if (!arm) return null;
  return {
    effector: arm.effector,
    L1: arm.l1,
    L2: arm.l2,
    inner: arm.inner,
    outer: arm.outer,
    shoulder: new THREE.Vector3(...arm.origin),
    normal: new THREE.Vector3(...arm.axis),
  };
}

const f3 = (x) => Number(x.toFixed(3));

/** The lecture's words for each of the core's cases (scene.twoLinkSolutions). */
const CASE_WORDS = {
  'off-plane': (c) => [
    'No solution:',
    `the target is ${f3(Math.abs(c.height))} off the arm\u2019s plane, which is all it can reach.`,
  ],
  'at-shoulder': () => ['Infinitely many solutions:', 'L1 = L2 and the target is at the shoulder, so \u03b81 is free.'],
  outside: (c) => [
    'No solution:',
    `outside the annulus (r > L1 + L2 = ${f3(c.outer)}); the closest approach is the arm stretched toward it.`,
  ],
  'in-hole': (c) => [
    'No solution:',
    `inside the hole (r < |L1 \u2212 L2| = ${f3(c.inner)}); the closest approach is the arm folded.`,
  ],
  'outer-boundary': () => ['One solution:', 'on the outer boundary, the arm fully stretched (\u03b82 = 0).'],
  'inner-boundary': () => ['One solution:', 'on the inner boundary, the arm folded back (\u03b82 = \u03c0).'],
  inside: () => [
    'Two solutions:',
    'inside the annulus: elbow up and elbow down, mirror images about the line to the target.',
  ],
};

/**
 * The lecture's cases for the two-link arm `arm` (twoLinkGeometry) and a target point, as the core counts them: no
 * solution outside the annulus or off the arm's plane, one on its boundary, two inside, infinitely many at the
 * shoulder when L1 = L2. { count, word, text, r }.
 */
export function solutionCount(scene, arm, target) {
  const c = scene.twoLinkSolutions(target, arm.effector);
  const [word, text] = CASE_WORDS[c.case](c);
  return { count: c.count, r: c.radius, word, text };
}

/** The ring |L1 − L2| ≤ r ≤ L1 + L2 in the arm's plane, with its edges drawn. */
export function annulusObject({ inner, outer, shoulder, normal }) {
  const group = new THREE.Group();
  const fill = new THREE.Mesh(
    new THREE.RingGeometry(inner, outer, 128, 1),
    new THREE.MeshBasicMaterial({
      color: 0x2bb39a,
      transparent: true,
      opacity: 0.1,
      side: THREE.DoubleSide,
      depthWrite: false,
    }),
  );
  group.add(fill);
  for (const r of [inner, outer]) {
    if (r < 1e-9) continue;
    const circle = new THREE.EllipseCurve(0, 0, r, r).getPoints(128).map((p) => new THREE.Vector3(p.x, p.y, 0));
    group.add(
      new THREE.LineLoop(
        new THREE.BufferGeometry().setFromPoints(circle),
        new THREE.LineBasicMaterial({ color: 0x2bb39a }),
      ),
    );
  }
  group.position.copy(shoulder);
  group.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), normal);
  group.userData = { inner, outer };
  return group;
}

/**
 * The velocity manipulability ellipsoid the core computed (report.ellipsoid of solver.jacobian()): its axes and
 * radii (the singular values of J_v) drawn times `scale`, at the effector.
 */
export function ellipsoidObject(ellipsoid, scale) {
  const group = new THREE.Group();
  const mesh = new THREE.Mesh(
    new THREE.SphereGeometry(1, 32, 16),
    new THREE.MeshStandardMaterial({ color: 0xffd166, transparent: true, opacity: 0.16, depthWrite: false }),
  );
  const wire = new THREE.LineSegments(
    new THREE.EdgesGeometry(new THREE.SphereGeometry(1, 12, 6), 25),
    new THREE.LineBasicMaterial({ color: 0xffd166, transparent: true, opacity: 0.3 }),
  );
  group.add(mesh, wire);
  group.userData.ellipsoid = true;
  return placeEllipsoid(group, ellipsoid, scale);
}

/** Moves an ellipsoidObject to a new { center, radii, axes } (a playing solver's: no new geometry per update). */
export function placeEllipsoid(group, { center, radii, axes }, scale) {
  const axis = (k) => new THREE.Vector3(axes[3 * k], axes[3 * k + 1], axes[3 * k + 2]);
  // A flat axis is still drawn, as a thin disc.
  const drawn = Array.from(radii, (r) => Math.max(r * scale, scale * 1e-3));
  group.quaternion.setFromRotationMatrix(new THREE.Matrix4().makeBasis(axis(0), axis(1), axis(2)));
  group.scale.set(...drawn);
  group.position.set(...center);
  return group;
}

/**
 * The core's workspace samples (scene.sampleWorkspace, seeded, so the cloud is the same each time): the effectors'
 * positions (Float32Array, xyz per point, as three.js draws them) and the core's dextrous mask per point.
 */
export function sampleWorkspace(scene, count, seed = 1) {
  const { points, dextrous } = scene.sampleWorkspace(count, seed);
  return { points: Float32Array.from(points), mask: dextrous };
}

/** The normal of the plane the chain moves in (the core's rule, scene.planeNormal), else null. */
export function planeNormal(scene) {
  const n = scene.planeNormal();
  return n ? new THREE.Vector3(...n) : null;
}

export const WORKSPACE_COLORS = { reachable: 0x7fd1ff, dextrous: 0xffd166 };

export function workspaceObject(points, mask = null) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(points, 3));
  const colors = new Float32Array(points.length);
  const a = new THREE.Color(WORKSPACE_COLORS.reachable);
  const b = new THREE.Color(WORKSPACE_COLORS.dextrous);
  for (let i = 0; i < points.length / 3; i++) (mask?.[i] ? b : a).toArray(colors, i * 3);
  geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
  return new THREE.Points(
    geometry,
    new THREE.PointsMaterial({ vertexColors: true, size: 2, sizeAttenuation: false, transparent: true, opacity: 0.6 }),
  );
}
