// The page hands a batch of targets to a module worker and shows what came back; nothing is solved on this thread.
const worker = new Worker(new URL('./solver.worker.js', import.meta.url), { type: 'module' });
const status = document.getElementById('status');

const count = 2000;
const positions = new Float64Array(3 * count);
for (let i = 0; i < count; i++) {
  const angle = (2 * Math.PI * i) / count;
  positions.set([1.5 * Math.cos(angle), 1.5 * Math.sin(angle), 0], 3 * i);
}
const started = performance.now();
worker.postMessage({ positions }, [positions.buffer]);

worker.onmessage = ({ data }) => {
  if (data.error) {
    status.textContent = `error: ${data.error}`;
    return;
  }
  const worst = Math.max(...data.positionErrors);
  status.textContent = `${data.converged} of ${data.count} converged, largest distance ${worst.toExponential(1)}, ${Math.round(performance.now() - started)} ms`;
};
worker.onerror = (event) => (status.textContent = `error: ${event.message}`);
