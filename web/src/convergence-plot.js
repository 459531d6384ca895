// The live plot of error against iteration, log scale, one series per solver (uPlot).
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';

const FLOOR = 1e-14; // log scale: an exact zero is drawn at the floor
/** uPlot's axis filter keeping the powers of ten of a log axis' splits. */
const decades = (u, splits) =>
  splits.map((v) => (Math.abs(Math.log10(v) - Math.round(Math.log10(v))) < 1e-6 ? v : null));

/** The axes' colours on the playground's dark panel; a figure on a light page passes its own. */
const PLOT_COLORS = { axis: '#9aa6b5', grid: '#2a313b' };

export class ConvergencePlot {
  constructor(container, { colors = {}, height = 170 } = {}) {
    this.container = container;
    this.colors = { ...PLOT_COLORS, ...colors };
    this.height = height;
    this.data = [[]];
    this.labels = [];
    this.plot = null;
    new ResizeObserver(() => this.#resize()).observe(container);
  }

  #size() {
    return { width: Math.max(200, this.container.clientWidth), height: this.height };
  }

  #resize() {
    if (this.plot && this.container.clientWidth) this.plot.setSize(this.#size());
  }

  /**
   * `series` = [{ label, color, errors: [error per recorded iteration] }]. A run that only went on (its earlier
   * errors as plotted) has its new points appended to the plotted arrays; uPlot then draws them once.
   */
  update(series) {
    const labels = series.map((s) => `${s.label}|${s.color}`);
    const length = Math.max(1, ...series.map((s) => s.errors.length));
    const point = (s, i) => (i < s.errors.length ? Math.max(s.errors[i], FLOOR) : null);
    const fresh = !this.plot || labels.join() !== this.labels.join();
    const [x, ...ys] = this.data;
    const appended =
      !fresh && length >= x.length && series.every((s, k) => [0, x.length - 1].every((i) => ys[k][i] === point(s, i)));
    if (appended && length === x.length) return; // nothing new
    if (appended) {
      for (let i = x.length; i < length; i++) {
        x.push(i);
        series.forEach((s, k) => ys[k].push(point(s, i)));
      }
    } else {
      const xs = Array.from({ length }, (_, i) => i);
      this.data = [xs, ...series.map((s) => xs.map((i) => point(s, i)))];
    }
    if (fresh) {
      this.labels = labels;
      this.plot?.destroy();
      this.plot = new uPlot(this.#options(series), this.data, this.container);
    } else this.plot.setData(this.data);
  }

  #options(series) {
    const axis = {
      stroke: this.colors.axis,
      grid: { stroke: this.colors.grid, width: 1 },
      ticks: { stroke: this.colors.grid },
      font: '11px system-ui',
    };
    return {
      ...this.#size(),
      legend: { show: true, live: false },
      cursor: { drag: { x: false, y: false } },
      scales: { x: { time: false }, y: { distr: 3, log: 10 } },
      axes: [
        {
          ...axis,
          label: 'iteration',
          labelSize: 16,
          labelFont: '11px system-ui',
          incrs: [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000], // whole iterations only
        },
        {
          ...axis,
          size: 52,
          // Decades only: the log scale's 2..9 lines would pack the grid into bands on a short plot.
          grid: { ...axis.grid, filter: decades },
          ticks: { ...axis.ticks, filter: decades },
          filter: decades,
          values: (u, ticks) => ticks.map((t) => (t == null ? '' : t.toExponential(0))),
        },
      ],
      series: [
        { label: 'iteration' },
        ...series.map((s) => ({ label: s.label, stroke: s.color, width: 2, points: { show: false }, spanGaps: false })),
      ],
    };
  }

  /** The plotted numbers ([iterations, ...series]), for tests and automation. */
  plotted() {
    return this.data.map((a) => Array.from(a));
  }
}
