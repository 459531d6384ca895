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
    return {
      count: 0,
      r,
      word: 'No solution:',
      text: `the target is ${f(off)} off the arm\u2019s plane, which is all it can reach.`,
    };
  if (inner <= tol && r <= tol)
    return {
      count: Infinity,
      r,
      word: 'Infinitely many solutions:',
      text: 'L1 = L2 and the target is at the shoulder, so \u03b81 is free.',
    };
  if (r > outer + tol)
    return {
      count: 0,
      r,
      word: 'No solution:',
      text: `outside the annulus (r > L1 + L2 = ${f(outer)}); the closest approach is the arm stretched toward it.`,
    };
  if (r < inner - tol)
    return {
      count: 0,
      r,
      word: 'No solution:',
      text: `inside the hole (r < |L1 \u2212 L2| = ${f(inner)}); the closest approach is the arm folded.`,
    };
  if (r >= outer - tol)
    return {
      count: 1,
      r,
      word: 'One solution:',
      text: 'on the outer boundary, the arm fully stretched (\u03b82 = 0).',
    };
  if (r <= inner + tol)
    return {
      count: 1,
      r,
      word: 'One solution:',
      text: 'on the inner boundary, the arm folded back (\u03b82 = \u03c0).',
    };
  return {
    count: 2,
    r,
    word: 'Two solutions:',
    text: 'inside the annulus: elbow up and elbow down, mirror images about the line to the target.',
  };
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

/**
 * Samples `count` poses uniformly within the limits: the effectors' FK positions (Float32Array, xyz per point) and
 * their tool directions (the effector offset, or the link's z axis without one, turned into the world).
 */
export function sampleWorkspace(scene, count, { directions = false } = {}) {
  const ranges = scene.joints.map((j) => j.limits ?? (j.type === 'prismatic' ? [-1, 1] : [-Math.PI, Math.PI]));
  const ne = scene.effectors.length;
  const points = new Float32Array(count * ne * 3);
  const dirs = directions ? new Float32Array(count * ne * 3) : null;
  const tools = scene.effectors.map((e) => {
    const v = new THREE.Vector3(...e.offset);
    return v.lengthSq() > 1e-18 ? v.normalize() : new THREE.Vector3(0, 0, 1);
  });
  const pose = new Float64Array(scene.dof);
  const q = new THREE.Quaternion();
  const d = new THREE.Vector3();
  for (let s = 0; s < count; s++) {
    ranges.forEach(([lo, hi], i) => (pose[i] = lo + Math.random() * (hi - lo)));
    const { effectors } = scene.forwardKinematics(pose);
    for (let e = 0; e < ne; e++) {
      points.set(effectors.subarray(e * 7, e * 7 + 3), (s * ne + e) * 3);
      if (dirs) {
        q.set(effectors[e * 7 + 3], effectors[e * 7 + 4], effectors[e * 7 + 5], effectors[e * 7 + 6]);
        d.copy(tools[e]).applyQuaternion(q);
        dirs.set([d.x, d.y, d.z], (s * ne + e) * 3);
      }
    }
  }
  return directions ? { points, dirs } : points;
}

/** The common normal of a planar chain's joint axes (all revolute and parallel at the default pose), else null. */
export function planeNormal(scene) {
  const moving = scene.links.map((l, i) => [l, i]).filter(([l]) => l.joint.type !== 'fixed');
  if (!moving.length || moving.some(([l]) => l.joint.type !== 'revolute')) return null;
  const fk = scene.forwardKinematics(scene.defaultPose());
  const axes = moving.map(([l, i]) =>
    new THREE.Vector3(...l.joint.axis)
      .normalize()
      .applyQuaternion(new THREE.Quaternion(...fk.links.subarray(i * 7 + 3, i * 7 + 7))),
  );
  return axes.every((a) => Math.abs(a.dot(axes[0])) > 0.999) ? axes[0] : null;
}

const OCTANTS = [
  [1, 0, 0],
  [-1, 0, 0],
  [0, 1, 0],
  [0, -1, 0],
  [0, 0, 1],
  [0, 0, -1],
  ...[-1, 1].flatMap((x) => [-1, 1].flatMap((y) => [-1, 1].map((z) => [x, y, z].map((v) => v / Math.sqrt(3))))),
];

/**
 * An estimate of the dextrous workspace (points the effector reaches in any orientation): the samples are binned in
 * cells of the workspace, and a cell counts when its samples' tool directions cover nearly every direction — 10 of 12
 * sectors of the arm's plane for a planar chain, 12 of 14 directions in space; points alternate between the
 * `effectors` as sampleWorkspace writes them. Returns a mask per point.
 */
export function dextrousMask(points, dirs, reach, normal, effectors = 1) {
  const n = points.length / 3;
  const cell = reach / (normal ? 8 : 5);
  const bins = normal ? 12 : 14;
  const need = normal ? 10 : 12;
  const u = new THREE.Vector3();
  const w = new THREE.Vector3();
  if (normal) {
    u.set(1, 0, 0).projectOnPlane(normal);
    if (u.lengthSq() < 1e-6) u.set(0, 1, 0).projectOnPlane(normal);
    u.normalize();
    w.crossVectors(normal, u);
  }
  const cells = new Map();
  const keys = new Array(n);
  for (let i = 0; i < n; i++) {
    // Cells per effector: each effector's orientations count on their own.
    const key = `${i % effectors}:${[0, 1, 2].map((c) => Math.floor(points[i * 3 + c] / cell)).join(',')}`;
    keys[i] = key;
    const [x, y, z] = [dirs[i * 3], dirs[i * 3 + 1], dirs[i * 3 + 2]];
    let bin;
    if (normal) {
      const a = Math.atan2(x * w.x + y * w.y + z * w.z, x * u.x + y * u.y + z * u.z);
      bin = Math.min(bins - 1, Math.floor(((a + Math.PI) / (2 * Math.PI)) * bins));
    } else {
      let best = -2;
      OCTANTS.forEach(([ox, oy, oz], b) => {
        const dot = ox * x + oy * y + oz * z;
        if (dot > best) ((best = dot), (bin = b));
      });
    }
    let mask = cells.get(key) ?? 0;
    cells.set(key, mask | (1 << bin));
  }
  const dextrous = new Map();
  for (const [key, mask] of cells) {
    let bits = 0;
    for (let m = mask; m; m &= m - 1) bits++;
    dextrous.set(key, bits >= need);
  }
  return Uint8Array.from(keys, (k) => (dextrous.get(k) ? 1 : 0));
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
