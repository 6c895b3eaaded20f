// Steps every page test shares: open the page and wait for the engine, wait for a run to end,
// run a preset, read a result's full-precision value, put a model in the URL, the native program.
import { spawnSync } from 'node:child_process';
import { homedir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import assert from 'node:assert/strict';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');

/** The native program, built when missing or out of date (cargo decides). */
export function nativeBinary() {
  const env = { ...process.env, PATH: `${path.join(process.env.CARGO_HOME || path.join(homedir(), '.cargo'), 'bin')}${path.delimiter}${process.env.PATH}` };
  const r = spawnSync('cargo', ['build', '--release', '--quiet', '--bin', 'stripflutter'], { cwd: root, env, encoding: 'utf8' });
  assert.equal(r.status, 0, `cargo build --release: ${r.stderr}`);
  return path.join(path.resolve(root, process.env.CARGO_TARGET_DIR || 'target'), 'release', 'stripflutter');
}

/**
 * Open the page (optionally with a `#model=` hash) and wait until the page and wasm are ready;
 * `all`: show every part of the workspace (its "All" tab), as the page was before issue 24.
 */
export async function open(page, url, hash = '', { all = true } = {}) {
  await page.goto(url + hash);
  await page.waitForSelector('body[data-page="ready"]');
  await page.waitForSelector('body[data-wasm="ready"]');
  // Tests written before the workspace (issue 24) reach every input: the "All" view.
  if (all) await page.evaluate(() => window.stripflutter.workspace?.show('all'));
}

/** Wait for the current run to end; its final state (`done`, `error`, `invalid`, `cancelled`). */
export async function waitRun(page) {
  await page.waitForFunction(() => ['done', 'error', 'invalid', 'cancelled'].includes(document.body.dataset.run));
  return page.evaluate(() => document.body.dataset.run);
}

/** Pick preset `name`, run it, and return the run's final state. */
export async function runPreset(page, name) {
  await page.getByTestId('preset').selectOption(name);
  await page.getByTestId('run').click();
  return waitRun(page);
}

/** The full-precision number a result element holds in `data-value`. */
export const num = async (page, id) => Number(await page.getByTestId(id).getAttribute('data-value'));

/** The URL hash that carries `model`. */
export const hashOf = (model) => '#model=' + encodeURIComponent(JSON.stringify(model));

/** The data plot `kind` was last drawn with (main plots or the study's), read from the page's Plots. */
export const plotData = (page, kind) =>
  page.evaluate((k) => {
    const s = window.stripflutter;
    return s.plots?.dataOf(k) ?? s.teach?.study.plots.dataOf(k) ?? null;
  }, kind);
