// The ikplay playground: loads the package, builds the view and the panels, and runs the frame loop.
// lil-gui's stylesheet as a file, before the page's styles that adjust it (its package exports no CSS path).
import '../../node_modules/lil-gui/dist/lil-gui.css';
import './styles.css';
import './embed.css';
import { loadIkplay } from 'ikplay';
import { SceneView } from './scene-view.js';
import { App } from './app.js';
import { presets, DEFAULT_PRESET } from './presets/index.js';
import { ChainEditor } from './chain-editor.js';
import { DhTable } from './dh-table.js';
import { PosePanel } from './pose-panel.js';
import { FkPanel } from './fk-panel.js';
import { Interpolation } from './interpolation.js';
import { SolverPanel } from './solver-panel.js';
import { ConvergencePlot } from './convergence-plot.js';
import { JacobianView } from './jacobian-view.js';
import { Scrubber } from './scrubber.js';
import { Hud } from './hud.js';
import { IkSession } from './ik-session.js';
import { RealtimePlayer } from './realtime-player.js';
import { installAutomation } from './automation.js';
import { startFromUrl, showProblems } from './page-start.js';
import { installMessageApi } from './message-api.js';
import { saveFile, openFile, acceptDrops, shareLink } from './file-io.js';
import { URDFRobotView } from './urdf-robot.js';
import { sampleWorkspace, workspaceObject, planeNormal } from './overlays.js';
import { h } from './elements.js';
import { typesetAll } from './math.js';

const $ = (id) => document.getElementById(id);
const MODE_NAMES = { fk: 'forward kinematics', ik: 'inverse kinematics', interp: 'pose interpolation' };
const MODE_TABS = { fk: 'pose', ik: 'solver', interp: 'pose' };

function toast(message, kind = 'info') {
  const el = h('div', { class: `toast ${kind}`, role: 'status' }, message);
  $('toasts').append(el);
  setTimeout(() => el.remove(), 4000);
}

/** Shows tab `name`, or the first shown one when the `panels` URL parameter hides it. */
function selectTab(name) {
  const tabs = [...document.querySelectorAll('[role=tab]')].filter((t) => !t.hidden);
  if (!tabs.some((t) => t.dataset.tab === name)) name = tabs[0]?.dataset.tab;
  for (const tab of document.querySelectorAll('[role=tab]')) {
    const on = tab.dataset.tab === name;
    tab.setAttribute('aria-selected', String(on));
    $(`panel-${tab.dataset.tab}`).hidden = !on;
  }
  // Panels skip their updates while hidden; the one shown catches up.
  if (name === 'jacobian') jacobian.flush();
  if (name === 'pose') fkPanel.refresh();
}

typesetAll();
const ik = await loadIkplay();
const view = new SceneView($('viewport'));
const app = new App(ik, view);
// A click on a link in the view selects it as the tree and the FK frame menu do; a click that hits no link keeps the
// selection (missing a thin bone should not drop it). Drags of the camera or a target are no clicks (SceneView).
view.addEventListener('pick', (e) => e.detail >= 0 && app.select(e.detail));
const scrubber = new Scrubber($('scrubber'));
const hud = new Hud($('hud'));
if (view.qualityNote) hud.setNote(view.qualityNote);
const posePanel = new PosePanel($('pose-sliders'), app);
const fkPanel = new FkPanel($('fk-product'), app, view);
const interpolation = new Interpolation($('interpolation'), app, scrubber);
new ChainEditor($('chain-editor'), app);
new DhTable($('dh-table'), app);
const panel = new SolverPanel($('solver-panel'), ik, $('solver-params'));
const plot = new ConvergencePlot($('plot'));
const jacobian = new JacobianView($('jacobian'));
jacobian.clear(
  'Switch to IK mode: the Jacobian of the current pose appears here, with its inverse and singular values.',
);
const session = new IkSession({ app, view, panel, plot, jacobian, posePanel, scrubber, hud });
const realtime = new RealtimePlayer({ app, view, container: $('viewport'), onPlay: () => session.pause() });

// ---- top bar
const presetSelect = $('preset');
// A scene that is no preset (opened, pasted, from a link or window.ikplay) shows as "custom scene".
const customOption = h('option', { value: '', disabled: true }, 'custom scene');
presetSelect.append(customOption, ...Object.entries(presets).map(([id, p]) => h('option', { value: id }, p.label)));
presetSelect.addEventListener('change', () => {
  session.pause();
  app.loadPreset(presetSelect.value);
});
for (const button of document.querySelectorAll('#modes button')) {
  button.addEventListener('click', () => {
    app.setMode(button.dataset.mode);
    selectTab(MODE_TABS[button.dataset.mode]);
  });
}
$('undo').addEventListener('click', () => app.undo());
$('redo').addEventListener('click', () => app.redo());
$('save').addEventListener('click', () => saveFile(app));
const robots = new URDFRobotView(app, view);
$('open').addEventListener('click', () => openFile(app, robots, toast, $('viewport')));
acceptDrops(document.body, app, robots, toast, $('viewport'));
$('share').addEventListener('click', async () => toast(await shareLink(app)));
for (const tab of document.querySelectorAll('[role=tab]'))
  tab.addEventListener('click', () => selectTab(tab.dataset.tab));
app.document.addEventListener('history', () => {
  $('undo').disabled = !app.document.canUndo;
  $('redo').disabled = !app.document.canRedo;
});
window.addEventListener('keydown', (e) => {
  if (e.target.matches?.('input, select, textarea')) return;
  const key = e.key.toLowerCase();
  if ((e.ctrlKey || e.metaKey) && key === 'z') (e.shiftKey ? app.redo() : app.undo(), e.preventDefault());
  else if ((e.ctrlKey || e.metaKey) && key === 'y') (app.redo(), e.preventDefault());
  else if (key === 't') view.setGizmoMode('translate');
  else if (key === 'r') view.setGizmoMode('rotate');
  else if (key === ' ' && app.mode === 'ik')
    (session.runner.playing ? session.pause() : session.play(), e.preventDefault());
});

// ---- view toggles
const toggles = {
  frames: { label: 'Frames', on: true, apply: (on) => view.setOptions({ frames: on }) },
  labels: { label: 'Labels', on: true, apply: (on) => view.setOptions({ labels: on }) },
  ghosts: { label: 'Ghosts', on: true, apply: (on) => ((session.options.ghosts = on), (session.dirty = true)) },
  ellipsoid: {
    label: 'Ellipsoid',
    on: true,
    apply: (on) => ((session.options.ellipsoid = on), view.setOverlay('ellipsoid', null), (session.dirty = true)),
  },
};
for (const [key, t] of Object.entries(toggles)) {
  const button = h('button', { class: 'toggle', 'aria-pressed': String(t.on), dataset: { toggle: key } }, t.label);
  button.addEventListener('click', () => {
    t.on = !t.on;
    button.setAttribute('aria-pressed', String(t.on));
    t.apply(t.on);
  });
  $('view-tools').append(button);
}
const workspaceButton = h(
  'button',
  {
    class: 'toggle',
    'aria-pressed': 'false',
    dataset: { toggle: 'workspace' },
    title:
      'reachable workspace: where the effector can get (FK of random poses within the limits); gold: the dextrous part, reached in any orientation',
  },
  'Workspace',
);
const workspaceLegend = h('div', { class: 'workspace-legend', hidden: true, dataset: { legend: 'workspace' } });
workspaceButton.addEventListener('click', () => {
  const on = workspaceButton.getAttribute('aria-pressed') !== 'true';
  workspaceButton.setAttribute('aria-pressed', String(on));
  workspaceLegend.hidden = !on;
  if (!on) {
    workspaceButton.dataset.points = '0';
    return view.setOverlay('workspace', null);
  }
  const scene = app.scene;
  const normal = planeNormal(scene);
  // Spatial chains need more samples per cell for the orientation estimate.
  const count = Math.round(Math.min(normal ? 6000 : 12000, (normal ? 120000 : 200000) / Math.max(1, scene.dof)));
  const { points, mask } = sampleWorkspace(scene, count);
  const dextrous = mask.reduce((a, b) => a + b, 0);
  workspaceButton.dataset.points = String(points.length / 3);
  workspaceButton.dataset.dextrous = String(dextrous);
  view.setOverlay('workspace', workspaceObject(points, mask));
  const pct = Math.round((100 * dextrous) / Math.max(1, points.length / 3));
  workspaceLegend.replaceChildren(
    h(
      'div',
      {},
      h('i', { class: 'swatch reachable' }),
      h('b', {}, 'Reachable'),
      ' workspace: every point the effector can reach.',
    ),
    h(
      'div',
      {},
      h('i', { class: 'swatch dextrous' }),
      h('b', {}, 'Dextrous'),
      ` workspace: reachable in any orientation${normal ? ' of the arm\u2019s plane' : ''}. `,
      h(
        'span',
        { class: 'muted' },
        dextrous
          ? `Estimated: cells where the sampled orientations vary widely (${pct}% of ${points.length / 3} samples).`
          : `None found in ${points.length / 3} samples: no point is reached in every orientation.`,
      ),
    ),
  );
});
const gizmoButton = h(
  'button',
  { class: 'toggle', title: 'target gizmo: translate (T) or rotate (R) for orientation targets' },
  'Move',
);
gizmoButton.addEventListener('click', () => {
  const rotate = view.gizmo.mode !== 'rotate';
  view.setGizmoMode(rotate ? 'rotate' : 'translate');
  gizmoButton.textContent = rotate ? 'Rotate' : 'Move';
});
$('view-tools').append(
  workspaceButton,
  gizmoButton,
  h(
    'button',
    {
      class: 'toggle',
      title: 'fit the chain in view',
      onclick: () => view.frameAll(app.scene.forwardKinematics(app.pose)),
    },
    'Fit',
  ),
);
$('viewport').append(workspaceLegend);

// ---- app events that the shell reflects
app.addEventListener('mode', ({ detail: { mode } }) => {
  for (const b of document.querySelectorAll('#modes button'))
    b.setAttribute('aria-pressed', String(b.dataset.mode === mode));
  document.body.dataset.mode = mode;
  hud.set({ mode: MODE_NAMES[mode] });
  if (mode === 'fk') scrubber.hide();
  if (mode !== 'ik') hud.set({ status: '\u2014', iteration: 0, error: null, ms: 0 });
  selectTab(MODE_TABS[mode]);
  gizmoButton.hidden = mode !== 'ik';
});
app.addEventListener('scene', () => {
  $('scene-name').textContent = app.doc.name ?? 'untitled scene';
  $('scene-about').textContent = presets[app.presetId]?.about ?? '';
  presetSelect.value = presets[app.presetId] ? app.presetId : '';
  $('error-banner').hidden = true;
  // The view drops its overlays with every new scene (the cloud would be stale): the toggle follows.
  workspaceButton.setAttribute('aria-pressed', 'false');
  workspaceButton.dataset.points = '0';
  workspaceLegend.hidden = true;
});
app.addEventListener('error', ({ detail }) => {
  const banner = $('error-banner');
  banner.hidden = false;
  banner.replaceChildren(
    h('b', {}, 'Not applied: '),
    h('code', {}, detail.path || 'scene'),
    ` ${detail.message}`,
    h('button', { class: 'link', onclick: () => app.document.revert() }, 'Revert'),
  );
});

// ---- start from the URL (its Share-link state, or preset / scene URL, mode, solver, target), else the default preset
const api = installAutomation({ app, session, panel, plot, presets });
document.body.dataset.setup = 'loading';
const { params, problems } = await startFromUrl({
  app,
  api,
  ik,
  presets,
  defaultPreset: DEFAULT_PRESET,
  container: $('viewport'),
});
hud.set({ mode: MODE_NAMES[app.mode] });
app.dispatchEvent(new CustomEvent('mode', { detail: { mode: app.mode } }));
showProblems($('viewport'), problems);
installMessageApi(api, params.allowOrigins);

function frame(now) {
  session.tick(now);
  realtime.tick(now);
  interpolation.tick(now);
  // The real-time motion and the interpolation redraw every frame: on a software renderer they draw in motion too
  // (scene-view.js setMoving), and the frame after they stop in full.
  view.setMoving('realtime', realtime.playing);
  view.setMoving('interpolation', interpolation.playing && app.mode === 'interp');
  view.renderIfNeeded();
  requestAnimationFrame(frame);
}
requestAnimationFrame(frame);
document.body.dataset.setup = 'done';
document.body.dataset.ready = 'true';
