// The buffeting panel (issue 23): the wind field form, RMS and peak against wind speed with the
// flutter speed marked, the response spectra, RMS along the span, CSV and JSON export. Renders
// into `#buffeting-mount`; the plots are drawn by the Rust plotters code (the wasm `drawChart`,
// kinds `buffeting_*`) on the main thread. The numbers are the run's own (`run.buffeting`): this
// module only edits the model's `buffeting` block and shows the result.
import { el, fmt } from '../dom.js';
import { download } from '../plots.js';

/**
 * Wind field presets. `iabse`: the IABSE TG3.1 benchmark's (Diana et al. 2020; as the wawi tests of
 * steps 11c and 2a give it). `terrain-2`: EN 1991-1-4 terrain category II (z0 = 0.05 m, z_min = 2 m)
 * at the deck height z: I_u = k_I / ln(z / z0) with k_I = 1 (Eq. 4.7), L_u = 300 (z / 200)^a with
 * a = 0.67 + 0.05 ln(z0) (Annex B, Eq. B.1); w from u by I_w = I_u / 2 and L_w = L_u / 12
 * (Strømmen, Theory of Bridge Aerodynamics, 2nd ed. 2010, Sec. 3.4; the Norwegian N400's ratios).
 */
export function windPreset(name, height = 50) {
  if (name === 'iabse') {
    return { intensity: { u: 0.1, w: 0.05 }, length_scale: { u: 200, w: 20 }, coherence_decay: { u: 10, w: 6.5 } };
  }
  const z0 = 0.05;
  const z = Math.max(height, 2);
  const iu = 1 / Math.log(z / z0);
  const lu = 300 * Math.pow(z / 200, 0.67 + 0.05 * Math.log(z0));
  return { intensity: { u: iu, w: iu / 2 }, length_scale: { u: lu, w: lu / 12 }, coherence_decay: { u: 10, w: 6.5 } };
}

const KINDS = ['buffeting_rms', 'buffeting_peak', 'buffeting_spectra', 'buffeting_span'];

/**
 * `sf`: the wasm module (drawChart); `mount`: the element to render into; `getBlock()`: the model's
 * current `buffeting` block (or undefined); `apply(block)`: put a block into the model and run it.
 */
export function setupBuffeting({ sf, mount, getBlock, apply }) {
  const inputs = {};
  const num = (key, label, unit) => {
    const input = el('input', { type: 'text', inputMode: 'decimal', size: 8, 'aria-label': label });
    input.dataset.testid = `buffeting-${key.replace(/\./g, '-')}`;
    inputs[key] = input;
    return el('label', { className: 'field' }, el('span', { text: `${label} ` }), input, el('span', { className: 'unit', text: unit ? ` ${unit}` : '' }));
  };
  const spectrum = el('select', { 'aria-label': 'spectrum' }, el('option', { value: 'von_karman', text: 'von Karman' }), el('option', { value: 'kaimal', text: 'Kaimal' }));
  const status = el('p', { className: 'buffeting-status' });
  status.dataset.testid = 'buffeting-status';
  const form = el(
    'fieldset',
    { className: 'buffeting-wind' },
    el('legend', { text: 'Wind field' }),
    num('wind_speeds', 'wind speeds U', 'm/s'),
    el('label', { className: 'field' }, el('span', { text: 'spectrum ' }), spectrum),
    num('intensity.u', 'I_u', ''),
    num('intensity.w', 'I_w', ''),
    num('length_scale.u', 'L_u', 'm'),
    num('length_scale.w', 'L_w', 'm'),
    num('coherence_decay.u', 'C_u', ''),
    num('coherence_decay.w', 'C_w', ''),
    num('positions', 'positions y', 'm'),
  );
  const presetIabse = el('button', { type: 'button', text: 'IABSE benchmark wind' });
  const presetTerrain = el('button', { type: 'button', text: 'EN 1991-1-4 terrain II at 50 m' });
  const applyButton = el('button', { type: 'button', text: 'Apply and run' });
  applyButton.dataset.testid = 'buffeting-apply';
  const csvButton = el('button', { type: 'button', text: 'CSV' });
  const jsonButton = el('button', { type: 'button', text: 'JSON' });
  csvButton.dataset.testid = 'buffeting-csv';
  const figures = {};
  for (const kind of KINDS) {
    const canvas = el('canvas', { 'aria-label': kind.replace(/_/g, ' ') });
    canvas.dataset.testid = kind.replace(/_/g, '-');
    figures[kind] = { fig: el('figure', { className: 'plot' }, canvas), canvas, chart: null };
  }
  const table = el('table', { className: 'buffeting-table' });
  table.dataset.testid = 'buffeting-table';
  // The table scrolls sideways inside its own box on a narrow screen, never the page.
  const tableBox = el('div', {}, table);
  tableBox.style.overflowX = 'auto';
  tableBox.style.maxWidth = '100%';
  const results = el('div', { className: 'buffeting-results', hidden: true }, tableBox, ...KINDS.map((k) => figures[k].fig), el('p', {}, csvButton, ' ', jsonButton));
  mount.append(form, el('p', {}, presetIabse, ' ', presetTerrain, ' ', applyButton), status, results);

  const list = (text) => text.split(/[\s,;]+/).filter(Boolean).map(Number);
  const fill = (block) => {
    const t = block?.turbulence || {};
    inputs.wind_speeds.value = (block?.wind_speeds || []).join(', ');
    spectrum.value = t.spectrum || 'von_karman';
    for (const group of ['intensity', 'length_scale', 'coherence_decay']) {
      for (const c of ['u', 'w']) inputs[`${group}.${c}`].value = t[group]?.[c] ?? '';
    }
    inputs.positions.value = (block?.positions || []).join(', ');
  };
  const read = () => {
    const block = structuredClone(getBlock() || {});
    block.wind_speeds = list(inputs.wind_speeds.value);
    const t = (block.turbulence = block.turbulence || {});
    t.spectrum = spectrum.value;
    for (const group of ['intensity', 'length_scale', 'coherence_decay']) {
      const u = inputs[`${group}.u`].value.trim();
      const w = inputs[`${group}.w`].value.trim();
      if (group === 'coherence_decay' && u === '' && w === '') delete t.coherence_decay;
      else t[group] = { u: Number(u), w: Number(w) };
    }
    const positions = list(inputs.positions.value);
    if (positions.length) block.positions = positions;
    else delete block.positions;
    // A block typed from nothing gets the thin plate's coefficients, said so in the status line.
    if (!block.static_coefficients) block.static_coefficients = { depth_ratio: 0.1, drag: 0, lift_slope: 2 * Math.PI, moment_slope: Math.PI / 2 };
    return block;
  };
  const preset = (name) => {
    const p = windPreset(name);
    for (const group of ['intensity', 'length_scale', 'coherence_decay']) {
      for (const c of ['u', 'w']) inputs[`${group}.${c}`].value = String(Number(p[group][c].toPrecision(4)));
    }
  };
  presetIabse.addEventListener('click', () => preset('iabse'));
  presetTerrain.addEventListener('click', () => preset('terrain-2'));
  applyButton.addEventListener('click', () => apply(read()));

  let last = null;
  const draw = (kind, data, halfWidth) => {
    const f = figures[kind];
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(240, f.fig.clientWidth || 600);
    f.canvas.style.width = '100%';
    f.canvas.style.maxWidth = '100%';
    f.canvas.style.height = `${Math.round(Math.min(340, w * 0.55))}px`;
    f.canvas.width = Math.round(w * dpr);
    f.canvas.height = Math.round(Math.min(340, w * 0.55) * dpr);
    f.chart?.free();
    f.chart = null;
    try {
      f.chart = sf.drawChart(f.canvas, kind, JSON.stringify(data), dpr, halfWidth, '');
      f.canvas.dataset.drawn = 'true';
    } catch (e) {
      f.canvas.dataset.drawn = 'false';
      status.textContent = `Could not draw ${kind}: ${e?.message || e}`;
    }
  };
  const renderTable = (b) => {
    table.replaceChildren();
    const lateral = b.points[0]?.rms.lateral != null;
    const head = ['y [m]', 'U [m/s]', ...(lateral ? ['RMS p [m]'] : []), 'RMS h [m]', 'RMS α [rad]', ...(lateral ? ['peak p [m]'] : []), 'peak h [m]', 'peak α [rad]'];
    table.append(el('tr', {}, ...head.map((h) => el('th', { text: h, scope: 'col' }))));
    for (const p of b.points) {
      b.wind_speed.forEach((u, i) => {
        const cells = [p.position, u];
        for (const m of [p.rms, p.peak]) {
          if (lateral) cells.push(m.lateral[i]);
          cells.push(m.vertical[i], m.torsion[i]);
        }
        table.append(el('tr', {}, ...cells.map((v) => el('td', { text: fmt(v, 4) }))));
      });
    }
  };
  const csv = (b) => {
    const lines = ['position_m,wind_speed_m_s,rms_lateral_m,rms_vertical_m,rms_torsion_rad,peak_lateral_m,peak_vertical_m,peak_torsion_rad'];
    const v = (x) => (x == null ? '' : String(x));
    for (const p of b.points) {
      b.wind_speed.forEach((u, i) => {
        lines.push([p.position, u, p.rms.lateral?.[i], p.rms.vertical[i], p.rms.torsion[i], p.peak.lateral?.[i], p.peak.vertical[i], p.peak.torsion[i]].map(v).join(','));
      });
    }
    return lines.join('\n') + '\n';
  };
  csvButton.addEventListener('click', () => last && download(new Blob([csv(last.b)], { type: 'text/csv' }), 'buffeting.csv'));
  jsonButton.addEventListener('click', () => last && download(new Blob([JSON.stringify(last.b, null, 1)], { type: 'application/json' }), 'buffeting.json'));

  return {
    /** Show the run `run` of `model` (its `buffeting` result, if any). */
    show(run, model) {
      fill(model?.buffeting);
      const b = run?.buffeting;
      results.hidden = !b;
      if (!b) {
        status.textContent = model?.buffeting ? 'No buffeting result.' : 'This model has no buffeting block: fill in the wind field and press Apply and run.';
        return;
      }
      last = { b };
      const width = model.section?.width ?? model.modal?.width ?? model.deck?.aero_width ?? model.deck?.width ?? 2;
      const data = {
        ...b,
        flutter_speed: run.flutter?.critical_wind_speed ?? null,
        mode_frequencies_hz: (run.modes || []).map((m) => m.frequency_hz),
        point: 0,
      };
      status.textContent = (b.notes || []).join(' ') || `Computed at ${b.wind_speed.length} wind speeds, ${b.frequency_hz.count} frequencies (${b.frequency_hz.rule}).`;
      renderTable(b);
      for (const kind of ['buffeting_rms', 'buffeting_peak', 'buffeting_spectra']) draw(kind, data, width / 2);
      const span = b.points.length > 1;
      figures.buffeting_span.fig.hidden = !span;
      if (span) draw('buffeting_span', data, width / 2);
    },
    clear() {
      results.hidden = true;
      last = null;
    },
  };
}
