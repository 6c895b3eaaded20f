// The bridge tab (issue 16): the Kap Shui Mun preset drawn as a wireframe with all its stays,
// turned from the keyboard, a mode animated on it, and a bad tower field named next to it. The
// checks read the page's data hooks (what is drawn, the view's angles, frames), not pixels.
import { readFileSync } from 'node:fs';
import { test, assert, assertClose } from './harness.mjs';
import { open, waitRun, hashOf } from './page-helpers.mjs';

/** A first model that does not run on opening (as tests/browser/trust.test.mjs opens the page). */
const QUIET = hashOf({ wind_speed: { from: 1, to: 2, step: 1 } });
/** The native run of the preset, recorded by tests/regression_presets.rs. */
const NATIVE = JSON.parse(readFileSync(new URL('../reference/presets/kap-shui-mun.json', import.meta.url), 'utf8'));
/**
 * Frequencies in the page against the native run: the same code compiled to wasm, so they agree
 * to round-off (libm and the order of operations differ); 1e-9 leaves room for the Lanczos
 * iteration to carry that round-off, far below any digit shown.
 */
const WASM_NATIVE = 1e-9;

const panel = '[data-testid="bridge-panel"]';

/** Load `kap-shui-mun` and wait for its wireframe. */
async function kapShuiMun(page, url) {
  await open(page, url, QUIET);
  await page.getByTestId('preset').selectOption('kap-shui-mun');
  await page.waitForSelector(`${panel}[data-drawing="drawn"]`);
}

test('bridge tab: Kap Shui Mun draws its 176 stays, turns with the arrow keys and animates a mode', async ({ page, url, shot }) => {
  await kapShuiMun(page, url);
  const drawn = await page.evaluate(() => window.stripflutter.bridge.view());
  // 2 towers x 2 sides x 2 legs x 22 stays; 2 towers and 2 piers.
  assert.equal(drawn.stays, 176);
  assert.equal(drawn.towers, 4);
  assert.equal(await page.locator(panel).getAttribute('data-stays'), '176');

  const canvas = page.getByTestId('bridge-wireframe');
  assert.ok(await canvas.getAttribute('aria-label'));
  const yaw = Number(await canvas.getAttribute('data-yaw'));
  const pitch = Number(await canvas.getAttribute('data-pitch'));
  await canvas.focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowUp');
  await page.waitForFunction((y) => Number(document.querySelector('[data-testid="bridge-wireframe"]').dataset.yaw) !== y, yaw);
  // One key press turns the view by KEY_STEP_DEG = 5 degrees.
  assert.equal(Number(await canvas.getAttribute('data-yaw')), yaw + 5);
  assert.equal(Number(await canvas.getAttribute('data-pitch')), pitch + 5);

  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'done');
  // The page computed the preset itself (its supports' bearing nodes kept by the form).
  const modes = await page.evaluate(() => window.stripflutter.state.result.modes);
  assert.equal(modes.length, NATIVE.modes.length);
  for (const [i, m] of modes.entries()) assertClose(m.frequency_hz, NATIVE.modes[i].frequency_hz, WASM_NATIVE, `mode ${m.number}`);
  // The modes table names the classes: the towers' modes and the deck's heave by symmetry.
  const classes = await page.locator('[data-testid="modes-table"] tbody tr td:nth-child(5)').allTextContents();
  assert.ok(classes.includes('tower'), classes.join(', '));
  assert.ok(classes.includes('symmetric heave') && classes.includes('antisymmetric heave'), classes.join(', '));
  assert.ok(classes.some((c) => c.endsWith('deck lateral')) && classes.some((c) => c.endsWith('torsion')), classes.join(', '));

  // The first symmetric heave mode animated on the wireframe: frames advance while it plays.
  const heave = await page.evaluate(() => window.stripflutter.state.modes.modes.find((m) => m.shape === 'symmetric heave 1').number);
  await page.getByTestId(`animate-mode-${heave}`).click();
  await page.waitForSelector(`${panel}[data-playing="true"][data-mode="mode:${heave}"]`);
  await page.waitForFunction(() => Number(document.querySelector('[data-testid="bridge-panel"]').dataset.frame) >= 3);
  await shot();
});

test('bridge tab: a bad tower field is shown next to it, named by the engine', async ({ page, url }) => {
  await kapShuiMun(page, url);
  const area = page.locator('[name="towers[0].area"]');
  await area.fill('-20');
  await page.waitForSelector(`${panel}[data-drawing="invalid"]`);
  const line = page.locator('[data-error-for="towers[0].area"]');
  assert.ok(await line.isVisible());
  assert.match(await line.textContent(), /greater than 0/);
  assert.equal(await area.getAttribute('aria-invalid'), 'true');
  // A run refuses it with the field's path in the summary.
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'invalid');
  assert.match(await page.getByTestId('error').textContent(), /towers\[0\]\.area/);
});

test('bridge tab: a tower’s leg segments are edited in its entry and checked by the engine', async ({ page, url }) => {
  await kapShuiMun(page, url);
  // The preset's lower legs: only I across differs from the leg's own (the fields left empty).
  const across = page.locator('[name="towers[0].segments[0].inertia_across"]');
  assert.equal(await across.inputValue(), '109.5');
  assert.equal(await page.locator('[name="towers[0].segments[0].to"]').inputValue(), '-8');
  const area = page.locator('[name="towers[0].segments[0].area"]');
  assert.equal(await area.inputValue(), '');
  assert.ok((await area.getAttribute('placeholder')).length > 0, 'the empty field shows what it defaults to');
  // A segment's top above the tower's is refused, named by its path, before any run.
  await page.locator('[name="towers[0].segments[0].to"]').fill('200');
  await page.waitForSelector(`${panel}[data-drawing="invalid"]`);
  const line = page.locator('[data-error-for="towers[0].segments[0].to"]');
  assert.ok(await line.isVisible());
  assert.match(await line.textContent(), /below the tower's top/);
  // Removed, the tower has no segments left in the model.
  await page.locator(`${panel} .bridge-segments button`, { hasText: 'Remove segment' }).first().click();
  await page.waitForSelector(`${panel}[data-drawing="drawn"]`);
  const towers = await page.evaluate(() => window.stripflutter.form.toModel().model.towers);
  assert.equal(towers[0].segments, undefined);
  assert.deepEqual(towers[1].segments, [{ to: -8, inertia_across: 109.5 }]);
  assert.equal(await page.locator('[name="towers[0].segments[0].to"]').count(), 0);
});

test('bridge tab: full-mode shows its estimated time from the speeds and factorisations its steps imply, adaptive below the grid', async ({ page, url }) => {
  await kapShuiMun(page, url);
  const warning = () => page.getByTestId('size-warning').textContent();
  // Nothing runs while the form is edited: the estimate is read from the form, not from a run.
  await page.selectOption('[name="analysis.method"]', 'full_mode');
  await page.waitForFunction(() => /whole bridge: about/.test(document.getElementById('size-warning').textContent));
  const grid = await warning();
  // The preset's 5 to 95 m/s by 5: 19 speeds.
  assert.match(grid, /all 19 wind speeds solved/, grid);
  await page.selectOption('[name="analysis.steps"]', 'adaptive');
  await page.waitForFunction(() => /adaptive steps/.test(document.getElementById('size-warning').textContent));
  const adaptive = await warning();
  assert.match(adaptive, /about 12 of 19 wind speeds solved/, adaptive);
  assert.notEqual(await page.evaluate(() => document.body.dataset.run), 'running');
  const seconds = (text) => Number(/about ([0-9.]+) s/.exec(text)[1]);
  const factorisations = (text) => Number(/about ([0-9]+) factorisations/.exec(text)[1]);
  assert.ok(seconds(adaptive) < seconds(grid), `adaptive ${adaptive} against grid ${grid}`);
  assert.ok(factorisations(adaptive) < factorisations(grid), `adaptive ${adaptive} against grid ${grid}`);
  // How close the estimate comes to a run's time is the browser bench's figure
  // (docs/performance.md, "The page's full-mode estimate"), not asserted here: a timed test on a
  // shared machine would race its load.
});
