// Web Worker: owns one computing wasm instance (one worker per task: the main run, the study).
// Messages in: first {type:'init', module} (the WebAssembly.Module the page compiled once), then
// {id, op, args} calls, or {type:'crash-next'} (self-test: the next call loses the worker).
// Out: {type:'ready', version} once, then per call {id, type:'progress', fraction} ... and
// finally {id, type:'result', result} or {id, type:'error', message, panic}.
// After a panic the instance is not reused: the page terminates this worker and starts another.
// A classic script (the glue is imported dynamically), so that the single-file calculator can
// start it from a blob: URL opened from disk, where Chromium refuses module workers.

/** The wasm-bindgen glue (its exports) once loaded. */
let sf = null;
let exports = null;
const glue = import('./pkg/stripflutter.js');

const ops = {
  version: () => sf.version(),
  theodorsen: (kind, k) => sf.theodorsen(kind, k),
  validate: (json) => sf.validate(json),
  // Natural modes alone (the shapes a loaded model's followed-mode list names).
  modes: (json) => sf.modes(json),
  // The bridge's wireframe (towers, every stay) for the bridge tab's drawing.
  bridgeDrawing: (json) => sf.bridgeDrawing(json),
  // The page's run: natural modes with their shapes and the flutter sweep, from one structure
  // build (kept in this instance for `working`).
  analyse: (json, progress) => sf.analyse(json, (f) => progress(f)),
  // The intermediate numbers of the last `analyse` of this model (built when the panel opens).
  working: (json) => sf.working(json),
  // A deck's natural modes as a modal model (JSON text), at `nodes` nodes (0: the default).
  modalModel: (json, nodes) => sf.modalModel(json, nodes),
  // The flutter run alone, for the browser benchmark.
  run: (json, progress) => sf.run(json, (f) => progress(f)),
  // A parameter study: the whole analysis at `steps` values of the field `vary`.
  study: (json, vary, from, to, steps, progress) => sf.study(json, vary, from, to, steps, (f) => progress(f)),
  // A pool's share of a study (js/pool.js): the points start, start + stride, ...; then the
  // study from all its points.
  studyPoints: (json, vary, from, to, steps, start, stride, progress) =>
    sf.studyPoints(json, vary, from, to, steps, start, stride, (f) => progress(f)),
  studyFinish: (json, vary, from, to, steps, points, cancelled) => sf.studyFinish(json, vary, from, to, steps, points, cancelled),
  // Bytes of this instance's linear memory: wasm memory only grows, so after a run it is the
  // run's peak (for the memory measurement and the size warning's check).
  memoryBytes: () => exports.memory.buffer.byteLength,
  selfTestPanic: () => sf.selfTestPanic(),
  // Debug hook: an uncaught error outside any call, as a broken worker would raise; the page
  // sees the worker's error event, restarts it and tells the user.
  selfTestCrash: () => crash('deliberate worker crash for the self-test'),
};

/** Throw an uncaught error from this worker's own event loop; the call never answers. */
function crash(message) {
  setTimeout(() => {
    throw new Error(message);
  }, 0);
  return new Promise(() => {});
}

let panicked = false;
let crashNext = null;

function describe(e) {
  const panic = sf?.takePanic ? safe(() => sf.takePanic()) : null;
  if (panic) {
    panicked = true;
    return { message: `Internal error in the calculation (please report it): ${panic}`, panic: true };
  }
  if (e instanceof WebAssembly.RuntimeError) {
    panicked = true;
    return { message: `Internal error in the calculation (please report it): ${e.message}`, panic: true };
  }
  if (e && typeof e === 'object' && typeof e.kind === 'string') {
    // A structured error from the wasm layer: {kind, message, fields?}.
    return { message: e.message, kind: e.kind, fields: e.fields || null, panic: false };
  }
  return { message: typeof e === 'string' ? e : (e && e.message) || String(e), panic: false };
}

function safe(f) {
  try {
    return f();
  } catch {
    return null;
  }
}

let resolveModule;
const module = new Promise((resolve) => (resolveModule = resolve));
const ready = Promise.all([glue, module])
  .then(([g, m]) => {
    sf = g;
    return g.default({ module_or_path: m });
  })
  .then(
    (w) => {
      exports = w;
      self.postMessage({ type: 'ready', version: sf.version() });
      return true;
    },
    (e) => {
      self.postMessage({ type: 'fatal', message: `Could not load the WebAssembly module: ${e && e.message ? e.message : e}` });
      return false;
    },
  );

self.onmessage = async (ev) => {
  const msg = ev.data || {};
  if (msg.type === 'init') {
    resolveModule(msg.module);
    return;
  }
  if (msg.type === 'crash-next') {
    crashNext = msg.message;
    return;
  }
  const { id, op, args = [] } = msg;
  if (!(await ready)) return;
  if (panicked) {
    self.postMessage({ id, type: 'error', message: 'The calculation engine stopped after an internal error; restarting.', panic: true });
    return;
  }
  if (crashNext) {
    // Self-test: this call is received and pending when the worker is lost, whatever its speed.
    const message = crashNext;
    crashNext = null;
    return crash(message);
  }
  const f = ops[op];
  if (!f) {
    self.postMessage({ id, type: 'error', message: `unknown operation ${op}`, panic: false });
    return;
  }
  try {
    const progress = (fraction) => {
      self.postMessage({ id, type: 'progress', fraction });
      return true;
    };
    const result = await f(...args, progress);
    self.postMessage({ id, type: 'result', result });
  } catch (e) {
    self.postMessage({ id, type: 'error', ...describe(e) });
  }
};
