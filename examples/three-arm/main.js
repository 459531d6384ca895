// A four-link arm whose hand follows the mouse: each mouse move sets the target and solves from the last pose.
import * as THREE from 'three';
import { loadIkplay } from 'ikplay';

const ik = await loadIkplay();
const lengths = [1, 0.8, 0.6, 0.4];
const hinge = { type: 'revolute', axis: [0, 0, 1], limits: [-2.5, 2.5] };
const arm = ik.loadScene({
  format: 'ikplay-scene',
  version: 1,
  links: lengths.map((_, i) => ({
    name: `link${i}`,
    parent: i ? `link${i - 1}` : null,
    origin: { xyz: [i ? lengths[i - 1] : 0, 0, 0] },
    joint: { ...hinge, value: 0.3 },
  })),
  effectors: [{ name: 'hand', link: 'link3', offset: [lengths[3], 0, 0] }],
});
const solver = arm.createSolver({ method: 'dls', targets: [{ effector: 'hand', position: [1.5, 1.5, 0] }] });

const renderer = new THREE.WebGLRenderer({ antialias: true });
renderer.setPixelRatio(devicePixelRatio);
document.body.append(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xf4f4f2);
const camera = new THREE.PerspectiveCamera(45, 1, 0.1, 100);
camera.position.set(0, 0.5, 8);
scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 3));

// One box per link, placed from the link frames forward kinematics returns (x, y, z, qx, qy, qz, qw each).
const links = lengths.map((length) => {
  const box = new THREE.Mesh(
    new THREE.BoxGeometry(length, 0.12, 0.12),
    new THREE.MeshStandardMaterial({ color: 0x3b6ea5 }),
  );
  box.geometry.translate(length / 2, 0, 0);
  return (scene.add(box), box);
});
const target = new THREE.Mesh(new THREE.SphereGeometry(0.08), new THREE.MeshBasicMaterial({ color: 0xd04a2f }));
scene.add(target);
const frames = { links: new Float64Array(7 * arm.links.length), effectors: new Float64Array(7) };
const status = document.getElementById('status');

function solveTo(point) {
  target.position.copy(point);
  solver.setTarget('hand', { position: point }); // a three.js Vector3 is read as a vector
  const result = solver.solve(); // starts where the last solve ended
  arm.forwardKinematics(result.pose, frames);
  links.forEach((box, i) => {
    box.position.fromArray(frames.links, 7 * i);
    box.quaternion.fromArray(frames.links, 7 * i + 3);
  });
  const hand = frames.effectors;
  status.textContent = `${result.status}: hand (${hand[0].toFixed(3)}, ${hand[1].toFixed(3)}), target (${point.x.toFixed(3)}, ${point.y.toFixed(3)})`;
}

// The mouse ray meets the arm's plane z = 0 at the new target.
const plane = new THREE.Plane(new THREE.Vector3(0, 0, 1), 0);
const raycaster = new THREE.Raycaster();
addEventListener('pointermove', (event) => {
  const ndc = new THREE.Vector2((event.clientX / innerWidth) * 2 - 1, -(event.clientY / innerHeight) * 2 + 1);
  raycaster.setFromCamera(ndc, camera);
  const point = raycaster.ray.intersectPlane(plane, new THREE.Vector3());
  if (point) solveTo(point);
});

function resize() {
  renderer.setSize(innerWidth, innerHeight);
  camera.aspect = innerWidth / innerHeight;
  camera.updateProjectionMatrix();
}
addEventListener('resize', resize);
resize();
solveTo(new THREE.Vector3(1.5, 1.5, 0));
renderer.setAnimationLoop(() => renderer.render(scene, camera));
