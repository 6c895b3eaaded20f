// The page as a workbench (issue 24): inputs that follow the model, imports that say what they
// did, routine notes that are notes, the parameter study behind the model, the smaller defects,
// and the layout. Each test failed on the page before issue 24.
import { spawnSync } from 'node:child_process';
import { test, assert, assertClose } from './harness.mjs';
import { open, waitRun, hashOf, nativeBinary } from './page-helpers.mjs';

/** A model in the URL that is not run on open (the tests choose what runs). */
const QUIET = hashOf({ wind_speed: { from: 1, to: 2, step: 1 } });

/**
 * The same computation in wasm (the page) and natively (the command line): only the last bits of
 * the floating-point library differ.
 */
const SAME_ENGINE = 1e-9;

/** The command line's run of `model`. */
function nativeRun(model) {
  const r = spawnSync(nativeBinary(), ['run', '-'], { input: JSON.stringify(model), encoding: 'utf8', maxBuffer: 1 << 26 });
  assert.equal(r.status, 0, r.stderr);
  return JSON.parse(r.stdout);
}

/** The command line's example `name`. */
function nativeExample(name) {
  return JSON.parse(spawnSync(nativeBinary(), ['example', name], { encoding: 'utf8', maxBuffer: 1 << 26 }).stdout);
}

test('no example opens with a Warning: routine messages (a heave branch turning overdamped) are quiet notes', async ({ page, url }) => {
  await open(page, url, QUIET);
  const names = await page.evaluate(() => window.stripflutter.exampleNames());
  for (const name of names) {
    await page.getByTestId('preset').selectOption(name);
    await page.getByTestId('run').click();
    assert.equal(await waitRun(page), 'done', name);
    const shown = await page.evaluate(() => ({
      warnings: !document.getElementById('warnings').hidden,
      text: document.getElementById('warnings').textContent,
      notes: window.stripflutter.state.result.notes ?? [],
    }));
    // great-belt-section's measured table starts at U/(f B) = 5: its torsion branch reads held
    // end rows from 5 to 39 m/s, below U_F = 72 m/s, so "stable below U_F" rests on them. That
    // can make the result wrong, so it is a warning (review M2), the one an example keeps.
    const allowed = name === 'great-belt-section' && /^derivatives\.table covers .*stability below U_F = [\d.]+ m\/s rests on extrapolated rows/.test(shown.text.replace(/^\s*Warnings?:?\s*/i, '').trim());
    assert.equal(shown.warnings && !allowed, false, `${name} opens with a warning: ${shown.text}`);
    if (name === 'seed-plate') {
      // The heave branch's overdamping is said, as a note, folded.
      assert.ok(shown.notes.some((n) => n.startsWith('branch of mode 1 becomes non-oscillatory')), JSON.stringify(shown.notes));
      assert.equal(await page.getByTestId('notes').isVisible(), true);
      assert.equal(await page.getByTestId('notes').getAttribute('open'), null);
    }
  }
});

test('followed modes follow the structure: the seed plate made a box girder flutters at its own speed without touching Modes followed', async ({ page, url, shot }) => {
  await open(page, url, QUIET);
  await page.getByTestId('preset').selectOption('seed-plate');
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'done');
  assert.match(await page.getByTestId('followed-modes').textContent(), /^1 \(symmetric heave 1\), 4 \(torsion 1\)$/);
  // The user builds the box girder's deck in place of the plate (the structure changes; the
  // model's `analysis.modes: [1, 4]` stays in its field, as the page kept it before).
  const box = nativeExample('box-girder');
  await page.evaluate((b) => {
    const s = window.stripflutter;
    const m = s.form.toModel().model;
    for (const k of ['deck', 'mesh', 'modes', 'wind_speed', 'damping_ratio']) m[k] = b[k];
    s.form.load(m);
    document.getElementById('model-form').dispatchEvent(new Event('input', { bubbles: true }));
  }, box);
  assert.equal(await page.locator('[name="analysis.modes"]').inputValue(), '1, 4');
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'done');
  // Mode 4 of the box is its second symmetric heave mode: [1, 4] has no torsion and finds no
  // flutter. The field returned to the default, and the run is the command line's default run.
  const model = await page.evaluate(() => window.stripflutter.state.model);
  assert.equal(model.analysis.modes, undefined);
  assert.equal(await page.locator('[name="analysis.modes"]').inputValue(), '');
  const listed = nativeRun({ ...model, analysis: { ...model.analysis, modes: [1, 4] } });
  assert.equal(listed.flutter.critical_wind_speed, null, 'the stale list finds no flutter (the defect)');
  const own = nativeRun(model);
  assertClose(await page.evaluate(() => window.stripflutter.state.result.flutter.critical_wind_speed), own.flutter.critical_wind_speed, SAME_ENGINE, 'U_F of the box');
  const why = await page.getByTestId('followed-why').textContent();
  assert.match(why, /returned to the default because the structure changed: mode 4 is now symmetric heave 2 \(was torsion 1\)/);
  assert.match(await page.getByTestId('followed-modes').textContent(), /6 \(torsion 1\)/);
  await shot('workbench-followed-modes');
  // A list the user types is kept (its shapes are recorded on its next run).
  await page.locator('[name="analysis.modes"]').fill('1, 6');
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'done');
  assert.equal(await page.locator('[name="analysis.modes"]').inputValue(), '1, 6');
  assert.match(await page.getByTestId('followed-why').textContent(), /as listed in Modes followed/);
});

test('followed modes follow the structure with no run before: the seed plate chosen and made a box girder, then Run', async ({ page, url }) => {
  await open(page, url, QUIET);
  await page.getByTestId('preset').selectOption('seed-plate');
  const box = nativeExample('box-girder');
  await page.evaluate((b) => {
    const s = window.stripflutter;
    const m = s.form.toModel().model;
    for (const k of ['deck', 'mesh', 'modes', 'wind_speed', 'damping_ratio']) m[k] = b[k];
    s.form.load(m);
    document.getElementById('model-form').dispatchEvent(new Event('input', { bubbles: true }));
  }, box);
  assert.equal(await page.locator('[name="analysis.modes"]').inputValue(), '1, 4');
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'done');
  // The list [1, 4] named the plate's heave 1 and torsion 1; on the box, mode 4 is heave 2.
  const model = await page.evaluate(() => window.stripflutter.state.model);
  assert.equal(model.analysis.modes, undefined);
  const own = nativeRun(model);
  assertClose(await page.evaluate(() => window.stripflutter.state.result.flutter.critical_wind_speed), own.flutter.critical_wind_speed, SAME_ENGINE, 'U_F of the box');
  assert.match(await page.getByTestId('followed-why').textContent(), /mode 4 is now symmetric heave 2 \(was torsion 1\)/);
});

/** A half-sine V1 (uz) and T1 (rx) at x = 0, 75, ..., 300 with `sep` between cells and `point` as the decimal mark. */
function halfSines(sep, point) {
  const lines = [['x', 'V1:uz', 'T1:rx'].join(sep)];
  for (let i = 0; i <= 4; i++) {
    const x = 75 * i;
    const s = Math.sin((Math.PI * x) / 300).toFixed(6);
    lines.push([String(x), s, (0.01 * Number(s)).toFixed(8)].map((c) => c.replace('.', point)).join(sep));
  }
  return lines.join('\n');
}
const MODES = 'name, frequency_hz, generalized_mass\nV1, 0.1, 1.8465e7\nT1, 0.278, 2.0056e9';

test('the FE import says what it did: a mistyped first coordinate is the line moved; a European table is read', async ({ page, url, shot }) => {
  await open(page, url, QUIET);
  const importTable = async (csv, modes = MODES) => {
    await page.getByTestId('modal-csv').fill(csv);
    await page.getByTestId('modal-properties').fill(modes);
    await page.getByTestId('modal-width').fill('31');
    await page.getByTestId('modal-import').click();
    assert.equal(await waitRun(page), 'done');
    return page.evaluate(() => window.stripflutter.form.toModel().model.modal);
  };
  // The typo: the first row's x 0 typed 900. The rows are sorted, and the report says so.
  const typo = await importTable(halfSines(',', '.').replace('\n0,', '\n900,'));
  assert.deepEqual(typo.positions, [75, 150, 225, 300, 900]);
  const report = await page.getByTestId('modal-report').textContent();
  assert.match(report, /1 line\(s\) out of order along the deck were moved into place: line 2 \(y = 900 m\)/);
  assert.match(report, /5 nodes from y = 75 to 900 m/);
  assert.match(report, /mode V1: vertical/);
  assert.match(report, /mode T1: torsion/);
  assert.match(report, /mode V1 still moves at the end node y = 75 m/);
  await shot('workbench-import-report');
  // Semicolons and decimal commas (mode table too): the same model as the plain table.
  const plain = await importTable(halfSines(',', '.'));
  const euro = await importTable(halfSines(';', ','), 'name; frequency_hz; generalized_mass\nV1; 0,1; 1,8465e7\nT1; 0,278; 2,0056e9');
  assert.equal(await page.getByTestId('modal-error').isVisible(), false);
  assert.deepEqual(euro, plain);
  assert.match(await page.getByTestId('modal-report').textContent(), /cells split at semicolons, decimal commas read/);
});

test('a width per modal segment: in the modal form and from a width column', async ({ page, url }) => {
  await open(page, url, QUIET);
  const csv = ['x, width, V1:uz, T1:rx', '0, 31, 0, 0', '75, 27, 0.707107, 0.00707107', '150, 27, 1, 0.01', '225, 31, 0.707107, 0.00707107', '300, 31, 0, 0'].join('\n');
  await page.getByTestId('modal-csv').fill(csv);
  await page.getByTestId('modal-properties').fill(MODES);
  await page.getByTestId('modal-width').fill('31');
  await page.getByTestId('modal-import').click();
  assert.equal(await waitRun(page), 'done');
  const modal = await page.evaluate(() => window.stripflutter.form.toModel().model.modal);
  assert.deepEqual(modal.segments, [{ from: 75, to: 225, width: 27 }]);
  // Shown in the form, and edited there.
  const input = page.locator('[name="modal.segments"]');
  assert.equal(await input.inputValue(), '75, 225, 27');
  await input.fill('75, 150, 25\n150, 225, 27');
  const edited = await page.evaluate(() => window.stripflutter.form.toModel());
  assert.deepEqual(edited.errors, []);
  assert.deepEqual(edited.model.modal.segments, [{ from: 75, to: 150, width: 25 }, { from: 150, to: 225, width: 27 }]);
  await input.fill('75, 150');
  const bad = await page.evaluate(() => window.stripflutter.form.toModel().errors);
  assert.deepEqual(bad.map((e) => e.field), ['modal.segments[0]']);
});

test('the parameter study follows the model: units in From/To, values now in the list, no stale suggestion, no paragraph of paths', async ({ page, url }) => {
  await open(page, url, QUIET);
  await page.getByTestId('preset').selectOption('seed-plate');
  const option = (path) => page.evaluate((p) => [...document.querySelectorAll('#study-field option')].find((o) => o.value === `field:${p}`)?.textContent ?? null, path);
  assert.equal(await option('deck.span'), 'deck.span (now 300 m)');
  await page.locator('[name="deck.span"]').fill('250 m');
  await page.waitForFunction(() => [...document.querySelectorAll('#study-field option')].some((o) => o.textContent === 'deck.span (now 250 m)'));
  // From and To in metres, as the form reads them.
  await page.getByTestId('study-field').selectOption('field:deck.span');
  await page.getByTestId('study-from').fill('200 m');
  await page.getByTestId('study-to').fill('0.3 km');
  await page.getByTestId('study-steps').fill('2');
  await page.getByTestId('study-run').click();
  await page.waitForFunction(() => ['done', 'error', 'invalid'].includes(document.body.dataset.study));
  assert.equal(await page.evaluate(() => document.body.dataset.study), 'done', await page.getByTestId('study-error').textContent());
  const values = await page.evaluate(() => window.stripflutter.teach.study.result.points.map((p) => p.value));
  assert.deepEqual(values, [200, 300]);
  // The seed plate made a cross-section has no deck.thickness: its suggestion is not offered.
  const suggested = async () => page.evaluate(() => [...document.querySelectorAll('#study-field optgroup:first-child option')].map((o) => o.textContent));
  assert.ok((await suggested()).some((t) => t.startsWith('deck.thickness')));
  await page.getByTestId('deck-kind').selectOption('section');
  await page.waitForSelector('[data-testid=section-editor][data-properties=shown]');
  await page.waitForFunction(() => ![...document.querySelectorAll('#study-field option')].some((o) => o.textContent.startsWith('deck.thickness')));
  // And a field the model lacks is refused in one sentence, naming only what this model could vary.
  const r = await page.evaluate(async () => {
    const s = window.stripflutter;
    try {
      await s.studyEngine.call('study', [JSON.stringify(s.form.toModel().model), 'deck.thickness', 0.5, 1, 2]);
      return null;
    } catch (e) {
      return e.fields?.map((f) => f.rule).join(' ') ?? e.message;
    }
  });
  assert.match(r, /names no numeric field of this model/);
  assert.doesNotMatch(r, /(?:^|[\s,(])(?:section|modal|towers)\./, r);
});

test('smaller defects: honest size warning, no stale Done in, no "Choose an example" under an error, pin without flutter, every error in one round and on leaving a field, 1,225, focus kept on Run', async ({ page, url }) => {
  await open(page, url, QUIET);
  await page.getByTestId('preset').selectOption('seed-plate');
  // 10 x 200: 4 x 11 x 203 = 8932 unknowns, above the validator's 6000: the warning says Run refuses it.
  await page.locator('[name="mesh.strips"]').fill('10');
  await page.locator('[name="mesh.sections"]').fill('200');
  await page.waitForFunction(() => !document.getElementById('size-warning').hidden);
  assert.equal(await page.getByTestId('size-warning').textContent(), 'Too large to run: 8932 unknowns, above the limit of 6000 (fewer strips or sections).');
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'invalid');
  assert.equal(await page.locator('#results-empty').isVisible(), false, '"Choose an example" under the error');
  // Done in ... is cleared when another example is chosen.
  await page.getByTestId('preset').selectOption('seed-plate');
  await page.getByTestId('run').focus();
  await page.keyboard.press('Enter');
  assert.equal(await waitRun(page), 'done');
  assert.match(await page.getByTestId('run-status').textContent(), /^Done in/);
  assert.equal(await page.evaluate(() => document.activeElement?.id), 'run', 'focus after Enter on Run');
  await page.getByTestId('preset').selectOption('box-girder');
  assert.equal(await page.getByTestId('run-status').textContent(), '');
  // Pinning a run with no flutter says so, not "U_F = — m/s".
  await page.getByTestId('preset').selectOption('seed-plate');
  await page.locator('[name="wind_speed.to"]').fill('50');
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'done');
  await page.getByTestId('pin-baseline').click();
  assert.match(await page.locator('#baseline-status').textContent(), /^Baseline pinned: no flutter up to 50 m\/s\./);
  // Every error in one round: a required field left empty (the page's) and a negative density (the engine's).
  await page.locator('[name="deck.thickness"]').fill('');
  await page.locator('[name="deck.density"]').fill('-2500');
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'invalid');
  const listed = await page.getByTestId('error').textContent();
  assert.match(listed, /2 inputs need attention/, listed);
  assert.match(listed, /deck\.thickness/);
  assert.match(listed, /deck\.density/);
  // On leaving a field: its own problem at once, the engine's rule included.
  await page.locator('[name="deck.width"]').fill('-40');
  await page.locator('[name="deck.width"]').blur();
  await page.waitForFunction(() => document.querySelector('[name="deck.width"]').getAttribute('aria-invalid') === 'true');
  // 1,225 is read back both ways.
  await page.locator('[name="air_density"]').fill('1,225');
  await page.locator('[name="air_density"]').blur();
  const err = await page.locator('#f-air_density-error, [data-path="air_density"] .field-error').first().textContent();
  assert.match(err, /write 1225 or 1\.225/, err);
});

test('the layout: Kap Shui Mun with one part open fits in two screens at 1280 x 800; nothing wider than a 390 px phone; screenshots of every part', async ({ page, url }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await open(page, url, QUIET, { all: false });
  await page.getByTestId('preset').selectOption('kap-shui-mun');
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'done');
  const parts = ['deck', 'spans', 'towers', 'modal', 'wind', 'analysis'];
  for (const part of parts) {
    await page.getByTestId(`part-${part}`).click();
    const h = await page.evaluate(() => document.documentElement.scrollHeight);
    assert.ok(h <= 2 * 800, `${part}: ${h} px tall at 1280 x 800`);
    await page.screenshot({ path: `test-output/workbench-1280x800-${part}.png`, fullPage: true });
  }
  // The results stay beside the editor: the summary is on screen with the deck part open.
  await page.getByTestId('part-deck').click();
  const box = await page.getByTestId('critical-branch').boundingBox();
  assert.ok(box && box.x > 640 && box.y < 800, JSON.stringify(box));
  // Mount points for the other open issues' panels.
  assert.equal(await page.locator('#beam-deck-mount').count(), 1);
  assert.equal(await page.locator('#buffeting-mount').count(), 1);
  // A phone: no horizontal scrolling in any part; the compact result line under Run.
  await page.setViewportSize({ width: 390, height: 844 });
  for (const part of parts) {
    await page.getByTestId(`part-${part}`).click();
    const w = await page.evaluate(() => document.documentElement.scrollWidth);
    assert.ok(w <= 390, `${part}: ${w} px wide on a 390 px phone`);
    await page.screenshot({ path: `test-output/workbench-390x844-${part}.png` });
  }
  assert.equal(await page.getByTestId('result-line').isVisible(), true);
  assert.match(await page.getByTestId('result-line').textContent(), /no flutter up to 95 m\/s · plots$/);
  const top = await page.evaluate(() => document.querySelector('[data-testid=result-line]').getBoundingClientRect().top + scrollY);
  assert.ok(top < 844, `the result line ${top} px down the page: not on the first screen`);
  await page.evaluate(() => scrollTo(0, 0));
  await page.screenshot({ path: 'test-output/workbench-390x844-top.png' });
  // A modal model opened from the spans part shows a part it uses.
  await page.getByTestId('part-spans').click();
  await page.getByTestId('preset').selectOption('great-belt-modal');
  assert.equal(await page.evaluate(() => window.stripflutter.workspace.current), 'modal');
  await page.getByTestId('tab-section').click();
  assert.equal(await page.evaluate(() => window.stripflutter.workspace.current), 'deck');
});

test('bearings at every support: an interior joint of a cross-section deck has its bearing nodes as an input', async ({ page, url }) => {
  await open(page, url, QUIET, { all: false });
  const box = nativeExample('box-girder');
  const model = { ...box, deck: { ...box.deck, spans: [300, 300] }, supports: { ...box.supports, interior: { support: 'simply_supported', nodes: [3, 4] } } };
  delete model.deck.span;
  await page.evaluate((m) => window.stripflutter.loadModel(m), model);
  await page.getByTestId('part-spans').click();
  const nodes = page.getByTestId('joint-1-nodes');
  assert.equal(await nodes.isVisible(), true);
  assert.equal(await nodes.inputValue(), '3, 4');
  await nodes.fill('2, 3');
  let m = await page.evaluate(() => window.stripflutter.form.toModel());
  assert.deepEqual(m.errors, []);
  assert.deepEqual(m.model.supports.interior, { support: 'simply_supported', nodes: [2, 3] });
  // The run is the command line's on the same model.
  await page.getByTestId('part-wind').click();
  await page.locator('[name="wind_speed.step"]').fill('20');
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'done');
  const ran = await page.evaluate(() => window.stripflutter.state.model);
  const native = nativeRun(ran);
  const inPage = await page.evaluate(() => window.stripflutter.state.result.modes.map((x) => x.frequency_hz));
  native.modes.forEach((x, i) => assertClose(inPage[i], x.frequency_hz, SAME_ENGINE, `mode ${i + 1} frequency`));
  assert.deepEqual(ran.supports.interior, { support: 'simply_supported', nodes: [2, 3] });
  // A node that is not a number is named at the joint.
  await page.getByTestId('part-spans').click();
  await nodes.fill('2, x');
  m = await page.evaluate(() => window.stripflutter.form.toModel());
  assert.deepEqual(m.errors.map((e) => e.field), ['supports.interior[0].nodes']);
});

test('section properties per deck segment: the box girder with thicker plates on its first 150 m, as the command line gives the section written with them', async ({ page, url }) => {
  // Kap Shui Mun's segments are beam properties (issue 22): a deck of plates with a segment here.
  const girder = nativeExample('box-girder');
  girder.deck.segments = [{ name: 'side spans', from: 0, to: 150, plates: [{ plate: 0, thickness: 0.04, material: 'steel' }, { plate: 2, thickness: 0.03, material: 'steel' }] }];
  girder.wind_speed = { from: 1, to: 2, step: 1 };
  await open(page, url, hashOf(girder), { all: false });
  await page.waitForSelector('[data-testid=section-editor][data-properties=shown]');
  const box = page.getByTestId('section-segment-properties');
  assert.equal(await box.isVisible(), true);
  await box.locator('summary').click();
  const mass = async (row) => Number(await page.getByTestId(`section-segment-${row}`).locator('td').nth(1).getAttribute('data-value'));
  // The segment's section written as the whole deck's: its plates 0 and 2 with their own thickness and material.
  const side = structuredClone(girder);
  for (const c of girder.deck.segments[0].plates) Object.assign(side.deck.cross_section.plates[c.plate], { thickness: c.thickness, material: c.material });
  delete side.deck.segments;
  const base = structuredClone(girder);
  delete base.deck.segments;
  const modes = (m) => JSON.parse(spawnSync(nativeBinary(), ['modes', '-'], { input: JSON.stringify(m), encoding: 'utf8', maxBuffer: 1 << 26 }).stdout).section_properties;
  assertClose(await mass(0), modes(side).mass, SAME_ENGINE, 'segment mass');
  assertClose(await mass('base'), modes(base).mass, SAME_ENGINE, 'base section mass');
  assert.ok(Math.abs((await mass(0)) / (await mass('base')) - 1) > 0.05, 'the segment differs from the base section');
  assert.match(await page.getByTestId('section-segment-0').locator('th').textContent(), /^side spans \(y = 0 to 150 m\)$/);
});

test('print: the model summary and the results only, no tools, empty forms or import text areas', async ({ page, url }) => {
  await open(page, url, '', { all: false });
  await waitRun(page);
  await page.emulateMedia({ media: 'print' });
  const shown = (sel) => page.evaluate((s) => [...document.querySelectorAll(s)].some((e) => e.getClientRects().length > 0), sel);
  for (const sel of ['#study-card', '#anim-card', '#modal-panel', '#modal-csv', '#sliders', '.toolbar', '.parts', '#run']) assert.equal(await shown(sel), false, `${sel} printed`);
  // Every part of the model is printed (not only the open tab), and the results.
  for (const sel of ['[name="deck.width"]', '[name="supports.start"]', '[name="wind_speed.to"]', '[name="analysis.method"]', '#summary', '#plots-card']) assert.equal(await shown(sel), true, `${sel} not printed`);
  await page.screenshot({ path: 'test-output/workbench-print.png', fullPage: true });
});

test('the result line and the pinned status say what was swept: divergence, the last speed reached, "(at most)"', async ({ page, url }) => {
  await open(page, url, QUIET);
  await page.getByTestId('preset').selectOption('seed-plate');
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'done');
  // The seed plate flutters and diverges in range (the result's U_d, as the summary shows it).
  const f = await page.evaluate(() => window.stripflutter.state.result.flutter);
  assert.ok(f.divergence_wind_speed > f.critical_wind_speed, JSON.stringify(f.divergence_wind_speed));
  const line = await page.getByTestId('result-line').textContent();
  assert.match(line, /^U_F = [\d.]+ m\/s · U_d = [\d.]+ m\/s · f_F = /, line);
  // The line quotes the last speed the branches reached: from 2 to 95 in steps of 2 the sweep
  // ends exactly at 95 (flutter::wind_speeds adds `to`), the review's 94 notwithstanding.
  await page.locator('[name="wind_speed.from"]').fill('2');
  await page.locator('[name="wind_speed.to"]').fill('95');
  await page.locator('[name="wind_speed.step"]').fill('2');
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'done');
  assert.match(await page.getByTestId('result-line').textContent(), /^no flutter up to 95 m\/s · plots$/);
  // An upper bound pinned keeps its "(at most)" (the result line's rule, one helper).
  await page.evaluate(() => {
    const r = window.stripflutter.state.result.flutter;
    Object.assign(r, { critical_wind_speed: 90, critical_source: 'upper_bound' });
  });
  await page.getByTestId('pin-baseline').click();
  assert.match(await page.locator('#baseline-status').textContent(), /^Baseline pinned: U_F = 90 m\/s \(at most\)\./);
});

test('the study offers the suggestions that apply, fields left at their default included: plate-section has four', async ({ page, url }) => {
  await open(page, url, QUIET);
  await page.getByTestId('preset').selectOption('plate-section');
  // section.elastic_axis and section.torsion_damping_ratio are absent from the example (their
  // defaults, 0, apply); the core's study reads them (study.rs base_value), so they are offered.
  const model = await page.evaluate(() => window.stripflutter.form.toModel().model);
  assert.equal(model.section.elastic_axis, undefined);
  const offered = await page.evaluate(() => [...document.querySelectorAll('#study-field optgroup:first-child option')].map((o) => o.textContent.split(':')[0]));
  assert.deepEqual(offered, ['section.heave_frequency_hz', 'section.mass', 'section.elastic_axis', 'section.torsion_damping_ratio']);
});

test('the size warning counts a cross-section deck as the engine does: its nodal lines, not mesh.strips', async ({ page, url }) => {
  await open(page, url, QUIET);
  await page.getByTestId('preset').selectOption('box-girder');
  const set = (mesh) =>
    page.evaluate((mesh) => {
      const s = window.stripflutter;
      const m = s.form.toModel().model;
      m.mesh = { ...m.mesh, ...mesh };
      s.form.load(m);
      document.getElementById('model-form').dispatchEvent(new Event('input', { bubbles: true }));
    }, mesh);
  // The box: 5 nodes and plates of 2, 2, 1, 4, 1 strips, so 5 + (1 + 1 + 0 + 3 + 0) = 10 nodal
  // lines; at 200 sections 4 x 10 x 203 = 8120 unknowns, above 6000 (mesh.strips plays no part).
  await set({ sections: 200, strips: 1 });
  await page.waitForFunction(() => !document.getElementById('size-warning').hidden);
  assert.equal(await page.getByTestId('size-warning').textContent(), 'Too large to run: 8120 unknowns, above the limit of 6000 (fewer strips or sections).');
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'invalid');
  // A large mesh.strips left on the box (the page's flat-plate count: 4 x 101 x 19 = 7676) is no
  // refusal: 4 x 10 x 19 = 760 unknowns, and it runs.
  await set({ sections: 16, strips: 100 });
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'done');
  assert.equal(await page.getByTestId('size-warning').isHidden(), true, await page.getByTestId('size-warning').textContent());
});
