// ikplay/three: IKSolver as a drop-in for three.js's CCDIKSolver on the skinned mesh of three's CCDIKSolver
// documentation example (both solvers run by the same app code), rotationMin/rotationMax and limitation respected,
// scaled hierarchies, and sceneFromObject3D/applyPose checked against three's own world matrices.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import {
  Bone,
  CylinderGeometry,
  Float32BufferAttribute,
  Group,
  Matrix4,
  MeshBasicMaterial,
  Object3D,
  Quaternion,
  Skeleton,
  SkinnedMesh,
  Uint16BufferAttribute,
  Vector3,
} from 'three';
import { CCDIKSolver } from 'three/addons/animation/CCDIKSolver.js';
import { loadIkplay } from 'ikplay';
import { IKSolver, applyPose, sceneFromObject3D } from 'ikplay/three';
import { seededRandom } from './fixtures.mjs';

const ik = await loadIkplay();

// The documentation example: a cylinder skinned to root -> bone0 -> bone1 -> bone2 -> bone3 (the effector), and a
// target bone under the root; bone indices 0..5 as there.
function docsMesh() {
  const segmentHeight = 8;
  const height = segmentHeight * 4;
  const geometry = new CylinderGeometry(5, 5, height, 5, 4 * 3, true);
  const position = geometry.attributes.position;
  const skinIndices = [];
  const skinWeights = [];
  const vertex = new Vector3();
  for (let i = 0; i < position.count; i++) {
    vertex.fromBufferAttribute(position, i);
    const y = vertex.y + height / 2;
    const skinIndex = Math.min(3, Math.floor(y / segmentHeight));
    const skinWeight = (y % segmentHeight) / segmentHeight;
    skinIndices.push(skinIndex + 1, Math.min(4, skinIndex + 2), 0, 0);
    skinWeights.push(1 - skinWeight, skinWeight, 0, 0);
  }
  geometry.setAttribute('skinIndex', new Uint16BufferAttribute(skinIndices, 4));
  geometry.setAttribute('skinWeight', new Float32BufferAttribute(skinWeights, 4));

  const bones = [];
  const root = new Bone();
  root.name = 'root';
  root.position.y = -12;
  bones.push(root);
  let previous = new Bone();
  previous.name = 'bone0';
  root.add(previous);
  bones.push(previous);
  for (let i = 1; i <= 3; i++) {
    const bone = new Bone();
    bone.name = `bone${i}`;
    bone.position.y = segmentHeight;
    previous.add(bone);
    bones.push(bone);
    previous = bone;
  }
  const target = new Bone();
  target.name = 'target';
  target.position.y = height + segmentHeight;
  root.add(target);
  bones.push(target);

  const mesh = new SkinnedMesh(geometry, new MeshBasicMaterial());
  mesh.add(bones[0]);
  mesh.bind(new Skeleton(bones));
  mesh.updateMatrixWorld(true);
  return { mesh, bones };
}

const worldPosition = (object) => new Vector3().setFromMatrixPosition(object.matrixWorld);

/** A target the chain reaches: the effector where random rotations of the links put it (then back to rest). */
function reachableTarget(
  mesh,
  bones,
  links,
  next,
  turn = (bone) => bone.rotation.set(next() - 0.5, next() - 0.5, next() - 0.5),
) {
  const rest = links.map((l) => bones[l.index].quaternion.clone());
  links.forEach((l) => turn(bones[l.index], l));
  mesh.updateMatrixWorld(true);
  const goal = worldPosition(bones[4]);
  links.forEach((l, i) => bones[l.index].quaternion.copy(rest[i]));
  bones[5].position.copy(bones[0].worldToLocal(goal.clone()));
  mesh.updateMatrixWorld(true);
  return goal;
}

// The app: written for three's CCDIKSolver; only the class differs.
function runApp(Solver, { links, frames, targets, options, prepare }) {
  const { mesh, bones } = docsMesh();
  prepare?.(mesh, bones);
  mesh.updateMatrixWorld(true);
  const iks = [{ target: 5, effector: 4, links }];
  const solver = new Solver(mesh, iks, options);
  const next = seededRandom(3);
  const results = [];
  for (let t = 0; t < targets; t++) {
    const goal = reachableTarget(mesh, bones, links, next);
    for (let f = 0; f < frames; f++) solver.update();
    results.push({ error: worldPosition(bones[4]).distanceTo(goal), bones: bones.map((b) => b.clone(false)) });
  }
  return { results, solver, mesh, bones };
}

const LINKS = () => [{ index: 3 }, { index: 2 }, { index: 1 }];

test("the CCDIKSolver app runs unchanged with ikplay's IKSolver, which reaches each target in one update", () => {
  const theirs = runApp(CCDIKSolver, { links: LINKS(), frames: 60, targets: 10 });
  const ours = runApp(IKSolver, { links: LINKS(), frames: 1, targets: 10 });
  for (const [i, r] of ours.results.entries()) assert.ok(r.error < 1e-4, `target ${i}: ikplay missed by ${r.error}`);
  // The same app with three's CCD gets there over frames: evidence the targets and the setup are what they seem.
  for (const [i, r] of theirs.results.entries())
    assert.ok(r.error < 0.5, `target ${i}: three's CCD missed by ${r.error}`);
  const helper = ours.solver.createHelper(0.5);
  assert.ok(helper.isObject3D && helper.children.length > 0, 'createHelper gives three.js CCDIKHelper');
  ours.solver.dispose();
});

test('rotationMin/rotationMax bound each Euler angle, and limitation keeps a bone on its hinge', () => {
  const min = new Vector3(-0.3, -0.2, -0.4);
  const max = new Vector3(0.3, 0.25, 0.1);
  const links = [
    {
      index: 3,
      limitation: new Vector3(1, 0, 0),
      rotationMin: new Vector3(-1, 0, 0),
      rotationMax: new Vector3(1.2, 0, 0),
    },
    { index: 2, rotationMin: min, rotationMax: max },
    { index: 1 },
  ];
  const { results } = runApp(IKSolver, { links, frames: 1, targets: 15 });
  for (const [i, { bones }] of results.entries()) {
    const r = bones[2].rotation;
    for (const c of ['x', 'y', 'z']) {
      assert.ok(r[c] >= min[c] - 1e-9 && r[c] <= max[c] + 1e-9, `target ${i}: bone1.rotation.${c} ${r[c]}`);
    }
    const q = bones[3].quaternion;
    assert.ok(Math.abs(q.y) < 1e-12 && Math.abs(q.z) < 1e-12, `target ${i}: bone2 off its x hinge`);
    const angle = 2 * Math.atan2(q.x, q.w);
    assert.ok(angle >= -1 - 1e-9 && angle <= 1.2 + 1e-9, `target ${i}: hinge angle ${angle}`);
  }
  // A target those limits allow is reached.
  const { mesh, bones } = docsMesh();
  const solver = new IKSolver(mesh, [{ target: 5, effector: 4, links }], { method: 'lm' });
  const next = seededRandom(9);
  const goal = reachableTarget(mesh, bones, links, next, (bone, l) => {
    if (l.limitation) bone.rotation.set(0.8 * next() - 0.3, 0, 0);
    else if (l.rotationMin) bone.rotation.set(0.5 * next() - 0.25, 0.4 * next() - 0.2, 0.4 * next() - 0.3);
    else bone.rotation.set(next() - 0.5, next() - 0.5, next() - 0.5);
  });
  solver.update();
  assert.ok(worldPosition(bones[4]).distanceTo(goal) < 1e-4);
  solver.dispose();
});

test('a disabled link and every link above it stay as they are', () => {
  const links = [{ index: 3 }, { index: 2, enabled: false }, { index: 1 }];
  const { results } = runApp(IKSolver, { links, frames: 1, targets: 3 });
  for (const { bones } of results) {
    assert.deepEqual(bones[2].quaternion.toArray(), [0, 0, 0, 1]);
    assert.deepEqual(bones[1].quaternion.toArray(), [0, 0, 0, 1]);
  }
});

test('every ikplay method drives the chain through options.method', () => {
  for (const { name } of ik.solverMethods.filter((m) => m.name !== 'analytic2')) {
    // Parameters go through too: the gradient method's step is in the scene's units (bones 8 long, so |J| is about
    // 20 and its default step 1 overshoots), with more iterations than the default 200.
    const options = { method: name, solver: name === 'transpose' ? { stepSize: 0.002, maxIterations: 2000 } : {} };
    // Bent a little: the straight chain is a singular pose, where the plain pseudoinverse (pinv) stops, as it should.
    const prepare = (mesh, bones) => bones.slice(1, 4).forEach((b) => b.rotation.set(0.2, 0.1, 0.3));
    const { results, solver } = runApp(IKSolver, { links: LINKS(), frames: 10, targets: 3, options, prepare });
    assert.equal(solver.method, name);
    const worst = Math.max(...results.map((r) => r.error));
    assert.ok(worst < 1e-2, `${name}: missed by ${worst}`);
    solver.dispose();
  }
});

test('a uniformly scaled mesh and bone are supported; a non-uniform scale is refused with the bone named', () => {
  const prepare = (mesh, bones) => {
    mesh.scale.setScalar(2);
    mesh.rotation.set(0.3, -0.2, 0.5);
    bones[2].scale.setScalar(1.5);
  };
  const { results } = runApp(IKSolver, { links: LINKS(), frames: 1, targets: 5, prepare });
  for (const [i, r] of results.entries()) assert.ok(r.error < 2e-4, `target ${i}: missed by ${r.error}`);
  const { mesh, bones } = docsMesh();
  bones[2].scale.set(1, 2, 1);
  assert.throws(
    () => new IKSolver(mesh, [{ target: 5, effector: 4, links: LINKS() }]),
    /^Error: "bone1": scale \(1, 2, 1\) is not uniform and positive/,
  );
  assert.throws(
    () => new IKSolver(mesh, [{ target: 9, effector: 4, links: LINKS() }]),
    /iks\[0\]\.target: must be the index of a bone/,
  );
  assert.throws(
    () => new IKSolver(mesh, [{ target: 5, effector: 4, links: [{ index: 5 }] }]),
    /iks\[0\]\.links\[0\]\.index: bone "target" is not an ancestor of the effector/,
  );
});

test('sceneFromObject3D and applyPose agree with three.js world matrices, rest poses, orders and scales included', () => {
  const root = new Group();
  root.position.set(1, 2, 3);
  root.scale.setScalar(3);
  const shoulder = new Object3D();
  shoulder.name = 'shoulder';
  shoulder.position.set(0.2, 0.5, 0);
  shoulder.rotation.order = 'ZYX';
  const spacer = new Object3D();
  spacer.name = 'spacer';
  spacer.position.set(0, 1, 0.1);
  spacer.rotation.set(0.4, 0.1, -0.3);
  spacer.scale.setScalar(0.5);
  const elbow = new Object3D();
  elbow.name = 'elbow';
  elbow.position.set(0.3, 1, 0);
  const hand = new Object3D();
  hand.name = 'hand';
  hand.position.set(0, 0.8, 0);
  root.add(shoulder);
  shoulder.add(spacer);
  spacer.add(elbow);
  elbow.add(hand);
  const description = sceneFromObject3D(root, {
    joints: ['shoulder', { object: elbow, limitation: new Vector3(0, 0, 2) }],
    effectors: [{ object: hand, name: 'tip', offset: new Vector3(0.1, 0.2, 0) }],
  });
  assert.equal(description.dof, 4);
  const scene = ik.loadScene(description.scene);
  const next = seededRandom(5);
  const inverse = new Matrix4();
  for (let trial = 0; trial < 50; trial++) {
    const pose = Array.from({ length: 4 }, () => 4 * next() - 2);
    applyPose(root, description, pose);
    assert.deepEqual(
      Array.from(description.poseFromObjects()).map((v) => v.toFixed(9)),
      pose.map((v) => v.toFixed(9)),
    );
    inverse.copy(root.matrixWorld).invert();
    const frames = scene.frames(pose);
    for (const object of [shoulder, spacer, elbow, hand]) {
      const local = new Matrix4().multiplyMatrices(inverse, object.matrixWorld);
      const position = new Vector3();
      const quaternion = new Quaternion();
      local.decompose(position, quaternion, new Vector3());
      const frame = frames.links.find((l) => l.name === object.name);
      assert.ok(position.distanceTo(new Vector3(...frame.position)) < 1e-12, `${object.name} position`);
      assert.ok(Math.abs(Math.abs(quaternion.dot(new Quaternion(...frame.quaternion))) - 1) < 1e-12, `${object.name}`);
    }
    const tip = new Vector3(0.1, 0.2, 0).applyMatrix4(hand.matrixWorld).applyMatrix4(inverse);
    assert.ok(tip.distanceTo(new Vector3(...frames.effectors[0].position)) < 1e-12, 'effector offset');
  }
  assert.throws(
    () => applyPose(new Group(), description, [0, 0, 0, 0]),
    /root: is not the root this scene was made from/,
  );
  assert.throws(() => applyPose(root, description, [0]), /pose: expected 4 values, got 1/);
  assert.throws(
    () => sceneFromObject3D(root, { joints: ['nowhere'] }),
    /joints\[0\]: "nowhere" is not an object under the root/,
  );
  scene.dispose();
});
