// The playground opens a .urdf (Open button, drag and drop): its scene from the package, drawn as bones, or with its
// meshes through urdf-loader when the mesh files come with it; a refused URDF names its joint.
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';
import { artifacts, canvasPixels, drawnFraction, frames, usePlayground } from './harness.mjs';

let page;
usePlayground(async (browser) => {
  page = await browser.open();
});

const gripper = fileURLToPath(new URL('../data/urdf/gripper.urdf', import.meta.url));

// A two-link arm whose links are drawn with one STL box each (package:// paths, as ROS packages name them).
const MESHED_URDF = `<robot name="boxes">
  <link name="base"><visual><geometry><mesh filename="package://boxes/meshes/box.stl" scale="0.2 0.2 0.1"/></geometry></visual></link>
  <link name="arm"><visual><origin xyz="0.25 0 0"/><geometry><mesh filename="package://boxes/meshes/box.stl" scale="0.5 0.08 0.08"/></geometry></visual></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3"/></joint>
</robot>`;

/** An ASCII STL of the unit cube centred at the origin: two triangles per face, wound outward, with normals. */
function cubeStl() {
  const facets = [];
  for (let axis = 0; axis < 3; axis++) {
    for (const sign of [-1, 1]) {
      const [u, v] = [(axis + 1) % 3, (axis + 2) % 3];
      const point = (a, b) => {
        const p = [0, 0, 0];
        p[axis] = sign / 2;
        p[u] = a / 2;
        p[v] = (sign * b) / 2;
        return p.join(' ');
      };
      const normal = [0, 0, 0].map((_, k) => (k === axis ? sign : 0)).join(' ');
      for (const tri of [
        [point(-1, -1), point(1, -1), point(1, 1)],
        [point(-1, -1), point(1, 1), point(-1, 1)],
      ]) {
        facets.push(
          `facet normal ${normal}\nouter loop\n${tri.map((p) => `vertex ${p}`).join('\n')}\nendloop\nendfacet`,
        );
      }
    }
  }
  return `solid cube\n${facets.join('\n')}\nendsolid cube\n`;
}

/** Drops files ({ name, text }) on the page as a user dragging them from a file manager. */
const drop = (files) =>
  page.evaluate((list) => {
    const transfer = new DataTransfer();
    for (const { name, text } of list) transfer.items.add(new File([text], name));
    document.body.dispatchEvent(new DragEvent('drop', { dataTransfer: transfer, bubbles: true, cancelable: true }));
  }, files);

const toasts = () => page.evaluate(() => [...document.querySelectorAll('.toast')].map((t) => t.textContent));

test('Open loads a .urdf as the scene: URDF link names, the pose in joint order, drawn as bones', async () => {
  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.click('#open')]);
  await chooser.setFiles(gripper);
  await page.waitForFunction(() => window.ikplay.scene().name === 'gripper_arm');
  const scene = await page.evaluate(() => window.ikplay.scene());
  assert.deepEqual(
    scene.links.map((l) => l.name),
    ['base', 'turret', 'upper', 'fore', 'palm', 'right_finger', 'left_finger', 'left_knuckle', 'camera'],
  );
  assert.deepEqual(scene.links[5].joint.mimic, { link: 'left_finger', multiplier: -1, offset: 0 });
  assert.equal((await page.evaluate(() => window.ikplay.state())).pose.length, 4);
  // The forward-kinematics panel shows the first effector's link, the right finger: its joint follows the left one's.
  await page.locator('input[data-joint="3"]').fill('0.02');
  await page.waitForFunction(() => /mimic/.test(document.querySelector('#fk-product').textContent));
  const panel = await page.textContent('#fk-product');
  assert.match(panel, /-1\.000\u00b7\u03b84 \+ 0\.000 = -0\.020 \(mimic\)/);
  await frames(page);
  assert.ok((await drawnFraction(page)) > 0.01, 'the bones are drawn');
  await page.screenshot({ path: `${artifacts}urdf-bones.png` });
  assert.deepEqual(page.consoleErrors, []);
});

test('a URDF dropped with its mesh files is drawn with its meshes; without them as bones, saying which are missing', async () => {
  await drop([{ name: 'boxes.urdf', text: MESHED_URDF }]);
  await page.waitForFunction(() => window.ikplay.scene().name === 'boxes');
  await page.waitForFunction(() =>
    [...document.querySelectorAll('.toast')].some((t) => /box\.stl/.test(t.textContent)),
  );
  assert.ok(
    (await toasts()).some((t) => t === 'boxes.urdf: drawn as bones; open its mesh files with it to see them (box.stl)'),
  );
  await frames(page);
  const bones = await canvasPixels(page);

  await drop([
    { name: 'boxes.urdf', text: MESHED_URDF },
    { name: 'box.stl', text: cubeStl() },
  ]);
  await page.waitForFunction(() => document.querySelector('#viewport canvas') !== null);
  await frames(page);
  await frames(page);
  const meshes = await canvasPixels(page);
  let changed = 0;
  for (let i = 0; i < meshes.length; i += 4) if (Math.abs(meshes[i] - bones[i]) > 30) changed++;
  assert.ok(changed / (meshes.length / 4) > 0.005, `the meshes replace the bones (${changed} pixels changed)`);
  await page.screenshot({ path: `${artifacts}urdf-meshes.png` });
  assert.deepEqual(page.consoleErrors, []);
});

test('a URDF the package refuses leaves the scene as it was and names the joint', async () => {
  const before = await page.evaluate(() => window.ikplay.scene().name);
  const floating = (await readFile(gripper, 'utf8')).replace('type="continuous"', 'type="floating"');
  await drop([{ name: 'floating.urdf', text: floating }]);
  await page.waitForFunction(() =>
    [...document.querySelectorAll('.toast.error')].some((t) => /floating/.test(t.textContent)),
  );
  assert.ok((await toasts()).some((t) => /^floating\.urdf: urdf: joint "shoulder" is floating/.test(t)));
  assert.equal(await page.evaluate(() => window.ikplay.scene().name), before);
});
