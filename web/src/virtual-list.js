// A long list of equal-height rows of which only those in and near the visible part exist in the page: a
// 10,000-joint chain's slider list or link tree costs the page the rows on screen, not 10,000 rows built at once and
// refreshed on every pose. The rows are made by `render(i)` when they scroll into view and dropped when they leave.
import { h } from './elements.js';
import './virtual-list.css';

/** Rows kept beyond each end of the visible part, so that a short scroll shows rows already made. */
const OVERSCAN = 8;
/** Rows made while the list has no height yet (its tab hidden): the first screenful once it is shown. */
const HIDDEN_ROWS = 24;

export class VirtualList {
  /**
   * `count` rows of `rowHeight` CSS pixels; `render(i)` makes row i's element (it is placed by the list);
   * `className` is the scrolling element's class (which sets its height). `label`: its accessible name.
   */
  constructor({ count, rowHeight, render, className = '', label = '' }) {
    Object.assign(this, { count, rowHeight, render });
    this.rows = new Map(); // row index -> element
    this.spacer = h('div', { class: 'virtual-spacer', style: `height:${count * rowHeight}px` });
    this.element = h(
      'div',
      {
        class: `virtual-list ${className}`.trim(),
        role: 'list',
        'aria-label': label,
        dataset: { rows: String(count) },
      },
      this.spacer,
    );
    let pending = false;
    this.element.addEventListener('scroll', () => {
      if (pending) return;
      pending = true;
      requestAnimationFrame(() => ((pending = false), this.update()));
    });
    new ResizeObserver(() => this.update()).observe(this.element);
    this.update();
  }

  /** The rows that should exist now: those in view, plus OVERSCAN each side. */
  #range() {
    const height = this.element.clientHeight;
    const top = this.element.scrollTop;
    const first = Math.max(0, Math.floor(top / this.rowHeight) - OVERSCAN);
    const visible = height > 0 ? Math.ceil(height / this.rowHeight) : HIDDEN_ROWS;
    return [first, Math.min(this.count, Math.floor(top / this.rowHeight) + visible + OVERSCAN)];
  }

  /** Makes the rows that scrolled into view and drops those that left. */
  update() {
    const [first, end] = this.#range();
    for (const [i, row] of this.rows) {
      if (i >= first && i < end) continue;
      row.remove();
      this.rows.delete(i);
    }
    for (let i = first; i < end; i++) {
      if (this.rows.has(i)) continue;
      const row = this.render(i);
      row.classList.add('virtual-row');
      row.setAttribute('role', 'listitem');
      row.style.top = `${i * this.rowHeight}px`;
      row.style.height = `${this.rowHeight}px`;
      this.rows.set(i, row);
      this.spacer.append(row);
    }
    this.onUpdate?.();
  }

  /** Calls `fn(i, element)` for each row that exists (the others are made up to date when they are rendered). */
  forEach(fn) {
    for (const [i, row] of this.rows) fn(i, row);
  }

  /** Scrolls row `i` into view and makes it (and its neighbours) at once; returns its element. */
  reveal(i) {
    const top = i * this.rowHeight;
    const { scrollTop, clientHeight } = this.element;
    if (top < scrollTop || top + this.rowHeight > scrollTop + clientHeight)
      this.element.scrollTop = Math.max(0, top - clientHeight / 2);
    this.update();
    return this.rows.get(i);
  }
}
