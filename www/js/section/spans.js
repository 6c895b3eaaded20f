// The span list (issue 15): a continuous deck over several spans, `deck.spans`, with the support
// at each joint (`supports.interior`, one for all or one per joint) and its bearing nodes on a
// cross-section (`{support, nodes}`: the deck rests on those nodes there). One span stays the form's
// `deck.span` field; "Add a span" turns it into the list, and removing down to one turns it back.
// An editor of the model form (form.addEditor), for flat plates and cross-sections alike.
import { SUPPORTS, showNumber, readInput } from '../form.js';
import { el } from '../dom.js';

const SPAN = 'deck.span';

export class SpansEditor {
  constructor({ container, form, fields }) {
    this.kind = 'deck';
    this.form = form;
    this.fields = fields;
    this.quantity = fields.quantity(SPAN);
    this.rows = [];
    this.interiorKept = undefined; // a loaded supports.interior the list cannot show (kept as it was)
    this.list = el('div', { className: 'spans-list', 'data-testid': 'spans-list' });
    this.add = el('button', { type: 'button', text: 'Add a span (continuous deck)', 'data-testid': 'spans-add' });
    this.add.addEventListener('click', () => {
      // The one span so far becomes the first of the list; the new one repeats the last.
      if (!this.rows.length) this.addRow(readInput(this.spanInput(), { quantity: this.quantity, optional: true }, SPAN, []));
      this.addRow(this.value(this.rows[this.rows.length - 1]));
      this.sync();
      form.onChange?.();
    });
    this.errors = el('p', { className: 'field-error', hidden: true });
    container.append(this.list, this.errors, this.add);
    form.addEditor(this);
    this.sync();
  }

  spanInput() {
    return this.form.form.querySelector(`[name="${SPAN}"]`);
  }

  value(row) {
    return readInput(row.input, { quantity: this.quantity, optional: true }, row.input.name, []);
  }

  addRow(span, interior = 'simply_supported') {
    const input = el('input', { type: 'text', autocomplete: 'off', inputMode: 'decimal', size: 8 });
    showNumber(input, span);
    const support = el('select');
    for (const [v, t] of SUPPORTS.filter(([v]) => v !== 'custom')) support.add(new Option(t, v));
    const named = typeof interior === 'string' ? interior : typeof interior?.support === 'string' ? interior.support : 'simply_supported';
    support.value = named;
    // Bearing nodes of the cross-section at this joint (empty: every node, a diaphragm).
    const nodes = el('input', { type: 'text', autocomplete: 'off', size: 8, placeholder: 'bearing nodes: all' });
    nodes.value = Array.isArray(interior?.nodes) ? interior.nodes.join(', ') : '';
    const remove = el('button', { type: 'button', text: '×', className: 'small-button' });
    const row = { input, support, nodes, remove, el: null };
    remove.addEventListener('click', () => {
      this.rows.splice(this.rows.indexOf(row), 1);
      if (this.rows.length === 1) {
        // Back to one span: the form's own field.
        showNumber(this.spanInput(), this.value(this.rows[0]));
        this.rows = [];
      }
      this.sync();
      this.form.onChange?.();
    });
    this.rows.push(row);
    return row;
  }

  /** Rebuild the list from the rows (names are the JSON paths, for the errors). */
  sync() {
    this.list.replaceChildren();
    const many = this.rows.length > 0;
    const field = this.form.form.querySelector(`.field[data-path="${SPAN}"]`);
    if (field) field.hidden = many;
    this.list.hidden = !many;
    this.rows.forEach((row, k) => {
      row.input.name = `deck.spans[${k}]`;
      row.input.dataset.testid = `span-${k}`;
      row.input.setAttribute('aria-label', `Span ${k + 1} [m]`);
      row.support.name = `supports.interior[${k - 1}]`;
      row.support.setAttribute('aria-label', `Support at joint ${k} (between spans ${k} and ${k + 1})`);
      row.nodes.name = `supports.interior[${k - 1}].nodes`;
      row.nodes.dataset.testid = `joint-${k}-nodes`;
      row.nodes.setAttribute('aria-label', `Bearing nodes at joint ${k} (cross-section node numbers; empty: all nodes)`);
      if (k > 0) this.list.append(el('div', { className: 'span-joint' }, el('span', { className: 'muted small', text: `joint ${k}:` }), row.support, row.nodes));
      this.list.append(el('div', { className: 'span-row' }, el('span', { text: `Span ${k + 1}` }), row.input, el('span', { className: 'unit', text: 'm' }), row.remove));
    });
  }

  hides(path) {
    return path === SPAN && this.rows.length > 0;
  }

  load(m) {
    this.rows = [];
    this.interiorKept = undefined;
    const spans = m.deck?.spans;
    const interior = m.supports?.interior;
    if (Array.isArray(spans)) {
      const each = Array.isArray(interior) ? interior : spans.map(() => interior);
      const shown = (s) =>
        s === undefined ||
        typeof s === 'string' ||
        (s && typeof s === 'object' && typeof s.support === 'string' && Object.keys(s).every((k) => k === 'support' || k === 'nodes') && (s.nodes === undefined || (Array.isArray(s.nodes) && s.nodes.every(Number.isInteger))));
      spans.forEach((s, k) => this.addRow(s, k > 0 ? each[k - 1] : undefined));
      // Interior supports the selects cannot show (custom restraint lists) are kept as they were.
      if (interior !== undefined && !(Array.isArray(interior) ? interior.every(shown) : shown(interior))) this.interiorKept = interior;
      delete m.deck.spans;
      if (m.supports) delete m.supports.interior;
    } else if (interior !== undefined) {
      this.interiorKept = interior;
      delete m.supports.interior;
    }
    this.sync();
  }

  write(model, errors) {
    if (this.interiorKept !== undefined) {
      model.supports ??= {};
      model.supports.interior = this.interiorKept;
    }
    if (!this.rows.length) return;
    model.deck ??= {};
    model.deck.spans = this.rows.map((row) => readInput(row.input, { quantity: this.quantity }, row.input.name, errors) ?? null);
    if (this.interiorKept === undefined && this.rows.length > 1) {
      const joints = this.rows.slice(1).map((r) => {
        const text = r.nodes.value.trim();
        if (!text) return r.support.value;
        const items = text.split(/[\s,;]+/).filter(Boolean);
        const nodes = items.map(Number);
        const bad = items.findIndex((t, i) => !Number.isInteger(nodes[i]) || nodes[i] < 0);
        if (bad >= 0) errors.push({ field: r.nodes.name, message: `“${items[bad]}” is not a node number (0, 1, 2, …)` });
        return { support: r.support.value, nodes: bad >= 0 ? [] : nodes };
      });
      model.supports ??= {};
      const same = joints.every((j) => JSON.stringify(j) === JSON.stringify(joints[0]));
      model.supports.interior = same ? joints[0] : joints;
    }
  }

  clearErrors() {
    for (const r of this.rows) {
      r.input.removeAttribute('aria-invalid');
      r.nodes.removeAttribute('aria-invalid');
    }
    this.errors.replaceChildren();
    this.errors.hidden = true;
  }

  showError(e) {
    const joint = this.rows.find((r) => e.field === r.nodes.name || e.field.startsWith(`${r.nodes.name}[`));
    joint?.nodes.setAttribute('aria-invalid', 'true');
    const row = this.rows.find((r) => e.field === r.input.name || e.field.startsWith(`${r.input.name}.`));
    const mine = row || (this.rows.length > 0 && (e.field === 'deck.spans' || e.field.startsWith('supports.interior')));
    if (!mine) return false;
    row?.input.setAttribute('aria-invalid', 'true');
    if (this.errors.childNodes.length) this.errors.append(el('br'));
    this.errors.append(el('span', { 'data-error-for': e.field, text: `${e.field}${e.value !== undefined ? ` = ${e.value}` : ''}: ${e.message}` }));
    this.errors.hidden = false;
    return true;
  }
}
