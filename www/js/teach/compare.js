// Compare with a pinned baseline: the baseline's curves drawn dashed under the current run's, a
// table of result changes and of the inputs that differ.
import { $, el, fmt, NONE, flutterHeadline } from '../dom.js';
import { formatValue } from '../numbers.js';

/** Every leaf (numbers, strings, booleans) as path -> JSON text, for the input comparison. */
function leaves(obj, prefix = '', out = new Map()) {
  if (Array.isArray(obj) && obj.every((x) => typeof x !== 'object' || x === null)) out.set(prefix, JSON.stringify(obj));
  else if (Array.isArray(obj)) obj.forEach((v, i) => leaves(v, `${prefix}[${i}]`, out));
  else if (obj && typeof obj === 'object') for (const [k, v] of Object.entries(obj)) leaves(v, prefix ? `${prefix}.${k}` : k, out);
  else out.set(prefix, JSON.stringify(obj));
  return out;
}

/** ctx: {state, rerender()}. */
export function setupCompare(ctx) {
  const { state } = ctx;
  const compare = { baseline: null };
  $('pin-baseline').addEventListener('click', () => {
    if (!state.result) return;
    compare.baseline = { model: structuredClone(state.model), result: structuredClone(state.result) };
    $('unpin-baseline').hidden = false;
    const f = state.result.flutter;
    // A run without flutter has no U_F to quote: it says so, with the range swept.
    const what = flutterHeadline(f);
    $('baseline-status').textContent = `Baseline pinned: ${what}. Change the model and run again to compare.`;
    ctx.rerender();
  });
  $('unpin-baseline').addEventListener('click', () => {
    compare.baseline = null;
    $('unpin-baseline').hidden = true;
    $('baseline-status').textContent = 'Baseline removed.';
    ctx.rerender();
  });

  /** The flutter data to plot: the current run's, with the baseline's under it when pinned. */
  compare.flutterData = (f) => (compare.baseline ? { ...f, baseline: compare.baseline.result.flutter } : f);

  compare.render = function renderCompare() {
    const card = $('compare-card');
    const b = compare.baseline;
    if (!b || !state.result) {
      card.hidden = true;
      return;
    }
    card.hidden = false;
    const rb = $('compare-results').querySelector('tbody');
    rb.replaceChildren();
    const fb = b.result.flutter;
    const fn = state.result.flutter;
    const rows = [
      ['Critical flutter speed U_F [m/s]', fb.critical_wind_speed, fn.critical_wind_speed, 'critical_wind_speed'],
      ['Flutter frequency f_F [Hz]', fb.critical_frequency_hz, fn.critical_frequency_hz, 'critical_frequency_hz'],
      ['Reduced frequency K_F', fb.critical_reduced_frequency, fn.critical_reduced_frequency, 'critical_reduced_frequency'],
    ];
    for (const [name, a, c, key] of rows) {
      const change = typeof a === 'number' && typeof c === 'number' && a !== 0 ? `${c >= a ? '+' : ''}${formatValue((100 * (c - a)) / a, 3)} %` : NONE;
      const tr = el('tr', { 'data-key': key });
      tr.append(el('th', { scope: 'row', text: name }));
      for (const [v, what] of [[a, 'baseline'], [c, 'now']]) {
        const td = el('td', { text: v == null ? 'no flutter in range' : fmt(v, 6) });
        if (typeof v === 'number') td.dataset.value = String(v);
        td.dataset.col = what;
        tr.append(td);
      }
      tr.append(el('td', { text: change }));
      rb.append(tr);
    }
    const ib = $('compare-inputs').querySelector('tbody');
    ib.replaceChildren();
    const la = leaves(b.model);
    const ln = leaves(state.model);
    const paths = [...new Set([...la.keys(), ...ln.keys()])].filter((p) => la.get(p) !== ln.get(p) && p !== 'description' && p !== 'name');
    for (const p of paths) {
      const tr = el('tr', { 'data-path': p });
      tr.append(el('th', { scope: 'row', text: p }), el('td', { text: la.get(p) ?? '(not set)' }), el('td', { text: ln.get(p) ?? '(not set)' }));
      ib.append(tr);
    }
    if (paths.length === 0) ib.append(el('tr', {}, el('td', { colSpan: 3, text: 'No input has changed.' })));
  };
  /** Results are shown: a baseline can be pinned. */
  compare.afterRender = () => {
    compare.render();
    $('compare-actions').hidden = false;
    $('pin-baseline').disabled = false;
  };
  compare.afterClear = () => {
    $('compare-card').hidden = true;
    $('pin-baseline').disabled = true;
  };
  return compare;
}
