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
    assert.equal(shown.warnings, false, `${name} opens with a warning: ${shown.text}`);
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
