// Math typesetting with KaTeX: formulas in the panels, rendered once per source and cached (the Jacobian panel
// redraws while a solver plays).
import katex from 'katex';
import 'katex/dist/katex.min.css';
import { h } from './elements.js';

const cache = new Map();

/** The KaTeX HTML of a TeX source (inline style unless `display`). */
export function texHtml(source, display = false) {
  const key = `${display ? 'D' : 'I'}${source}`;
  let html = cache.get(key);
  if (html === undefined) {
    html = katex.renderToString(source, { displayMode: display, throwOnError: false, output: 'htmlAndMathml' });
    cache.set(key, html);
  }
  return html;
}

/** A span holding the typeset formula; `attrs` as for h(). */
export function tex(source, attrs = {}) {
  const el = h('span', { ...attrs, class: `math${attrs.class ? ` ${attrs.class}` : ''}` });
  el.innerHTML = texHtml(source);
  el.dataset.tex = source;
  return el;
}

/** Typesets every element under `root` that carries data-tex="..." (the static parts of index.html). */
export function typesetAll(root = document) {
  for (const el of root.querySelectorAll('[data-tex]')) {
    el.classList.add('math');
    el.innerHTML = texHtml(el.dataset.tex);
  }
}

/** The lecture's formulas the panels show (each method's own update rule comes with the method table). */
export const TEX = {
  velocity: String.raw`V = J(\theta)\,\dot\theta`,
  nullspace: String.raw`\dot\theta = J^{+}V + (I - J^{+}J)\,z`,
  bias: String.raw`z = \alpha\,(\theta_{\mathrm{rest}} - \theta)`,
  manipulability: String.raw`\sqrt{\det(JJ^{\mathsf T})}`,
  condition: String.raw`\sigma_{\max}/\sigma_{\min}`,
  annulus: String.raw`|L_1 - L_2| \le \sqrt{X^2 + Y^2} \le L_1 + L_2`,
  euler: String.raw`\theta \leftarrow \theta + h\,\dot\theta`,
};
