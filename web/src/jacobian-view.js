// The Jacobian J and the inverse the method uses (J⁺ or the damped inverse) as tables coloured by magnitude, with the
// singular values, the manipulability sqrt(det(J Jᵀ)), the condition number and the radii of the core's velocity
// ellipsoid.
import { h, formatNumber } from './elements.js';
import { tex, TEX } from './math.js';

function cellColor(value, max) {
  const m = max > 0 ? Math.min(1, Math.abs(value) / max) : 0;
  const hue = value >= 0 ? '210 90% 60%' : '20 95% 60%';
  return `hsl(${hue} / ${(0.08 + 0.72 * m).toFixed(3)})`;
}

function matrixTable(caption, rows, cols, data, rowLabels, colLabels) {
  let max = 0;
  for (const v of data) max = Math.max(max, Math.abs(v));
  const table = h('table', { class: 'matrix' });
  table.append(h('caption', {}, ...[caption].flat()));
  table.append(h('tr', {}, h('th', {}), ...colLabels.map((c) => h('th', { title: c.title ?? '' }, c.text))));
  for (let r = 0; r < rows; r++) {
    const tr = h('tr', {}, h('th', { title: rowLabels[r]?.title ?? '' }, rowLabels[r]?.text ?? `${r + 1}`));
    for (let c = 0; c < cols; c++) {
      const v = data[r * cols + c];
      tr.append(h('td', { style: `background:${cellColor(v, max)}`, title: String(v) }, formatNumber(v, 3)));
    }
    table.append(tr);
  }
  return h('div', { class: 'matrix-scroll' }, table);
}

export class JacobianView {
  constructor(container) {
    this.container = container;
    this.report = null;
  }

  /** Draws the report kept while the tab was hidden. */
  flush() {
    if (this.#pending) this.show(...this.#pending);
  }

  clear(message) {
    this.#pending = null;
    this.report = null;
    this.container.replaceChildren(h('p', { class: 'hint' }, message));
  }

  /** The radii of the velocity ellipsoid drawn in the view: the singular values of the effector's J_v. */
  #ellipsoidMeasure(ellipsoid) {
    if (!ellipsoid) return '';
    return h(
      'div',
      {
        title: `the ellipsoid at ${ellipsoid.effector}: the velocities of unit joint rates`,
        style: 'grid-column: 1 / -1',
      },
      h('span', { class: 'k' }, 'ellipsoid radii ', tex(String.raw`\sigma(J_v)`)),
      h(
        'b',
        { dataset: { ellipsoid: 'radii' } },
        Array.from(ellipsoid.radii, (r) => formatNumber(r, 3)).join(' \u00b7 '),
      ),
    );
  }

  #pending = null;

  /**
   * Shows `report` (solver.jacobian()) for `scene`. While its tab is hidden the report is only kept, and drawn by
   * flush() when the tab is shown: a playing solver does not rebuild tables nobody sees.
   */
  show(report, scene) {
    this.report = report;
    if (this.container.closest('[hidden]')) {
      this.#pending = [report, scene];
      return;
    }
    this.#pending = null;
    // The core's task rows: "hand vx" is the effector and the direction (a planar chain keeps only its plane's).
    const rowLabels = Array.from(report.rowLabels, (label) => {
      const split = label.lastIndexOf(' ');
      const direction = label.slice(split + 1);
      const kind = direction.startsWith('v') ? 'linear' : 'angular';
      return { text: direction, title: `${label.slice(0, split)}: ${kind} velocity` };
    });
    const joints = scene.joints.map((j, i) => ({ text: `\u03b8${i + 1}`, title: `${j.name} (${j.type})` }));
    const sv = Array.from(report.singularValues);
    const svMax = Math.max(...sv, 1e-12);
    // The core names the matrix the method applies in its current state (none for ccd, fabrik, analytic2...).
    const inverse = report.inverseKind
      ? matrixTable(
          [`Applied: ${report.inverseKind} (${report.cols}\u00d7${report.rows})`],
          report.cols,
          report.rows,
          report.inverse,
          joints,
          rowLabels,
        )
      : h('p', { class: 'hint' }, 'This method applies no single matrix to the error.');
    this.container.replaceChildren(
      h(
        'p',
        { class: 'hint', dataset: { space: report.planar ? 'planar' : '3d' } },
        report.planar
          ? `Planar chain: J, its inverse and the figures are taken over ${report.space}; the rows it can never move are left out.`
          : `Over all task directions (${report.space}).`,
      ),
      h(
        'div',
        { class: 'measures' },
        h(
          'div',
          {},
          h('span', { class: 'k' }, 'manipulability ', tex(TEX.manipulability)),
          h('b', {}, formatNumber(report.manipulability, 5)),
        ),
        h(
          'div',
          {},
          h('span', { class: 'k' }, 'condition ', tex(TEX.condition)),
          h('b', {}, Number.isFinite(report.condition) ? formatNumber(report.condition, 2) : '\u221e (singular)'),
        ),
        this.#ellipsoidMeasure(report.ellipsoid),
      ),
      h(
        'div',
        { class: 'singular-values', 'aria-label': 'singular values' },
        h('div', { class: 'k' }, 'singular values ', h('span', { class: 'greek' }, '\u03c3'), ` (${sv.length})`),
        ...sv.map((s, i) =>
          h(
            'div',
            { class: 'sv' },
            h('span', {}, `\u03c3${i + 1}`),
            h('i', { style: `width:${Math.max(1, (100 * s) / svMax).toFixed(1)}%` }),
            h('b', {}, formatNumber(s, 4)),
          ),
        ),
      ),
      matrixTable(
        [`Jacobian J (${report.rows}\u00d7${report.cols}) `, tex(TEX.velocity)],
        report.rows,
        report.cols,
        report.data,
        rowLabels,
        joints,
      ),
      inverse,
    );
  }
}
