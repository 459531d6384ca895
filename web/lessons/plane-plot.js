// A small SVG drawing of the x-y plane for the lessons' planar arms: points, polylines and markers in scene units,
// y up, square scale. The numbers drawn come from the core; this only places them.
const NS = 'http://www.w3.org/2000/svg';

function el(tag, attrs) {
  const node = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, String(v));
  return node;
}

export class PlanePlot {
  /** `half`: the half-width of the square shown, centred on the origin. */
  constructor(container, { half = 2.6, label = 'plot' } = {}) {
    this.half = half;
    this.svg = el('svg', { class: 'plot', viewBox: `${-half} ${-half} ${2 * half} ${2 * half}`, role: 'img' });
    this.svg.setAttribute('aria-label', label);
    this.stroke = (2 * half) / 300; // about one pixel at 300 px
    const axes = el('g', { stroke: '#aab4c0', 'stroke-width': this.stroke });
    axes.append(el('line', { x1: -half, y1: 0, x2: half, y2: 0 }), el('line', { x1: 0, y1: -half, x2: 0, y2: half }));
    this.layer = el('g', {});
    this.top = el('g', {});
    this.svg.append(axes, this.layer, this.top);
    container.append(this.svg);
  }

  /** Dots at [x, y] pairs (y up). */
  dots(points, { r = 1.5, fill = '#5c6877', opacity = 0.6, layer = this.layer } = {}) {
    const g = el('g', { fill, 'fill-opacity': opacity });
    for (const [x, y] of points) g.append(el('circle', { cx: x, cy: -y, r: r * this.stroke }));
    layer.append(g);
    return g;
  }

  line(points, { stroke = '#1f6fd1', width = 2, dash = '', layer = this.layer } = {}) {
    const path = el('polyline', {
      points: points.map(([x, y]) => `${x},${-y}`).join(' '),
      fill: 'none',
      stroke,
      'stroke-width': width * this.stroke,
      'stroke-dasharray': dash
        ? dash
            .split(' ')
            .map((d) => d * this.stroke)
            .join(' ')
        : 'none',
      'stroke-linejoin': 'round',
    });
    layer.append(path);
    return path;
  }

  circle([x, y], radius, { stroke = '#aab4c0', width = 1, dash = '4 3' } = {}) {
    const c = el('circle', {
      cx: x,
      cy: -y,
      r: radius,
      fill: 'none',
      stroke,
      'stroke-width': width * this.stroke,
      'stroke-dasharray': dash
        .split(' ')
        .map((d) => d * this.stroke)
        .join(' '),
    });
    this.layer.append(c);
    return c;
  }

  /** A layer to redraw: clear() empties it; pass it as `layer` to dots() and line(). */
  group() {
    const g = el('g', {});
    this.layer.append(g);
    g.clear = () => g.replaceChildren();
    return g;
  }

  /** An ellipse centred at `center` with semi-axes `radii`, its first axis along the 2-vector `axis`. */
  ellipse([x, y], [r1, r2], [ax, ay], { fill = '#1f6fd1', opacity = 0.18, layer = this.layer } = {}) {
    const angle = (-Math.atan2(ay, ax) * 180) / Math.PI;
    const e = el('ellipse', {
      cx: 0,
      cy: 0,
      rx: Math.max(r1, 1e-6),
      ry: Math.max(r2, 1e-6),
      transform: `translate(${x} ${-y}) rotate(${angle})`,
      fill,
      'fill-opacity': opacity,
      stroke: fill,
      'stroke-width': this.stroke,
    });
    layer.append(e);
    return e;
  }

  /** A marker that can be moved: returns move([x, y]). */
  marker({ r = 5, fill = '#d81b60', stroke = '#fff' } = {}) {
    const c = el('circle', { r: r * this.stroke, fill, stroke, 'stroke-width': this.stroke });
    this.top.append(c);
    return ([x, y]) => {
      c.setAttribute('cx', x);
      c.setAttribute('cy', -y);
    };
  }
}
