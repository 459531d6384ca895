// Teaching overlays: the two-link reachable annulus, the manipulability ellipsoid at an effector, and the reachable
// workspace sampled by forward kinematics.
import * as THREE from 'three';

/**
 * For a planar two-link arm (two revolute joints with parallel axes and one effector): the lengths L1, L2, the
 * shoulder position and the plane's normal. Null for any other scene.
 */
export function twoLinkGeometry(scene, fk) {
  const revolute = scene.links.filter((l) => l.joint.type !== 'fixed');
  if (
    scene.dof !== 2 ||
    revolute.length !== 2 ||
    revolute.some((l) => l.joint.type !== 'revolute') ||
    scene.effectors.length !== 1
  )
    return null;
  const at = (packed, i) => new THREE.Vector3(packed[i * 7], packed[i * 7 + 1], packed[i * 7 + 2]);
  const rot = (i) =>
    new THREE.Quaternion(fk.links[i * 7 + 3], fk.links[i * 7 + 4], fk.links[i * 7 + 5], fk.links[i * 7 + 6]);
  const [a, b] = revolute.map((l) => scene.links.indexOf(l));
  const n1 = new THREE.Vector3(...scene.links[a].joint.axis).normalize().applyQuaternion(rot(a));
  const n2 = new THREE.Vector3(...scene.links[b].joint.axis).normalize().applyQuaternion(rot(b));
  if (Math.abs(n1.dot(n2)) < 0.999) return null;
  const shoulder = at(fk.links, a);
  const elbow = at(fk.links, b);
  const hand = at(fk.effectors, 0);
  const flat = (v) => v.clone().sub(shoulder).projectOnPlane(n1);
  const L1 = flat(elbow).length();
  const L2 = flat(hand).sub(flat(elbow)).length();
  return { L1, L2, shoulder, normal: n1 };
}

/**
 * The lecture's cases for a two-link arm and a target point: no solution outside the annulus (or off the arm's
 * plane), one on its boundary (arm stretched or folded), two inside (elbow up and down), infinitely many at the
 * shoulder when L1 = L2. Boundaries count within 0.5 % of the reach. { count, word, text, r }.
 */
export function solutionCount({ L1, L2, shoulder, normal }, target) {
  const v = new THREE.Vector3(...target).sub(shoulder);
  const off = Math.abs(v.dot(normal));
  const r = v.projectOnPlane(normal).length();
  const inner = Math.abs(L1 - L2);
  const outer = L1 + L2;
  const tol = Math.max(1e-9, 0.005 * outer);
  const f = (x) => Number(x.toFixed(3));
  if (off > tol)
    return { count: 0, r, word: 'No solution:', text: `the target is ${f(off)} off the arm\u2019s plane, which is all it can reach.` };
  if (inner <= tol && r <= tol)
    return { count: Infinity, r, word: 'Infinitely many solutions:', text: 'L1 = L2 and the target is at the shoulder, so \u03b81 is free.' };
  if (r > outer + tol)
    return { count: 0, r, word: 'No solution:', text: `outside the annulus (r > L1 + L2 = ${f(outer)}); the closest approach is the arm stretched toward it.` };
  if (r < inner - tol)
    return { count: 0, r, word: 'No solution:', text: `inside the hole (r < |L1 \u2212 L2| = ${f(inner)}); the closest approach is the arm folded.` };
  if (r >= outer - tol)
    return { count: 1, r, word: 'One solution:', text: 'on the outer boundary, the arm fully stretched (\u03b82 = 0).' };
  if (r <= inner + tol)
    return { count: 1, r, word: 'One solution:', text: 'on the inner boundary, the arm folded back (\u03b82 = \u03c0).' };
  return { count: 2, r, word: 'Two solutions:', text: 'inside the annulus: elbow up and elbow down, mirror images about the line to the target.' };
}

/** The ring |L1 − L2| ≤ r ≤ L1 + L2 in the arm's plane, with its edges drawn. */
export function annulusObject({ L1, L2, shoulder, normal }) {
  const group = new THREE.Group();
  const inner = Math.abs(L1 - L2);
  const outer = L1 + L2;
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

/** Eigen-decomposition of a symmetric 3×3 matrix (cyclic Jacobi): { values, vectors (columns) }. */
export function symmetricEigen3(m) {
  const a = m.map((row) => row.slice());
  const v = [
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
  ];
  for (let sweep = 0; sweep < 30; sweep++) {
    let off = 0;
    for (const [p, q] of [
      [0, 1],
      [0, 2],
      [1, 2],
    ]) {
      off += a[p][q] ** 2;
      if (Math.abs(a[p][q]) < 1e-15) continue;
      const theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
      const t = Math.sign(theta || 1) / (Math.abs(theta) + Math.sqrt(theta * theta + 1));
      const c = 1 / Math.sqrt(t * t + 1);
      const s = t * c;
      for (let k = 0; k < 3; k++) {
        const akp = a[k][p];
        const akq = a[k][q];
        a[k][p] = c * akp - s * akq;
        a[k][q] = s * akp + c * akq;
      }
      for (let k = 0; k < 3; k++) {
        const apk = a[p][k];
        const aqk = a[q][k];
        a[p][k] = c * apk - s * aqk;
        a[q][k] = s * apk + c * aqk;
      }
      for (let k = 0; k < 3; k++) {
        const vkp = v[k][p];
        const vkq = v[k][q];
        v[k][p] = c * vkp - s * vkq;
        v[k][q] = s * vkp + c * vkq;
      }
    }
    if (off < 1e-24) break;
  }
  return { values: [a[0][0], a[1][1], a[2][2]], vectors: v };
}

/**
 * The velocity manipulability ellipsoid of the linear rows `rowOffset..rowOffset+2` of J: axes along the
 * eigenvectors of J_v J_vᵀ, radii the singular values times `scale`.
 */
export function ellipsoidObject(report, rowOffset, center, scale) {
  const { cols, data } = report;
  const jj = [0, 1, 2].map((r) =>
    [0, 1, 2].map((c) => {
      let sum = 0;
      for (let k = 0; k < cols; k++) sum += data[(rowOffset + r) * cols + k] * data[(rowOffset + c) * cols + k];
      return sum;
    }),
  );
  const { values, vectors } = symmetricEigen3(jj);
  const radii = values.map((l) => Math.max(Math.sqrt(Math.max(l, 0)) * scale, scale * 1e-3));
  const basis = new THREE.Matrix4().makeBasis(
    ...[0, 1, 2].map((i) => new THREE.Vector3(vectors[0][i], vectors[1][i], vectors[2][i])),
  );
  if (basis.determinant() < 0) basis.scale(new THREE.Vector3(1, 1, -1));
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
  group.quaternion.setFromRotationMatrix(basis);
  group.scale.set(...radii);
  group.position.set(...center);
  return group;
}

/** Samples `count` poses uniformly within the limits and returns the effectors' FK positions (Float32Array). */
export function sampleWorkspace(scene, count) {
  const ranges = scene.joints.map((j) => j.limits ?? (j.type === 'prismatic' ? [-1, 1] : [-Math.PI, Math.PI]));
  const ne = scene.effectors.length;
  const points = new Float32Array(count * ne * 3);
  const pose = new Float64Array(scene.dof);
  for (let s = 0; s < count; s++) {
    ranges.forEach(([lo, hi], i) => (pose[i] = lo + Math.random() * (hi - lo)));
    const { effectors } = scene.forwardKinematics(pose);
    for (let e = 0; e < ne; e++) points.set(effectors.subarray(e * 7, e * 7 + 3), (s * ne + e) * 3);
  }
  return points;
}

export function workspaceObject(points, color = 0x7fd1ff) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(points, 3));
  return new THREE.Points(
    geometry,
    new THREE.PointsMaterial({ color, size: 2, sizeAttenuation: false, transparent: true, opacity: 0.55 }),
  );
}
