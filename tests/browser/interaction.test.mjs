// The playground's interactions beyond the spec's list: dragging a target through the gizmo with the mouse, the
// race of two solvers, the workspace cloud, Save and Open, frame labels on long chains, null-space settings, an
// error on an unselected link, and the README screenshot (written only with UPDATE_SCREENSHOTS=1).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFile, mkdir } from 'node:fs/promises';
import { fileURLToPath } from 'node:url';
import { usePlayground, drawnFraction, frames, artifacts, canvasPixels } from './harness.mjs';

let browser;
let page;
usePlayground(async (started) => {
  browser = started;
  page = await browser.open();
});

const ikplay = (fn, ...args) => page.evaluate(fn, ...args);

test('a target dragged with the mouse through the gizmo moves, and a step then reduces the error', async () => {
  await page.selectOption('#preset', 'three-link');
  await page.click('#modes button[data-mode=ik]');
  await ikplay(() => window.ikplay.setSolver('dls', { damping: 0.2, maxJointStep: 0.05 }));
  await frames(page);
  const before = (await ikplay(() => window.ikplay.scene())).targets[0].position;
  const { x, y } = await ikplay(() => window.ikplay.screenOf('hand'));
  // The gizmo's centre handle moves the target in the view plane; real pointer events on the canvas.
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x - 40, y + 20, { steps: 4 });
  await page.mouse.move(x - 90, y + 50, { steps: 6 });
  await page.mouse.up();
  await frames(page);
  const after = (await ikplay(() => window.ikplay.scene())).targets[0].position;
  const moved = Math.hypot(...after.map((v, i) => v - before[i]));
  assert.ok(moved > 0.1, `the target moved by ${moved.toFixed(3)}`);
  const screen = await ikplay(() => window.ikplay.screenOf('hand'));
  assert.ok(Math.abs(screen.x - (x - 90)) < 8 && Math.abs(screen.y - (y + 50)) < 8, 'it follows the mouse');
  assert.equal(await page.locator('#undo').isEnabled(), true, 'the drag is an undo step');
  await page.click('[data-action=reset]');
  await page.click('[data-action=step]');
  // The plot redraws on the next animation frame, as it does for every step.
  await frames(page);
  const [, errors] = await ikplay(() => window.ikplay.plotData());
  assert.equal(errors.length, 2);
  assert.ok(errors[1] < errors[0], `one step: ${errors[0]} -> ${errors[1]}`);
  assert.deepEqual(page.consoleErrors, []);
});

test('a race: two solvers step together and both are plotted', async () => {
  await page.selectOption('#preset', 'three-link');
  await page.click('#modes button[data-mode=ik]');
  await page.click('.lil-gui .lil-title:has-text("Race a second solver")');
  await page.locator('.lil-controller:has-text("second method") select').selectOption({ label: 'Jacobian transpose' });
  await page.locator('.lil-controller:has-text("race") input[type=checkbox]').check();
  for (let i = 0; i < 6; i++) await page.click('[data-action=step]');
  await frames(page);
  const [iterations, a, b] = await ikplay(() => window.ikplay.plotData());
  assert.equal(iterations.length, 7);
  for (const [name, series] of [
    ['A', a],
    ['B', b],
  ]) {
    assert.equal(series.length, 7, `${name} plotted`);
    assert.ok(
      series.every((e) => typeof e === 'number' && e > 0),
      `${name} has an error per iteration`,
    );
    assert.ok(series[6] < series[0], `${name} converges`);
  }
  assert.notDeepEqual(a, b, 'two different solvers');
  const legend = await page.locator('#plot .u-legend .u-series .u-label').allTextContents();
  assert.ok(legend.some((l) => /^A /.test(l)) && legend.some((l) => /^B transpose/.test(l)), legend.join(', '));
  assert.match(await page.locator('.status.race').textContent(), /B · transpose/);
  assert.ok((await page.locator('.label.tag', { hasText: 'B · transpose' }).count()) === 1, 'B is drawn');
  await page.screenshot({ path: `${artifacts}race-1280x800.png` });
  await page.locator('.lil-controller:has-text("race") input[type=checkbox]').uncheck();
  await frames(page);
  assert.equal((await ikplay(() => window.ikplay.plotData())).length, 2, 'one solver again');
});

test('the workspace toggle shows a non-empty point cloud', async () => {
  await page.selectOption('#preset', 'two-link');
  await page.click('#modes button[data-mode=fk]');
  await frames(page);
  const off = await canvasPixels(page);
  await page.click('[data-toggle=workspace]');
  await frames(page);
  assert.equal(await page.getAttribute('[data-toggle=workspace]', 'aria-pressed'), 'true');
  assert.ok(Number(await page.getAttribute('[data-toggle=workspace]', 'data-points')) > 1000, 'points sampled');
  const on = await canvasPixels(page);
  let changed = 0;
  for (let i = 0; i < on.length; i += 4)
    if (Math.abs(on[i] - off[i]) + Math.abs(on[i + 1] - off[i + 1]) + Math.abs(on[i + 2] - off[i + 2]) > 30) changed++;
  assert.ok(changed / (on.length / 4) > 0.03, `the cloud is drawn (${((100 * changed * 4) / on.length).toFixed(1)} %)`);
  await page.screenshot({ path: `${artifacts}workspace-1280x800.png` });
  await page.click('[data-toggle=workspace]');
  assert.equal(await page.getAttribute('[data-toggle=workspace]', 'data-points'), '0');
});

test('Save downloads a scene that loads again; Open with that file reproduces the scene', async () => {
  await page.selectOption('#preset', 'double-y');
  await page.click('#modes button[data-mode=fk]');
  await page.locator('input[aria-label="joint 2 trunk2"]').evaluate((el) => {
    el.value = '0.35';
    el.dispatchEvent(new Event('input', { bubbles: true }));
  });
  const scene = await ikplay(() => window.ikplay.scene());
  const pose = (await ikplay(() => window.ikplay.state())).pose;
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#save')]);
  assert.match(download.suggestedFilename(), /\.json$/);
  const file = `${artifacts}saved-scene.json`;
  await download.saveAs(file);
  const saved = JSON.parse(await readFile(file, 'utf8'));
  assert.equal(saved.format, 'ikplay-scene');
  assert.equal(saved.name, scene.name);
  assert.deepEqual(saved.targets, scene.targets);
  assert.deepEqual(saved.effectors, scene.effectors);
  assert.equal(saved.links.find((l) => l.name === 'trunk2').joint.value, +pose[1].toFixed(6), 'the pose is saved');

  await page.selectOption('#preset', 'blank');
  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.click('#open')]);
  await chooser.setFiles(file);
  await page.waitForFunction((name) => window.ikplay.scene().name === name, saved.name);
  assert.deepEqual(await ikplay(() => window.ikplay.scene()), saved, 'Open loads the file as saved');
  const opened = (await ikplay(() => window.ikplay.state())).pose;
  opened.forEach((v, i) => assert.ok(Math.abs(v - pose[i]) < 1e-5, `joint ${i + 1}: ${v} vs ${pose[i]}`));

  await ikplay(() => window.ikplay.loadPreset('two-link'));
  const reloaded = await ikplay((doc) => window.ikplay.loadScene(doc), saved);
  assert.deepEqual(reloaded, saved, 'window.ikplay.loadScene accepts the saved file');
  assert.deepEqual(page.consoleErrors, []);
});

test('frame labels on the 40-link snake are thinned: K0, every k-th, the selected and the effector link', async () => {
  await page.selectOption('#preset', 'snake');
  await page.click('#modes button[data-mode=fk]');
  await page.click('[role=tab][data-tab=chain]');
  await page.click('.tree-item[data-link="16"]'); // K17
  await frames(page);
  const labels = await page.evaluate(() =>
    [...document.querySelectorAll('.label.frame')]
      .filter((el) => el.style.display !== 'none' && !el.classList.contains('thinned'))
      .map((el) => {
        const r = el.getBoundingClientRect();
        return { text: el.textContent, x: r.x + r.width / 2, y: r.y + r.height / 2 };
      }),
  );
  const names = labels.map((l) => l.text);
  for (const key of ['K0', 'K17', 'K40']) assert.ok(names.includes(key), `${key} shown (${names.join(' ')})`);
  assert.ok(names.length >= 5 && names.length <= 20, `${names.length} of 41 frame labels shown`);
  const regular = names.filter((n) => !['K0', 'K17', 'K40'].includes(n)).map((n) => Number(n.slice(1)));
  const stride = Math.min(...regular.map((k, i) => (i ? k - regular[i - 1] : k)));
  assert.ok(
    regular.every((k) => k % stride === 0),
    `every ${stride}th: ${regular.join(' ')}`,
  );
  for (let i = 0; i < labels.length; i++)
    for (let j = 0; j < i; j++) {
      const d = Math.hypot(labels[i].x - labels[j].x, labels[i].y - labels[j].y);
      if (![labels[i].text, labels[j].text].some((t) => ['K0', 'K17', 'K40'].includes(t)))
        assert.ok(d >= 25, `${labels[i].text} and ${labels[j].text} are ${d.toFixed(0)} px apart`);
    }
  await page.screenshot({ path: `${artifacts}snake-labels-1280x800.png` });
});

test('an error on a link that is not selected selects it and shows the message at its field', async () => {
  await page.selectOption('#preset', 'three-link');
  await page.click('[role=tab][data-tab=chain]');
  await page.click('.tree-item[data-link="0"]');
  await page.fill('input[aria-label="link name"]', 'link2');
  await page.press('input[aria-label="link name"]', 'Enter');
  await page.locator('.field-error').first().waitFor();
  assert.equal(await page.getAttribute('.tree-item[data-link="1"]', 'aria-pressed'), 'true', 'link2 is selected');
  assert.match(await page.locator('#chain-editor .field-error').textContent(), /^links\[1\]\.name: duplicate/);
  assert.match((await page.getAttribute('input[aria-label="link name"]', 'class')) ?? '', /invalid/);
  assert.equal(await page.locator('#error-banner').isVisible(), true);
  await page.click('#error-banner button.link'); // Revert
  assert.equal(await page.locator('.field-error').count(), 0);
  assert.deepEqual(
    (await ikplay(() => window.ikplay.scene())).links.map((l) => l.name),
    ['link1', 'link2', 'link3'],
  );
});

test('null-space gains per joint and the rest pose are edited in the solver panel', async () => {
  await page.selectOption('#preset', 'three-link');
  await page.click('#modes button[data-mode=ik]');
  await ikplay(() => window.ikplay.setSolver('dls'));
  const folder = page.locator('.lil-gui', { hasText: 'Null space' }).last();
  const gain = folder
    .locator(
      '.lil-controller:has-text("gain α (all joints)") input[type=text], .lil-controller:has-text("gain α (all joints)") input[type=number]',
    )
    .first();
  await gain.fill('0.2');
  await gain.press('Enter');
  assert.equal((await ikplay(() => window.ikplay.scene())).solver.nullspaceGains, 0.2, 'one gain by default');
  await folder.locator('details.per-joint summary').click();
  await page.fill('input[data-gain="2"]', '0.5');
  await page.press('input[data-gain="2"]', 'Enter');
  await page.fill('input[data-rest="1"]', 'pi/4');
  await page.press('input[data-rest="1"]', 'Enter');
  const solver = (await ikplay(() => window.ikplay.scene())).solver;
  assert.deepEqual(solver.nullspaceGains, [0.2, 0.2, 0.5]);
  assert.equal(solver.restPose.length, 3);
  assert.ok(Math.abs(solver.restPose[1] - Math.PI / 4) < 1e-12);
  assert.equal(await page.locator('.lil-controller:has-text("rest pose") select').inputValue(), 'custom');
  const result = await ikplay(() => window.ikplay.solve());
  assert.equal(result.status, 'converged', 'the bias keeps the goal');
  await page.click('[data-action=one-gain]');
  assert.equal((await ikplay(() => window.ikplay.scene())).solver.nullspaceGains, 0.2);
  assert.equal(await page.locator('#panel-solver .katex').first().isVisible(), true, 'formulas are typeset');
  await page.screenshot({ path: `${artifacts}nullspace-1280x800.png` });
  assert.deepEqual(page.consoleErrors, []);
});

test('README screenshot: the two-link preset in IK mode (written with UPDATE_SCREENSHOTS=1)', async () => {
  const shot = await browser.open('', { width: 1280, height: 800 });
  await shot.evaluate(() => window.ikplay.loadPreset('two-link'));
  await shot.click('#modes button[data-mode=ik]');
  await shot.click('[data-action=solve]');
  await shot.waitForFunction(() => window.ikplay.state().status === 'converged');
  await frames(shot);
  assert.equal(await shot.locator('.label.tag').count(), 2, 'both elbows');
  assert.ok((await drawnFraction(shot)) > 0.05);
  assert.equal((await shot.locator('.formula.annulus .katex').count()) > 0, true, 'the annulus formula');
  assert.equal(await shot.locator('#plot .u-over').isVisible(), true, 'the error plot is on screen');
  await shot.screenshot({ path: `${artifacts}readme-1280x800.png` });
  if (process.env.UPDATE_SCREENSHOTS === '1') {
    const dir = fileURLToPath(new URL('../../web/screenshots/', import.meta.url));
    await mkdir(dir, { recursive: true });
    await shot.screenshot({ path: `${dir}playground.png` });
  }
  assert.deepEqual(shot.consoleErrors, []);
  await shot.close();
});

test('a click on a link in the view selects it as the tree does; a camera drag selects nothing', async () => {
  await page.selectOption('#preset', 'three-link');
  await page.click('#modes button[data-mode=fk]');
  await page.click('[role=tab][data-tab=chain]');
  await page.click('.tree-item[data-link="0"]');
  await frames(page);
  const selectedLink = () => page.locator('.tree-item.selected').getAttribute('data-link');
  assert.equal(await selectedLink(), '0');
  // The bone from K2 to K3 is link 2's body (K2 is link index 1): its midpoint, projected through the camera.
  const { links } = await ikplay(() => window.ikplay.frames());
  const mid = links[1].position.map((v, i) => (v + links[2].position[i]) / 2);
  const at = await ikplay((p) => window.ikplay.screenOf(p), mid);
  await page.mouse.click(at.x, at.y);
  await frames(page);
  assert.equal(await selectedLink(), '1', 'the clicked link is selected in the tree');
  const name = await ikplay(() => window.ikplay.scene().links[1].name);
  assert.ok((await page.locator('#chain-editor').textContent()).includes(name), `the editor shows ${name}'s form`);
  await page.screenshot({ path: `${artifacts}pick-link-1280x800.png` });
  // The frame shown in the FK panel follows the selection.
  await page.click('[role=tab][data-tab=pose]');
  assert.equal(await page.locator('#fk-product select').inputValue(), '1', 'the FK panel shows K2');
  // A drag starting on another link's bone orbits the camera and selects nothing.
  const other = await ikplay(
    (p) => window.ikplay.screenOf(p),
    links[0].position.map((v, i) => (v + links[1].position[i]) / 2),
  );
  await page.mouse.move(other.x, other.y);
  await page.mouse.down();
  await page.mouse.move(other.x + 60, other.y + 30, { steps: 6 });
  await page.mouse.up();
  await frames(page);
  assert.equal(await selectedLink(), '1', 'still link index 1 after the drag');
  assert.deepEqual(page.consoleErrors, []);
});
