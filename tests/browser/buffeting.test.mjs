// The buffeting panel (issue 23): the Great Belt section preset's buffeting against the IABSE
// TG3.1 benchmark (step 11c, Diana et al. 2020, as transcribed in knutankv/wawi
// tests/test_IABSE_step11c.py at 395f0fd), its plots drawn, the table showing the run's numbers,
// and the wind field form: doubling both intensities doubles every RMS (the response is linear
// in the turbulence).
import { test, assert } from './harness.mjs';
import { open, waitRun, runPreset, hashOf } from './page-helpers.mjs';

/** The benchmark's vertical RMS at 15, 30, 45, 60 m/s [m] and its 15 % spread. */
const STEP_11C_VERTICAL = [0.173, 0.5596, 0.9888, 1.5557];
const STEP_11C = 0.15;

test('buffeting panel: the Great Belt section against IABSE step 11c, plots, table, the wind form', async ({ page, url, shot, problems }) => {
  await open(page, url, hashOf({ wind_speed: { from: 1, to: 2, step: 1 } })); // no auto-run
  assert.equal(await runPreset(page, 'great-belt-section'), 'done');
  const rms = () => page.evaluate(() => window.stripflutter.state.result.buffeting.points[0].rms);
  const first = await rms();
  first.vertical.forEach((v, i) => {
    assert.ok(Math.abs(v / STEP_11C_VERTICAL[i] - 1) < STEP_11C, `vertical RMS at speed ${i}: ${v} against ${STEP_11C_VERTICAL[i]}`);
  });
  for (const kind of ['buffeting-rms', 'buffeting-peak', 'buffeting-spectra']) {
    await page.waitForFunction((k) => document.querySelector(`[data-testid=${k}]`)?.dataset.drawn === 'true', kind);
  }
  // A section has one point: no plot along the span.
  assert.equal(await page.getByTestId('buffeting-span').isVisible(), false);
  // The table shows the run's numbers (4 digits): row 3 is 45 m/s.
  const cells = await page.locator('[data-testid=buffeting-table] tr').nth(3).locator('td').allTextContents();
  assert.equal(Number(cells[1]), 45);
  assert.ok(Math.abs(Number(cells[3]) / first.vertical[2] - 1) < 1e-3, `table ${cells[3]} against ${first.vertical[2]}`);
  await page.getByTestId('buffeting-panel').scrollIntoViewIfNeeded();
  await shot('buffeting-panel');
  // The form: both intensities doubled, applied and run.
  await page.getByTestId('buffeting-intensity-u').fill('0.2');
  await page.getByTestId('buffeting-intensity-w').fill('0.1');
  await page.getByTestId('buffeting-apply').click();
  assert.equal(await waitRun(page), 'done');
  await page.waitForFunction(() => window.stripflutter.state.result.buffeting.points[0].rms.vertical[0] > 0.3);
  const second = await rms();
  for (const d of ['lateral', 'vertical', 'torsion']) {
    second[d].forEach((v, i) => assert.ok(Math.abs(v / first[d][i] - 2) < 1e-9, `${d} at speed ${i}: ${first[d][i]} -> ${v}`));
  }
  assert.deepEqual(problems, []);
});
