// The cross-section editor (issue 15): a deck made of plates instead of the flat plate, as tables
// of nodes [x, z], plates (from, to, thickness, material, strips), line masses and materials
// (with the orthotropic fields), the loaded node, the diaphragms and the bearing nodes of the
// supports; a drawing of the section that follows every keystroke, and the section's properties
// under it, computed by the engine (wasm `sectionProperties`, the run's own code). It is an editor
// of the model form (form.addEditor): it reads its paths out of a loaded model and writes them back.
//
// Units, defaults, whole-number fields and placeholders come from the engine's field table
// (src/fields.rs through `fields()`); the rules are the engine's: its errors, named by JSON path
// (`deck.cross_section.plates[2].to`), are shown at the input of that path.
import { showNumber, readInput } from '../form.js';
import { displayUnit } from '../fields.js';
import { el, fmt } from '../dom.js';
import { unitHint, parseInteger, parseNumber } from '../numbers.js';
import { drawSection } from './drawing.js';

const CS = 'deck.cross_section';
/** The flat plate's inputs, which a deck made of plates does not have (its plates give them). */
const PLATE_ONLY = ['deck.width', 'deck.thickness', 'deck.young_modulus', 'deck.poisson_ratio', 'deck.density', 'mesh.strips'];
const DIAPHRAGMS = [
  ['supports', 'At every support (default)'],
  ['none', 'None (the section distorts)'],
  ['continuous', 'Continuous (the section keeps its shape)'],
  ['list', 'At positions y…'],
];
/** What the properties list shows: [key, label, unit, component of a point]. */
const PROPERTIES = [
  ['area', 'Area A', 'm2'],
  ['mass', 'Mass m', 'kg/m'],
  ['mass_moment', 'Mass moment I_m (about the mass centre)', 'kg m2/m'],
  ['centroid', 'Centroid x_c, z_c', 'm'],
  ['mass_centre', 'Mass centre', 'm'],
  ['shear_centre', 'Shear centre', 'm'],
  ['second_moment_vertical', 'Second moment I_v (vertical bending)', 'm4'],
  ['second_moment_lateral', 'Second moment I_l (lateral bending)', 'm4'],
  ['torsion_constant', 'Torsion constant J', 'm4'],
  ['warping_constant', 'Warping constant I_w', 'm6'],
];

const text = (v) => (typeof v === 'string' ? v : '');
const slug = (path) => path.replace(/[^a-zA-Z0-9]+/g, '-').replace(/-$/, '');

export class SectionEditor {
  /** `container`: the element to build in; `form`: the ModelForm; `fields`: its FieldTable; `sf`: the wasm glue. */
  constructor({ container, form, fields, sf }) {
    this.form = form;
    this.fields = fields;
    this.sf = sf;
    this.kind = 'deck';
    this.mode = 'plate';
    this.summary = null;
    this.drawn = null;
    this.version = 0;
    this.build(container);
    form.addEditor(this);
    this.setMode('plate');
  }

  // ---------------------------------------------------------------- building

  /** Column meta from the engine's field table (`tpl` a template path) or for a coordinate. */
  meta(tpl, label) {
    const f = this.fields.get(tpl);
    if (!f) return { label, unit: 'm', quantity: this.fields.quantity('deck.span'), integer: false, optional: false, placeholder: '' };
    return { label, tpl, unit: displayUnit(f.unit), quantity: f.quantity, integer: f.integer, optional: this.fields.optional(tpl), placeholder: this.fields.placeholder(tpl) };
  }

  build(root) {
    this.root = root;
    const kind = el('select', { id: 'deck-kind', 'data-testid': 'deck-kind' });
    kind.add(new Option('A flat plate', 'plate'));
    kind.add(new Option('Plates: a cross-section', 'section'));
    kind.addEventListener('change', () => this.switchTo(kind.value));
    this.kindSelect = kind;
    this.body = el('div', { className: 'section-body' });
    root.append(el('div', { className: 'field' }, el('label', { htmlFor: 'deck-kind', text: 'The deck is' }), el('div', { className: 'control' }, kind)), this.body);

    this.canvas = el('canvas', { id: 'section-drawing', 'data-testid': 'section-drawing', role: 'img', 'aria-label': 'The cross-section as entered' });
    this.canvas.className = 'section-drawing';
    this.props = el('dl', { className: 'section-props', 'data-testid': 'section-properties' });
    this.propsNote = el('p', { className: 'muted small', 'data-testid': 'section-properties-note' });
    this.generalErrors = el('p', { className: 'field-error', 'data-testid': 'section-errors', hidden: true });
    // Each deck segment's properties beside the base section's (issue 24).
    this.segmentProps = el('details', { className: 'table-wrap section-block-wide', 'data-testid': 'section-segment-properties', hidden: true });

    const C = (tpl, label) => this.meta(tpl, label);
    this.nodes = this.table('nodes', 'Nodes [x, z]: x across from the windward edge, z up', [C(null, 'x'), C(null, 'z')], (i, c) => `${CS}.nodes[${i}][${c}]`, 'Add node');
    this.plates = this.table(
      'plates',
      'Plates',
      [C(`${CS}.plates.from`, 'from'), C(`${CS}.plates.to`, 'to'), C(`${CS}.plates.thickness`, 't'), { label: 'material', key: 'material', text: true }, C(`${CS}.plates.strips`, 'strips')],
      (i, c, cols) => `${CS}.plates[${i}].${cols[c].key ?? cols[c].tpl.split('.').pop()}`,
      'Add plate',
    );
    this.masses = this.table(
      'line_masses',
      'Line masses (surfacing, barriers)',
      [C(`${CS}.line_masses.node`, 'node'), C(`${CS}.line_masses.mass`, 'm'), C(`${CS}.line_masses.mass_moment`, 'J')],
      (i, c, cols) => `${CS}.line_masses[${i}].${cols[c].tpl.split('.').pop()}`,
      'Add line mass',
    );
    const M = (k, label) => C(`deck.materials.*.${k}`, label);
    this.materialCols = [{ label: 'name', key: 'name', text: true }, M('young_modulus', 'E'), M('poisson_ratio', 'ν'), M('density', 'ρ'), M('young_modulus_across', 'E_x'), M('shear_modulus', 'G')];
    this.materials = this.table('materials', 'Materials (E along the span; E_x across and G make a plate orthotropic)', this.materialCols, (i, c, cols, row) => {
      const name = row.cells[0].value.trim();
      return c === 0 ? `deck.materials.${name}` : `deck.materials.${name}.${cols[c].tpl.split('.').pop()}`;
    }, 'Add material');
    // (six columns: the whole width of the editor, where the other tables sit side by side)
    this.materials.el.classList.add('section-block-wide');
    this.plates.el.classList.add('section-block-wide');

    // Not named `loaded_line`: the form's fields are named by their paths, and this is no form field.
    this.loaded = el('select', { id: 'section-loaded', name: 'section-loaded-node', 'data-testid': 'section-loaded' });
    this.diaphragms = el('select', { id: 'section-diaphragms', name: 'deck.diaphragms', 'data-testid': 'section-diaphragms' });
    for (const [v, t] of DIAPHRAGMS) this.diaphragms.add(new Option(t, v));
    this.diaphragmList = el('input', { type: 'text', name: 'deck.diaphragms[]', placeholder: 'y [m], e.g. 0, 150, 300', hidden: true });
    this.diaphragmList.setAttribute('aria-label', 'Diaphragm positions y [m]');
    this.diaphragms.addEventListener('change', () => (this.diaphragmList.hidden = this.diaphragms.value !== 'list'));
    this.bearings = ['start', 'end'].map((end) => {
      const input = el('input', { type: 'text', id: `section-bearings-${end}`, name: `section-bearings-${end}`, 'data-testid': `section-bearings-${end}`, placeholder: 'all nodes (a diaphragm)' });
      return { end, input };
    });
    const row = (label, id, ...controls) => el('div', { className: 'field' }, el('label', { htmlFor: id, text: label }), el('div', { className: 'control' }, ...controls));
    this.body.append(
      el('figure', { className: 'section-figure' }, this.canvas, el('figcaption', {}, this.propsNote, this.props)),
      this.segmentProps,
      this.generalErrors,
      this.nodes.el,
      // (beside the nodes on a wide workspace: the short table and the single inputs)
      el(
        'div',
        { className: 'section-side' },
        this.masses.el,
        row('Loaded node (reference axis of the forces)', 'section-loaded', this.loaded),
        row('Diaphragms', 'section-diaphragms', this.diaphragms),
        this.diaphragmList,
        row('Bearing nodes at y = 0', 'section-bearings-start', this.bearings[0].input),
        row('Bearing nodes at y = L', 'section-bearings-end', this.bearings[1].input),
      ),
      this.plates.el,
      this.materials.el,
    );
    this.errorsEl = new Map();
    root.addEventListener('input', () => this.refresh());
    root.addEventListener('change', () => this.refresh());
  }

  /** A table of numeric (or text) cells: {el, add(values), rows, clear()}. `pathOf(i, c, cols, row)` names cell c of row i. */
  table(key, caption, cols, pathOf, addLabel) {
    const tbody = el('tbody');
    const head = el('tr', {}, el('th', { scope: 'col', text: '#' }), ...cols.map((c) => el('th', { scope: 'col', text: c.unit && c.unit !== '–' ? `${c.label} [${c.unit}]` : c.label })), el('th', { scope: 'col', text: '' }));
    const t = el('table', { className: 'section-table', 'data-testid': `section-${key.replace(/_/g, '-')}` }, el('caption', { text: caption }), el('thead', {}, head), tbody);
    const errors = el('div', { className: 'field-error', hidden: true });
    const spec = { key, cols, pathOf, rows: [], tbody, errors };
    const add = el('button', { type: 'button', text: addLabel, 'data-testid': `section-add-${key.replace(/_/g, '-')}` });
    add.addEventListener('click', () => {
      this.addRow(spec, []);
      this.refresh();
      this.form.onChange?.();
    });
    spec.el = el('div', { className: 'table-wrap section-part' }, t, errors, add);
    return spec;
  }

  addRow(spec, values) {
    const tr = el('tr');
    const label = el('th', { scope: 'row' });
    const cells = spec.cols.map((c, k) => {
      const input = el('input', { type: 'text', autocomplete: 'off', spellcheck: false, size: c.text ? 6 : 7 });
      input.inputMode = c.text ? 'text' : c.integer ? 'numeric' : 'decimal';
      if (c.placeholder) input.placeholder = c.placeholder.replace(/^default:? /, '');
      const hint = c.quantity ? unitHint(c.quantity) : '';
      if (hint) input.title = hint;
      const v = values[k];
      if (c.text) input.value = text(v);
      else showNumber(input, v);
      return input;
    });
    const remove = el('button', { type: 'button', text: '×', className: 'small-button' });
    const row = { tr, cells, label };
    remove.addEventListener('click', () => {
      spec.rows.splice(spec.rows.indexOf(row), 1);
      tr.remove();
      this.renumber(spec);
      this.refresh();
      this.form.onChange?.();
    });
    tr.append(label, ...cells.map((c) => el('td', {}, c)), el('td', {}, remove));
    spec.tbody.append(tr);
    spec.rows.push(row);
    this.renumber(spec);
    return row;
  }

  /** Row numbers and the cells' names (their JSON paths) after rows or material names change. */
  renumber(spec) {
    spec.rows.forEach((row, i) => {
      row.label.textContent = String(i);
      row.cells.forEach((input, c) => {
        input.name = spec.pathOf(i, c, spec.cols, row);
        input.setAttribute('aria-label', `${spec.key.replace(/_/g, ' ')} ${i}: ${spec.cols[c].label}`);
        input.dataset.testid = slug(input.name);
      });
    });
  }

  setRows(spec, list) {
    spec.rows = [];
    spec.tbody.replaceChildren();
    for (const values of list) this.addRow(spec, values);
  }

  // ---------------------------------------------------------------- the form part

  setMode(mode) {
    this.mode = mode;
    this.kindSelect.value = mode;
    this.body.hidden = mode !== 'section';
    for (const path of PLATE_ONLY) {
      const f = this.form.form.querySelector(`.field[data-path="${path}"]`);
      if (f) f.hidden = mode === 'section';
    }
  }

  /**
   * The user switched the deck's kind: a new cross-section starts as the flat plate written as
   * plates, its strips split between two plates meeting at mid-width (for an even count; the
   * engine's default loaded node is then the plate's middle nodal line), so it runs as the plate.
   */
  switchTo(mode) {
    if (mode === 'section' && this.nodes.rows.length === 0) {
      const read = (path) => {
        const input = this.form.form.querySelector(`[name="${path}"]`);
        const v = input ? readInput(input, { integer: this.fields.get(path)?.integer, quantity: this.fields.quantity(path), optional: true }, path, []) : undefined;
        return v ?? this.fields.defaultValue(path) ?? undefined;
      };
      const [B, t, E, nu, rho, strips] = PLATE_ONLY.map(read);
      if (strips > 1) {
        const a = Math.ceil(strips / 2);
        this.setRows(this.nodes, [[0, 0], [B === undefined ? undefined : (B * a) / strips, 0], [B, 0]]);
        this.setRows(this.plates, [[0, 1, t, 'deck', a], [1, 2, t, 'deck', strips - a]]);
      } else {
        this.setRows(this.nodes, [[0, 0], [B, 0]]);
        this.setRows(this.plates, [[0, 1, t, 'deck', 1]]);
      }
      this.setRows(this.materials, [['deck', E, nu, rho]]);
    }
    this.setMode(mode);
    this.refresh();
    this.form.onChange?.();
  }

  hides(path) {
    return this.mode === 'section' && PLATE_ONLY.includes(path);
  }

  /** Take the cross-section's paths out of a model being loaded. */
  load(m) {
    const deck = m.deck && typeof m.deck === 'object' ? m.deck : null;
    const cs = deck?.cross_section;
    // Bearing nodes of the end supports (the form's support fields show the support itself).
    for (const b of this.bearings) {
      const s = m.supports?.[b.end];
      b.input.value = s && typeof s === 'object' && Array.isArray(s.nodes) ? s.nodes.join(', ') : '';
    }
    if (!cs || typeof cs !== 'object') {
      this.setRows(this.nodes, []);
      this.setRows(this.plates, []);
      this.setRows(this.masses, []);
      this.setRows(this.materials, []);
      this.setMode('plate');
      return;
    }
    this.setRows(this.nodes, Array.isArray(cs.nodes) ? cs.nodes.map((p) => (Array.isArray(p) ? p : [])) : []);
    this.setRows(this.plates, (cs.plates || []).map((p) => [p.from, p.to, p.thickness, p.material, p.strips]));
    this.setRows(this.masses, (cs.line_masses || []).map((l) => [l.node, l.mass, l.mass_moment]));
    const mats = deck.materials && typeof deck.materials === 'object' ? deck.materials : {};
    this.setRows(this.materials, Object.entries(mats).map(([name, v]) => [name, ...this.materialCols.slice(1).map((c) => v?.[c.tpl.split('.').pop()])]));
    const d = deck.diaphragms;
    this.diaphragms.value = Array.isArray(d) ? 'list' : DIAPHRAGMS.some(([v]) => v === d) ? d : 'supports';
    this.diaphragmList.value = Array.isArray(d) ? d.join(', ') : '';
    this.diaphragmList.hidden = !Array.isArray(d);
    this.loadedValue = Number.isInteger(m.loaded_line) ? m.loaded_line : null;
    delete deck.cross_section;
    delete deck.materials;
    delete deck.diaphragms;
    delete m.loaded_line;
    this.setMode('section');
    // After the form has filled its own fields from the same model.
    queueMicrotask(() => this.refresh());
  }

  /** Write the cross-section into `model`, the problems of the inputs themselves into `errors`. */
  write(model, errors) {
    for (const b of this.bearings) {
      const list = this.intList(b.input, `supports.${b.end}.nodes`, errors);
      if (!list) continue;
      model.supports ??= {};
      const s = model.supports[b.end] ?? 'simply_supported';
      model.supports[b.end] = typeof s === 'string' ? { support: s, nodes: list } : { ...s, nodes: list };
    }
    if (this.mode !== 'section') return;
    model.deck ??= {};
    const cell = (row, c, col, path) => (col.text ? row.cells[c].value.trim() : readInput(row.cells[c], col, path, errors));
    const rows = (spec) => spec.rows.map((row, i) => spec.cols.map((col, c) => cell(row, c, col, spec.pathOf(i, c, spec.cols, row))));
    const cs = { nodes: rows(this.nodes).map(([x, z]) => [x ?? null, z ?? null]) };
    cs.plates = rows(this.plates).map(([from, to, thickness, material, strips]) => {
      const p = { from, to, thickness, material };
      if (strips !== undefined) p.strips = strips;
      return p;
    });
    const masses = rows(this.masses).map(([node, mass, mass_moment]) => (mass_moment === undefined ? { node, mass } : { node, mass, mass_moment }));
    if (masses.length) cs.line_masses = masses;
    model.deck.cross_section = cs;
    const materials = {};
    for (const [name, ...values] of rows(this.materials)) {
      const m = {};
      this.materialCols.slice(1).forEach((c, k) => values[k] !== undefined && (m[c.tpl.split('.').pop()] = values[k]));
      materials[name] = m;
    }
    model.deck.materials = materials;
    if (this.diaphragms.value === 'list') {
      const ys = this.numberList(this.diaphragmList, 'deck.diaphragms', errors);
      model.deck.diaphragms = ys ?? [];
    } else if (this.diaphragms.value !== 'supports') model.deck.diaphragms = this.diaphragms.value;
    if (this.loaded.value !== '') model.loaded_line = Number(this.loaded.value);
  }

  intList(input, path, errors) {
    const items = input.value.split(/[\s,;]+/).filter(Boolean);
    if (!items.length) return null;
    const out = [];
    for (const s of items) {
      const r = parseInteger(s);
      if (r.value === undefined) {
        errors.push({ field: path, message: `“${s}” is not a node number` });
        return null;
      }
      out.push(r.value);
    }
    return out;
  }

  numberList(input, path, errors) {
    const quantity = this.fields.quantity('deck.span');
    const out = [];
    for (const s of input.value.split(/[;\s]+|,\s+/).filter(Boolean)) {
      const r = parseNumber(s, quantity);
      if (r.value === undefined) {
        errors.push({ field: path, message: `“${s}” ${r.error || 'is not a number'}` });
        return null;
      }
      out.push(r.value);
    }
    return out;
  }

  // ---------------------------------------------------------------- errors

  inputs() {
    return [...this.root.querySelectorAll('input[name], select[name]')];
  }

  clearErrors() {
    for (const i of this.inputs()) i.removeAttribute('aria-invalid');
    for (const e of this.root.querySelectorAll('.field-error')) {
      e.replaceChildren();
      e.hidden = true;
    }
  }

  /** Show `e` ({field, value?, message}) at the input of its path or of the nearest enclosing one; false when it is not the editor's. */
  showError(e) {
    if (this.mode !== 'section' && !/^supports\.(start|end)\.nodes/.test(e.field)) return false;
    const inputs = this.inputs();
    let p = String(e.field || '');
    let input = null;
    while (p && !input) {
      // The input of the path, or of a row's first cell (`nodes[4]`: its x).
      input = inputs.find((i) => i.name === p) || (p.endsWith(']') ? inputs.find((i) => i.name.startsWith(p + '[') || i.name.startsWith(p + '.')) : null) || null;
      if (input) break;
      const cut = Math.max(p.lastIndexOf('.'), p.lastIndexOf('['));
      if (cut <= 0) break;
      p = p.slice(0, cut);
    }
    const bearing = this.bearings.find((b) => e.field.startsWith(`supports.${b.end}.nodes`));
    if (bearing) input = bearing.input;
    if (e.field === 'loaded_line' && this.mode === 'section') input = this.loaded;
    const mine = input || e.field.startsWith(CS) || e.field.startsWith('deck.materials') || e.field.startsWith('deck.diaphragms') || (this.mode === 'section' && e.field === 'loaded_line');
    if (!mine) return false;
    const where = input?.closest('.section-part')?.querySelector(':scope > .field-error') || this.generalErrors;
    if (input) input.setAttribute('aria-invalid', 'true');
    const line = el('span', { className: 'section-error', 'data-error-for': e.field, text: `${e.field}${e.value !== undefined ? ` = ${e.value}` : ''}: ${e.message}` });
    if (where.childNodes.length) where.append(el('br'));
    where.append(line);
    where.hidden = false;
    return true;
  }

  // ---------------------------------------------------------------- drawing and properties

  /** Redraw the section from the inputs and ask the engine for its properties (and problems). */
  refresh() {
    if (this.mode !== 'section') return;
    // A material's cells are named after its (possibly just edited) name.
    this.renumber(this.materials);
    this.updateLoadedChoices();
    const { model, errors } = this.form.toModel();
    this.clearErrors();
    let summary = null;
    let engineErrors = [];
    if (!errors.length) {
      try {
        summary = this.sf.sectionProperties(JSON.stringify(model));
      } catch (e) {
        engineErrors = e?.kind === 'invalid' && Array.isArray(e.fields) ? e.fields.map((f) => ({ field: f.field, value: f.value, message: f.rule })) : [];
        if (!engineErrors.length) this.propsNote.textContent = e?.message || String(e);
      }
    }
    // Problems of the editor's inputs at those inputs; the rest of the model's listed above the tables.
    const elsewhere = [...errors, ...engineErrors].filter((e) => !this.showError(e));
    if (elsewhere.length) {
      this.generalErrors.append(`Elsewhere in the model: ${elsewhere.map((e) => `${e.field}: ${e.message}`).join('; ')}`);
      this.generalErrors.hidden = false;
    }
    this.summary = summary;
    this.loaded.options[0].textContent = summary ? `default: node ${summary.loaded_node}` : 'default';
    this.showProperties(summary, errors.length + engineErrors.length);
    const cs = model.deck?.cross_section || { nodes: [], plates: [] };
    const nodes = cs.nodes.map((p) => (Number.isFinite(p?.[0]) && Number.isFinite(p?.[1]) ? p : null));
    const loaded = model.loaded_line ?? summary?.loaded_node ?? null;
    const bearings = ['start', 'end'].map((end) => {
      const s = model.supports?.[end];
      const listed = s && typeof s === 'object' && Array.isArray(s.nodes);
      return { label: `bearings at y = ${end === 'start' ? '0' : 'L'}: ${listed ? `nodes ${s.nodes.join(', ')}` : 'all nodes'}`, nodes: listed ? s.nodes : nodes.map((_, i) => i) };
    });
    this.drawn = drawSection(this.canvas, { nodes, plates: cs.plates, loaded, bearings });
    this.version++;
    this.root.dataset.drawn = String(this.version);
  }

  /** One choice per node and the default (labelled once the engine has named it). */
  updateLoadedChoices() {
    const keep = this.loadedValue ?? (this.loaded.value === '' ? null : Number(this.loaded.value));
    this.loadedValue = null;
    this.loaded.replaceChildren(new Option('default', ''));
    this.nodes.rows.forEach((_, i) => this.loaded.add(new Option(`node ${i}`, String(i))));
    if (keep != null && keep < this.nodes.rows.length) this.loaded.value = String(keep);
    else if (keep != null) {
      // A loaded node the table does not have (yet): kept, so the engine names the problem.
      this.loaded.add(new Option(`node ${keep} (no such node)`, String(keep)));
      this.loaded.value = String(keep);
    }
  }

  showProperties(summary, problems) {
    this.props.replaceChildren();
    if (!summary) {
      if (problems) this.propsNote.textContent = 'The properties appear once the model is valid (the problems are shown below).';
      this.root.dataset.properties = 'none';
      return;
    }
    this.propsNote.textContent = 'Section properties from the strips (thin-walled; geometric, not weighted by the moduli):';
    const p = summary.properties;
    for (const [key, label, unit] of PROPERTIES) {
      const v = p[key];
      const dd = el('dd', { 'data-testid': `section-prop-${key.replace(/_/g, '-')}` });
      if (Array.isArray(v)) {
        dd.textContent = `${fmt(v[0], 5)}, ${fmt(v[1], 5)} ${displayUnit(unit)}`;
        dd.dataset.value = JSON.stringify(v);
      } else {
        dd.textContent = `${fmt(v, 5)} ${displayUnit(unit)}`;
        dd.dataset.value = String(v);
      }
      this.props.append(el('dt', { text: label }), dd);
    }
    this.root.dataset.properties = 'shown';
    this.showSegmentProperties(summary);
  }

  /** The base section's and each segment's main properties, one row each. */
  showSegmentProperties(summary) {
    const list = summary?.segments ?? [];
    this.segmentProps.replaceChildren();
    this.segmentProps.hidden = list.length === 0;
    if (!list.length) return;
    const keys = ['area', 'mass', 'mass_moment', 'second_moment_vertical', 'second_moment_lateral', 'torsion_constant'];
    const cols = keys.map((k) => PROPERTIES.find(([key]) => key === k));
    const head = el('tr', {}, el('th', { scope: 'col', text: 'Section' }), ...cols.map(([, label, unit]) => el('th', { scope: 'col', text: `${label.split(' (')[0]} [${displayUnit(unit)}]` })));
    const where = (s) => (s.range ? `y = ${fmt(s.range[0], 5)} to ${fmt(s.range[1], 5)} m` : s.spans ? `spans ${s.spans.map((i) => i + 1).join(', ')}` : '');
    const row = (name, p, i) =>
      el(
        'tr',
        { 'data-testid': `section-segment-${i}` },
        el('th', { scope: 'row', text: name }),
        ...keys.map((k) => el('td', { text: fmt(p[k], 5), 'data-value': String(p[k]) })),
      );
    const rows = [row('base section (outside the segments)', summary.properties, 'base'), ...list.map((s, i) => row(`${s.name ?? `segment ${i}`}${where(s) ? ` (${where(s)})` : ''}`, s.properties, i))];
    this.segmentProps.append(
      el('summary', { text: `Section properties per deck segment (the base section and ${list.length} segment${list.length === 1 ? '' : 's'})` }),
      el('table', { className: 'segment-props' }, el('thead', {}, head), el('tbody', {}, ...rows)),
    );
  }
}
