// Figures off screen neither iterate nor render: an IntersectionObserver keeps the set of figures in view, and one
// animation-frame loop for the page runs only those (and stops while none is in view).
const shown = new Set();
const hooks = new WeakMap(); // figure → { frame(now), shown() }
let running = false;

function frame(now) {
  for (const figure of shown) {
    try {
      hooks.get(figure).frame(now);
    } catch (error) {
      reportError(error); // one figure's fault does not stop the others' frames
    }
  }
  if (shown.size) requestAnimationFrame(frame);
  else running = false;
}

const observer = new IntersectionObserver(
  (entries) => {
    for (const { target, isIntersecting } of entries) {
      if (isIntersecting) {
        shown.add(target);
        hooks.get(target).shown();
      } else shown.delete(target);
    }
    if (shown.size && !running) {
      running = true;
      requestAnimationFrame(frame);
    }
  },
  { rootMargin: '64px' },
);

/** `frame(now)` runs each animation frame while `figure` is in view, `shown()` when it comes into view. */
export function watch(figure, { frame, shown: onShown }) {
  hooks.set(figure, { frame, shown: onShown });
  observer.observe(figure);
}

export function unwatch(figure) {
  observer.unobserve(figure);
  shown.delete(figure);
}
