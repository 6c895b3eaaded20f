// Modal models on the page (issue 14): the modal form's nodes and modes (ModalEditor, one of the
// model form's editors), the import of an FE node table (CSV, pasted or from a file) with the FE
// program's axes mapped to (p, h, alpha) once and saved in the model, and the export of the
// current deck's modes as a modal model. The import and the export are computed by the wasm core
// (importModalCsv; modalModel in the worker); the result is loaded into the modal form. Units,
// defaults and rules of the numbers come from the wasm field table (`modal.modes.frequency_hz`,
// ...), and the engine's validation names any problem by its path (`modal.positions[2]`), shown
// at the input that holds it.
import { parseList } from './numbers.js';
import { displayUnit } from './fields.js';
import { el } from './dom.js';
import { readNumber } from './form.js';

const AXES = ['+x', '-x', '+y', '-y', '+z', '-z'];
/** The per-node components of a mode, as the model names them, with their labels and units. */
const COMPONENTS = [
  ['lateral', 'Lateral p (downwind)', 'm'],
  ['vertical', 'Vertical h (up)', 'm'],
  ['torsion', 'Torsion α (nose-up)', 'rad'],
];
/** A mode's numbers, with their labels; their units and defaults are those of `modal.modes.<key>`. */
const MODE_NUMBERS = [
  ['frequency_hz', 'Frequency f'],
  ['generalized_mass', 'Generalised mass M'],
  ['damping_ratio', 'Damping ratio ζ'],
];
/** The keys of a mode the editor shows; any other is kept as it is. */
const MODE_KEYS = ['name', ...MODE_NUMBERS.map((n) => n[0]), ...COMPONENTS.map((c) => c[0])];

/**
 * The modes' properties from CSV text `name, frequency_hz, generalized_mass[, damping_ratio]`,
 * each number read through the field table (`fields`: the FieldTable) as the form reads it, with
 * the units of `modal.modes.<key>` (`0.12 Hz`, `2.5e7 kg`, `0.5 %`). Cells are separated by
 * commas, semicolons or tabs, or, in a line with none of them, by spaces.
 */
export function parseProperties(text, fields) {
  const rows = [];
  for (const [i, line] of text.split(/\r?\n/).entries()) {
    // A line with semicolons (a European export) splits there only, so `0,1` is a decimal comma.
    const cells = (/;/.test(line) ? line.split(/[;\t]/) : /[,\t]/.test(line) ? line.split(/[,\t]/) : line.split(/\s+/)).map((c) => c.trim()).filter(Boolean);
    if (cells.length === 0 || line.trim().startsWith('#') || /^name$/i.test(cells[0])) continue;
    const [name, ...numbers] = cells;
    const row = { name };
    const bad = [];
    for (const [[key], cell] of MODE_NUMBERS.map((n, k) => [n, numbers[k]])) {
      const path = `modal.modes.${key}`;
      const v = readNumber(cell ?? '', { quantity: fields.quantity(path), optional: fields.optional(path) }, path, bad);
      if (v !== undefined) row[key] = v;
    }
    if (bad.length) {
      throw new Error(`mode table line ${i + 1}: ${bad.map((b) => `${b.field.replace('modal.modes.', '')} ${b.message}`).join('; ')} (give name, frequency [Hz], generalised mass [kg][, damping ratio])`);
    }
    rows.push(row);
  }
  return rows;
}

/** A list of numbers as an input shows it: each exactly (shortest round-trip text). */
const showList = (v) => (Array.isArray(v) ? v.map(String).join(', ') : '');

/** The numbers of a list input at `path` (undefined when empty); bad items go to `errors` by index (`modal.positions[3]`). */
function readList(text, path, errors) {
  const { values, bad } = parseList(text);
  for (const b of bad) errors.push({ field: `${path}[${b.index}]`, message: `“${b.text}” ${b.error}` });
  return values.length ? values : undefined;
}

/**
 * The modal form's nodes and modes: `modal.positions` and `modal.modes[i]` (name, frequency,
 * generalised mass, damping ratio, the per-node lateral, vertical and torsion values). The rest
 * of `modal` (width, elastic axis, integration) are ordinary fields of the form; `modal.axes` and
 * any key the editor does not know stay in the model as they are.
 */
export class ModalEditor {
  /** `container`: where to build; `fields`: the FieldTable; `onChange()`; `onLoad(modal)` when a modal model is loaded. */
  constructor(container, fields, { onChange, onLoad } = {}) {
    this.kind = 'modal';
    this.container = container;
    this.fields = fields;
    this.onChange = onChange;
    this.onLoad = onLoad;
    this.items = [];
    this.modes = [];
    container.replaceChildren();
    this.positions = this.item(container, 'modal.positions', 'Node positions y along the span (increasing)', 'm', {
      textarea: true,
      placeholder: '0, 406, 812, 1218, 1624',
    });
    this.segments = this.item(container, 'modal.segments', 'Width segments: from, to, width [m] per line (stretches, node to node, whose width is not B)', '', {
      textarea: true,
      placeholder: 'absent: width B all along; e.g.\n0, 500, 31\n500, 1624, 29.5',
    });
    this.list = el('div', { className: 'modal-modes' });
    this.modesError = this.errorFor('modal.modes');
    const add = el('button', { type: 'button', textContent: 'Add a mode', 'data-testid': 'modal-add-mode' });
    add.addEventListener('click', () => {
      this.addMode({});
      this.onChange?.();
    });
    container.append(el('h3', { text: 'Modes' }), this.modesError, this.list, add);
  }

  /** An error line for `path` (hidden until an error is shown). */
  errorFor(path) {
    const err = el('p', { className: 'field-error', hidden: true, 'data-error-for': path });
    err.id = `f-${path.replace(/[^a-zA-Z0-9_]/g, '-')}-error`;
    return err;
  }

  /** One labelled input of the editor at `path` (an item errors can be shown at). */
  item(parent, path, label, unit, { textarea = false, placeholder = '', title = '' } = {}) {
    const id = `f-${path.replace(/[^a-zA-Z0-9_]/g, '-')}`;
    const row = el('div', { className: 'field modal-item' });
    const input = el(textarea ? 'textarea' : 'input', { id, name: path, autocomplete: 'off', spellcheck: false });
    if (textarea) input.rows = 2;
    else {
      input.type = 'text';
      input.inputMode = 'decimal';
    }
    if (placeholder) input.placeholder = placeholder;
    if (title) input.title = title;
    const err = this.errorFor(path);
    const describe = [err.id];
    const lab = el('label', { htmlFor: id, textContent: label });
    if (textarea) {
      lab.textContent = unit ? `${label} [${unit}]` : label;
      row.append(lab, input, err);
    } else {
      const wrap = el('div', { className: 'control' }, input);
      if (unit) {
        const u = el('span', { className: 'unit', id: `${id}-unit`, textContent: unit });
        wrap.append(u);
        describe.unshift(u.id);
      }
      row.append(lab, wrap, err);
    }
    input.setAttribute('aria-describedby', describe.join(' '));
    parent.append(row);
    const it = { path, el: row, input, err };
    this.items.push(it);
    return it;
  }

  /** Append a mode's inputs, filled from `mode`. */
  addMode(mode) {
    const j = this.modes.length;
    const p = `modal.modes[${j}]`;
    const box = el('fieldset', { className: 'modal-mode', 'data-testid': `modal-mode-${j}` });
    const legend = el('legend', { textContent: `Mode ${j + 1}` });
    box.append(legend);
    const entry = { box, inputs: {}, extra: {}, error: this.errorFor(p) };
    box.append(entry.error);
    entry.inputs.name = this.item(box, `${p}.name`, 'Name', '', { placeholder: `mode ${j + 1}` });
    entry.inputs.name.input.inputMode = 'text';
    for (const [key, label] of MODE_NUMBERS) {
      const meta = `modal.modes.${key}`;
      entry.inputs[key] = this.item(box, `${p}.${key}`, label, displayUnit(this.fields.get(meta)?.unit), {
        placeholder: this.fields.placeholder(meta),
        title: this.fields.hint(meta),
      });
    }
    for (const [key, label, unit] of COMPONENTS) {
      entry.inputs[key] = this.item(box, `${p}.${key}`, `${label} at each node`, unit, { textarea: true, placeholder: 'absent: 0 at every node' });
    }
    const remove = el('button', { type: 'button', textContent: 'Remove this mode', 'data-testid': `modal-remove-mode-${j}` });
    remove.addEventListener('click', () => {
      const kept = this.readModes([]).filter((_, i) => i !== j);
      this.setModes(kept);
      this.onChange?.();
    });
    box.append(remove);
    for (const [k, v] of Object.entries(mode || {})) {
      if (!MODE_KEYS.includes(k)) entry.extra[k] = v;
    }
    entry.inputs.name.input.value = typeof mode?.name === 'string' ? mode.name : '';
    for (const [key] of MODE_NUMBERS) entry.inputs[key].input.value = typeof mode?.[key] === 'number' ? String(mode[key]) : '';
    for (const [key] of COMPONENTS) entry.inputs[key].input.value = showList(mode?.[key]);
    this.list.append(box);
    this.modes.push(entry);
  }

  setModes(list) {
    this.items = this.items.filter((it) => !it.path.startsWith('modal.modes['));
    this.modes = [];
    this.list.replaceChildren();
    for (const m of list) this.addMode(m);
  }

  /** Take what the editor shows from model `m` (removed from it; the form keeps the rest). */
  load(m) {
    const modal = m?.modal && typeof m.modal === 'object' ? m.modal : {};
    this.positions.input.value = showList(modal.positions);
    const segs = Array.isArray(modal.segments) ? modal.segments : [];
    this.segments.input.value = segs.map((g) => [g?.from, g?.to, g?.width].map(String).join(', ')).join('\n');
    this.segments.input.rows = Math.max(2, segs.length);
    this.setModes(Array.isArray(modal.modes) ? modal.modes : []);
    if (m?.modal) {
      this.onLoad?.(modal);
      delete modal.positions;
      delete modal.modes;
      delete modal.segments;
    }
  }

  /** The modes as the inputs hold them; problems found in the page itself go to `errors`. */
  readModes(errors) {
    return this.modes.map((entry, j) => {
      const p = `modal.modes[${j}]`;
      const mode = { ...entry.extra };
      const name = entry.inputs.name.input.value.trim();
      if (name) mode.name = name;
      for (const [key] of MODE_NUMBERS) {
        const meta = `modal.modes.${key}`;
        const field = { quantity: this.fields.quantity(meta), optional: this.fields.optional(meta) };
        const v = readNumber(entry.inputs[key].input.value, field, `${p}.${key}`, errors);
        if (v !== undefined) mode[key] = v;
      }
      for (const [key] of COMPONENTS) {
        const v = readList(entry.inputs[key].input.value, `${p}.${key}`, errors);
        if (v !== undefined) mode[key] = v;
      }
      return mode;
    });
  }

  /** Put the nodes and modes into `model.modal`. */
  write(model, errors) {
    if (!model.modal || typeof model.modal !== 'object') model.modal = {};
    const positions = readList(this.positions.input.value, 'modal.positions', errors);
    if (positions !== undefined) model.modal.positions = positions;
    const segments = readSegments(this.segments.input.value, errors);
    if (segments.length) model.modal.segments = segments;
    model.modal.modes = this.readModes(errors);
  }

  clearErrors() {
    for (const err of this.container.querySelectorAll('.field-error')) {
      err.hidden = true;
      err.textContent = '';
    }
    for (const it of this.items) {
      it.input.removeAttribute('aria-invalid');
      it.el.classList.remove('invalid');
    }
  }

  /** Show `{field, value, message}` at the input that holds it; false when it is not the editor's. */
  showError(e) {
    const path = String(e.field || '');
    if (!path.startsWith('modal.positions') && !path.startsWith('modal.modes') && !path.startsWith('modal.segments')) return false;
    const within = (p) => path === p || path.startsWith(`${p}[`) || path.startsWith(`${p}.`);
    const it = this.items.filter((x) => within(x.path)).sort((a, b) => b.path.length - a.path.length)[0];
    const j = path.match(/^modal\.modes\[(\d+)\]/)?.[1];
    const err = it ? it.err : j !== undefined && this.modes[Number(j)] ? this.modes[Number(j)].error : this.modesError;
    const at = it ? it.path : j !== undefined ? `modal.modes[${j}]` : 'modal.modes';
    const line = el('span');
    const where = at === path ? '' : `${path}${e.value !== undefined ? ` = ${e.value}` : ''}: `;
    line.textContent = (err.textContent ? ' ' : '') + where + e.message;
    err.append(line);
    err.hidden = false;
    if (it) {
      it.input.setAttribute('aria-invalid', 'true');
      it.el.classList.add('invalid');
    }
    return true;
  }
}

/** Width segments, one `from, to, width` per line, as `modal.segments`; bad lines go to `errors` (`modal.segments[1]`). */
function readSegments(text, errors) {
  const out = [];
  for (const line of String(text ?? '').split(/\r?\n/)) {
    if (!line.trim()) continue;
    const i = out.length;
    const { values, bad } = parseList(line);
    if (bad.length) errors.push({ field: `modal.segments[${i}]`, message: `“${bad[0].text}” ${bad[0].error}` });
    else if (values.length !== 3) errors.push({ field: `modal.segments[${i}]`, message: `“${line.trim()}” must be three numbers: from, to, width [m]` });
    out.push({ from: values[0], to: values[1], width: values[2] });
  }
  return out;
}

const labelled = (text, control) => el('label', { className: 'block' }, `${text} `, control);

function select(id, label, options, value) {
  const s = el('select', { id, 'data-testid': id });
  for (const o of options) s.add(new Option(o, o, o === value, o === value));
  return el('label', {}, `${label} `, s);
}

/** A readable message of a wasm error object ({message, fields}) or an Error. */
function message(e) {
  if (e && Array.isArray(e.fields) && e.fields.length) {
    return e.fields.map((f) => `${f.field}${f.value !== undefined ? ` = ${f.value}` : ''}: ${f.rule}`).join('; ');
  }
  return (e && e.message) || String(e);
}

/**
 * Build the modal panel inside `container` and the modal form's editor in `editorContainer`:
 * `sf` the wasm module (initialised), `engine` the run's worker (for the deck's modes), `form`
 * the model form, `baseModel()` the air, damping, derivatives and wind speeds to give an imported
 * model, `open(model)` loads a model into the form and runs it.
 */
export function setupModal({ sf, engine, form, fields, container, editorContainer, baseModel, open }) {
  let loaded = null;
  const editor = new ModalEditor(editorContainer, fields, {
    onChange: () => form.onChange?.(),
    onLoad: (modal) => loaded?.(modal),
  });
  form.addEditor(editor);
  if (!container) return { editor };
  container.innerHTML = '';
  const h = el('h2', { text: 'Modal model: modes from an FE program' });
  const note = el('p', {
    className: 'muted small',
    text:
      'Node table: first column the coordinate along the deck [m], then MODE:ux … MODE:rz in the FE axes, and optionally a column “width” (the deck width [m] from that node to the next). ' +
      'Commas, or semicolons with decimal commas (a European export). Lines out of order are sorted, and the import says which. ' +
      'Mode table: name, frequency [Hz], generalised mass [kg], optional damping ratio. The axes are chosen once and saved in the model; ' +
      'the modes are loaded into the form (Modal model tab) and run.',
  });
  const csv = el('textarea', { id: 'modal-csv', 'data-testid': 'modal-csv', rows: 6, placeholder: 'x, V1:uy, V1:uz, V1:rx\n0, 0, 0, 0\n812, 0.01, 1.0, 0\n1624, 0, 0, 0' });
  const file = el('input', { type: 'file', id: 'modal-csv-file', 'data-testid': 'modal-csv-file', accept: '.csv,.txt,text/csv,text/plain', className: 'visually-hidden-file' });
  const fileLabel = el('label', { className: 'button', htmlFor: file.id, text: 'Load the node table from a file (CSV)' });
  const props = el('textarea', { id: 'modal-properties', 'data-testid': 'modal-properties', rows: 3, placeholder: 'name, frequency_hz, generalized_mass\nV1, 0.1, 1.8465e7' });
  const width = el('input', { id: 'modal-width', 'data-testid': 'modal-width', placeholder: 'deck width B [m]' });
  const axesRow = el(
    'div',
    { className: 'row' },
    select('modal-along', 'along the deck', AXES, '+x'),
    select('modal-up', 'up', AXES, '+z'),
    select('modal-wind', 'wind blows towards', AXES, '+y'),
    select('modal-rotation', 'rotations', ['right_hand', 'left_hand'], 'right_hand'),
  );
  const importButton = el('button', { type: 'button', id: 'modal-import', 'data-testid': 'modal-import', text: 'Import into the modal form and run' });
  const exportButton = el('button', { type: 'button', id: 'modal-export', 'data-testid': 'modal-export', text: "Export this deck's modes as a modal model and run it" });
  // Problems of the import or the export are shown here, beside the inputs they concern.
  const problem = el('div', { className: 'error', id: 'modal-error', 'data-testid': 'modal-error', role: 'alert', hidden: true });
  const report = (text) => {
    problem.textContent = text;
    problem.hidden = !text;
  };
  // What the last import did (lines moved, span, kinds, open ends, segments): the core's words.
  const done = el('div', { className: 'import-report', id: 'modal-report', 'data-testid': 'modal-report', role: 'status', hidden: true });
  const showReport = (r) => {
    done.replaceChildren();
    done.hidden = !r;
    if (!r) return;
    done.append(el('p', { text: 'The import:' }));
    const ul = el('ul');
    for (const line of r.lines) {
      const attention = /out of order|stop short/.test(line);
      ul.append(el('li', { text: line, className: attention ? 'warning-text' : '' }));
    }
    done.append(ul);
  };
  container.append(
    h,
    note,
    problem,
    labelled('Node table (CSV)', csv),
    fileLabel,
    file,
    labelled('Mode table: name, frequency, generalised mass', props),
    labelled('Deck width B [m]', width),
    axesRow,
    importButton,
    exportButton,
    done,
  );
  const pick = (id) => container.querySelector(`#${id}`);
  // A loaded model's axes (and width) are the next import's: chosen once, saved in the model.
  loaded = (modal) => {
    const a = modal.axes || {};
    for (const [id, key] of [['modal-along', 'along'], ['modal-up', 'up'], ['modal-wind', 'wind_towards'], ['modal-rotation', 'rotation']]) {
      if (typeof a[key] === 'string') pick(id).value = a[key];
    }
    if (typeof modal.width === 'number') width.value = String(modal.width);
  };

  file.addEventListener('change', async () => {
    const f = file.files?.[0];
    if (f) csv.value = await f.text();
    file.value = '';
  });
  importButton.addEventListener('click', () => {
    try {
      const mapping = {
        along: pick('modal-along').value,
        up: pick('modal-up').value,
        wind_towards: pick('modal-wind').value,
        rotation: pick('modal-rotation').value,
      };
      const bad = [];
      const w = readNumber(width.value, { quantity: fields.quantity('modal.width'), optional: fields.optional('modal.width') }, 'modal.width', bad);
      if (bad.length) throw new Error(`${bad[0].field}: ${bad[0].message}`);
      const { model: modal, report: what } = JSON.parse(sf.importModalCsv(csv.value, JSON.stringify(parseProperties(props.value, fields)), JSON.stringify(mapping), w));
      report('');
      showReport(what);
      open({ ...baseModel(), modal });
    } catch (e) {
      showReport(null);
      report(`Modal import: ${message(e)}`);
    }
  });
  exportButton.addEventListener('click', async () => {
    document.body.dataset.modalExport = 'running';
    try {
      const text = await engine.call('modalModel', [JSON.stringify(form.toModel().model), 0]);
      document.body.dataset.modalExport = 'done';
      report('');
      open(JSON.parse(text));
    } catch (e) {
      document.body.dataset.modalExport = 'error';
      if (!e.cancelled) report(`Modal export: ${message(e)}`);
    }
  });
  return { editor, importButton, exportButton };
}
