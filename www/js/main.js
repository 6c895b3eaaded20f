// Page entry point: the form, the worker runs, the results and the plots. The teaching tools
// live in ./teach/ (one module per tool), the offline pieces in ../sw.js and ./assets.js.
import init, * as sf from '../pkg/stripflutter.js';
import { Engine } from './engine.js';
import { StudyPool } from './pool.js';
import { ModelForm, notForTheForm } from './form.js';
import { FieldTable } from './fields.js';
import { Plots, download } from './plots.js';
import { formatValue } from './numbers.js';
import { setupTeach } from './teach/index.js';
import { compileWasm, workerUrl, singleFile } from './assets.js';
import { $, flutterHeadline } from './dom.js';
import { setupModal } from './modal.js';
import { setupSection } from './section/index.js';
import { BeamDeckEditor } from './section/beam.js';
import { setupBridge } from './bridge/tab.js';
import { setupWorkspace } from './workspace.js';
import { setupBuffeting } from './buffeting/panel.js';

const DEFAULT_PRESET = 'seed-plate';

// `preset`: the example the form was loaded from (null for a file or a link); `edited`: the user
// has changed the model since, so it is theirs (no longer named or described as the example).
const state = { result: null, modes: null, model: null, running: false, runId: 0, started: false, preset: null, edited: false, section: null, follow: null, followReset: null, followLoaded: null };

// ---------------------------------------------------------------- messages

function showError(message, { html = null } = {}) {
  const el = $('error');
  el.replaceChildren();
  if (html) el.append(...html);
  else el.textContent = message;
  el.hidden = false;
  // (not "Choose an example…" under it: the error says what to do)
  $('results-empty').hidden = true;
}
function clearError() {
  $('error').hidden = true;
  $('error').replaceChildren();
  $('results-empty').hidden = Boolean(state.result);
}
function setStatus(text) {
  $('run-status').textContent = text;
}
function showWarnings(list) {
  const el = $('warnings');
  el.replaceChildren();
  if (!list || list.length === 0) {
    el.hidden = true;
    return;
  }
  const h = document.createElement('p');
  h.textContent = list.length === 1 ? 'Warning:' : `${list.length} warnings:`;
  const ul = document.createElement('ul');
  for (const w of list) {
    const li = document.createElement('li');
    li.textContent = w;
    ul.append(li);
  }
  el.append(h, ul);
  el.hidden = false;
}

/**
 * Notes of the run (normal behaviour the core files as `notes`, not `warnings`: a damped branch
 * turning overdamped, a table extrapolated away from the critical point): shown quietly, folded.
 */
function showNotes(list) {
  const el = $('notes');
  const n = list?.length ?? 0;
  el.hidden = n === 0;
  el.querySelector('summary').textContent = n === 1 ? 'Note on the run (normal behaviour, not a problem)' : `${n} notes on the run (normal behaviour, not a problem)`;
  el.querySelector('ul').replaceChildren(...(list ?? []).map((t) => Object.assign(document.createElement('li'), { textContent: t })));
}

/** Show input problems next to their fields, the rest (and a summary) in the error area. */
function showFieldErrors(errors) {
  form.showErrors(errors);
  bridge?.showErrors(errors);
  const p = document.createElement('p');
  p.textContent = errors.length === 1 ? 'One input needs attention:' : `${errors.length} inputs need attention:`;
  const ul = document.createElement('ul');
  for (const e of errors) {
    const li = document.createElement('li');
    li.textContent = `${e.field}${e.value !== undefined ? ` = ${e.value}` : ''}: ${e.message}`;
    ul.append(li);
  }
  showError('', { html: [p, ul] });
  // The first problem's part of the workspace is shown, so its input can take the focus.
  workspace?.reveal(document.querySelector('#workspace .invalid, #workspace [aria-invalid=true]'));
  form.focusFirstError();
}

// ---------------------------------------------------------------- the engine and the form

// The wasm is compiled once; every worker instantiates that module (no second download).
const wasmModule = compileWasm();
/** The main run's engine; the parameter study has its own pool of them (js/pool.js, teach/study.js). */
const engine = new Engine({ module: wasmModule, url: workerUrl(), name: 'run' });
const studyEngine = new StudyPool({ module: wasmModule, url: workerUrl(), name: 'study' });
let form;
let fields;
let plots;
let teach = null;
let section = null;
let bridge = null;
let workspace = null;
let buffeting = null;

engine.on('restarted', (message) => {
  // A call in flight has its own rejection shown; this covers a crash between calls.
  showError(message);
  setStatus('Engine restarted.');
});

for (const e of [engine, studyEngine]) {
  e.on('fatal', (message) => {
    $('wasm-status').textContent = 'the engine could not be started.';
    showError(message);
  });
}

/** The parts of the workspace each kind of model uses (null: all of them). */
const KIND_PARTS = { deck: null, section: ['deck', 'wind', 'analysis'], modal: ['modal', 'wind', 'analysis'] };
/** A kind of model chosen (its tab, a model loaded) shows a part it uses: a section model has no spans or towers. */
function showUsedPart() {
  const parts = KIND_PARTS[form.kind];
  if (workspace && parts && workspace.current !== 'all' && !parts.includes(workspace.current)) workspace.show(parts[0]);
}

let hashTimer = 0;
function modelChanged() {
  markEdited();
  undo = null;
  $('undo-load').hidden = true;
  if (state.result) $('stale').hidden = false;
  teach?.syncSliders();
  bridge?.modelChanged();
  clearTimeout(hashTimer);
  hashTimer = setTimeout(() => {
    writeHash();
    // A pasted table (or a changed source) is shown back before running.
    const { model, errors } = form.toModel();
    teach?.modelEdited();
    if (!errors.length) updateSizeWarning(model);
    if (!errors.length && !$('plots-card').hidden) drawDerivatives(model);
  }, 250);
}

/**
 * After any edit the model is the user's: the example selector says so, the example's name and
 * description leave the model (so saved files are named after it, not the example).
 */
function markEdited() {
  if (state.edited) return;
  state.edited = true;
  if (state.preset) {
    form.forget(['name', 'description']);
    const sel = $('preset');
    let custom = sel.querySelector('option[value="custom"]');
    if (!custom) {
      custom = new Option('', 'custom');
      custom.hidden = true;
      sel.add(custom, 1);
    }
    custom.textContent = `Custom model (edited from ${state.preset})`;
    sel.value = 'custom';
    $('preset-description').textContent = `Your model, edited from the ${state.preset} example.`;
  }
}

/**
 * Cost of a deck model before running. Time from the measured scaling (docs/performance.md): in
 * Chromium the 2x10 plate (135 unknowns) takes ~20 ms multi-mode, growing as about n^1.5;
 * full-mode from the work its steps imply (`fullModeWork`, `fullModeSeconds`). Memory is what the run allocates in the worker's wasm instance (measured as its
 * linear memory after the run, docs/performance.md "In Chromium"): the instance itself (~1.5 MB),
 * and, full-mode, three complex band LU factorisations of P(lambda) alive at once (two kept, one
 * being built), each `n (4 kd + 1)` complex numbers for the half-bandwidth `kd = 12 (strips + 1)
 * + 16` of the knot-by-knot numbering; multi-mode, the modal analysis's real bands (about four
 * of `n (kd + 1)` doubles). Sections cost nothing worth saying. The hard limit is the Rust
 * validation's (6000 unknowns).
 */
export function estimateCost(model) {
  const m = model?.mesh ?? {};
  if (!model?.deck) return null;
  const strips = Number(m.strips ?? fields.defaultValue('mesh.strips'));
  const sections = Number(m.sections ?? fields.defaultValue('mesh.sections'));
  // The unknowns as the engine's size limit counts them (a cross-section's nodal lines are its
  // nodes and plate strips, not mesh.strips); the flat-plate count only where it gives none.
  const n = sf.modelUnknowns(JSON.stringify(model)) ?? 4 * (strips + 1) * (sections + 3);
  const kd = 12 * (n / (4 * (sections + 3))) + 16;
  const w = model.wind_speed ?? {};
  const [from, to, step] = ['from', 'to', 'step'].map((k) => Number(w[k] ?? fields.defaultValue(`wind_speed.${k}`)));
  const speeds = Math.max(1, Math.floor((to - from) / step) + 1 || 150);
  const full = model.analysis?.method === 'full_mode';
  const bytes = INSTANCE_BYTES + (full ? 3 * 16 * n * (4 * kd + 1) : 4 * 8 * n * (kd + 1));
  if (full && model.towers?.length) return bridgeFullCost(model, speeds, n, kd);
  if (full) {
    const work = fullModeWork(model, speeds);
    return { unknowns: n, seconds: fullModeSeconds(work, n, kd), megabytes: bytes / 1e6, work };
  }
  return { unknowns: n, seconds: 0.02 * (n / 135) ** 1.5 * (speeds / 150), megabytes: bytes / 1e6 };
}

/**
 * The full-mode sweep's work (issue 22): its factorisations of `P(lambda)` and its iteration steps
 * (each one solve with a kept factorisation and the pencil's products), per followed branch and
 * wind speed solved, as measured (`Sweep::factorisations`, `Sweep::steps`; docs/performance.md
 * "The page's full-mode estimate"): on the grid every requested speed is solved, at 1.1
 * factorisations and 4.5 steps (`seed-plate-full` 2x10 and 8x80 on its 1 m/s grid: 1.04 and 1.14,
 * 4.4 and 4.5); with adaptive steps (`analysis.steps = "adaptive"`) about `ADAPTIVE_SOLVED` of
 * them, at 0.3 factorisations and 3.8 steps (0.34 and 0.30, 3.8 both). Near a whole bridge's flutter
 * a point costs more (Kap Shui Mun 350 to 550 m/s: 3.7 factorisations grid, 1.7 adaptive), so there
 * the estimate is low by up to 3x.
 */
export function fullModeWork(model, speeds) {
  const adaptive = model.analysis?.steps === 'adaptive';
  const branches = Math.max(1, model.analysis?.modes?.length ?? 2);
  const solved = adaptive ? Math.min(speeds, Math.ceil(ADAPTIVE_SOLVED * speeds)) : speeds;
  const per = adaptive ? { factorisations: 0.3, steps: 3.8 } : { factorisations: 1.1, steps: 4.5 };
  return { adaptive, branches, speeds, solved, factorisations: per.factorisations * branches * solved, steps: per.steps * branches * solved };
}
/**
 * Speeds adaptive steps solve, as a fraction of the requested grid's: measured 0.53 (the plate, 1 to
 * 150 by 1 m/s), 0.66 and 0.68 (Kap Shui Mun 350 to 550 and 5 to 95 by 5 m/s). On a finer grid
 * they solve a smaller fraction (the steps grow from the grid's own), so the estimate is then high.
 */
const ADAPTIVE_SOLVED = 0.6;
/**
 * Seconds in Chromium of a full-mode run of `work` on `n` unknowns with half-bandwidth `kd`
 * (`sweep`: the profile LU's cost over a band LU's, 1 for a deck): a band LU costs `~ n kd^2`
 * complex multiply-adds, a step `~ n kd` (a solve reads the factors once: memory-bound), and the
 * modal analysis, divergence and buffeting beside the sweep about `OVERHEAD_SECONDS n kd`. Fitted
 * to the browser bench's `seed-plate-full` 8x80 adaptive run (4.9 s in wasm: 48 factorisations of
 * about 36 ms, 595 steps of about 3.5 ms, 0.5 s beside them; docs/performance.md, "The page's
 * full-mode estimate").
 */
function fullModeSeconds(work, n, kd, sweep = 1) {
  return OVERHEAD_SECONDS * n * kd + sweep * (work.factorisations * FACTOR_SECONDS * n * kd * kd + work.steps * STEP_SECONDS * n * kd);
}
const FACTOR_SECONDS = 8e-10;
const STEP_SECONDS = 1e-8;
const OVERHEAD_SECONDS = 1.4e-6;

/**
 * Full-mode of a whole bridge (towers and stays, issue 22): the deck's `n` unknowns and band `kd`
 * as for a deck, the work as the chosen steps imply (`fullModeWork`), and the profile LU on the
 * bridge's envelope (the deck's band plus the towers' border) `BRIDGE_FACTOR` times a band LU's
 * cost: fitted to `kap-shui-mun` in Chromium (the browser bench: 5 to 95 m/s 0.61 s, 350 to 450
 * m/s 0.87 s grid, 0.67 s adaptive; estimated 0.96, 1.05 and 0.44 s); memory 24 MB above the
 * multi-mode run's at 100 sections, growing as the square of the sections.
 */
function bridgeFullCost(model, speeds, n, kd) {
  const grow = (Number(model.mesh?.sections ?? fields.defaultValue('mesh.sections')) / 100) ** 2;
  const work = fullModeWork(model, speeds);
  return { unknowns: null, bridge: true, seconds: fullModeSeconds(work, n, kd, BRIDGE_FACTOR), megabytes: (INSTANCE_BYTES + 24e6 * grow) / 1e6, work };
}
const BRIDGE_FACTOR = 2;
/** The wasm instance before a run (code, data, stack), measured after a 1 x 1 run: 1.5 MB. */
const INSTANCE_BYTES = 1.5e6;

/** Show the size warning for `model` (with its numbers), or hide it when it does not apply. */
function updateSizeWarning(model) {
  const cost = estimateCost(model);
  const limit = sf.maxUnknowns();
  const refused = cost && cost.unknowns > limit;
  const big = cost && (refused || cost.seconds > WARN_SECONDS || cost.megabytes > WARN_MEGABYTES);
  // Full-mode on a whole bridge always says its estimated cost (it is seconds, not milliseconds).
  $('size-warning').hidden = !(big || cost?.bridge);
  // Above the validator's limit no estimate is given: the run will be refused.
  $('size-warning').textContent = refused
    ? `Too large to run: ${cost.unknowns} unknowns, above the limit of ${limit} (fewer strips or sections).`
    : cost?.bridge
      ? `Full-mode on the whole bridge: about ${formatValue(cost.seconds, 2)} s${workText(cost.work)} and ${formatValue(cost.megabytes, 2)} MB (estimated).`
      : big
        ? `Large model: ${cost.unknowns} unknowns, about ${formatValue(cost.seconds, 2)} s${workText(cost.work)} and ${formatValue(cost.megabytes, 2)} MB.`
        : '';
}

/** What a full-mode estimate counts (`fullModeWork`), in words; nothing for multi-mode. */
function workText(work) {
  if (!work) return '';
  const solved = work.adaptive ? `adaptive steps, about ${work.solved} of ${work.speeds} wind speeds solved` : `all ${work.speeds} wind speeds solved`;
  return ` (${solved}, about ${Math.round(work.factorisations)} factorisations)`;
}

/** Thresholds above which the page warns before a run (it still runs; Rust refuses past its limit). */
const WARN_SECONDS = 5;
const WARN_MEGABYTES = 200;
function writeHash() {
  const { model } = form.toModel();
  const hash = '#model=' + encodeURIComponent(JSON.stringify(model));
  if (location.hash !== hash) history.replaceState(null, '', hash);
}
/** The model in the page address: the model object, or null (with the reason shown) when absent or unreadable. */
function readHash() {
  const m = location.hash.match(/^#model=(.*)$/s);
  if (!m) return null;
  const fallback = state.started ? 'the model shown is unchanged.' : 'the default example is shown instead.';
  let text;
  try {
    text = decodeURIComponent(m[1]);
  } catch {
    showError(`The link's model is not correctly encoded (a broken %-escape, perhaps a truncated link); ${fallback}`);
    return null;
  }
  let model;
  try {
    model = JSON.parse(text);
  } catch (e) {
    showError(`The link's model is not valid JSON (${e.message}); ${fallback}`);
    return null;
  }
  if (!model || typeof model !== 'object' || Array.isArray(model)) {
    showError(`The link's model is not a JSON object (it is ${Array.isArray(model) ? 'an array' : JSON.stringify(model)}); ${fallback}`);
    return null;
  }
  return model;
}

/**
 * Check a model just loaded from the link or a file without running it: problems are shown next
 * to their fields (and summarised in the error area), so that the user sees at once what to fix.
 */
async function checkLoaded(source) {
  const { model, errors } = form.toModel();
  document.body.dataset.loadcheck = 'running';
  if (errors.length) {
    showFieldErrors(errors);
    prependNote(`${source} holds a model with invalid values:`);
    document.body.dataset.loadcheck = 'invalid';
    return false;
  }
  try {
    await engine.call('validate', [JSON.stringify(model)]);
    document.body.dataset.loadcheck = 'ok';
    return true;
  } catch (e) {
    if (e.cancelled) return false;
    if (e.kind === 'invalid' && Array.isArray(e.fields)) {
      showFieldErrors(e.fields.map((f) => ({ field: f.field, value: f.value, message: f.rule })));
      prependNote(`${source} holds a model with invalid values:`);
    } else showError(`${source}: ${e.message || e}`);
    document.body.dataset.loadcheck = 'invalid';
    return false;
  }
}

/**
 * Every problem of the form in one round: the page's own (a number it cannot read, a required
 * field left empty) and the engine's checks of the rest (a negative frequency), run on the
 * main thread (validation is cheap). The engine's messages about fields the page already
 * flagged (absent from the model it was given) are left out.
 */
function allErrors(model, pageErrors) {
  const flagged = pageErrors.map((e) => e.field);
  const covered = (field) => flagged.some((p) => field === p || field.startsWith(`${p}.`) || field.startsWith(`${p}[`));
  // The flagged fields hold a stand-in (1) for the engine, so that a missing required field does
  // not stop its checks of the others; what it says about them, or naming them, is left out.
  const probe = structuredClone(model);
  for (const p of flagged) {
    if (!/^[a-z_]+(\.[a-z_]+)*$/.test(p)) continue;
    const keys = p.split('.');
    let o = probe;
    for (const k of keys.slice(0, -1)) o = o[k] && typeof o[k] === 'object' ? o[k] : (o[k] = {});
    o[keys.at(-1)] = 1;
  }
  const names = (f) => flagged.some((p) => String(f.rule ?? '').includes(p));
  try {
    sf.validate(JSON.stringify(probe));
    return pageErrors;
  } catch (e) {
    const more = e?.kind === 'invalid' && Array.isArray(e.fields) ? e.fields.filter((f) => !names(f)).map((f) => ({ field: f.field, value: f.value, message: f.rule })) : [];
    return [...pageErrors, ...more.filter((f) => !covered(f.field))];
  }
}

/** The problems of the field `f` alone (leaving it): the page's reading and the engine's rules. */
function checkField(f) {
  const { model, errors } = form.toModel();
  const mine = (list) => list.filter((e) => e.field === f.path || e.field.startsWith(`${f.path}.`) || e.field.startsWith(`${f.path}[`));
  const found = mine(errors).length ? mine(errors) : mine(allErrors(model, errors));
  f.err.replaceChildren();
  f.err.hidden = true;
  f.input.removeAttribute('aria-invalid');
  f.el.classList.remove('invalid');
  if (found.length) form.showErrors(found);
}

/** Seconds below which a model from a link runs on open (about what a user waits for a page). */
const RUN_ON_OPEN_SECONDS = 1;

/** A link (or a reload) shows its results: the model runs when it is quick, else says Run is needed. */
async function openLink() {
  const before = state.runId;
  if (!(await checkLoaded('The link'))) return;
  // The user pressed Run (or loaded something else) while the link was checked.
  if (state.runId !== before || state.running) return;
  const { model } = form.toModel();
  const cost = estimateCost(model);
  if (!cost || cost.seconds < RUN_ON_OPEN_SECONDS) runAnalysis();
  else setStatus(`Press Run analysis to compute this model (about ${formatValue(cost.seconds, 2)} s).`);
}

function prependNote(text) {
  const p = document.createElement('p');
  p.textContent = text;
  $('error').prepend(p);
}

function loadModel(model, { description = '', preset = null } = {}) {
  const refused = notForTheForm(model);
  if (refused) {
    // Never show a model the form would silently change; the current model stays.
    showError(`${refused} The model shown is unchanged.`);
    return;
  }
  // A run in progress belongs to the previous model.
  if (state.running) cancelRun();
  else state.runId++;
  form.load(model);
  showUsedPart();
  setStatus('');
  state.follow = null;
  state.followReset = null;
  state.followLoaded = form.toModel().model;
  state.preset = preset;
  state.edited = false;
  $('preset-description').textContent = description || model?.description || '';
  clearResults();
  writeHash();
  teach?.modelLoaded();
  bridge?.modelLoaded();
}

/** Load a model the page made (an import, a deck's modes) and run it; Undo brings back the previous one. */
function openGenerated(model) {
  const previous = snapshot();
  $('preset').value = '';
  loadModel(model);
  runAnalysis();
  // (after the run starts: a run forgets the undo of the model before)
  $('undo-load').hidden = false;
  undo = previous;
}

function loadPreset(name) {
  const text = sf.example(name);
  if (!text) return false;
  const model = JSON.parse(text);
  $('preset').value = name;
  loadModel(model, { preset: name });
  return true;
}

// ---------------------------------------------------------------- running

function setRunning(on) {
  state.running = on;
  $('run').disabled = on;
  $('cancel').disabled = !on;
  $('progress').hidden = !on;
  document.body.dataset.running = String(on);
  if (on) $('progress').value = 0;
}

/** Run the model in the form; `reveal`: a Run press on a narrow screen scrolls to the results. */
async function runAnalysis({ reveal = false } = {}) {
  const fromRun = document.activeElement === $('run');
  liveWanted = false;
  undo = null;
  $('undo-load').hidden = true;
  if (state.running) engine.cancel();
  clearError();
  form.clearErrors();
  bridge?.clearErrors();
  const { model, errors } = form.toModel();
  if (errors.length) {
    clearResults();
    showFieldErrors(allErrors(model, errors));
    document.body.dataset.run = 'invalid';
    return;
  }
  writeHash();
  updateSizeWarning(model);
  const id = ++state.runId;
  setRunning(true);
  document.body.dataset.run = 'running';
  setStatus('Computing natural modes…');
  try {
    await recordLoadedShapes(model);
    if (id !== state.runId) return;
    const out = await engine.call('analyse', [JSON.stringify(model)], (f) => {
      if (id !== state.runId) return;
      $('progress').value = f;
      setStatus(`Wind speed sweep: ${Math.round(f * 100)} %`);
    });
    if (id !== state.runId) return;
    if (followedModesMoved(model, out.run.modes)) {
      // Run again on the default modes (the `finally` below starts it; the state stays running).
      liveWanted = true;
      return;
    }
    state.model = model;
    state.modes = out.modes;
    state.result = out.run;
    state.section = out.section ?? null;
    render();
    // Time from the start of the page load to the first result on screen (for the benchmark).
    if (!document.body.dataset.firstResultMs) document.body.dataset.firstResultMs = String(performance.now());
    setStatus(out.run.flutter?.cancelled ? 'Stopped early.' : `Done in ${formatValue(out.run.elapsed_ms / 1000, 3)} s.`);
    document.body.dataset.run = 'done';
    if (reveal && matchMedia('(max-width: 60rem)').matches) $('results').scrollIntoView({ block: 'start' });
  } catch (e) {
    if (id !== state.runId) return;
    if (e.cancelled) {
      setStatus('Cancelled.');
      document.body.dataset.run = 'cancelled';
    } else if (e.kind === 'invalid' && Array.isArray(e.fields)) {
      clearResults();
      showFieldErrors(e.fields.map((f) => ({ field: f.field, value: f.value, message: f.rule })));
      setStatus('');
      document.body.dataset.run = 'invalid';
    } else {
      clearResults();
      showError(e.message || String(e));
      setStatus('');
      document.body.dataset.run = 'error';
    }
  } finally {
    if (id === state.runId) {
      setRunning(false);
      // Run was disabled while it ran, which drops the focus to <body>: give it back.
      if (fromRun && (document.activeElement === document.body || document.activeElement === null)) $('run').focus();
      if (liveWanted) {
        liveWanted = false;
        runAnalysis();
      }
    }
  }
}

// ---------------------------------------------------------------- followed modes

/**
 * `analysis.modes` names a deck's modes by number, and a number names another mode once the
 * structure changes (the seed plate made a box girder: its mode 4 is no longer torsion 1). The
 * page keeps the shapes a list named when it was loaded with a model or first run (`state.follow`:
 * {list, shapes}; see `recordLoadedShapes`); a
 * later run of the same list that finds other shapes at those numbers returns the field to the
 * default (heave and torsion modes up to the first torsion) and runs again, and the result says
 * why (`state.followReset`: {list, was, now}). Typing in the field starts a new list.
 */
function followedModesMoved(model, modes) {
  const list = followedList(model);
  if (!list) return false;
  const shapes = list.map((n) => modes.find((m) => m.number === n)?.shape ?? null);
  const f = state.follow;
  if (!f || f.list.join() !== list.join()) {
    state.follow = { list, shapes };
    return false;
  }
  if (f.shapes.every((s, i) => s === shapes[i])) return false;
  const input = document.querySelector('[name="analysis.modes"]');
  input.value = '';
  input.dispatchEvent(new Event('input', { bubbles: true }));
  state.follow = null;
  state.followReset = { list, was: f.shapes, now: shapes };
  return true;
}

/**
 * A list that came with a loaded model (an example, a file, a link) names that model's modes: when
 * the structure changed before the list's first run, its shapes are taken from the model as it
 * was loaded (`state.followLoaded`), so that the run below compares against them, not against the
 * changed structure's.
 */
async function recordLoadedShapes(model) {
  const loaded = state.followLoaded;
  const list = followedList(model);
  if (!list || state.follow || !loaded || followedList(loaded)?.join() !== list.join()) return;
  const strip = (m) => JSON.stringify({ ...m, analysis: undefined, wind_speed: undefined });
  if (strip(loaded) === strip(model)) return;
  try {
    const r = await engine.call('modes', [JSON.stringify(loaded)]);
    state.follow = { list, shapes: list.map((n) => r.modes.find((m) => m.number === n)?.shape ?? null) };
  } catch {
    // The loaded model does not build (it was being edited): its first run records the list.
  }
}

/** A deck model's `analysis.modes` when it is a list of mode numbers, else null. */
function followedList(model) {
  return model?.deck && Array.isArray(model.analysis?.modes) && model.analysis.modes.every(Number.isInteger) ? model.analysis.modes : null;
}

/** The compact result under Run (shown on phones): U_F, f_F and a link to the plots. */
function renderResultLine(r, model) {
  const f = r.flutter;
  const line = $('result-line');
  const speed = flutterHeadline(f);
  const freq = f.critical_frequency_hz != null ? ` · f_F = ${formatValue(f.critical_frequency_hz, 4)} Hz` : '';
  const link = Object.assign(document.createElement('a'), { href: '#plots-card', textContent: 'plots' });
  link.dataset.testid = 'result-line-plots';
  line.replaceChildren(`${speed}${freq}${r.warnings?.length ? ' · see the warnings' : ''} · `, link);
  line.hidden = false;
}

/** Which modes the run followed, and why those: listed, the default, or the default after a reset. */
function renderFollowed(r, model) {
  $('followed-modes').textContent = r.flutter.branches.map((b) => (b.shape && b.shape !== String(b.mode) ? `${b.mode} (${b.shape})` : String(b.mode))).join(', ') || '—';
  const listed = Array.isArray(model.analysis?.modes) && model.analysis.modes.length > 0;
  const reset = state.followReset;
  let why;
  if (model.section) why = "the section's own degrees of freedom";
  else if (listed) why = 'as listed in Modes followed';
  else if (model.modal) why = 'the default: every mode of the modal model';
  else why = 'the default: the heave and torsion modes up to the first torsion mode';
  if (reset && !listed && model.deck) {
    const moved = reset.list.map((n, i) => (reset.was[i] !== reset.now[i] ? `mode ${n} is now ${reset.now[i] ?? 'not computed'} (was ${reset.was[i]})` : null)).filter(Boolean);
    why += `; Modes followed (${reset.list.join(', ')}) returned to the default because the structure changed: ${moved.join(', ')}`;
  }
  $('followed-why').textContent = `(${why})`;
}

let liveWanted = false;
/**
 * A slider moved: run the model now, or, while a run is in flight, once it ends (the newest
 * slider position wins). The engine is never cancelled for it, so the wasm is not reloaded.
 */
function liveRun() {
  if (state.running) liveWanted = true;
  else runAnalysis();
}

function cancelRun() {
  if (!state.running) return;
  state.runId++;
  engine.cancel();
  setRunning(false);
  setStatus('Cancelled.');
  document.body.dataset.run = 'cancelled';
}

// ---------------------------------------------------------------- results

function clearResults() {
  buffeting?.clear();
  state.result = null;
  state.modes = null;
  state.section = null;
  section?.afterClear();
  $('summary').hidden = true;
  $('stale').hidden = true;
  $('modes-card').hidden = true;
  $('plots-card').hidden = true;
  $('results-empty').hidden = false;
  $('export-csv').disabled = true;
  teach?.afterClear();
  bridge?.afterClear();
  showWarnings([]);
  showNotes([]);
  $('result-line').hidden = true;
  document.body.dataset.run = 'none';
}

function setValue(id, v, { digits = 5, none = '—' } = {}) {
  const el = $(id);
  if (typeof v === 'number' && Number.isFinite(v)) {
    el.textContent = formatValue(v, digits);
    el.dataset.value = String(v);
  } else {
    el.textContent = none;
    delete el.dataset.value;
  }
}

function render() {
  const r = state.result;
  const f = r.flutter;
  const model = state.model;
  $('results-empty').hidden = true;
  $('stale').hidden = true;
  $('summary').hidden = false;
  setValue('critical-wind-speed', f.critical_wind_speed);
  $('critical-wind-speed-unit').hidden = f.critical_wind_speed == null;
  $('critical-approximate').hidden = f.critical_source !== 'interpolated';
  $('critical-upper-bound').hidden = f.critical_source !== 'upper_bound';
  setValue('critical-frequency', f.critical_frequency_hz);
  $('critical-frequency-unit').hidden = f.critical_frequency_hz == null;
  const branch = f.branches.find((b) => b.mode === f.critical_branch);
  $('critical-branch').textContent =
    f.critical_branch != null
      ? `mode ${f.critical_branch}${branch?.shape ? ': ' + branch.shape : ''}`
      : `no flutter up to ${model.wind_speed?.to ?? fields.defaultValue('wind_speed.to')} m/s (from ${model.wind_speed?.from ?? fields.defaultValue('wind_speed.from')} m/s)`;
  setValue('critical-reduced-frequency', f.critical_reduced_frequency);
  // Section models: the numbers textbooks quote, U_F/(b omega_alpha) and omega_F/omega_alpha.
  const sec = model.section;
  const omegaAlpha = sec ? 2 * Math.PI * sec.torsion_frequency_hz : null;
  for (const e of document.querySelectorAll('#summary .section-only')) e.hidden = !sec;
  setValue('reduced-flutter-speed', sec && f.critical_wind_speed != null ? f.critical_wind_speed / ((sec.width / 2) * omegaAlpha) : null, { digits: 4 });
  setValue('flutter-frequency-ratio', sec && f.critical_frequency_hz != null ? (2 * Math.PI * f.critical_frequency_hz) / omegaAlpha : null, { digits: 4 });
  showExtendSweep(r, model);
  setValue('divergence-wind-speed', f.divergence_wind_speed, { none: 'none in range' });
  if (f.divergence_wind_speed != null) $('divergence-wind-speed').textContent += ' m/s';
  for (const [id, key] of [['selberg', 'selberg'], ['rocard', 'rocard'], ['van-der-put', 'van_der_put']]) {
    const v = r.estimates?.[key];
    const basis = r.estimates?.basis?.[key];
    // A null estimate says why (estimates.reasons: f_h >= f_t, no torsion mode computed, ...).
    setValue(id, v, { none: r.estimates?.reasons?.[key] ?? 'not applicable' });
    if (v != null) $(id).textContent += basis && !basis.verified ? ' m/s (unverified formula)' : ' m/s';
    $(id).title = basis ? `Assumes: ${basis.assumes}. Source: ${basis.source}. Check: ${basis.check}.` : '';
  }
  $('unknowns').textContent = String(r.unknowns);
  $('elapsed').textContent = `${formatValue(r.elapsed_ms / 1000, 3)} s`;
  showWarnings(r.warnings);
  showNotes(r.notes);
  renderResultLine(r, model);
  renderFollowed(r, model);
  renderModes(r.modes, f.branches.map((b) => b.mode));
  renderPlots();
  buffeting?.show(r, model);
  $('export-csv').disabled = f.branches.length === 0;
  teach?.afterRender();
  bridge?.afterRender();
}

/**
 * "No flutter up to U_1": offer to extend the sweep to 1.5 x Selberg's estimate (or 2 U_1 when
 * that is not beyond U_1) and run again.
 */
function showExtendSweep(r, model) {
  const b = $('extend-sweep');
  const to = model.wind_speed?.to ?? fields.defaultValue('wind_speed.to');
  const selberg = r.estimates?.selberg;
  const target = Math.ceil(selberg && 1.5 * selberg > to ? 1.5 * selberg : 2 * to);
  b.hidden = r.flutter.critical_branch != null || r.flutter.cancelled;
  b.textContent = `Extend the sweep to ${target} m/s${selberg && 1.5 * selberg > to ? ' (1.5 × Selberg)' : ''} and run`;
  b.onclick = () => {
    const input = document.querySelector('[name="wind_speed.to"]');
    input.value = String(target);
    input.dispatchEvent(new Event('input', { bubbles: true }));
    runAnalysis();
  };
}

function renderModes(modes, followed) {
  const tbody = $('modes-table').querySelector('tbody');
  tbody.replaceChildren();
  for (const m of modes) {
    const tr = document.createElement('tr');
    const cells = [
      String(m.number),
      formatValue(m.frequency_hz, 5),
      formatValue(m.angular_frequency, 5),
      m.shape,
      bridge?.modeClass(m) ?? m.kind,
      m.symmetric == null ? '—' : m.symmetric ? 'yes' : 'no',
      followed.includes(m.number) ? '●' : '',
    ];
    for (const [i, c] of cells.entries()) {
      const td = document.createElement(i === 0 ? 'th' : 'td');
      if (i === 0) td.scope = 'row';
      td.textContent = c;
      if (i === 6 && c) td.setAttribute('aria-label', 'followed');
      tr.append(td);
    }
    const td = document.createElement('td');
    if (state.modes?.shapes?.some((s) => s.number === m.number)) {
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = 'Animate';
      b.dataset.testid = `animate-mode-${m.number}`;
      b.setAttribute('aria-label', `Animate mode ${m.number}`);
      b.addEventListener('click', () => {
        teach?.animateMode(m.number);
        bridge?.animateMode(m.number);
      });
      td.append(b);
    }
    tr.append(td);
    tbody.append(tr);
  }
  $('modes-card').hidden = modes.length === 0;
}

function halfWidth() {
  const m = state.model;
  const modal = typeof m?.modal?.width === 'number' ? m.modal.width : null;
  return ((state.section?.width ?? m?.deck?.width ?? m?.section?.width ?? modal ?? 2) / 2);
}

/** The derivatives of `model` against reduced velocity (computed on the main thread: cheap). */
function drawDerivatives(model = state.model) {
  try {
    plots.draw('derivatives', sf.derivativeCurves(JSON.stringify(model)));
  } catch (e) {
    plots.hide('derivatives');
  }
}

function renderPlots() {
  const f = state.result.flutter;
  $('plots-card').hidden = false;
  plots.lastWidth = $('plots-card').clientWidth;
  const data = teach ? teach.flutterData(f) : f;
  plots.draw('log_decrement', data);
  plots.draw('frequency', data);
  drawDerivatives();
  if (f.flutter_mode && f.flutter_mode.y.length > 1) {
    plots.draw('flutter_mode', f.flutter_mode, { halfWidth: halfWidth() });
    plots.draw('flutter_phase', f.flutter_mode);
  } else {
    plots.hide('flutter_mode');
    plots.hide('flutter_phase');
  }
  const shapes = state.modes?.shapes || [];
  const sel = $('shape-select');
  sel.replaceChildren();
  for (const s of shapes) {
    const m = state.result.modes.find((x) => x.number === s.number) || state.modes.modes.find((x) => x.number === s.number);
    sel.add(new Option(`${s.number}: ${m ? `${m.shape}, ${formatValue(m.frequency_hz, 4)} Hz` : ''}`, String(s.number)));
  }
  if (shapes.length) {
    const critical = f.critical_branch && shapes.some((s) => s.number === f.critical_branch) ? f.critical_branch : shapes[0].number;
    sel.value = String(critical);
    drawShape();
  } else plots.hide('mode_shape');
}

function drawShape() {
  const n = Number($('shape-select').value);
  const s = state.modes?.shapes?.find((x) => x.number === n);
  if (!s) return;
  const m = state.modes.modes.find((x) => x.number === n);
  const title = m ? `Mode ${n}: ${m.shape}, ${formatValue(m.frequency_hz, 4)} Hz` : `Mode ${n}`;
  plots.draw('mode_shape', s, { halfWidth: halfWidth(), title });
  section?.drawMode(n);
}

// ---------------------------------------------------------------- export

function csvCell(v) {
  if (v == null) return '';
  const s = String(v);
  return /[",\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}

/** One row per wind speed and branch. */
export function branchesCsv(result) {
  const rows = [['mode', 'shape', 'wind_speed_m_s', 'frequency_hz', 'log_decrement', 'damping_ratio']];
  for (const b of result.flutter.branches) {
    for (let i = 0; i < b.wind_speed.length; i++) {
      rows.push([b.mode, b.shape, b.wind_speed[i], b.frequency_hz[i], b.log_decrement[i], b.damping_ratio[i]]);
    }
  }
  return rows.map((r) => r.map(csvCell).join(',')).join('\n') + '\n';
}

let undo = null;
/** What a preset switch replaces: the form's model, where it came from, the results. */
function snapshot() {
  return {
    formModel: form.toModel().model,
    preset: state.preset,
    edited: state.edited,
    // (the selector already shows the new choice: the old one is known from the state)
    selector: state.edited && state.preset ? 'custom' : state.preset ?? '',
    custom: $('preset').querySelector('option[value="custom"]')?.textContent ?? null,
    description: $('preset-description').textContent,
    result: state.result,
    modes: state.modes,
    model: state.model,
    section: state.section,
  };
}
function restore(s) {
  if (state.running) cancelRun();
  form.load(s.formModel);
  state.follow = null;
  state.followReset = null;
  state.followLoaded = form.toModel().model;
  state.preset = s.preset;
  state.edited = s.edited;
  $('preset').value = s.selector;
  $('preset-description').textContent = s.description;
  clearResults();
  teach?.modelLoaded();
  bridge?.modelLoaded();
  if (s.result) {
    state.result = s.result;
    state.modes = s.modes;
    state.model = s.model;
    state.section = s.section;
    render();
    document.body.dataset.run = 'done';
  }
  writeHash();
  setStatus('Previous model and results restored.');
}

/** The saved files' name: the model's own name (an edited example has none: `custom-model`). */
function modelFileName() {
  const { model } = form.toModel();
  return (model.name || (state.edited ? 'custom-model' : state.preset) || 'stripflutter-model').replace(/[^a-zA-Z0-9_-]+/g, '-');
}

function saveJson() {
  const { model } = form.toModel();
  download(new Blob([JSON.stringify(model, null, 2) + '\n'], { type: 'application/json' }), `${modelFileName()}.json`);
}

async function loadJsonFile(file) {
  let model;
  try {
    const text = await file.text();
    try {
      model = JSON.parse(text);
    } catch (e) {
      throw new Error(`it is not valid JSON (${e.message})`);
    }
    if (!model || typeof model !== 'object' || Array.isArray(model)) throw new Error('the file does not hold a JSON object');
  } catch (e) {
    showError(`Could not load ${file.name}: ${e.message}. The model shown is unchanged.`);
    setStatus('');
    document.body.dataset.loadcheck = 'unreadable';
    return;
  }
  $('preset').value = '';
  loadModel(model);
  clearError();
  setStatus(`Loaded ${file.name}.`);
  await checkLoaded(`The file ${file.name}`);
}

// ---------------------------------------------------------------- start

async function selfCheck() {
  const version = await engine.ready;
  $('version').textContent = version;
  $('wasm-status').textContent = 'ready (WebAssembly in a Web Worker) ·';
  document.body.dataset.wasm = 'ready';
  try {
    const c = await engine.call('theodorsen', ['jones', 0.5]);
    for (const [id, v] of [['theodorsen-f', c.re], ['theodorsen-g', c.im]]) {
      $(id).textContent = v.toPrecision(6);
      $(id).dataset.value = String(v);
    }
  } catch (e) {
    showError(e.message);
  } finally {
    document.body.dataset.selfcheck = 'done';
  }
}

async function main() {
  await init({ module_or_path: await wasmModule });
  fields = new FieldTable(sf.fields());
  workspace = setupWorkspace($('workspace'));
  form = new ModelForm($('model-form'), fields, () => modelChanged());
  // (after the form's own listeners: its kind is the new one when this runs)
  for (const kind of Object.keys(KIND_PARTS)) $(`tab-${kind}`).addEventListener('click', showUsedPart);
  section = setupSection({ sf, form, fields, state });
  // The beam-properties deck (issue 22): its own module, mounted at #beam-deck-mount.
  new BeamDeckEditor({ container: $('beam-deck-mount'), form, fields, sf, sectionEditor: section.editor });
  plots = new Plots(sf, $('plots-card'), () => modelFileName());
  plots.onError = (m) => showError(m);
  teach = setupTeach({
    sf,
    engine,
    studyEngine,
    form,
    fields,
    state,
    preset: () => state.preset,
    fileName: () => modelFileName(),
    rerender: () => state.result && render(),
    liveRun,
  });
  bridge = setupBridge({
    sf,
    container: $('bridge-panel'),
    form,
    fields,
    state,
    makeEngine: () => new Engine({ module: wasmModule, url: workerUrl(), name: 'bridge' }),
  });
  registerOffline();
  // A long example description is two lines until clicked (the page's height is the model's).
  const description = $('preset-description');
  description.classList.add('clamped');
  description.title = 'Click to show the whole description';
  description.addEventListener('click', () => description.classList.toggle('clamped'));
  const sel = $('preset');
  for (const name of sf.exampleNames()) {
    const text = sf.example(name);
    const d = text ? JSON.parse(text).description || '' : '';
    const opt = new Option(name, name);
    opt.title = d;
    sel.add(opt);
  }
  sel.addEventListener('change', () => {
    if (!sel.value || sel.value === 'custom') return;
    // Arrow keys change a closed select at once: what it replaces can be brought back.
    const previous = state.result || state.edited ? snapshot() : null;
    loadPreset(sel.value);
    $('undo-load').hidden = !previous;
    undo = previous;
  });
  $('undo-load').addEventListener('click', () => {
    if (undo) restore(undo);
    undo = null;
    $('undo-load').hidden = true;
  });
  $('run').addEventListener('click', () => runAnalysis({ reveal: true }));
  $('cancel').addEventListener('click', cancelRun);
  $('model-form').addEventListener('submit', (ev) => {
    ev.preventDefault();
    runAnalysis();
  });
  $('model-form').addEventListener('keydown', (ev) => {
    if (ev.key === 'Enter' && ev.target.tagName === 'INPUT') {
      ev.preventDefault();
      runAnalysis();
    }
  });
  $('shape-select').addEventListener('change', drawShape);
  // A field's problems are shown on leaving it, not only on Run.
  $('model-form').addEventListener('change', (ev) => {
    const f = ev.target?.name && form.fieldFor(ev.target.name);
    if (f && f.input === ev.target && !state.running) checkField(f);
  });
  // A list typed in Modes followed is the user's: its shapes are recorded on its next run.
  $('model-form').addEventListener('input', (ev) => {
    if (ev.target.name === 'analysis.modes' && ev.isTrusted) {
      state.follow = null;
      state.followReset = null;
      state.followLoaded = null;
    }
  });
  buffeting = setupBuffeting({
    sf,
    mount: $('buffeting-mount'),
    getBlock: () => form.extras.buffeting,
    apply: (block) => {
      form.extras.buffeting = block;
      runAnalysis();
    },
  });
  setupModal({
    sf,
    engine,
    form,
    fields,
    container: $('modal-panel'),
    editorContainer: $('modal-editor'),
    baseModel: () => {
      const { model } = form.toModel();
      return { air_density: model.air_density, damping_ratio: model.damping_ratio, derivatives: model.derivatives, wind_speed: model.wind_speed };
    },
    open: openGenerated,
  });
  $('save-json').addEventListener('click', saveJson);
  $('load-json').addEventListener('change', (ev) => {
    const file = ev.target.files?.[0];
    if (file) loadJsonFile(file);
    ev.target.value = '';
  });
  $('export-csv').addEventListener('click', () => {
    if (state.result) download(new Blob([branchesCsv(state.result)], { type: 'text/csv' }), `${modelFileName()}-branches.csv`);
  });
  $('copy-link').addEventListener('click', async () => {
    writeHash();
    try {
      await navigator.clipboard.writeText(location.href);
      setStatus('Link copied to the clipboard.');
    } catch {
      setStatus('Copy the address from the address bar: it holds the model.');
    }
  });
  $('print').addEventListener('click', () => window.print());
  window.addEventListener('hashchange', () => {
    // Our own rewrites of the hash use replaceState and fire no event: this is the user's link.
    clearError();
    const m = readHash();
    if (m) {
      loadModel(m);
      openLink();
    }
  });

  const fromHash = readHash();
  const badHash = !fromHash && /^#model=/.test(location.hash);
  if (fromHash) {
    loadModel(fromHash);
  } else {
    loadPreset(DEFAULT_PRESET);
    if (badHash) document.body.dataset.loadcheck = 'unreadable';
  }
  state.started = true;
  document.body.dataset.page = 'ready';
  await selfCheck();
  if (fromHash) await openLink();
  // A first visit without a model in the link shows the default example computed (not after an
  // unreadable link: its message stays until the user acts).
  if (!fromHash && !badHash) runAnalysis();
}

main().catch((e) => {
  showError(`The page could not start: ${e && e.message ? e.message : e}`);
});

/** Make the engine panic on purpose and show the message as any failure is shown (self-test). */
async function selfTestPanic() {
  clearError();
  try {
    await engine.call('selfTestPanic');
  } catch (e) {
    showError(e.message);
  }
}

/** Make the worker crash (an uncaught error in it) while a call is pending (self-test). */
async function selfTestCrash() {
  clearError();
  try {
    await engine.selfTestCrash();
  } catch (e) {
    showError(e.message);
  }
}

/** Offline use: a service worker caches the page, its modules and the wasm (not from disk). */
function registerOffline() {
  if (singleFile || !('serviceWorker' in navigator) || !/^https?:$/.test(location.protocol)) return;
  navigator.serviceWorker.register(new URL('../sw.js', import.meta.url), { type: 'module' }).then(
    () => (document.body.dataset.offline = 'registered'),
    () => (document.body.dataset.offline = 'unavailable'),
  );
}

// For the browser tests and the console.
window.stripflutter = {
  engine,
  studyEngine,
  get form() {
    return form;
  },
  get fields() {
    return fields;
  },
  get plots() {
    return plots;
  },
  get teach() {
    return teach;
  },
  get section() {
    return section;
  },
  get bridge() {
    return bridge;
  },
  get workspace() {
    return workspace;
  },
  state,
  branchesCsv,
  estimateCost,
  runAnalysis,
  cancelRun,
  loadPreset,
  loadModel,
  selfTestPanic,
  selfTestCrash,
  example: (name) => sf.example(name),
  exampleNames: () => sf.exampleNames(),
};
