// A deck given by its beam properties (issue 22, `deck.beam`): mass, mass moment, the two second
// moments and the torsion constant with a material's E and ν, as a third kind of deck beside the
// flat plate and the plates of a cross-section. The engine builds the equivalent single-cell box
// (src/structure/section/beam.rs); this editor shows it drawn, with its properties beside the
// ones asked for and what it could not match (wasm `sectionProperties` -> `built_section`,
// `beams`). It is an editor of the model form (form.addEditor) and adds its kind to the section
// editor's "The deck is" choice. Segments' own beams (`deck.segments[k].beam`) are kept as loaded.
//
// Units, placeholders and rules come from the engine's field table (src/fields.rs, `deck.beam.*`);
// its errors, named by JSON path, are shown at the input of that path.
import { showNumber, readInput } from '../form.js';
import { displayUnit } from '../fields.js';
import { el, fmt } from '../dom.js';
import { unitHint } from '../numbers.js';
import { drawSection } from './drawing.js';

const BEAM = 'deck.beam';
/** The beam's numbers: [field, label]. */
const NUMBERS = [
  ['mass', 'Mass m'],
  ['mass_moment', 'Mass moment I_m (about the mass centre)'],
  ['inertia_vertical', 'Second moment I_v (vertical bending)'],
  ['inertia_lateral', 'Second moment I_l (lateral bending)'],
  ['torsion_constant', 'Torsion constant J (Saint-Venant)'],
];
/** The flat plate's inputs a beam deck does not have (the width it keeps). */
const PLATE_ONLY = ['deck.thickness', 'deck.young_modulus', 'deck.poisson_ratio', 'deck.density', 'mesh.strips'];
const SOFT_WALLS = [
  ['bottom_flange', 'The bottom flange (default)'],
  ['flanges', 'Both flanges (they also soften the lateral shear)'],
];

export class BeamDeckEditor {
  /** `container`: where to build; `form`: the ModelForm; `fields`: its FieldTable; `sf`: the wasm glue; `sectionEditor`: the deck-kind choice's owner. */
  constructor({ container, form, fields, sf, sectionEditor }) {
    this.kind = 'deck';
    this.form = form;
    this.fields = fields;
    this.sf = sf;
    this.sectionEditor = sectionEditor;
    this.active = false;
    this.density = undefined;
    this.version = 0;
    this.build(container);
    form.addEditor(this);
    const select = sectionEditor.kindSelect;
    select.add(new Option('Beam properties (the box is built)', 'beam'));
    select.addEventListener('change', () => this.switchTo(select.value === 'beam'));
  }

  build(root) {
    this.root = root;
    root.classList.add('beam-deck');
    root.dataset.testid = 'beam-deck';
    const input = (path, label, { text = false, unit = '' } = {}) => {
      const id = `beam-${path.split('.').pop().replace(/_/g, '-')}`;
      const box = el('input', { id, name: path, 'data-testid': id, autocomplete: 'off' });
      if (!text) {
        box.inputMode = 'decimal';
        box.placeholder = this.fields.placeholder(path) ?? '';
        box.title = unitHint(this.fields.quantity(path)) ?? '';
      }
      const error = el('div', { className: 'field-error', hidden: true });
      const row = el('div', { className: 'field' }, el('label', { htmlFor: id, text: label }), el('div', { className: 'control' }, box, unit ? el('span', { className: 'unit', id: `f-${path.replace(/[^a-zA-Z0-9_]/g, '-')}-unit`, text: unit }) : ''), error);
      return { box, error, row, path };
    };
    this.material = input(`${BEAM}.material`, 'Material (in deck.materials)', { text: true });
    this.modulus = input('deck.materials.*.young_modulus', "Its Young's modulus E", { unit: this.fields.unit('deck.materials.*.young_modulus') });
    this.poisson = input('deck.materials.*.poisson_ratio', "Its Poisson's ratio ν", { unit: '–' });
    this.numbers = NUMBERS.map(([name, label]) => input(`${BEAM}.${name}`, label, { unit: this.fields.unit(`${BEAM}.${name}`) }));
    const soft = el('select', { id: 'beam-soft-wall', 'data-testid': 'beam-soft-wall' });
    for (const [v, t] of SOFT_WALLS) soft.add(new Option(t, v));
    this.soft = soft;
    const softRow = el('div', { className: 'field' }, el('label', { htmlFor: 'beam-soft-wall', text: 'The wall whose shear gives J' }), el('div', { className: 'control' }, soft));
    this.canvas = el('canvas', { id: 'beam-drawing', 'data-testid': 'beam-drawing', role: 'img', 'aria-label': 'The box built from the beam properties' });
    this.canvas.className = 'section-drawing';
    this.table = el('table', { className: 'beam-built', 'data-testid': 'beam-built' });
    this.notes = el('ul', { className: 'beam-notes', 'data-testid': 'beam-notes' });
    this.general = el('p', { className: 'field-error', hidden: true });
    root.append(
      el('p', { className: 'hint', text: 'The engine builds a single-cell box with these properties: flanges and depth from the two inertias, shear-stiff webs, the soft wall’s shear from J (Bredt), the mass on the walls and the rest of the mass moment at the corners.' }),
      this.material.row,
      this.modulus.row,
      this.poisson.row,
      ...this.numbers.map((n) => n.row),
      softRow,
      this.general,
      this.canvas,
      this.table,
      // Folded: the built box's walls and what it could not match (the Deck part stays within two screens).
      el('details', { className: 'beam-notes-box' }, el('summary', { text: 'The built box, and what it could not match' }), this.notes),
    );
    root.hidden = true;
    root.addEventListener('input', () => this.refresh());
    root.addEventListener('change', () => this.refresh());
  }

  /** Show or hide the beam's inputs and the plate's, as the deck's kind says. */
  setActive(on) {
    this.active = on;
    this.root.hidden = !on;
    if (!on) return;
    // The section editor's mode first: it shows the plate's inputs for any mode but its own.
    this.sectionEditor.setMode('beam');
    for (const path of PLATE_ONLY) {
      const f = this.form.form.querySelector(`.field[data-path="${path}"]`);
      if (f) f.hidden = true;
    }
  }

  /** The user chose the deck's kind: a new beam deck takes the plate's E, ν and ρ for its material. */
  switchTo(on) {
    if (on && !this.material.box.value.trim()) {
      const read = (path) => {
        const box = this.form.form.querySelector(`[name="${path}"]`);
        return box ? readInput(box, { quantity: this.fields.quantity(path), optional: true }, path, []) : undefined;
      };
      this.material.box.value = 'deck';
      showNumber(this.modulus.box, read('deck.young_modulus'));
      showNumber(this.poisson.box, read('deck.poisson_ratio'));
      this.density = read('deck.density');
    }
    this.setActive(on);
    this.refresh();
    this.form.onChange?.();
  }

  hides(path) {
    return this.active && PLATE_ONLY.includes(path);
  }

  /** Take `deck.beam` (and its material's E and ν) out of a model being loaded. */
  load(m) {
    const deck = m.deck && typeof m.deck === 'object' ? m.deck : null;
    const beam = deck?.beam;
    if (!beam || typeof beam !== 'object') {
      this.setActive(false);
      return;
    }
    this.material.box.value = typeof beam.material === 'string' ? beam.material : '';
    const mat = deck.materials?.[beam.material];
    showNumber(this.modulus.box, mat?.young_modulus);
    showNumber(this.poisson.box, mat?.poisson_ratio);
    this.density = mat?.density;
    for (const n of this.numbers) showNumber(n.box, beam[n.path.split('.').pop()]);
    this.soft.value = SOFT_WALLS.some(([v]) => v === beam.soft_wall) ? beam.soft_wall : 'bottom_flange';
    delete deck.beam;
    this.setActive(true);
    queueMicrotask(() => this.refresh());
  }

  /** Write `deck.beam` and its material's E and ν into `model`; the inputs' own problems into `errors`. */
  write(model, errors) {
    if (!this.active) return;
    model.deck ??= {};
    const name = this.material.box.value.trim();
    const beam = { material: name };
    for (const n of this.numbers) {
      const v = readInput(n.box, { quantity: this.fields.quantity(n.path), optional: false }, n.path, errors);
      if (v !== undefined) beam[n.path.split('.').pop()] = v;
    }
    if (this.soft.value !== 'bottom_flange') beam.soft_wall = this.soft.value;
    model.deck.beam = beam;
    if (!name) return;
    const path = `deck.materials.${name}`;
    const E = readInput(this.modulus.box, { quantity: this.fields.quantity('deck.materials.*.young_modulus') }, `${path}.young_modulus`, errors);
    const nu = readInput(this.poisson.box, { quantity: this.fields.quantity('deck.materials.*.poisson_ratio') }, `${path}.poisson_ratio`, errors);
    model.deck.materials ??= {};
    const mat = { ...(model.deck.materials[name] ?? {}) };
    if (E !== undefined) mat.young_modulus = E;
    if (nu !== undefined) mat.poisson_ratio = nu;
    if (mat.density === undefined && this.density !== undefined) mat.density = this.density;
    model.deck.materials[name] = mat;
  }

  inputFor(field) {
    const all = [this.material, ...this.numbers];
    const hit = all.find((x) => x.path === field);
    if (hit) return hit;
    const name = this.material.box.value.trim();
    if (field === `deck.materials.${name}.young_modulus`) return this.modulus;
    if (field === `deck.materials.${name}.poisson_ratio`) return this.poisson;
    return null;
  }

  showError(e) {
    if (!this.active) return false;
    const at = this.inputFor(e.field);
    if (!at) return false;
    at.box.setAttribute('aria-invalid', 'true');
    at.error.textContent = `${e.value !== undefined ? `${e.value}: ` : ''}${e.message}`;
    at.error.hidden = false;
    return true;
  }

  clearErrors() {
    for (const x of [this.material, this.modulus, this.poisson, ...this.numbers]) {
      x.box.removeAttribute('aria-invalid');
      x.error.hidden = true;
      x.error.textContent = '';
    }
    this.general.hidden = true;
    this.general.textContent = '';
  }

  /** Ask the engine for the built box and draw it, its properties beside the requested ones. */
  refresh() {
    if (!this.active) return;
    const { model, errors } = this.form.toModel();
    this.clearErrors();
    let summary = null;
    let problems = errors;
    if (!errors.length) {
      try {
        summary = this.sf.sectionProperties(JSON.stringify(model));
      } catch (e) {
        problems = e?.kind === 'invalid' && Array.isArray(e.fields) ? e.fields.map((f) => ({ field: f.field, value: f.value, message: f.rule })) : [{ field: 'deck.beam', message: e?.message || String(e) }];
      }
    }
    const elsewhere = problems.filter((p) => !this.showError(p));
    if (elsewhere.length) {
      this.general.textContent = `Elsewhere in the model: ${elsewhere.map((p) => `${p.field}: ${p.message}`).join('; ')}`;
      this.general.hidden = false;
    }
    this.show(summary);
    this.version++;
    this.root.dataset.drawn = String(this.version);
  }

  show(summary) {
    const built = summary?.built_section;
    const b = summary?.beams?.find((x) => x.path === BEAM);
    this.table.replaceChildren();
    this.notes.replaceChildren();
    this.root.dataset.built = built && b ? 'shown' : 'none';
    drawSection(this.canvas, { nodes: built?.nodes ?? [], plates: built?.plates ?? [] });
    if (!built || !b) return;
    const p = summary.properties;
    const unit = (path) => this.fields.unit(`${BEAM}.${path}`);
    const rows = [
      ['mass', 'Mass m', b.requested.mass, p.mass],
      ['mass_moment', 'Mass moment I_m', b.requested.mass_moment, p.mass_moment],
      ['inertia_vertical', 'I_v', b.requested.inertia_vertical, p.second_moment_vertical],
      ['inertia_lateral', 'I_l', b.requested.inertia_lateral, p.second_moment_lateral],
      ['torsion_constant', 'J (each wall at its G)', b.requested.torsion_constant, b.torsion_constant],
    ];
    this.table.append(el('tr', {}, el('th', { text: '' }), el('th', { text: 'asked for' }), el('th', { text: 'built' })));
    for (const [key, label, asked, got] of rows) {
      this.table.append(el('tr', { 'data-testid': `beam-built-${key.replace(/_/g, '-')}` }, el('th', { text: `${label} [${unit(key)}]` }), el('td', { text: fmt(asked, 5), 'data-value': String(asked) }), el('td', { text: fmt(got, 5), 'data-value': String(got) })));
    }
    const w = b.walls;
    const m = displayUnit('m');
    this.notes.append(
      el('li', { text: `box ${fmt(w.width, 4)} ${m} wide, ${fmt(w.depth, 4)} ${m} deep; flanges ${fmt(w.top, 4)} and ${fmt(w.bottom, 4)} ${m}, webs ${fmt(w.web, 4)} ${m}; walls' density ${fmt(b.density, 5)} kg/m³` }),
      el('li', { text: `soft wall's shear modulus ${fmt(b.soft_shear_modulus, 4)} Pa (the material's G ${fmt(b.shear_modulus, 4)} Pa)` }),
      ...b.notes.map((t) => el('li', { text: t })),
    );
  }
}
