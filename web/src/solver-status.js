// The solver's statuses as the page shows them: a word for each status the core reports, which of them end a run,
// and a run's state in words (for the solver panel and the HUD), built on the core's own reason for stopping.
import { formatNumber } from './elements.js';

/** One word per status of index.d.ts' SolverStatus. */
export const STATUS_WORDS = {
  running: 'Running',
  converged: 'Converged',
  unreachable: 'Unreachable',
  stalled: 'Stalled',
  diverged: 'Diverged',
  'max-iterations': 'Iteration cap reached',
  singular: 'Singular',
  timeout: 'Time budget spent',
};

/** The statuses a solver stops with: every one but `running`. */
export const TERMINAL = new Set(Object.keys(STATUS_WORDS).filter((status) => status !== 'running'));

/** What a learner can try next, where the status suggests something. */
const HINTS = {
  singular: 'A damped method (damping \u03bb) or another start pose gets past it.',
  stalled: 'Another start pose or method may find a lower minimum.',
};

/** The core's reason as a sentence, without a leading "<status>: " that the word already says. */
function sentence(reason, status) {
  const text = reason.startsWith(`${status}: `) ? reason.slice(status.length + 2) : reason;
  return text ? `${text[0].toUpperCase()}${text.slice(1)}` : '';
}

/**
 * The state of one run (solver-runner.js) in words: `word` for the status and `text` with the core's reason, the
 * error and, for a stop short of the goals, the closest error seen.
 */
export function describeRun(run, scene) {
  if (!run) return { word: '\u2014', text: '' };
  const last = run.last; // a step's report, iteration 0's (solver.report()) or analytic2's solve
  const word = STATUS_WORDS[run.status] ?? run.status;
  const err = formatNumber(last.error, 6);
  const atLimit = (last.atLimit ?? []).map((i) => `\u03b8${i + 1} ${scene.joints[i]?.name ?? ''}`.trim());
  const limits = atLimit.length ? ` At a joint limit: ${atLimit.join(', ')}.` : '';
  if (run.status === 'running') {
    const text = last.iteration
      ? `Iteration ${last.iteration}, error ${err}.${limits}`
      : `Ready: error ${err}. Step, Play or Solve.`;
    return { word, text };
  }
  const reason = sentence(last.reason ?? '', run.status);
  const where = last.iteration ? `Iteration ${last.iteration}` : 'Before any iteration';
  const closest = last.closestError;
  const closer =
    run.status !== 'converged' && closest !== undefined && closest < last.error
      ? ` (closest ${formatNumber(closest, 6)})`
      : '';
  const near = run.nearestReachable
    ? ` Nearest reachable point (${Array.from(run.nearestReachable, (v) => formatNumber(v, 3)).join(', ')}).`
    : '';
  const hint = HINTS[run.status] ? ` ${HINTS[run.status]}` : '';
  return { word, text: `${reason}. ${where}, error ${err}${closer}.${near}${limits}${hint}` };
}
