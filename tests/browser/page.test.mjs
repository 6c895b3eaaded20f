// The calculator page against the analysis API: presets with independently known answers,
// validation messages next to their inputs, cancel, panics, URL, files, plots and accessibility.
import { readFileSync } from 'node:fs';
import { test, assert, assertClose } from './harness.mjs';
import { open, waitRun, runPreset, num, hashOf, plotData } from './page-helpers.mjs';

const TWO_PI = 2 * Math.PI;


// Hodges & Pierce (2002, Sec. 5.6) typical section: a = -1/5, x_a = 1/10, mu = 20, r^2 = 6/25,
// w_h/w_a = 2/5; b = 1 m, f_a = 1 Hz. Flutter at U/(b w_a) ~ 2.18, w/w_a ~ 0.65 (read off their plot).
const HODGES_PIERCE = (() => {
  const rho = 1.225;
  const m = 20 * Math.PI * rho;
  return {
    section: {
      width: 2, mass: m, mass_moment: 0.24 * m, heave_frequency_hz: 0.4, torsion_frequency_hz: 1,
      heave_damping_ratio: 0, torsion_damping_ratio: 0, elastic_axis: -0.2, mass_offset: 0.1,
    },
    air_density: rho,
    derivatives: { theodorsen: 'exact' },
    wind_speed: { from: 0.5, to: 25, step: 0.25 },
  };
})();

test('first visit: the default example is computed and shown', async ({ page, url, shot, problems }) => {
  await open(page, url);
  assert.equal(await waitRun(page), 'done');
  assert.equal(await page.getByTestId('preset').inputValue(), 'seed-plate');
  await page.waitForFunction(() => document.querySelector('[data-testid=plot-log-decrement]').dataset.drawn === 'true');
  await shot('first-visit');
  assert.deepEqual(problems, []);
});

test('Hodges-Pierce preset: flutter speed and frequency match the textbook', async ({ page, url }) => {
  await open(page, url, hashOf({ wind_speed: { from: 1, to: 2, step: 1 } })); // no auto-run
  assert.equal(await runPreset(page, 'hodges-pierce'), 'done');
  const u = await num(page, 'critical-wind-speed');
  const f = await num(page, 'critical-frequency');
  // b = 1 m, w_a = 2 pi rad/s: U/(b w_a) ~ 2.18 and f/f_a = w/w_a ~ 0.65, two digits read off a plot.
  assert.ok(Math.abs(u / TWO_PI / 2.18 - 1) < 0.02, `U/(b w_a) = ${u / TWO_PI}`);
  assert.ok(Math.abs(f / 0.65 - 1) < 0.03, `w/w_a = ${f}`);
  // The displayed text is the plain number.
  assertClose(Number(await page.getByTestId('critical-wind-speed').textContent()), u, 1e-4, 'shown U_F');
  // A section model: the section tab is the one selected.
  assert.equal(await page.getByTestId('tab-section').getAttribute('aria-selected'), 'true');
});

test('seed plate: modal table matches the paper (Table 1) and flutter is near 113 m/s', async ({ page, url, shot }) => {
  await open(page, url, hashOf({ wind_speed: { from: 1, to: 2, step: 1 } }));
  assert.equal(await runPreset(page, 'seed-plate'), 'done');
  const rows = await page.locator('[data-testid=modes-table] tbody tr').evaluateAll((trs) =>
    trs.map((tr) => [...tr.children].map((c) => c.textContent)),
  );
  const table1 = { 'symmetric heave 1': 0.0189, 'antisymmetric heave 1': 0.0755, 'symmetric heave 2': 0.1702, 'torsion 1': 0.205, 'torsion 2': 0.415 };
  for (const [shape, hz] of Object.entries(table1)) {
    const row = rows.find((r) => r[3] === shape);
    assert.ok(row, `row ${shape} in ${JSON.stringify(rows)}`);
    assert.ok(Math.abs(Number(row[1]) / hz - 1) < 0.015, `${shape}: ${row[1]} Hz vs ${hz} Hz`);
  }
  // Naderian et al. (2019) Sec. 6.1: coupled flutter near 113 m/s; the 2-DOF equivalent gives
  // 112.1 m/s at 0.1067 Hz (notes Sec. 8), which tests/flutter_plate.rs checks natively. The
  // page runs the same code compiled to wasm, so it must give the native result (recorded by
  // tests/regression_presets.rs: 112.0916 m/s, 0.106714 Hz) up to the last bits of libm's
  // functions, which move the converged critical point by far less than SAME_AS_NATIVE (the
  // bench test holds the 2x10 runs to the same bound).
  const SAME_AS_NATIVE = 1e-9;
  const native = JSON.parse(readFileSync(new URL('../reference/presets/seed-plate.json', import.meta.url), 'utf8')).flutter;
  const u = await num(page, 'critical-wind-speed');
  const f = await num(page, 'critical-frequency');
  assertClose(u / native.critical_wind_speed, 1, SAME_AS_NATIVE, `U_F = ${u} against the native build`);
  assertClose(f / native.critical_frequency_hz, 1, SAME_AS_NATIVE, `f_F = ${f} against the native build`);
  assert.match(await page.getByTestId('critical-branch').textContent(), /torsion 1/);
  for (const id of ['plot-log-decrement', 'plot-frequency', 'plot-flutter-mode', 'plot-mode-shape']) {
    assert.equal(await page.getByTestId(id).getAttribute('data-drawn'), 'true', id);
  }
  await shot('seed-plate');
});

test('stiff deck: no flutter in range is said plainly, not as a number', async ({ page, url }) => {
  await open(page, url, hashOf({ wind_speed: { from: 1, to: 2, step: 1 } }));
  assert.equal(await runPreset(page, 'stiff-deck'), 'done');
  assert.equal(await page.getByTestId('critical-wind-speed').getAttribute('data-value'), null);
  assert.ok(Number.isNaN(Number(await page.getByTestId('critical-wind-speed').textContent())));
  assert.match(await page.getByTestId('critical-branch').textContent(), /no flutter/);
});

test('a sweep that starts above flutter reports U_F as an upper bound, marked at the value', async ({ page, url }) => {
  // The seed plate flutters at 112.09 m/s (its 2-DOF section 112.1, notes Sec. 8): from 120 m/s its
  // torsion branch is unstable at the first speed, so U_F <= 120 m/s is all the sweep can say.
  await open(page, url);
  await page.getByTestId('preset').selectOption('seed-plate');
  await page.fill('[name="wind_speed.from"]', '120');
  await page.fill('[name="wind_speed.to"]', '150');
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'done');
  assert.equal(await num(page, 'critical-wind-speed'), 120);
  assert.equal(await page.getByTestId('critical-upper-bound').isVisible(), true);
  assert.equal(await page.getByTestId('critical-approximate').isVisible(), false);
  // The seed plate from its default range: a refined crossing, no mark.
  await page.fill('[name="wind_speed.from"]', '1');
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'done');
  assert.equal(await page.getByTestId('critical-upper-bound').isVisible(), false);
});

test('invalid input: each message sits next to its input', async ({ page, url, shot }) => {
  await open(page, url, hashOf({ wind_speed: { from: 1, to: 2, step: 1 } }));
  await page.getByTestId('preset').selectOption('seed-plate');
  await page.fill('[name="deck.span"]', '-300');
  await page.fill('[name="mesh.sections"]', '0');
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'invalid');
  for (const path of ['deck.span', 'mesh.sections']) {
    const msg = page.locator(`[data-error-for="${path}"]`);
    assert.equal(await msg.isVisible(), true, `message for ${path}`);
    assert.ok((await msg.textContent()).length > 3, `message for ${path}: ${await msg.textContent()}`);
    assert.equal(await page.locator(`[name="${path}"]`).getAttribute('aria-invalid'), 'true');
  }
  assert.equal(await page.getByTestId('error').isVisible(), true);
  assert.match(await page.getByTestId('error').textContent(), /deck\.span/);
  await shot('invalid-input');
  // A custom support with an unknown restraint: the message sits by that support.
  await page.fill('[name="deck.span"]', '300');
  await page.fill('[name="mesh.sections"]', '10');
  await page.selectOption('[name="supports.start"]', 'custom');
  await page.fill('[name="supports.start.restrain"]', 'u, q');
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'invalid');
  assert.match(await page.locator('[data-error-for="supports.start"]').textContent(), /"q"|q/);
  assert.equal(await page.locator('[data-error-for="deck.span"]').isVisible(), false);
  // Not a number at all: caught in the page, before the engine.
  await page.fill('[name="deck.span"]', 'three hundred');
  await page.getByTestId('run').click();
  assert.match(await page.locator('[data-error-for="deck.span"]').textContent(), /not a number/);
});

test('numbers with units: 35 GPa is 3.5e10, 300 m is 300, a wrong unit is refused at its field, a decimal comma is read', async ({ page, url }) => {
  await open(page, url, hashOf({ wind_speed: { from: 1, to: 2, step: 1 } }));
  await page.getByTestId('preset').selectOption('seed-plate');
  const read = async (name, text) => {
    await page.fill(`[name="${name}"]`, text);
    const m = await page.evaluate(() => window.stripflutter.form.toModel());
    return { value: name.split('.').reduce((o, k) => o?.[k], m.model), errors: m.errors };
  };
  const ok = [
    ['deck.young_modulus', '35 GPa', 35e9],
    ['deck.young_modulus', '35GPa', 35e9],
    ['deck.young_modulus', '35G', 35e9],
    ['deck.young_modulus', '3.5e10', 3.5e10],
    ['deck.young_modulus', '35000 MPa', 35e9],
    ['deck.span', '300 m', 300],
    ['deck.span', '0.3 km', 300],
    ['deck.thickness', '250 mm', 0.25],
    ['deck.density', '2.5 t/m3', 2500],
    ['deck.density', '2.5 t/m³', 2500],
    ['air_density', '1.225 kg/m3', 1.225],
    ['damping_ratio', '0.5 %', 0.005],
    ['deck.width', '2,5', 2.5],
    ['deck.poisson_ratio', '1/6', 1 / 6],
  ];
  for (const [name, text, value] of ok) {
    const r = await read(name, text);
    assert.deepEqual(r.errors, [], `${name} = ${text}`);
    assertClose(r.value, value, 1e-15, `${name} = ${text}`);
  }
  // A unit of another quantity, a detached or colliding prefix, an ambiguous comma: refused,
  // with the reason, at the field.
  const bad = [
    ['deck.span', '300 kg/m', /is a mass per unit length .* this field is a length/],
    ['deck.young_modulus', '35 G', /prefix G apart from its number: write 35G/],
    ['deck.young_modulus', '35000M', /M, which is not a prefix here \(m is metres\)/],
    ['deck.width', '1,500', /ambiguous/],
    ['deck.poisson_ratio', '0.3 %', /unknown unit|this field is a pure number/],
  ];
  for (const [name, text, re] of bad) {
    await page.fill(`[name="${name}"]`, text);
    await page.getByTestId('run').click();
    assert.equal(await waitRun(page), 'invalid', `${name} = ${text}`);
    assert.match(await page.locator(`[data-error-for="${name}"]`).textContent(), re, `${name} = ${text}`);
    await page.getByTestId('preset').selectOption('seed-plate');
  }
});

test('300 m in Span runs the same structure as span 300 (the model the command line reads)', async ({ page, url }) => {
  await open(page, url, hashOf({ wind_speed: { from: 1, to: 2, step: 1 } }));
  await page.getByTestId('preset').selectOption('seed-plate');
  await page.fill('[name="deck.span"]', '300');
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'done');
  const plain = await page.evaluate(() => window.stripflutter.state.result.flutter.critical_wind_speed);
  await page.fill('[name="deck.span"]', '300 m');
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'done');
  assert.equal(await page.evaluate(() => window.stripflutter.state.model.deck.span), 300);
  assert.equal(await page.evaluate(() => window.stripflutter.state.result.flutter.critical_wind_speed), plain);
});

test('fields show their units, defaults and values from the wasm field table, readably', async ({ page, url }) => {
  await open(page, url, hashOf({ wind_speed: { from: 1, to: 2, step: 1 } }));
  await page.getByTestId('preset').selectOption('seed-plate');
  const table = await page.evaluate(() => [...window.stripflutter.fields.byPath.values()]);
  assert.ok(table.length > 20);
  for (const f of table) {
    const input = page.locator(`[name="${f.path}"]`);
    if ((await input.count()) === 0) continue;
    const unit = await page.locator(`#f-${f.path.replace(/[^a-zA-Z0-9_]/g, '-')}-unit`).textContent();
    const shown = f.unit === '-' ? '–' : f.unit.replace(/m4\b/g, 'm⁴').replace(/m3\b/g, 'm³').replace(/m2\b/g, 'm²').replace(/ /g, '·');
    assert.equal(unit, shown, f.path);
    if (f.default && typeof f.default.value === 'number') assert.equal(await input.getAttribute('placeholder'), `default ${f.default.value}`, f.path);
  }
  // Large and long numbers are shown readably; the exact value is kept while unedited.
  assert.equal(await page.inputValue('[name="deck.young_modulus"]'), '3.5e10');
  await page.evaluate(() => {
    const m = JSON.parse(window.stripflutter.example('seed-plate'));
    m.deck.poisson_ratio = 1 / 6;
    m.wind_speed.step = 76.96902001294994;
    window.stripflutter.form.load(m);
  });
  assert.equal(await page.inputValue('[name="deck.poisson_ratio"]'), '0.166667');
  assert.equal(await page.inputValue('[name="wind_speed.step"]'), '76.969');
  const m = await page.evaluate(() => window.stripflutter.form.toModel().model);
  assert.equal(m.deck.poisson_ratio, 1 / 6);
  assert.equal(m.wind_speed.step, 76.96902001294994);
});

test('progress is reported and cancel stops the run; the page stays usable', async ({ page, url }) => {
  await open(page, url, hashOf({ wind_speed: { from: 1, to: 2, step: 1 } }));
  await page.getByTestId('preset').selectOption('seed-plate-full');
  // A fine sweep on a finer mesh (near the 10000 wind speed limit) so that the run is long enough to cancel.
  await page.fill('[name="wind_speed.step"]', '0.015');
  await page.fill('[name="mesh.sections"]', '30');
  await page.getByTestId('run').click();
  await page.waitForFunction(() => Number(document.querySelector('[data-testid=progress]').value) > 0);
  assert.equal(await page.getByTestId('progress').isVisible(), true);
  // The page answers clicks while the worker computes: input latency (handler time minus the
  // event's own time stamp) under 200 ms, measured in the page, while the run is still going.
  await page.evaluate(() => {
    document.body.addEventListener('click', (e) => { window.__clickLatency = performance.now() - e.timeStamp; }, { once: true });
  });
  await page.mouse.click(2, 2);
  await page.waitForFunction(() => window.__clickLatency !== undefined);
  const latency = await page.evaluate(() => window.__clickLatency);
  assert.equal(await page.evaluate(() => document.body.dataset.run), 'running');
  assert.ok(latency < 200, `click answered after ${latency} ms`);
  await page.getByTestId('cancel').click();
  assert.equal(await waitRun(page), 'cancelled');
  assert.match(await page.getByTestId('run-status').textContent(), /Cancelled/);
  assert.equal(await page.getByTestId('run').isDisabled(), false);
  // A fresh worker answers at once.
  assert.equal(await runPreset(page, 'hodges-pierce'), 'done');
  assert.ok((await num(page, 'critical-wind-speed')) > 0);
});

test('a panic in the engine is shown readably and the page stays usable', async ({ page, url }) => {
  await open(page, url, hashOf({ wind_speed: { from: 1, to: 2, step: 1 } }));
  await page.evaluate(() => window.stripflutter.selfTestPanic());
  const text = await page.getByTestId('error').textContent();
  assert.match(text, /Internal error/);
  assert.match(text, /deliberate panic for the self-test/);
  assert.equal(await runPreset(page, 'hodges-pierce'), 'done');
  assert.equal(await page.getByTestId('error').isVisible(), false);
});

test('the model travels in the URL hash', async ({ page, url }) => {
  const model = structuredClone(HODGES_PIERCE);
  model.wind_speed.to = 20;
  await open(page, url, hashOf(model));
  assert.equal(await page.inputValue('[name="wind_speed.to"]'), '20');
  assert.equal(await page.inputValue('[name="section.torsion_frequency_hz"]'), '1');
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'done');
  const u = await num(page, 'critical-wind-speed');
  assert.ok(Math.abs(u / TWO_PI / 2.18 - 1) < 0.02, `U/(b w_a) = ${u / TWO_PI}`);
  // Editing a field rewrites the hash.
  await page.fill('[name="wind_speed.to"]', '22');
  await page.waitForFunction(() => decodeURIComponent(location.hash).includes('"to":22'));
  // ... and says that the results shown are for the model before the edit.
  assert.equal(await page.getByTestId('stale').isVisible(), true);
});

test('save and load the model as JSON', async ({ page, url }) => {
  await open(page, url, hashOf(HODGES_PIERCE));
  const [dl] = await Promise.all([page.waitForEvent('download'), page.getByTestId('save-json').click()]);
  const saved = JSON.parse(readFileSync(await dl.path(), 'utf8'));
  assert.deepEqual(saved.section, HODGES_PIERCE.section);
  assert.deepEqual(saved.wind_speed, HODGES_PIERCE.wind_speed);
  saved.wind_speed.step = 0.5;
  saved.section.heave_frequency_hz = 0.3;
  await page.getByTestId('load-json').setInputFiles({ name: 'changed.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(saved)) });
  await page.waitForFunction(() => document.querySelector('[name="wind_speed.step"]').value === '0.5');
  assert.equal(await page.inputValue('[name="section.heave_frequency_hz"]'), '0.3');
});

test('CSV export: one row per wind speed and branch', async ({ page, url }) => {
  await open(page, url, hashOf(HODGES_PIERCE));
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'done');
  const [dl] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-csv').click()]);
  const lines = readFileSync(await dl.path(), 'utf8').trim().split('\n');
  assert.equal(lines[0], 'mode,shape,wind_speed_m_s,frequency_hz,log_decrement,damping_ratio');
  const result = await page.evaluate(() => window.stripflutter.state.result);
  // 0.5 to 25 m/s by 0.25: 99 wind speeds, for each of the section's two branches.
  const speeds = Math.round((25 - 0.5) / 0.25) + 1;
  assert.equal(result.flutter.branches.length, 2);
  assert.equal(lines.length - 1, 2 * speeds);
  const first = lines[1].split(',');
  assert.equal(Number(first[2]), 0.5);
  assert.equal(Number(first[0]), result.flutter.branches[0].mode);
});

test('plots: canvases sized by devicePixelRatio, hover and keyboard readouts, PNG download', async ({ page, url, shot }) => {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Emulation.setDeviceMetricsOverride', { width: 1280, height: 900, deviceScaleFactor: 2, mobile: false });
  await open(page, url, hashOf(HODGES_PIERCE));
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'done');
  const canvas = page.getByTestId('plot-log-decrement');
  const size = await canvas.evaluate((c) => ({ w: c.width, h: c.height, cw: c.clientWidth, ch: c.clientHeight, dpr: devicePixelRatio }));
  assert.equal(size.dpr, 2);
  assert.ok(Math.abs(size.w - 2 * size.cw) <= 1 && Math.abs(size.h - 2 * size.ch) <= 1, JSON.stringify(size));
  // The canvas is not blank: it holds more than one colour.
  const colours = await canvas.evaluate((c) => {
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    const seen = new Set();
    for (let i = 0; i < d.length; i += 4 * 97) seen.add(`${d[i]},${d[i + 1]},${d[i + 2]}`);
    return seen.size;
  });
  assert.ok(colours > 3, `${colours} colours`);
  // Hover in the middle of the plot: the readout gives a wind speed inside the sweep.
  await canvas.scrollIntoViewIfNeeded();
  const box = await canvas.boundingBox();
  await page.mouse.move(box.x + box.width * 0.55, box.y + box.height * 0.45);
  const readout = page.getByTestId('readout-log-decrement');
  await page.waitForFunction(() => document.querySelector('[data-testid=readout-log-decrement]').textContent.startsWith('U ='));
  const x = Number(await readout.getAttribute('data-x'));
  assert.ok(x > 0.5 && x < 25, `hover U = ${x}`);
  // Keyboard: focus the plot, Home then → reads the second wind speed, 0.75 m/s.
  await canvas.focus();
  await page.keyboard.press('Home');
  await page.keyboard.press('ArrowRight');
  assert.match(await readout.textContent(), /^U = 0\.75 m\/s — mode 1/);
  const [dl] = await Promise.all([page.waitForEvent('download'), page.getByTestId('png-log-decrement').click()]);
  const png = readFileSync(await dl.path());
  assert.deepEqual([...png.subarray(1, 4)].map((c) => String.fromCharCode(c)).join(''), 'PNG');
  await shot('plots-dpr2');
});

test('accessibility: every control is labelled, tabs work by keyboard, print hides the controls', async ({ page, url }) => {
  await open(page, url, hashOf({ wind_speed: { from: 1, to: 2, step: 1 } }));
  const unlabelled = await page.evaluate(() =>
    [...document.querySelectorAll('input, select, textarea, button')]
      .filter((el) => !(el.labels && el.labels.length) && !el.getAttribute('aria-label') && !el.textContent.trim() && el.type !== 'file')
      .map((el) => el.outerHTML.slice(0, 80)),
  );
  assert.deepEqual(unlabelled, []);
  await page.getByTestId('tab-deck').focus();
  await page.keyboard.press('ArrowRight');
  assert.equal(await page.getByTestId('tab-section').getAttribute('aria-selected'), 'true');
  assert.equal(await page.locator('[name="section.mass"]').isVisible(), true);
  assert.equal(await page.locator('[name="deck.span"]').isVisible(), false);
  // Visible focus: a focused input gets an outline.
  await page.locator('[name="section.mass"]').focus();
  await page.keyboard.press('Tab');
  const outline = await page.evaluate(() => getComputedStyle(document.activeElement).outlineStyle);
  assert.notEqual(outline, 'none');
  await page.emulateMedia({ media: 'print' });
  assert.equal(await page.getByTestId('run').isVisible(), false);
  await page.emulateMedia({ media: 'screen' });
});

test('fields with a default may be left empty; required ones may not', async ({ page, url }) => {
  await open(page, url, hashOf(HODGES_PIERCE));
  await page.fill('[name="section.elastic_axis"]', '');
  await page.fill('[name="air_density"]', '');
  let m = await page.evaluate(() => window.stripflutter.form.toModel());
  assert.deepEqual(m.errors, []);
  assert.equal(m.model.section.elastic_axis, undefined);
  assert.equal(m.model.air_density, undefined);
  await page.fill('[name="section.mass"]', '');
  m = await page.evaluate(() => window.stripflutter.form.toModel());
  assert.deepEqual(m.errors.map((e) => e.field), ['section.mass']);
});

test('a narrow (phone) screen: one column, no sideways scrolling', async ({ page, url }) => {
  await page.setViewportSize({ width: 400, height: 850 });
  await open(page, url);
  assert.equal(await waitRun(page), 'done');
  const { scroll, inner } = await page.evaluate(() => ({ scroll: document.documentElement.scrollWidth, inner: innerWidth }));
  assert.ok(scroll <= inner, `page is ${scroll} px wide in a ${inner} px window`);
  const c = await page.getByTestId('plot-log-decrement').evaluate((el) => [el.width, el.clientWidth]);
  assert.equal(c[0], c[1], 'canvas buffer = CSS width at devicePixelRatio 1');
});

// Flat-plate derivatives in this tool's convention (h up, alpha nose-up, full width B, K = B w / U),
// from Theodorsen's lift and moment with R. T. Jones' C(k), k = K/2 — tabulated against U/(f B) = 2 pi / K.
function flatPlateTable() {
  const jones = (k) => ({
    F: 1 - 0.165 / (1 + (0.0455 / k) ** 2) - 0.335 / (1 + (0.3 / k) ** 2),
    G: -(0.165 * 0.0455 / k) / (1 + (0.0455 / k) ** 2) - (0.335 * 0.3 / k) / (1 + (0.3 / k) ** 2),
  });
  const PI = Math.PI;
  const vr = [];
  const cols = { H1: [], H2: [], H3: [], H4: [], A1: [], A2: [], A3: [], A4: [] };
  for (let i = 0; i <= 300; i++) {
    const v = 0.5 * Math.pow(800, i / 300); // 0.5 .. 400
    const K = (2 * PI) / v;
    const { F: f, G: g } = jones(K / 2);
    const ki = 1 / K;
    const ki2 = ki * ki;
    vr.push(v);
    cols.H1.push(-2 * PI * f * ki);
    cols.H2.push(0.5 * PI * (1 + f) * ki + 2 * PI * g * ki2);
    cols.H3.push(2 * PI * f * ki2 - 0.5 * PI * g * ki);
    cols.H4.push(0.5 * PI + 2 * PI * g * ki);
    cols.A1.push(-0.5 * PI * f * ki);
    cols.A2.push(-0.125 * PI * (1 - f) * ki + 0.5 * PI * g * ki2);
    cols.A3.push(0.5 * PI * f * ki2 - 0.125 * PI * g * ki + PI / 64);
    cols.A4.push(0.5 * PI * g * ki);
  }
  return { convention: 'this_tool', reduced_velocity: vr, columns: cols };
}

test('a measured derivative table typed into the form: the tabulated flat plate flutters like Theodorsen', async ({ page, url }) => {
  await open(page, url, hashOf({ wind_speed: { from: 1, to: 2, step: 1 } }));
  assert.equal(await runPreset(page, 'seed-plate'), 'done');
  const theodorsen = await num(page, 'critical-wind-speed');
  await page.selectOption('[name="derivatives"]', 'table');
  await page.fill('[name="derivatives.table"]', JSON.stringify(flatPlateTable()));
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'done', await page.getByTestId('error').textContent());
  const tabulated = await num(page, 'critical-wind-speed');
  // Paper: near 113 m/s; the table interpolates the same derivatives, so the speeds agree closely.
  assert.ok(Math.abs(tabulated / 113 - 1) < 0.02, `U_F = ${tabulated}`);
  assert.ok(Math.abs(tabulated / theodorsen - 1) < 0.005, `table ${tabulated} vs Theodorsen ${theodorsen}`);
  // The table survives the URL round trip.
  assert.match(decodeURIComponent(await page.evaluate(() => location.hash)), /"reduced_velocity"/);
});

test('the derivatives the run used are plotted against reduced velocity', async ({ page, url }) => {
  await open(page, url);
  assert.equal(await runPreset(page, 'seed-plate'), 'done');
  assert.equal(await page.getByTestId('plot-derivatives').getAttribute('data-drawn'), 'true');
  const d = await plotData(page, 'derivatives');
  // The flat plate: exactly H1-H4 and A1-A4 (notes Sec. 5); H1 = -2 pi F / K with Jones' F at
  // k = K/2 and K = 2 pi / (U/fB), computed here independently of the engine.
  assert.deepEqual(Object.keys(d.columns).sort(), ['A1', 'A2', 'A3', 'A4', 'H1', 'H2', 'H3', 'H4']);
  const i = 30;
  const K = (2 * Math.PI) / d.reduced_velocity[i];
  const k = K / 2;
  const F = 1 - 0.165 / (1 + (0.0455 / k) ** 2) - 0.335 / (1 + (0.3 / k) ** 2);
  assertClose(d.columns.H1[i], (-2 * Math.PI * F) / K, 1e-12, 'H1');
});

test('a large mesh is flagged with its estimated cost before it runs; a pasted table is plotted before running', async ({ page, url }) => {
  await open(page, url);
  assert.equal(await runPreset(page, 'seed-plate'), 'done');
  assert.equal(await page.getByTestId('size-warning').isHidden(), true);
  // 8 x 200: 4 * 9 * 203 = 7308 unknowns, about 8 s multi-mode: warned, then refused by the
  // validation's hard limit (6000 unknowns) with the reason at the field.
  await page.fill('[name="mesh.strips"]', '8');
  await page.fill('[name="mesh.sections"]', '200');
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'invalid');
  assert.match(await page.getByTestId('size-warning').textContent(), /7308 unknowns/);
  // After a valid run, a table typed into the form is drawn back before the next run.
  await page.fill('[name="mesh.strips"]', '2');
  await page.fill('[name="mesh.sections"]', '10');
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'done');
  assert.equal(await page.getByTestId('size-warning').isHidden(), true);
  await page.selectOption('[name="derivatives"]', 'table');
  const table = { convention: 'this_tool', reduced_velocity: [2, 4, 8], columns: { H1: [-1, -2, -4], A2: [-0.1, -0.2, -0.3] } };
  await page.fill('[name="derivatives.table"]', JSON.stringify(table));
  await page.waitForFunction(() => { const d = window.stripflutter.plots.dataOf('derivatives'); return d?.columns && !('H3' in d.columns); });
  const d = await plotData(page, 'derivatives');
  assert.deepEqual(Object.keys(d.columns).sort(), ['A2', 'H1']);
  assertClose(d.reduced_velocity[0], 2, 1e-12, 'first reduced velocity');
  assertClose(d.columns.H1[0], -1, 1e-12, 'H1 at the first row');
});
