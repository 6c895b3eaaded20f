// The bridge tab (issue 16): an editor of the model's `towers`, `stay_layouts` and `cables` (the
// form keeps them as they are; this module edits them in place and tells the form), the 3-D
// wireframe of the whole bridge (./wireframe.js) from the wasm's `bridgeDrawing` in a worker of
// its own, and the natural modes and the flutter mode animated on it.
//
// Units, placeholders and defaults of the numeric fields come from the wasm field table
// (`towers.area`, ...), the names of layouts, sides and connections from `bridgeChoices`; the
// rules are the engine's: a value the page cannot read is handed on as typed, so the engine's
// message names the field, and every message is shown next to its input. The spans are the
// cross-section editor's (deck.span / deck.spans), only drawn here.
import { parseNumber, parseInteger, formatInput } from '../numbers.js';
import { displayUnit } from '../fields.js';
import { el, fmt } from '../dom.js';
import { Wireframe, naturalMode, flutterMode } from './wireframe.js';

/** Milliseconds after the last edit before the drawing is brought up to date. */
const DRAW_DEBOUNCE_MS = 250;
/** Cycles per second of the mode animation. */
const CYCLES_PER_SECOND = 0.5;

const GROUPS = [
  { key: 'towers', title: 'Towers and piers', one: 'tower' },
  { key: 'stay_layouts', title: 'Stay layouts', one: 'layout' },
  { key: 'cables', title: 'Single stays', one: 'stay' },
];

// What each entry shows, in order: [key, label, kind]; kind `number` (from the field table),
// `text`, `list` (whole numbers), `material`, `tower`, `choice:NAME` (bridgeChoices), `connection`.
const ENTRY = {
  towers: [
    ['name', 'Name', 'text'],
    ['at', 'Position y', 'number'],
    ['legs', 'Legs at section nodes', 'list'],
    ['base', 'Base z', 'number'],
    ['top', 'Top z', 'number'],
    ['area', 'Leg area A', 'number'],
    ['inertia_along', 'I along the bridge', 'number'],
    ['inertia_across', 'I across the bridge', 'number'],
    ['material', 'Material', 'material'],
    ['sections', 'Sections per leg', 'number'],
    ['connection', 'Tied to the deck', 'connection'],
  ],
  stay_layouts: [
    ['tower', 'Tower', 'tower'],
    ['layout', 'Layout', 'choice:layout'],
    ['side', 'Side', 'choice:side'],
    ['count', 'Stays per leg and side', 'number'],
    ['first', 'First deck anchor from the tower', 'number'],
    ['spacing', 'Spacing on the deck', 'number'],
    ['top', 'Highest tower anchor z', 'number'],
    ['tower_spacing', 'Spacing on the tower (semi-fan)', 'number'],
    ['legs', 'Legs (indices; empty: all)', 'list'],
    ['nodes', 'Deck nodes per leg (empty: the legs’)', 'list'],
    ['area', 'Area A', 'number'],
    ['dead_load', 'Dead load per leg (sizes A)', 'number'],
    ['material', 'Material', 'material'],
    ['stress', 'Dead-load stress σ', 'number'],
  ],
  cables: [
    ['tower', 'Tower', 'tower'],
    ['leg', 'Leg', 'number'],
    ['height', 'Tower anchor z', 'number'],
    ['at', 'Deck anchor y', 'number'],
    ['node', 'Deck anchor node', 'number'],
    ['area', 'Area A', 'number'],
    ['material', 'Material', 'material'],
    ['stress', 'Dead-load stress σ', 'number'],
  ],
};
// A tower's sub-lists, each shown under the tower's fields: its key, the field table's group,
// the title, what one is called, and its fields [key, label].
const SUBLISTS = [
  {
    key: 'segments',
    group: 'towers.segments',
    title: 'Leg segments from the base up (each to its top z; a field left empty is the leg’s own)',
    one: 'segment',
    fields: [
      ['to', 'Top z'],
      ['area', 'Leg area A'],
      ['inertia_along', 'I along the bridge'],
      ['inertia_across', 'I across the bridge'],
    ],
  },
  {
    key: 'cross_beams',
    group: 'towers.cross_beams',
    title: 'Cross-beams between consecutive legs',
    one: 'cross-beam',
    fields: [
      ['height', 'Height z'],
      ['area', 'Area A'],
      ['inertia', 'I'],
    ],
  },
];

/** ctx: {sf, container, form, fields, state, makeEngine()}; returns the hooks main.js calls. */
export function setupBridge(ctx) {
  const { sf, container, form, fields, state } = ctx;
  const choices = sf.bridgeChoices();
  let engine = null;
  let drawTimer = 0;
  let drawSeq = 0;
  let geometry = null;
  const anim = { playing: false, phase: 0, last: 0, raf: 0, frame: 0 };
  const errorsAt = new Map();
  /** Tower index -> its connection checkboxes, while the tower leaves `connection` to the default. */
  const defaultConnections = new Map();

  // ------------------------------------------------------------------ the card
  const details = el('details', { id: 'bridge-details', className: 'bridge' });
  const summary = el('summary', {}, el('h2', { className: 'inline', id: 'bridge-heading', text: 'Bridge: towers, stays and 3-D view' }));
  const intro = el('p', {
    className: 'muted small',
    text: 'Towers and piers are column strips, stays cable strips, on the deck of the model (docs/model-format.md). The spans are the deck’s; the stay layouts generate fan, semi-fan or harp stays per tower and side.',
  });
  const tablist = el('div', { role: 'tablist', className: 'tabs', 'aria-label': 'Bridge members' });
  const panels = {};
  const tabs = {};
  for (const g of GROUPS) {
    const tab = el('button', { type: 'button', role: 'tab', id: `bridge-tab-${g.key}`, 'data-testid': `bridge-tab-${g.key}`, text: g.title });
    tab.setAttribute('aria-controls', `bridge-panel-${g.key}`);
    const panel = el('div', { role: 'tabpanel', id: `bridge-panel-${g.key}`, 'data-testid': `bridge-panel-${g.key}` });
    panel.setAttribute('aria-labelledby', tab.id);
    tab.addEventListener('click', () => selectTab(g.key));
    tab.addEventListener('keydown', (ev) => {
      const i = GROUPS.findIndex((x) => x.key === g.key);
      const step = { ArrowRight: 1, ArrowLeft: -1 }[ev.key];
      if (!step) return;
      const next = GROUPS[(i + step + GROUPS.length) % GROUPS.length].key;
      selectTab(next);
      tabs[next].focus();
      ev.preventDefault();
    });
    tabs[g.key] = tab;
    panels[g.key] = panel;
    tablist.append(tab);
  }
  const editor = el('div', { className: 'bridge-editor' }, tablist, ...Object.values(panels));

  const canvas = el('canvas', {
    id: 'bridge-wireframe',
    'data-testid': 'bridge-wireframe',
    tabIndex: 0,
    role: 'img',
    'aria-label': '3-D wireframe of the bridge: drag or use the arrow keys to turn it, + and − to zoom, Home to reset',
  });
  const status = el('p', { id: 'bridge-status', 'data-testid': 'bridge-status', role: 'status', className: 'muted small' });
  canvas.setAttribute('aria-describedby', status.id);
  const modeSelect = el('select', { id: 'bridge-mode', 'data-testid': 'bridge-mode' });
  const play = el('button', { type: 'button', id: 'bridge-play', 'data-testid': 'bridge-play', text: 'Play' });
  play.setAttribute('aria-pressed', 'false');
  const modeNote = el('p', { id: 'bridge-mode-note', className: 'muted small' });
  const view = el(
    'div',
    { className: 'bridge-view' },
    canvas,
    status,
    el('div', { className: 'row actions' }, el('label', { htmlFor: 'bridge-mode', text: 'Shape' }), modeSelect, play),
    modeNote,
  );
  details.append(summary, intro, el('div', { className: 'bridge-layout' }, editor, view));
  container.append(details);
  const wire = new Wireframe(canvas);

  function selectTab(key) {
    for (const g of GROUPS) {
      const on = g.key === key;
      tabs[g.key].setAttribute('aria-selected', String(on));
      tabs[g.key].tabIndex = on ? 0 : -1;
      panels[g.key].hidden = !on;
    }
  }
  selectTab('towers');

  // ------------------------------------------------------------------ the model's lists
  const list = (key) => (Array.isArray(form.extras[key]) ? form.extras[key] : []);
  /** The edited list `key` back to the form (an empty list leaves the model). */
  function commit(key, items) {
    if (items.length) form.extras[key] = items;
    else delete form.extras[key];
    form.onChange?.();
  }
  const materials = () => Object.keys(form.extras.deck?.materials ?? {});
  const isBridge = () => GROUPS.some((g) => list(g.key).length > 0);

  // ------------------------------------------------------------------ inputs
  function errorLine(path) {
    const p = el('p', { className: 'field-error', hidden: true });
    p.dataset.errorFor = path;
    p.id = `bridge-err-${path.replace(/[^a-zA-Z0-9_]/g, '-')}`;
    errorsAt.set(path, p);
    return p;
  }

  /**
   * One labelled input of `obj[key]` at JSON path `path`; `table` the field table's path of the
   * key (`towers.area`), `done()` tells the form.
   */
  function input(table, obj, key, path, label, kind, done) {
    const id = `bridge-${path.replace(/[^a-zA-Z0-9_]/g, '-')}`;
    const wrap = el('div', { className: 'field' });
    wrap.dataset.path = path;
    const lab = el('label', { htmlFor: id, text: label });
    const control = el('div', { className: 'control' });
    const err = errorLine(path);
    let inp;
    const tablePath = `${table}.${key}`;
    const meta = fields.get(tablePath);
    const set = (v) => {
      if (v === undefined) delete obj[key];
      else obj[key] = v;
      done();
    };
    if (kind === 'material' || kind === 'tower' || kind.startsWith('choice:')) {
      inp = el('select', { id, name: path });
      const options =
        kind === 'material'
          ? materials().map((m) => [m, m])
          : kind === 'tower'
            ? list('towers').map((t, i) => [i, `${i}: ${t.name || 'tower'}`])
            : choices[kind.slice(7)].map((c) => [c, c.replace(/_/g, '-')]);
      const optional = kind.startsWith('choice:') && key === 'side';
      if (optional || obj[key] === undefined) inp.add(new Option(optional ? '(default)' : '—', ''));
      for (const [v, t] of options) inp.add(new Option(t, String(v)));
      if (obj[key] !== undefined && ![...inp.options].some((o) => o.value === String(obj[key]))) inp.add(new Option(String(obj[key]), String(obj[key])));
      inp.value = obj[key] === undefined ? '' : String(obj[key]);
      inp.addEventListener('change', () => {
        const v = inp.value;
        set(v === '' ? undefined : kind === 'tower' ? Number(v) : v);
      });
    } else if (kind === 'connection') {
      // Absent: the engine's default, shown once a drawing brings the tower as it resolved it.
      inp = el('span', { id, className: 'checks', role: 'group', 'aria-label': label });
      const tower = Number(path.match(/\[(\d+)\]/)[1]);
      if (obj.connection === undefined) defaultConnections.set(tower, inp);
      const shown = obj.connection ?? geometry?.towers?.[tower]?.connection ?? [];
      for (const c of choices.connection) {
        const box = el('input', { type: 'checkbox', checked: shown.includes(c), name: `${path}.${c}` });
        box.setAttribute('aria-label', `${label}: ${c}`);
        box.addEventListener('change', () => {
          defaultConnections.delete(tower);
          const now = [...inp.querySelectorAll('input')].filter((b) => b.checked).map((b) => b.name.split('.').pop());
          set(now);
        });
        inp.append(el('label', { className: 'check' }, box, ` ${c}`));
      }
    } else {
      inp = el('input', { id, name: path, type: 'text', autocomplete: 'off', spellcheck: false });
      inp.inputMode = kind === 'list' || kind === 'text' ? 'text' : meta?.integer ? 'numeric' : 'decimal';
      const v = obj[key];
      inp.value = kind === 'list' ? (Array.isArray(v) ? v.join(', ') : v ?? '') : kind === 'text' ? v ?? '' : typeof v === 'number' ? formatInput(v) : v ?? '';
      const shown = inp.value;
      const placeholder = fields.placeholder(tablePath);
      if (placeholder) inp.placeholder = placeholder;
      const hint = fields.hint(tablePath);
      if (hint) inp.title = hint;
      inp.addEventListener('input', () => {
        const text = inp.value;
        if (kind === 'text') return set(text === '' ? undefined : text);
        if (kind === 'list') {
          const parts = text.split(/[\s,;]+/).filter(Boolean);
          if (!parts.length) return set(undefined);
          const nums = parts.map((p) => parseInteger(p).value);
          // What cannot be read goes on as typed: the engine names the field.
          return set(nums.every((n) => n !== undefined) ? nums : text);
        }
        // An unedited value keeps its full precision (the input shows 6 digits).
        if (text === shown && typeof v === 'number') return set(v);
        const r = meta?.integer ? parseInteger(text, meta.quantity) : parseNumber(text, meta?.quantity ?? null);
        if (r.empty) return set(undefined);
        set(r.value !== undefined ? r.value : text);
      });
    }
    control.append(inp);
    if (meta && meta.unit !== '-') control.append(el('span', { className: 'unit', text: displayUnit(meta.unit) }));
    inp.setAttribute?.('aria-describedby', err.id);
    wrap.append(lab, control, err);
    return wrap;
  }

  function entryBox(group, items, i) {
    const obj = items[i];
    const path = `${group}[${i}]`;
    const g = GROUPS.find((x) => x.key === group);
    const box = el('fieldset', { className: 'bridge-entry' });
    box.dataset.path = path;
    const legendText = group === 'towers' ? `${i}: ${obj.name || 'tower'}` : `${g.one} ${i}`;
    const remove = el('button', { type: 'button', className: 'small', text: 'Remove' });
    remove.setAttribute('aria-label', `Remove ${g.one} ${i}`);
    remove.addEventListener('click', () => {
      items.splice(i, 1);
      commit(group, items);
      build();
    });
    box.append(el('legend', { text: legendText }), errorLine(path));
    const done = () => commit(group, items);
    for (const [key, label, kind] of ENTRY[group]) box.append(input(group, obj, key, `${path}.${key}`, label, kind, done));
    if (group === 'towers') for (const sub of SUBLISTS) box.append(sublist(obj, path, items, sub));
    box.append(el('div', { className: 'row actions' }, remove));
    return box;
  }

  /** A tower's sub-list `sub` (one of SUBLISTS): a row per entry with a remove button, and an add button. */
  function sublist(tower, path, items, sub) {
    const wrap = el('div', { className: `bridge-beams bridge-${sub.key}` }, el('p', { className: 'small', text: sub.title }));
    const entries = () => (Array.isArray(tower[sub.key]) ? tower[sub.key] : []);
    entries().forEach((b, k) => {
      const p = `${path}.${sub.key}[${k}]`;
      const row = el('div', { className: 'bridge-beam' }, errorLine(p));
      for (const [key, label] of sub.fields) {
        row.append(input(sub.group, b, key, `${p}.${key}`, label, 'number', () => commit('towers', items)));
      }
      const remove = el('button', { type: 'button', className: 'small', text: `Remove ${sub.one}` });
      remove.addEventListener('click', () => {
        const list = entries();
        list.splice(k, 1);
        if (list.length) tower[sub.key] = list;
        else delete tower[sub.key];
        commit('towers', items);
        build();
      });
      row.append(remove);
      wrap.append(row);
    });
    const add = el('button', { type: 'button', className: 'small', text: `Add a ${sub.one}` });
    add.addEventListener('click', () => {
      tower[sub.key] = [...entries(), {}];
      commit('towers', items);
      build();
    });
    wrap.append(add);
    return wrap;
  }

  /** The editor from the form's lists (after a load, an add or a remove). */
  function build() {
    errorsAt.clear();
    defaultConnections.clear();
    for (const g of GROUPS) {
      const items = list(g.key);
      const panel = panels[g.key];
      panel.replaceChildren();
      items.forEach((_, i) => panel.append(entryBox(g.key, items, i)));
      const add = el('button', { type: 'button', 'data-testid': `bridge-add-${g.key}`, text: `Add a ${g.one}` });
      add.addEventListener('click', () => {
        const now = [...list(g.key), newEntry(g.key)];
        commit(g.key, now);
        build();
      });
      panel.append(el('div', { className: 'row actions' }, add));
      tabs[g.key].textContent = `${g.title} (${items.length})`;
    }
  }

  /** A new entry: the previous one's copy (the usual case: a second tower, the other side), else empty. */
  function newEntry(key) {
    const items = list(key);
    if (items.length) return structuredClone(items[items.length - 1]);
    return key === 'towers' ? { name: '', legs: [] } : {};
  }

  // ------------------------------------------------------------------ errors
  function clearErrors() {
    for (const p of errorsAt.values()) {
      p.hidden = true;
      p.textContent = '';
    }
    for (const e of container.querySelectorAll('[aria-invalid]')) e.removeAttribute('aria-invalid');
    for (const e of container.querySelectorAll('.invalid')) e.classList.remove('invalid');
  }

  /** Show each {field, value, message} at its input (or the nearest enclosing entry); returns the rest. */
  function showErrors(list) {
    const unmatched = [];
    let first = null;
    for (const e of list) {
      let p = String(e.field || '');
      let line = null;
      while (p && !(line = errorsAt.get(p))) {
        const cut = Math.max(p.lastIndexOf('.'), p.lastIndexOf('['));
        if (cut <= 0) break;
        p = p.slice(0, cut);
      }
      if (!line) {
        unmatched.push(e);
        continue;
      }
      const where = p === e.field ? '' : `${e.field}: `;
      const value = e.value !== undefined && e.value !== null ? ` (${e.value})` : '';
      line.append(el('span', { text: `${line.textContent ? ' ' : ''}${where}${e.message}${value}` }));
      line.hidden = false;
      const field = line.closest('.field');
      if (field) {
        field.classList.add('invalid');
        field.querySelector('input, select')?.setAttribute('aria-invalid', 'true');
      }
      first ??= GROUPS.find((g) => e.field.startsWith(`${g.key}[`));
    }
    // The first problem's list is the one shown.
    if (first) {
      details.open = true;
      selectTab(first.key);
    }
    return unmatched;
  }

  // ------------------------------------------------------------------ the drawing
  function scheduleDraw() {
    clearTimeout(drawTimer);
    if (!details.open || form.kind !== 'deck') return;
    drawTimer = setTimeout(draw, DRAW_DEBOUNCE_MS);
  }

  async function draw() {
    const seq = ++drawSeq;
    const { model } = form.toModel();
    engine ??= ctx.makeEngine();
    container.dataset.drawing = 'running';
    try {
      const g = await engine.call('bridgeDrawing', [JSON.stringify(model)]);
      if (seq !== drawSeq) return;
      geometry = g;
      clearErrors();
      wire.setGeometry(g);
      for (const [t, group] of defaultConnections) {
        for (const box of group.querySelectorAll('input')) box.checked = (g.towers[t]?.connection ?? []).includes(box.name.split('.').pop());
      }
      const piers = g.towers.filter((t) => t.pier).length;
      status.textContent = `${g.towers.length - piers} towers, ${piers} piers, ${g.stays.length} stays on ${fmt(g.length, 5)} m of deck. Drag or use the arrow keys to turn.`;
      container.dataset.stays = String(g.stays.length);
      container.dataset.towers = String(g.towers.length);
      container.dataset.drawing = 'drawn';
    } catch (e) {
      if (seq !== drawSeq || e.cancelled) return;
      clearErrors();
      const named = e.kind === 'invalid' && Array.isArray(e.fields) ? e.fields.map((f) => ({ field: f.field, value: f.value, message: f.rule })) : [];
      const rest = showErrors(named);
      const here = named.length - rest.length;
      const parts = [];
      if (here) parts.push(`${here} ${here === 1 ? 'problem is' : 'problems are'} shown at ${here === 1 ? 'its field' : 'their fields'} in the editor`);
      for (const r of rest) parts.push(`${r.field}: ${r.message}`);
      if (!named.length) parts.push(e.message);
      status.textContent = `The drawing shows the last valid model: ${parts.join('; ')}.`;
      container.dataset.drawing = 'invalid';
    }
  }

  details.addEventListener('toggle', () => {
    if (details.open) scheduleDraw();
  });

  // ------------------------------------------------------------------ modes on the drawing
  function halfWidth() {
    if (!geometry) return 1;
    const xs = geometry.nodes.map((n) => n[0]);
    return 0.5 * (Math.max(...xs) - Math.min(...xs)) || 1;
  }

  function modeChoices() {
    const keep = modeSelect.value;
    modeSelect.replaceChildren(new Option('undeformed', ''));
    const f = state.result?.flutter;
    if (f?.flutter_mode && f.flutter_mode.y.length > 1) modeSelect.add(new Option(`flutter mode at U_F = ${fmt(f.critical_wind_speed, 5)} m/s`, 'flutter'));
    for (const s of state.modes?.shapes || []) {
      const m = state.modes.modes.find((x) => x.number === s.number);
      modeSelect.add(new Option(`mode ${s.number}${m ? `: ${m.shape}, ${fmt(m.frequency_hz, 4)} Hz` : ''}`, `mode:${s.number}`));
    }
    if ([...modeSelect.options].some((o) => o.value === keep)) modeSelect.value = keep;
    pickMode();
  }

  function pickMode() {
    const v = modeSelect.value;
    let mode = null;
    if (v === 'flutter') {
      mode = flutterMode(state.result.flutter.flutter_mode, halfWidth());
      modeNote.textContent = `Heave and pitch of the deck and the legs' motion at f_F = ${fmt(state.result.flutter.critical_frequency_hz, 4)} Hz, with their phases (amplitudes exaggerated).`;
    } else if (v.startsWith('mode:')) {
      const n = Number(v.slice(5));
      const s = state.modes?.shapes?.find((x) => x.number === n);
      const legs = state.modes?.legs?.find((x) => x.number === n)?.legs ?? [];
      if (s) mode = naturalMode(s, legs, halfWidth());
      const m = state.modes?.modes?.find((x) => x.number === n);
      modeNote.textContent = m ? `Mode ${n}, ${modeClass(m)}: the deck as a rigid section (its heave, sway and rotation at the reference axis) and every leg (amplitudes exaggerated).` : '';
    } else modeNote.textContent = '';
    container.dataset.mode = v;
    if (!mode) setPlaying(false);
    wire.phase = anim.playing ? anim.phase : 0;
    wire.setMode(mode);
  }

  function tick(now) {
    if (!anim.playing) return;
    const dt = anim.last ? (now - anim.last) / 1000 : 0;
    anim.last = now;
    anim.phase = (anim.phase + 2 * Math.PI * CYCLES_PER_SECOND * dt) % (2 * Math.PI);
    anim.frame++;
    container.dataset.frame = String(anim.frame);
    wire.phase = anim.phase;
    wire.draw();
    anim.raf = requestAnimationFrame(tick);
  }

  function setPlaying(on) {
    anim.playing = on && Boolean(wire.mode);
    container.dataset.playing = String(anim.playing);
    play.textContent = anim.playing ? 'Pause' : 'Play';
    play.setAttribute('aria-pressed', String(anim.playing));
    cancelAnimationFrame(anim.raf);
    if (anim.playing) {
      anim.last = 0;
      anim.raf = requestAnimationFrame(tick);
    }
  }
  play.addEventListener('click', () => setPlaying(!anim.playing));
  modeSelect.addEventListener('change', pickMode);

  /** The mode's class as the paper names them (tower, deck lateral, symmetric heave, ...). */
  function modeClass(m) {
    const side = m.symmetric == null ? '' : m.symmetric ? 'symmetric ' : 'antisymmetric ';
    if (m.kind === 'tower') return 'tower';
    if (m.kind === 'lateral') return `${side}deck lateral`;
    if (m.kind === 'heave' || m.kind === 'torsion') return `${side}${m.kind}`;
    return m.kind;
  }

  // ------------------------------------------------------------------ hooks
  function modelLoaded() {
    geometry = null;
    build();
    details.open = isBridge();
    container.hidden = form.kind !== 'deck';
    modeChoices();
    scheduleDraw();
  }
  modelLoaded();

  const hooks = {
    modelLoaded,
    modelChanged() {
      container.hidden = form.kind !== 'deck';
      scheduleDraw();
    },
    afterRender() {
      modeChoices();
    },
    afterClear() {
      setPlaying(false);
      modeChoices();
    },
    showErrors,
    clearErrors,
    /** The class shown in the modes table for a bridge's mode, or null for a plain deck. */
    modeClass: (m) => (state.modes?.legs?.length ? modeClass(m) : null),
    /** Animate natural mode `n` on the wireframe (the modes table's buttons), when it is a bridge. */
    animateMode(n) {
      if (!state.modes?.legs?.length || ![...modeSelect.options].some((o) => o.value === `mode:${n}`)) return false;
      details.open = true;
      modeSelect.value = `mode:${n}`;
      pickMode();
      setPlaying(true);
      return true;
    },
    /** For the tests: what is drawn (stays, towers), the view and the animation. */
    view: () => ({ ...wire.view(), stays: geometry?.stays.length ?? null, towers: geometry?.towers.length ?? null, playing: anim.playing, frame: anim.frame, mode: modeSelect.value }),
    wireframe: wire,
  };
  return hooks;
}
