// Parameter study: the whole analysis at several values of one model field, on its own engine
// (cancelling a study never stops the main run), plotted as flutter speed and frequency.
import { $, el, fmt, numericPaths } from '../dom.js';
import { parseNumber, parseInteger } from '../numbers.js';
import { Plots } from '../plots.js';

/** ctx: {sf, engine (the study's own), form, fields, preset()}. */
export function setupStudy(ctx) {
  const { sf, engine, form, fields } = ctx;
  const plots = new Plots(sf, $('study-plots'), ctx.fileName);
  plots.onError = (msg) => showStudyError(msg);
  const study = { result: null, suggested: [], id: 0, plots };

  function showStudyError(msg, list = null) {
    const box = $('study-error');
    box.replaceChildren();
    box.append(el('p', { text: msg }));
    if (list) box.append(el('ul', {}, ...list.map((t) => el('li', { text: t }))));
    box.hidden = false;
  }
  const clearStudyError = () => {
    $('study-error').hidden = true;
    $('study-error').replaceChildren();
  };

  const unitOf = (path) => fields.unit(path.replace(/\[\d+\]/g, ''));

  /**
   * Fill the field select from the model's numeric fields (with their values now) and the
   * preset's suggested studies that still apply (their field is in the model: a plate made a
   * cross-section has no deck.thickness). `edited`: called after an edit, so From and To keep
   * what the user typed while the same field stays chosen.
   */
  function refreshStudyFields({ edited = false } = {}) {
    const sel = $('study-field');
    const keep = sel.value;
    const keepVary = studyVary();
    sel.replaceChildren();
    const { model } = form.toModel();
    const preset = ctx.preset();
    let suggested = [];
    try {
      suggested = preset ? sf.suggestedStudies(preset) : [];
    } catch {
      suggested = [];
    }
    // A suggestion applies where the model holds the field, or may leave it at its default (its
    // parent is in the model: no section default on a deck), as the core's study reads it.
    const present = new Set(numericPaths(model).map(([p]) => p));
    const defaulted = (path) => fields.defaultValue(path) != null && model[path.split('.')[0]] != null && typeof model[path.split('.')[0]] === 'object';
    suggested = suggested.filter((s) => present.has(s.vary) || defaulted(s.vary));
    study.suggested = suggested;
    if (suggested.length) {
      const g = el('optgroup', { label: 'Suggested for this example' });
      suggested.forEach((s, i) => g.append(new Option(`${s.vary}: ${s.label}`, `suggested:${i}`)));
      sel.append(g);
    }
    const g = el('optgroup', { label: 'Any numeric field of the model' });
    // (not a modal model's per-node positions and shapes: one node's value is no study)
    const perNode = /^modal\.(positions|modes\[\d+\]\.(lateral|vertical|torsion))\[/;
    for (const [path, v] of numericPaths(model).filter(([p]) => !perNode.test(p))) g.append(new Option(`${path} (now ${fmt(v, 5)}${unitOf(path) ? ' ' + unitOf(path) : ''})`, `field:${path}`));
    sel.append(g);
    if ([...sel.options].some((o) => o.value === keep)) sel.value = keep;
    if (!edited || studyVary() !== keepVary) studyFieldChanged();
  }

  function studyFieldChanged() {
    const v = $('study-field').value || '';
    $('study-label').textContent = '';
    if (v.startsWith('suggested:')) {
      const s = study.suggested[Number(v.slice(10))];
      $('study-from').value = String(s.from);
      $('study-to').value = String(s.to);
      $('study-steps').value = String(s.steps);
      $('study-label').textContent = s.label;
    } else if (v.startsWith('field:')) {
      const path = v.slice(6);
      const now = numericPaths(form.toModel().model).find(([p]) => p === path)?.[1];
      if (typeof now === 'number') {
        const integer = fields.get(path)?.integer ?? false;
        $('study-from').value = String(integer ? Math.max(1, Math.round(now / 2)) : Number((now * 0.5).toPrecision(4)));
        $('study-to').value = String(integer ? now * 2 : Number((now * 1.5).toPrecision(4)));
      }
    }
  }

  function studyVary() {
    const v = $('study-field').value || '';
    if (v.startsWith('suggested:')) return study.suggested[Number(v.slice(10))].vary;
    if (v.startsWith('field:')) return v.slice(6);
    return '';
  }

  async function runStudy() {
    clearStudyError();
    const { model, errors } = form.toModel();
    if (errors.length) {
      showStudyError('The model has inputs that need attention (see the form); fix them first.');
      form.showErrors(errors);
      return;
    }
    const vary = studyVary();
    // With the field's unit, as the form reads it (`200 m` for deck.span).
    const quantity = vary ? fields.quantity(vary.replace(/\[\d+\]/g, '')) : null;
    const from = parseNumber($('study-from').value, quantity);
    const to = parseNumber($('study-to').value, quantity);
    const steps = parseInteger($('study-steps').value);
    const bad = [];
    if (!vary) bad.push('Field: choose a field to vary');
    if (from.value === undefined) bad.push(`From: ${from.empty ? 'is required' : from.error}`);
    if (to.value === undefined) bad.push(`To: ${to.empty ? 'is required' : to.error}`);
    if (steps.value === undefined) bad.push(`Steps: ${steps.empty ? 'is required' : steps.error}`);
    if (bad.length) {
      showStudyError('The study needs:', bad);
      document.body.dataset.study = 'invalid';
      return;
    }
    document.body.dataset.study = 'running';
    $('study-run').disabled = true;
    $('study-cancel').disabled = false;
    $('study-progress').hidden = false;
    $('study-progress').value = 0;
    $('study-status').textContent = 'Running the study…';
    const id = (study.id = (study.id || 0) + 1);
    try {
      const r = await engine.call('study', [JSON.stringify(model), vary, from.value, to.value, steps.value], (f) => {
        if (id !== study.id) return;
        $('study-progress').value = f;
        $('study-status').textContent = `Study: ${Math.round(f * 100)} %`;
      });
      if (id !== study.id) return;
      study.result = { ...r, unit: unitOf(vary), wind_to: model.wind_speed?.to ?? null };
      drawStudy();
      const invalid = r.points.filter((p) => p.errors?.length || /^invalid model/.test(p.reason || ''));
      const none = r.points.filter((p) => p.critical_wind_speed == null && !invalid.includes(p)).length;
      const bad = invalid.map((p) => `${fmt(p.value, 5)}${p.errors?.length ? ` (${p.errors.map((e) => `${e.field}: ${e.rule}`).join('; ')})` : ''}`);
      $('study-status').textContent = `${r.points.length} points${r.cancelled ? ' (stopped early)' : ''}${none ? `; ${none} without flutter in range (open circles at the top)` : ''}${invalid.length ? `; ${invalid.length} invalid, not run: ${bad.join(', ')}` : ''}.`;
      document.body.dataset.study = 'done';
    } catch (e) {
      if (id !== study.id) return;
      if (e.cancelled) {
        $('study-status').textContent = 'Study cancelled.';
        document.body.dataset.study = 'cancelled';
      } else {
        const fields = Array.isArray(e.fields) ? e.fields.map((f) => `${f.field}${f.value !== undefined ? ` = ${f.value}` : ''}: ${f.rule}`) : null;
        showStudyError(e.kind === 'invalid' ? 'The study could not run:' : e.message, fields);
        $('study-status').textContent = '';
        document.body.dataset.study = 'error';
      }
    } finally {
      if (id === study.id) {
        $('study-run').disabled = false;
        $('study-cancel').disabled = true;
        $('study-progress').hidden = true;
      }
    }
  }

  function drawStudy() {
    const s = study.result;
    if (!s) return;
    plots.lastWidth = $('study-plots').clientWidth;
    plots.draw('study_speed', s);
    plots.draw('study_frequency', s);
    const notes = [...(s.notes || [])];
    const reasons = [...new Set(s.points.filter((p) => p.critical_wind_speed == null).map((p) => p.reason).filter(Boolean))];
    if (reasons.length) notes.push(`No flutter point: ${reasons.join('; ')}.`);
    $('study-note').textContent = notes.join(' ');
  }

  $('study-field').addEventListener('change', studyFieldChanged);
  $('study-run').addEventListener('click', runStudy);
  $('study-cancel').addEventListener('click', () => {
    study.id++;
    engine.cancel();
    $('study-status').textContent = 'Study cancelled.';
    document.body.dataset.study = 'cancelled';
    $('study-run').disabled = false;
    $('study-cancel').disabled = true;
    $('study-progress').hidden = true;
  });
  study.refreshFields = refreshStudyFields;
  study.redraw = drawStudy;
  return study;
}
