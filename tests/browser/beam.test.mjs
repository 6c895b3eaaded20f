// The deck given by its beam properties (issue 22): the Kap Shui Mun preset loads into the beam
// editor (www/js/section/beam.js), which shows the box the engine built with its properties
// beside the requested ones; a torsion constant no box reaches is named at its input; the preset
// runs. The checks read the page's data hooks, not pixels.
import { test, assert, assertClose } from './harness.mjs';
import { open, waitRun, hashOf } from './page-helpers.mjs';

/** A first model that does not run on opening (as tests/browser/trust.test.mjs opens the page). */
const QUIET = hashOf({ wind_speed: { from: 1, to: 2, step: 1 } });
/** The built box's properties come from its strips; the builder solves to 1e-12 (data-value holds all digits). */
const BUILT = 1e-9;

test('beam deck: Kap Shui Mun shows its built box beside Table 4, refuses an unreachable J, and runs', async ({ page, url, shot }) => {
  await open(page, url, QUIET);
  await page.getByTestId('preset').selectOption('kap-shui-mun');
  await page.waitForSelector('#beam-deck-mount[data-built="shown"]');
  assert.equal(await page.getByTestId('deck-kind').inputValue(), 'beam');
  assert.ok(!(await page.locator('.field[data-path="deck.thickness"]').isVisible()), 'a beam deck has no plate thickness');
  const cell = async (key, col) => Number(await page.getByTestId(`beam-built-${key}`).locator('td').nth(col).getAttribute('data-value'));
  // Table 4's main span: 191 and 2530 m4, asked for and built.
  for (const [key, v] of [['inertia-vertical', 191], ['inertia-lateral', 2530], ['mass', 64000]]) {
    assertClose(await cell(key, 0), v, 0, `${key} asked`);
    assertClose(await cell(key, 1) / v, 1, BUILT, `${key} built`);
  }
  assert.match(await page.getByTestId('beam-notes').textContent(), /lateral shear stiffness .* tied to J/);
  await shot();
  // A torsion constant above the closed box's: named at its input by the engine's rule.
  const j = page.getByTestId('beam-torsion-constant');
  await j.fill('1e5');
  await page.waitForSelector('#beam-deck-mount[data-built="none"]');
  assert.equal(await j.getAttribute('aria-invalid'), 'true');
  assert.match(await page.locator('#beam-deck-mount').textContent(), /must lie in .* never raises it/);
  // Back to the preset's J, it runs: no flutter to 95 m/s.
  await j.fill('37');
  await page.waitForSelector('#beam-deck-mount[data-built="shown"]');
  await page.getByTestId('run').click();
  assert.equal(await waitRun(page), 'done');
});
