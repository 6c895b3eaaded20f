// Modal models in the page (issue 14): a modal preset edited and run in the form, the FE node
// table import with its axis mapping, a bad modal field named at its input, and the round trip
// from a strip deck's modes to a modal model and back to the same flutter speed.
import { readFileSync } from 'node:fs';
import { test, assert, assertClose } from './harness.mjs';
import { open, waitRun, runPreset, num, hashOf } from './page-helpers.mjs';

/** A model in the URL that is not run on open (the tests choose what runs). */
const QUIET = hashOf({ wind_speed: { from: 1, to: 2, step: 1 } });

/**
 * The same computation in wasm (the page) and natively (the command line's record): only the
 * last bits of the floating-point library differ, far below the 5 digits the page prints.
 */
const SAME_ENGINE = 1e-9;

test('great-belt-modal: loaded from the examples, run in the page, the critical speed the command line prints', async ({ page, url, shot }) => {
  // tests/reference/presets/great-belt-modal.json is `stripflutter run` of the preset (kept equal to
  // the command line to 1e-12 by tests/regression_presets.rs).
  const cli = JSON.parse(readFileSync(new URL('../reference/presets/great-belt-modal.json', import.meta.url), 'utf8'));
  await open(page, url, QUIET);
  assert.equal(await runPreset(page, 'great-belt-modal'), 'done');
  assert.equal(await page.getByTestId('tab-modal').getAttribute('aria-selected'), 'true');
  // The form shows the modes as the preset has them.
  assert.equal(await page.locator('[name="modal.modes[1].name"]').inputValue(), 'T1');
  assert.equal(await page.locator('[name="modal.width"]').inputValue(), '31');
  const u = await num(page, 'critical-wind-speed');
  assertClose(u, cli.flutter.critical_wind_speed, SAME_ENGINE, 'U_F against the command line');
  assertClose(await num(page, 'critical-frequency'), cli.flutter.critical_frequency_hz, SAME_ENGINE, 'f_F against the command line');
  // What the page prints is the command line's number to the page's digits.
  const shown = await page.getByTestId('critical-wind-speed').textContent();
  assert.equal(shown, String(Number(cli.flutter.critical_wind_speed.toPrecision(5))));
  assert.match(await page.getByTestId('critical-branch').textContent(), /T1/);
  for (const id of ['plot-log-decrement', 'plot-frequency']) {
    assert.equal(await page.getByTestId(id).getAttribute('data-drawn'), 'true', id);
  }
  await shot('great-belt-modal');
});

// A SAP2000-like table: X along the deck, Z up; one vertical-with-sway mode and one torsion mode
// at three nodes, written in node order from the far end (the import sorts them).
const NODE_TABLE = ['x, V1:uy, V1:uz, V1:rx, T1:uy, T1:uz, T1:rx', '1624, 0, 0, 0, 0, 0, 0', '0, 0, 0, 0, 0, 0, 0', '812, 0.02, 1.0, 0.001, 0, 0.003, 0.01'].join('\n');
const MODE_TABLE = 'name, frequency_hz, generalized_mass\nV1, 0.1, 1.8465e7\nT1, 0.278, 2.0056e9';

test('FE node table import: the axis mapping turns FE axes into (p, h, alpha), flipping the wind side flips p and alpha', async ({ page, url }) => {
  await open(page, url, QUIET);
  const importWith = async (wind) => {
    await page.getByTestId('modal-properties').fill(MODE_TABLE);
    await page.getByTestId('modal-width').fill('31');
    await page.getByTestId('modal-along').selectOption('+x');
    await page.getByTestId('modal-up').selectOption('+z');
    await page.getByTestId('modal-wind').selectOption(wind);
    await page.getByTestId('modal-import').click();
    assert.equal(await waitRun(page), 'done');
    return page.evaluate(() => window.stripflutter.form.toModel());
  };
  // Pasted, wind towards +Y. Downwind is +Y, so p = uy. A right-hand rotation rx > 0 about the
  // deck axis +X turns +Y into +Z: the downwind (leeward) edge rises, a nose-down pitch: alpha = -rx.
  await page.getByTestId('modal-csv').fill(NODE_TABLE);
  const plus = await importWith('+y');
  assert.deepEqual(plus.errors, []);
  const m = plus.model.modal;
  assert.deepEqual(m.positions, [0, 812, 1624]);
  assert.deepEqual(m.modes.map((x) => x.name), ['V1', 'T1']);
  assert.deepEqual(m.modes[0].lateral, [0, 0.02, 0]);
  assert.deepEqual(m.modes[0].vertical, [0, 1, 0]);
  assert.deepEqual(m.modes[0].torsion, [0, -0.001, 0]);
  assert.deepEqual(m.modes[1].torsion, [0, -0.01, 0]);
  assert.equal(m.modes[1].generalized_mass, 2.0056e9);
  assert.equal(m.width, 31);
  assert.deepEqual(m.axes, { along: '+x', up: '+z', wind_towards: '+y', rotation: 'right_hand' });
  assert.equal(await page.getByTestId('tab-modal').getAttribute('aria-selected'), 'true');
  // From a file, wind towards -Y: downwind is -Y, p = -uy; the same rotation now lifts the
  // windward edge, alpha = +rx; heave is unchanged.
  await page.getByTestId('modal-csv').fill('');
  await page.getByTestId('modal-csv-file').setInputFiles({ name: 'modes.csv', mimeType: 'text/csv', buffer: Buffer.from(NODE_TABLE) });
  await page.waitForFunction(() => document.querySelector('[data-testid=modal-csv]').value.startsWith('x,'));
  const minus = (await importWith('-y')).model.modal;
  assert.deepEqual(minus.modes[0].lateral, [0, -0.02, 0]);
  assert.deepEqual(minus.modes[0].vertical, [0, 1, 0]);
  assert.deepEqual(minus.modes[0].torsion, [0, 0.001, 0]);
  assert.equal(minus.axes.wind_towards, '-y');
  // The mapping is saved in the model: loading the first model again brings its axes back.
  await page.evaluate((model) => window.stripflutter.loadModel(model), plus.model);
  assert.equal(await page.getByTestId('modal-wind').inputValue(), '+y');
});

// Damping ratios are damping ratios everywhere (issue 21): the mode table of the import and the
// editor's damping input read "0.5 %" through the field table (modal.modes.damping_ratio), as the
// deck's damping_ratio does; before, the import parsed it with a bare Number() and the editor
// refused the percent sign (the field was tagged a plain ratio).
test('a mode damping ratio written in % is read as a damping ratio, in the import and in the editor', async ({ page, url }) => {
  await open(page, url, QUIET);
  await page.getByTestId('modal-csv').fill(NODE_TABLE);
  await page.getByTestId('modal-properties').fill('name, frequency_hz, generalized_mass, damping_ratio\nV1, 0.1 Hz, 1.8465e7, 0.5 %\nT1, 0.278, 2.0056e9, 0.3%');
  await page.getByTestId('modal-width').fill('31');
  await page.getByTestId('modal-import').click();
  assert.equal(await waitRun(page), 'done');
  const imported = await page.evaluate(() => window.stripflutter.form.toModel());
  assert.deepEqual(imported.errors, []);
  assertClose(imported.model.modal.modes[0].damping_ratio, 0.005, 1e-15, 'V1 damping');
  assertClose(imported.model.modal.modes[1].damping_ratio, 0.003, 1e-15, 'T1 damping');
  assert.equal(imported.model.modal.modes[0].frequency_hz, 0.1);
  const damping = page.locator('[name="modal.modes[0].damping_ratio"]');
  await damping.fill('0.8 %');
  const edited = await page.evaluate(() => window.stripflutter.form.toModel());
  assert.deepEqual(edited.errors, []);
  assertClose(edited.model.modal.modes[0].damping_ratio, 0.008, 1e-15, 'edited damping');
});

test('a bad modal field is named at its input: positions that do not increase; quasi-steady coefficients are form fields', async ({ page, url, shot }) => {
  await open(page, url, QUIET);
  await page.getByTestId('preset').selectOption('great-belt-modal');
  const positions = page.locator('[name="modal.positions"]');
  const list = (await positions.inputValue()).split(/,\s*/);
  [list[1], list[2]] = [list[2], list[1]];
  await positions.fill(list.join(', '));
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'invalid');
  const msg = page.locator('[data-error-for="modal.positions"]');
  assert.equal(await msg.isVisible(), true);
  assert.match(await msg.textContent(), /modal\.positions\[2\].*greater than the node before/);
  assert.equal(await positions.getAttribute('aria-invalid'), 'true');
  assert.match(await page.getByTestId('error').textContent(), /modal\.positions\[2\]/);
  await shot('modal-bad-positions');
  // Quasi-steady derivatives: their inputs appear with the source; a required one left empty is named.
  await page.selectOption('[name="derivatives"]', 'quasi_steady');
  assert.equal(await page.locator('[name="derivatives.quasi_steady.lift_slope"]').isVisible(), true);
  await page.fill('[name="derivatives.quasi_steady.depth_ratio"]', '0.14');
  await page.fill('[name="derivatives.quasi_steady.drag"]', '0.7');
  await page.fill('[name="derivatives.quasi_steady.moment_slope"]', '1.2');
  const { model, errors } = await page.evaluate(() => window.stripflutter.form.toModel());
  assert.deepEqual(errors.map((e) => e.field), ['derivatives.quasi_steady.lift_slope']);
  assert.deepEqual(model.derivatives, { quasi_steady: { depth_ratio: 0.14, drag: 0.7, moment_slope: 1.2 } });
});

/**
 * The seed plate's modes exported at the default 41 nodes and integrated by the trapezoidal rule
 * reproduce the strip deck's multi-mode critical speed to 5.3e-8 (tests/modal_model.rs, the
 * convergence table in the note); 1e-6 leaves room for nothing else.
 */
const ROUND_TRIP = 1e-6;

test('round trip in the page: the deck\'s modes exported as a modal model run to the deck\'s flutter speed', async ({ page, url }) => {
  await open(page, url, QUIET);
  assert.equal(await runPreset(page, 'seed-plate'), 'done');
  const deck = await num(page, 'critical-wind-speed');
  await page.getByTestId('modal-export').click();
  await page.waitForFunction(() => document.body.dataset.modalExport === 'done');
  assert.equal(await waitRun(page), 'done');
  assert.equal(await page.getByTestId('tab-modal').getAttribute('aria-selected'), 'true');
  const model = await page.evaluate(() => window.stripflutter.state.model);
  assert.equal(model.modal.positions.length, 41);
  assertClose(await num(page, 'critical-wind-speed'), deck, ROUND_TRIP, 'modal U_F against the strip deck');
  // Undo brings back the deck and its results.
  await page.getByTestId('undo-load').click();
  assert.equal(await page.getByTestId('tab-deck').getAttribute('aria-selected'), 'true');
  assert.equal(await num(page, 'critical-wind-speed'), deck);
});
