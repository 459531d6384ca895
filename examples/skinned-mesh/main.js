// three's CCDIKSolver set-up (a skinned cylinder with a bone chain and a target bone, as in its documentation and the
// webgl_animation_skinning_ik example's `iks` fields) with one change: the import of IKSolver from ikplay/three.
import * as THREE from 'three';
import { loadIkplay } from 'ikplay';
import { IKSolver } from 'ikplay/three'; // was: import { CCDIKSolver } from 'three/addons/animation/CCDIKSolver.js';

await loadIkplay(); // IKSolver's constructor is synchronous once the module has loaded

// Bones: root, four segments of 8 up the y axis, and a target bone under the root.
const segment = 8;
const bones = [new THREE.Bone()];
for (let i = 0; i < 4; i++) {
  const bone = new THREE.Bone();
  bone.position.y = i ? segment : 0;
  bones[i].add(bone);
  bones.push(bone);
}
const targetBone = new THREE.Bone();
targetBone.position.set(10, 18, 0);
bones[0].add(targetBone);
bones.push(targetBone);

// A cylinder skinned to the four segments: each vertex follows the bone below it and the next by its height.
const height = 3 * segment;
const geometry = new THREE.CylinderGeometry(1.2, 1.2, height, 12, 24, true);
geometry.translate(0, height / 2, 0);
const skinIndices = [];
const skinWeights = [];
const position = geometry.attributes.position;
for (let v = 0; v < position.count; v++) {
  const y = position.getY(v) / segment;
  const below = Math.min(Math.floor(y), 2);
  skinIndices.push(below + 1, below + 2, 0, 0);
  skinWeights.push(1 - (y - below), y - below, 0, 0);
}
geometry.setAttribute('skinIndex', new THREE.Uint16BufferAttribute(skinIndices, 4));
geometry.setAttribute('skinWeight', new THREE.Float32BufferAttribute(skinWeights, 4));
const mesh = new THREE.SkinnedMesh(
  geometry,
  new THREE.MeshStandardMaterial({ color: 0x3b6ea5, side: THREE.DoubleSide }),
);
mesh.add(bones[0]);
mesh.bind(new THREE.Skeleton(bones));

// CCDIKSolver's data: the effector (bone 4) reaches for the target (bone 5) through bones 3, 2 and 1.
const iks = [
  {
    target: 5,
    effector: 4,
    iteration: 10,
    links: [
      { index: 3, rotationMin: new THREE.Vector3(-1.2, -1.2, -1.2), rotationMax: new THREE.Vector3(1.2, 1.2, 1.2) },
      { index: 2, limitation: new THREE.Vector3(0, 0, 1) }, // a hinge about the bone's z axis
      { index: 1 },
    ],
  },
];
const ikSolver = new IKSolver(mesh, iks); // was: new CCDIKSolver(mesh, iks)

const renderer = new THREE.WebGLRenderer({ antialias: true });
renderer.setPixelRatio(devicePixelRatio);
document.body.append(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xf4f4f2);
scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 3), mesh, ikSolver.createHelper());
const camera = new THREE.PerspectiveCamera(45, 1, 1, 500);
camera.position.set(0, 14, 55);
camera.lookAt(0, 14, 0);

const status = document.getElementById('status');
const effectorAt = new THREE.Vector3();
const targetAt = new THREE.Vector3();
renderer.setAnimationLoop((time) => {
  // The target circles in front of the chain; the solver follows it once per frame.
  targetBone.position.set(12 * Math.cos(time / 1500), 14 + 6 * Math.sin(time / 1500), 4);
  ikSolver.update();
  bones[4].getWorldPosition(effectorAt);
  targetBone.getWorldPosition(targetAt);
  status.textContent = `${ikSolver.method}: effector ${effectorAt.distanceTo(targetAt).toFixed(4)} from the target`;
  renderer.render(scene, camera);
});

function resize() {
  renderer.setSize(innerWidth, innerHeight);
  camera.aspect = innerWidth / innerHeight;
  camera.updateProjectionMatrix();
}
addEventListener('resize', resize);
resize();
