// How the page starts from its URL: the layout (embed, panels), then the Share link's state or the query's preset or
// scene URL, then mode, solver and target. Every field is checked (url-state.js and the core); what is wrong is
// listed in the view's notice with its field named, and the page starts with the rest (the default preset when no
// scene loads), so a bad link never leaves a blank or broken page.
import { h } from './elements.js';
import { splitError } from './scene-document.js';
import { readQuery, readHashOffThread, checkPageSize, PANELS } from './url-state.js';

/** The embed layout (no top bar; the view takes the room) and the tabs `panels` lists (all when null). */
export function applyLayout({ embed, panels }) {
  document.body.classList.toggle('embed', embed);
  const shown = panels ?? (embed ? [] : PANELS);
  document.body.classList.toggle('no-panels', shown.length === 0);
  for (const tab of document.querySelectorAll('[role=tab]')) tab.hidden = !shown.includes(tab.dataset.tab);
  return shown;
}

/** Lists `problems` ({ path, message }) in the view's notice; an empty list removes it. */
export function showProblems(container, problems) {
  container.querySelector('.url-notice')?.remove();
  if (!problems.length) return;
  const notice = h(
    'div',
    { class: 'url-notice', role: 'alert', dataset: { problems: String(problems.length) } },
    h('b', {}, 'This link was not fully applied'),
    h(
      'ul',
      {},
      problems.map(({ path, message }) => h('li', { dataset: { path } }, h('code', {}, path), ` ${message}`)),
    ),
    h('button', { class: 'link', 'aria-label': 'dismiss', onclick: () => notice.remove() }, 'Dismiss'),
  );
  container.append(notice);
}

const asProblem = (error, fallbackPath) => {
  const { path, message } = splitError(error);
  return { path: path || fallbackPath, message };
};

/** Fetches the scene JSON at `url`; throws with `scene:` first. */
async function fetchScene(url) {
  let response;
  try {
    response = await fetch(url, { credentials: 'omit' });
  } catch (error) {
    throw new Error(`scene: could not fetch ${url} (${error.message})`);
  }
  if (!response.ok) throw new Error(`scene: could not fetch ${url} (HTTP ${response.status})`);
  const text = await response.text();
  try {
    return JSON.parse(text);
  } catch (error) {
    throw new Error(`scene: ${url} is not JSON (${error.message})`);
  }
}

/** Links above which a scene (from the link, a scene URL, a file) is loaded behind a notice saying so, in slices. */
export const NOTICE_FROM_LINKS = 1000;

/** Resolves in a task after the next frame has been painted. */
const painted = () => new Promise((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0)));

/** What the notice says the page is doing at each step of loadWithNotice, in order. */
const STEPS = {
  copy: 'copying it',
  core: 'the core reads and checks it',
  view: 'building the view and the panels',
};

/**
 * Loads the big document `doc` (parsed from JSON text) behind a notice in `container` saying what the page is doing,
 * in slices with a paint between each (no task holds the page for the whole load, and input is answered in between):
 * its copy, the core's read (one call), the view, then each panel (App.loadInSlices). The notice names the step and
 * counts the slices done (`data-slices`); `body[data-load-slices]` keeps the count of the last such load.
 */
async function loadWithNotice(app, container, doc, what) {
  const notice = h('div', { class: 'load-progress', role: 'status', dataset: { slices: '0' } });
  let slices = 0;
  const say = (step) => {
    notice.dataset.step = step;
    notice.textContent = `Loading ${what}: ${STEPS[step]}\u2026 (${slices} slices done)`;
  };
  const pause = async (step) => {
    if (step) say(step);
    await painted();
    notice.dataset.slices = String(++slices);
    if (step) say(step);
  };
  container?.append(notice);
  try {
    await pause('copy');
    const read = await app.document.readInSlices(doc, pause);
    await pause('view');
    await app.loadInSlices(doc, { frame: true, read, pause: () => pause('view') });
  } finally {
    notice.remove();
    document.body.dataset.loadSlices = String(slices);
  }
}

/**
 * Loads a scene document from outside (a link, a scene URL, an opened or dropped file: parsed JSON) with the page's
 * size check, behind the notice and in slices when it has more than NOTICE_FROM_LINKS links; `what(links)` names it
 * for the notice ("the link's 10,000-link scene"). Throws when it does not load, with the field first.
 */
export async function loadOutsideDocument(app, container, doc, what) {
  checkPageSize(doc);
  const links = linkCount(doc);
  if (links > NOTICE_FROM_LINKS) await loadWithNotice(app, container, doc, what(links.toLocaleString('en')));
  else app.loadDocument(doc, { frame: true });
}

const linkCount = (scene) =>
  Array.isArray(scene?.links) ? scene.links.length : Array.isArray(scene?.dh?.joints) ? scene.dh.joints.length : 0;

/**
 * Starts the page from the URL; returns { params, problems, shown } (params: readQuery's, shown: the tabs shown).
 * `api` is window.ikplay (the solver and the target go through it, as any caller's would); `container` (the view)
 * shows what the page is doing while a big scene loads.
 */
export async function startFromUrl({ app, api, ik, presets, defaultPreset, container = null }) {
  const { params, errors } = readQuery(location.search, {
    presets: Object.keys(presets),
    methods: ik.solverMethods.map((m) => m.name),
  });
  const { state, errors: hashErrors } = await readHashOffThread(location.hash);
  const problems = [...errors, ...hashErrors];
  const shown = applyLayout(params);

  let loaded = false;
  if (state) {
    try {
      await loadOutsideDocument(app, container, state.scene, (n) => `the link's ${n}-link scene`);
      loaded = true;
      if (params.preset || params.sceneUrl)
        problems.push({
          path: params.preset ? 'preset' : 'scene',
          message: 'ignored: the link\u2019s #scene gives the scene',
        });
    } catch (error) {
      problems.push(asProblem(error, '#scene.scene'));
    }
    if (loaded && state.pose) {
      try {
        app.scene.forwardKinematics(Float64Array.from(state.pose)); // the core's check: length and range
        app.setPose(state.pose, 'url');
      } catch (error) {
        const { path, message } = splitError(error);
        problems.push({ path: `#scene.${path || 'pose'}`, message: `${message}; the scene's own pose is shown` });
      }
    }
  }
  if (!loaded && params.sceneUrl) {
    try {
      const fetched = await fetchScene(params.sceneUrl);
      await loadOutsideDocument(app, container, fetched, (n) => `the ${n}-link scene from ${params.sceneUrl}`);
      loaded = true;
    } catch (error) {
      problems.push(asProblem(error, 'scene'));
    }
  }
  if (!loaded) app.loadPreset(params.preset ?? defaultPreset);

  app.setMode((loaded && state?.mode) || params.mode || 'fk');
  if (params.solver) {
    try {
      await api.setSolver(params.solver);
    } catch (error) {
      problems.push(asProblem(error, 'solver'));
    }
  }
  if (params.target) {
    const effector = app.scene.effectors[0]?.name;
    if (effector === undefined) problems.push({ path: 'target', message: 'the scene has no effector to aim' });
    else await api.setTarget(effector, { position: params.target });
  }
  return { params, problems, shown };
}
