// Minimal page: loads the module and draws a chain from a scene with three.js.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { loadIkplay } from 'ikplay';

const scene3 = new THREE.Scene();
const canvas = document.getElementById('viewport');
const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
const camera = new THREE.PerspectiveCamera(45, 1, 0.01, 100);
camera.position.set(1.5, -2.5, 2);
camera.up.set(0, 0, 1);
const controls = new OrbitControls(camera, canvas);
scene3.add(new THREE.GridHelper(4, 20, 0x445066, 0x2a303b).rotateX(Math.PI / 2));
scene3.add(new THREE.HemisphereLight(0xffffff, 0x303040, 2));

const ik = await loadIkplay();
const scene = ik.loadScene({
  format: 'ikplay-scene',
  version: 1,
  name: 'two-link arm',
  links: [
    { name: 'upper', parent: null, joint: { type: 'revolute', axis: [0, 0, 1], value: 0.3 } },
    { name: 'fore', parent: 'upper', origin: { xyz: [1, 0, 0] }, joint: { type: 'revolute', axis: [0, 0, 1], value: 0.8 } },
  ],
  effectors: [{ name: 'hand', link: 'fore', offset: [0.7, 0, 0] }],
});
const fk = scene.forwardKinematics();
const points = [];
for (let i = 0; i < scene.links.length; i++) points.push(new THREE.Vector3(...fk.links.subarray(i * 7, i * 7 + 3)));
points.push(new THREE.Vector3(...fk.effectors.subarray(0, 3)));
const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(points), new THREE.LineBasicMaterial({ color: 0xffb347 }));
scene3.add(line);

function resize() {
  const { clientWidth: w, clientHeight: h } = canvas;
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
}
window.addEventListener('resize', resize);
resize();
renderer.setAnimationLoop(() => {
  controls.update();
  renderer.render(scene3, camera);
});
