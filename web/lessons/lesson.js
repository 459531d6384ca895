// What every lesson page shares: the page's one WebAssembly instance (loaded before <ik-figure> is defined, so the
// figures and the exercise read the same core), the formulas typeset by KaTeX, the header and the links to the
// neighbouring lessons, and the exercise box that a page's check() keeps up to date.
import 'katex/dist/katex.min.css';
import renderMathInElement from 'katex/contrib/auto-render';
import wasmUrl from '../../wasm_bindings/dist/ikplay_core.wasm?url';
import { loadCore } from '../element/core.js';
import { LESSONS } from './pages.js';
import './lesson.css';

/** The package's API over the page's module instance (the figures' too: loadCore keeps the first promise). */
export const core = loadCore(new URL(wasmUrl, import.meta.url).href);
// Registered here rather than by the module's side effect (the package declares only its built element file as having
// side effects, so a bundler may drop the registration in index.js).
const defined = import('../element/index.js').then(({ IkFigure }) => {
  if (!customElements.get('ik-figure')) customElements.define('ik-figure', IkFigure);
});

const slug = document.body.dataset.lesson;
const index = LESSONS.findIndex((l) => l.slug === slug);

function link(lesson, rel, text) {
  const a = document.createElement('a');
  a.href = `./${lesson.slug}.html`;
  a.rel = rel;
  a.innerHTML = `<small>${text}</small><span>${LESSONS.indexOf(lesson) + 1}. ${lesson.title}</span>`;
  return a;
}

function chrome() {
  const header = document.createElement('header');
  header.className = 'lesson-header';
  header.innerHTML = `<a class="brand" href="../">ik<b>play</b></a><nav aria-label="lessons"><a href="./">Lessons</a>
    <span aria-hidden="true">›</span><span>${index + 1} of ${LESSONS.length}</span></nav>`;
  document.body.prepend(header);
  const pager = document.createElement('nav');
  pager.className = 'pager';
  pager.setAttribute('aria-label', 'previous and next lesson');
  pager.append(
    index > 0 ? link(LESSONS[index - 1], 'prev', '← previous') : document.createElement('span'),
    index < LESSONS.length - 1 ? link(LESSONS[index + 1], 'next', 'next →') : document.createElement('span'),
  );
  document.querySelector('main').append(pager);
}

function typeset() {
  renderMathInElement(document.querySelector('main'), {
    delimiters: [
      { left: '\\[', right: '\\]', display: true },
      { left: '\\(', right: '\\)', display: false },
    ],
    ignoredTags: ['script', 'noscript', 'style', 'textarea', 'pre', 'code', 'ik-figure'],
    throwOnError: false,
  });
}

/** The figure with this id. */
export const figure = (id) => document.getElementById(id);

/** Runs fn(scene) on a scene loaded into the core, and frees it. */
export async function withScene(doc, fn) {
  const ik = await core;
  const scene = ik.loadScene(doc);
  try {
    return await fn(scene, ik);
  } finally {
    scene.dispose();
  }
}

/**
 * The core's Jacobian of a figure's first effector at the pose the figure shows (a position target at the effector
 * itself: the Jacobian does not depend on where the target is), with the inverse `method` would apply. Plain numbers.
 */
export function jacobianOf(fig, { pose = fig.state().pose, method = 'pinv-svd' } = {}) {
  return withScene(fig.scene(), (scene) => {
    const effector = scene.frames(pose).effectors[0];
    const solver = scene.createSolver({
      method,
      pose,
      targets: [{ effector: effector.name, position: effector.position }],
    });
    try {
      const j = solver.jacobian();
      return {
        rows: j.rows,
        cols: j.cols,
        data: Array.from(j.data),
        rowLabels: j.rowLabels,
        inverse: Array.from(j.inverse),
        inverseKind: j.inverseKind,
        singularValues: Array.from(j.singularValues),
        manipulability: j.manipulability,
        condition: j.condition,
        ellipsoid: j.ellipsoid && {
          center: Array.from(j.ellipsoid.center),
          radii: Array.from(j.ellipsoid.radii),
          axes: Array.from(j.ellipsoid.axes),
        },
      };
    } finally {
      solver.dispose();
    }
  });
}

/**
 * A figure's problem (its scene, targets and solver section) run again in the core from the scene's start pose, one
 * step at a time, to read what the figure's own run does not keep: the size of every step.
 */
export function rerun(fig, maxIterations = 300) {
  const doc = fig.scene();
  return withScene(doc, (scene) => {
    const solver = scene.createSolver({ ...doc.solver, pose: scene.defaultPose(), targets: doc.targets });
    try {
      let report = solver.report();
      let largest = 0;
      while (report.status === 'running' && solver.iteration < maxIterations) {
        report = solver.step();
        largest = Math.max(largest, report.stepNorm);
      }
      return { status: report.status, iterations: report.iteration, largest, error: report.error };
    } finally {
      solver.dispose();
    }
  });
}

/** The first effector's world position at the pose the figure shows (the core's FK). */
export const effectorOf = (fig) => fig.frames().effectors[0].position;

/** The position of the figure's first target, or null. */
export const targetOf = (fig) => fig.scene().targets?.find((t) => t.position)?.position ?? null;

/** A number for prose: fixed digits, a real minus sign. */
export const fmt = (v, digits = 2) =>
  (Object.is(Math.round(v * 10 ** digits), -0) ? 0 : v).toFixed(digits).replace('-', '\u2212');

export const vec = (v, digits = 2) => `(${Array.from(v, (x) => fmt(x, digits)).join(', ')})`;

/**
 * The exercise: `check()` returns { done, text } from the figures' state and the core; it runs whenever a figure
 * reports a step, a stop, a pose or a target, and whenever what the figures show changes. Once done, the exercise
 * stays marked solved (the text keeps following the figures).
 */
function watchExercise(check) {
  const box = document.querySelector('.exercise');
  const verdict = box.querySelector('.verdict');
  const figures = [...document.querySelectorAll('ik-figure')];
  let running = false;
  let again = false;
  let shown = '';
  const run = async () => {
    if (running) return void (again = true);
    running = true;
    try {
      const { done, text } = await check();
      if (done) box.dataset.done = 'true';
      verdict.dataset.now = String(done);
      verdict.textContent = text;
    } catch (error) {
      verdict.textContent = `The check failed: ${error.message}`;
    } finally {
      running = false;
      if (again) {
        again = false;
        run();
      }
    }
  };
  for (const fig of figures)
    for (const type of ['ik-step', 'ik-stop', 'ik-pose', 'ik-target', 'input']) fig.addEventListener(type, run);
  // Changes that fire no event (a method called from the console, a target set by the page) are seen here.
  const signature = () =>
    JSON.stringify(figures.map((f) => [f.state()?.pose, f.state()?.status, f.scene()?.targets, f.scene()?.solver]));
  setInterval(() => {
    const now = signature();
    if (now !== shown) {
      shown = now;
      run();
    }
  }, 300);
  shown = signature();
  return run();
}

/**
 * Sets the page up: header and pager, formulas, the figures; then `setup()` (the page's own drawings) and the
 * exercise's `check`. body[data-ready] says when all of it is in place.
 */
export async function lesson({ setup, check } = {}) {
  chrome();
  typeset();
  await defined;
  const figures = [...document.querySelectorAll('ik-figure')];
  await Promise.all(figures.map((f) => f.ready));
  await setup?.();
  if (check) await watchExercise(check);
  document.body.dataset.ready = 'true';
}
