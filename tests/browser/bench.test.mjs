// Browser benchmark (issue 6): times the wasm build in Chromium on the paper's plate and writes
// test-output/browser-bench.json. Nothing is asserted about time. What is asserted: every run
// gives the flutter speed of the notes' two-degree-of-freedom check (so that a broken run is not
// timed as a fast one), the 2x10 runs give the native build's own numbers (the recorded preset
// results), and the module keeps within its size budget (issue 17: under 1.2 MB raw; the gzip
// size, what a server sends, is recorded beside it; docs/performance.md).
// `node tests/browser/bench.mjs` runs this alone.
//
// Issue 17: every row also has `native_ms`, the same model's `run` by the native release binary
// (target/release/stripflutter, when built) timed inside the process (`elapsed_ms`), and
// `wasm_over_native` (median in-wasm time over median native time); the presets that
// `stripflutter bench` times get rows too; and a 16-point study is timed with 1, 2 and all
// workers of the study pool (`study_speedup`).
import { gzipSync } from 'node:zlib';
import { spawnSync } from 'node:child_process';
import { existsSync, readFileSync, writeFileSync, mkdirSync, statSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { test, assert, assertClose } from './harness.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const REPEATS = 3;
const MESHES = [[2, 10], [4, 20]];
/** Full-mode runs of presets up to this many unknowns, as `stripflutter bench` (FULL_MODE_UNKNOWNS). */
const FULL_MODE_UNKNOWNS = 3000;
/** The study timed over 1, 2 and all workers: 16 full-mode points of the paper's 2x10 plate. */
const STUDY = { preset: 'seed-plate-full', vary: 'deck.thickness', from: 0.6, to: 1.2, steps: 16 };
const NATIVE = path.join(process.env.CARGO_TARGET_DIR ? path.resolve(process.env.CARGO_TARGET_DIR) : path.join(root, 'target'), 'release', 'stripflutter');
/**
 * Issue 22's full-mode speed cases: Kap Shui Mun's extended study around the flat-plate flutter
 * (tests/bridge_full_mode.rs), full-mode on the whole bridge, on the grid and with adaptive steps,
 * and the paper's plate on 8 x 80 (2933 unknowns) with adaptive steps (its grid run takes tens of
 * seconds: docs/performance.md).
 */
const ISSUE_22 = [
  { preset: 'kap-shui-mun', wind_speed: { from: 250, to: 350, step: 5 }, steps: 'grid' },
  { preset: 'kap-shui-mun', wind_speed: { from: 250, to: 350, step: 5 }, steps: 'adaptive' },
  { preset: 'seed-plate-full', mesh: { strips: 8, sections: 80 }, steps: 'adaptive' },
];
/** Issue 22: adaptive steps refine the same crossing as the grid, so U_F agrees to this. */
const SAME_CRITICAL = 1e-6;

/** Median in-process time [ms] of the native `run` of `json`, or null without a release build. */
function nativeMs(json) {
  if (!existsSync(NATIVE)) return null;
  const all = [];
  for (let i = 0; i < REPEATS; i++) {
    const r = spawnSync(NATIVE, ['run', '-'], { input: json, encoding: 'utf8', maxBuffer: 1 << 28 });
    if (r.status !== 0) return null;
    all.push(JSON.parse(r.stdout).elapsed_ms);
  }
  return median(all);
}
// The notes' two-degree-of-freedom check of this plate (heave 1 and torsion 1 as a section, Jones'
// C), 112.1 m/s, unrounded as the section model computes it (the plate-section preset, recorded
// by tests/regression_presets.rs: 112.1034 m/s). The strip model on these meshes is measured
// 1.1e-4 (2x10) and 2.1e-4 (4x20) below it: the section takes Table 1's frequencies rounded to
// 4 digits (+-2.4e-4 on the torsion's) and the strips spread by 1.1e-4 (docs/model-format.md,
// "0.02 %"). Bound 3e-4.
const TWO_DOF_SPEED = JSON.parse(readFileSync(path.join(root, 'tests', 'reference', 'presets', 'plate-section.json'), 'utf8')).flutter.critical_wind_speed;
const TWO_DOF = 3e-4;
// The same code compiled to wasm: only the last bits of libm's transcendental functions may differ
// from the native build, which moves U_f by far less than this.
const SAME_AS_NATIVE = 1e-9;
// The native results of the 2x10 runs, as recorded by tests/regression_presets.rs.
const NATIVE_RESULTS = {
  multi_mode: JSON.parse(readFileSync(path.join(root, 'tests', 'reference', 'presets', 'seed-plate.json'), 'utf8')),
  full_mode: JSON.parse(readFileSync(path.join(root, 'tests', 'reference', 'presets', 'seed-plate-full.json'), 'utf8')),
};
// Size budget of the module, raw bytes of www/pkg/stripflutter_bg.wasm (issue 17: under 1.2 MB "or
// say what the growth buys"; docs/performance.md, "Module size"). The size work brought it to
// 1 194 141 B; issue 15's properties along the bridge then added 66 KB of its own code (segment
// checks and zones, slope ties and the serde of the new fields): 1 259 804 B.
// 1.3 MB left that growth room (1 294 716 B before issue 21). Issue 21's honest numbers then added
// 72 KB of their own code (error values that carry the offending value and its message, the
// validator's every-problem-in-one-round pass, the 18-derivative axis shift, lost-branch seeks,
// the estimates' assumptions and reasons): 1 366 849 B. 1.4 MB still catches a regression like
// issue 16's (+490 KB). Issue 23's buffeting then added 104 KB (its model block and validator
// rules, spectra, the coherence kernel, the response, four plots and their serde): 1 471 095 B
// (585 545 B gzip -9). 1.5 MB leaves that growth room and still catches a regression like issue
// 16's. Merged with issue 22 (beam decks, the bridge's complex profile LU, adaptive steps) and
// issue 24 (the import report, notes, per-segment properties, the unknowns count for the page) and
// their review fixes: 1 567 796 B. 1.6 MB leaves 32 KB and still catches a regression like issue
// 16's. The gzip size is recorded, not budgeted: it follows the raw size.
const BUDGET_BYTES = 1.6e6;

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};

test('bench: wasm timings in Chromium (recorded in test-output/browser-bench.json)', async ({ page, url, problems }) => {
  const out = { chromium: null, repeats: REPEATS, unit: 'ms', runs: [], first_result_ms: null, wasm: null };
  // Time from navigation to the first result shown (the default example, seed-plate 2x10), median of 3 loads.
  const loads = [];
  for (let i = 0; i < REPEATS; i++) {
    await page.goto(url + '?bench=' + i);
    await page.waitForSelector('body[data-run="done"]', { timeout: 120_000 });
    loads.push(Number(await page.evaluate(() => document.body.dataset.firstResultMs)));
  }
  out.first_result_ms = { median: median(loads), all: loads };
  out.chromium = await page.evaluate(() => navigator.userAgent);
  const base = await page.evaluate(() => JSON.parse(window.stripflutter.example('seed-plate')));
  for (const [strips, sections] of MESHES) {
    for (const method of ['multi_mode', 'full_mode']) {
      const model = structuredClone(base);
      model.mesh = { strips, sections };
      model.analysis = { ...model.analysis, method };
      const times = await page.evaluate(async ({ json, repeats }) => {
        const engine = window.stripflutter.engine;
        const all = [];
        let last;
        for (let i = 0; i < repeats; i++) {
          const t0 = performance.now();
          last = await engine.call('run', [json]);
          all.push({ wall: performance.now() - t0, wasm: last.elapsed_ms });
        }
        return { all, u: last.flutter.critical_wind_speed, unknowns: last.unknowns };
      }, { json: JSON.stringify(model), repeats: REPEATS });
      assertClose(times.u, TWO_DOF_SPEED, TWO_DOF, `${strips}x${sections} ${method}: U_F against the 2-DOF check`);
      if (strips === 2 && sections === 10) {
        const native = NATIVE_RESULTS[method].flutter.critical_wind_speed;
        assertClose(times.u, native, SAME_AS_NATIVE, `2x10 ${method}: U_F against the native build`);
      }
      const native = nativeMs(JSON.stringify(model));
      const inWasm = median(times.all.map((t) => t.wasm));
      out.runs.push({
        native_ms: native,
        wasm_over_native: native ? inWasm / native : null,
        mesh: `${strips}x${sections}`,
        method,
        unknowns: times.unknowns,
        critical_wind_speed: times.u,
        median_ms: median(times.all.map((t) => t.wall)),
        median_in_wasm_ms: median(times.all.map((t) => t.wasm)),
        all_ms: times.all.map((t) => t.wall),
      });
    }
  }
  // The presets `stripflutter bench` times (all but the plate and the 2-DOF sections).
  const names = await page.evaluate(() => window.stripflutter.exampleNames());
  out.presets = [];
  for (const name of names.filter((n) => !n.startsWith('seed-plate'))) {
    const preset = await page.evaluate((n) => JSON.parse(window.stripflutter.example(n)), name);
    if (preset.section) continue;
    let unknowns = 0;
    for (const method of ['multi_mode', 'full_mode']) {
      if (method === 'full_mode' && !(unknowns <= FULL_MODE_UNKNOWNS && preset.deck)) {
        out.presets.push({ preset: name, method, note: `skipped: ${unknowns} unknowns (timed up to ${FULL_MODE_UNKNOWNS}, or no deck)` });
        continue;
      }
      const model = { ...preset, analysis: { ...preset.analysis, method } };
      const json = JSON.stringify(model);
      const times = await page.evaluate(async ({ json, repeats }) => {
        const engine = window.stripflutter.engine;
        const all = [];
        let last;
        for (let i = 0; i < repeats; i++) {
          try {
            last = await engine.call('run', [json]);
          } catch (e) {
            return { error: e.message };
          }
          all.push(last.elapsed_ms);
        }
        return { all, unknowns: last.unknowns, u: last.flutter.critical_wind_speed };
      }, { json, repeats: REPEATS });
      if (times.error) {
        out.presets.push({ preset: name, method, note: times.error });
        continue;
      }
      unknowns = times.unknowns;
      const native = nativeMs(json);
      const inWasm = median(times.all);
      out.presets.push({ preset: name, method, unknowns: times.unknowns, critical_wind_speed: times.u, median_in_wasm_ms: inWasm, native_ms: native, wasm_over_native: native ? inWasm / native : null });
    }
  }
  // Issue 22: Kap Shui Mun's full-mode row is timed, not skipped.
  const ksm = out.presets.find((r) => r.preset === 'kap-shui-mun' && r.method === 'full_mode');
  assert.ok(ksm && ksm.median_in_wasm_ms > 0, `kap-shui-mun full_mode: ${ksm?.note ?? 'no row'}`);
  // Issue 22: the extended study, on the grid and with adaptive steps (the same U_F), and 8 x 80.
  out.issue_22 = [];
  for (const c of ISSUE_22) {
    const preset = await page.evaluate((n) => JSON.parse(window.stripflutter.example(n)), c.preset);
    const model = { ...preset, analysis: { ...preset.analysis, method: 'full_mode', steps: c.steps } };
    if (c.wind_speed) model.wind_speed = c.wind_speed;
    if (c.mesh) model.mesh = c.mesh;
    const json = JSON.stringify(model);
    const times = await page.evaluate(async ({ json, repeats }) => {
      const all = [];
      let last;
      for (let i = 0; i < repeats; i++) {
        last = await window.stripflutter.engine.call('run', [json]);
        all.push(last.elapsed_ms);
      }
      return { all, unknowns: last.unknowns, u: last.flutter.critical_wind_speed, source: last.flutter.critical_source, solved: last.flutter.branches[0].wind_speed.length };
    }, { json, repeats: REPEATS });
    out.issue_22.push({ ...c, unknowns: times.unknowns, critical_wind_speed: times.u, critical_source: times.source, speeds_solved: times.solved, median_in_wasm_ms: median(times.all), all_ms: times.all, native_ms: nativeMs(json) });
  }
  const [grid, adaptive, plate] = out.issue_22;
  // The extended study brackets its flutter (lateral 1's branch near 285 m/s), not an upper bound at its start.
  assert.equal(grid.critical_source, 'refined', 'the extended study finds and refines its flutter');
  assertClose(adaptive.critical_wind_speed, grid.critical_wind_speed, SAME_CRITICAL, 'adaptive against grid U_F');
  // The plate's flutter on 8 x 80 (docs/performance.md: 112.0786 m/s) against the two-degree-of-freedom check.
  assertClose(plate.critical_wind_speed, TWO_DOF_SPEED, TWO_DOF, '8 x 80 full-mode against the 2-DOF check');
  // The study pool: the same 16-point study with 1, 2 and all workers (results identical).
  const all = await page.evaluate(() => window.stripflutter.studyEngine.size);
  const study = await page.evaluate(async ({ s, counts }) => {
    const json = window.stripflutter.example(s.preset);
    const rows = [];
    for (const workers of counts) {
      const t0 = performance.now();
      const r = await window.stripflutter.studyEngine.call('study', [json, s.vary, s.from, s.to, s.steps], null, { workers });
      rows.push({ workers, ms: performance.now() - t0, speeds: r.points.map((p) => p.critical_wind_speed) });
    }
    return rows;
  }, { s: STUDY, counts: [...new Set([1, 2, all])] });
  for (const r of study) assert.deepEqual(r.speeds, study[0].speeds, `study with ${r.workers} workers differs from 1 worker`);
  out.study_speedup = { ...STUDY, hardware_concurrency: await page.evaluate(() => navigator.hardwareConcurrency), rows: study.map((r) => ({ workers: r.workers, ms: r.ms, speedup: study[0].ms / r.ms })) };
  const wasmFile = path.join(root, 'www', 'pkg', 'stripflutter_bg.wasm');
  const bytes = readFileSync(wasmFile);
  out.wasm = { bytes: statSync(wasmFile).size, gzip_bytes: gzipSync(bytes, { level: 9 }).length, budget_bytes: BUDGET_BYTES };
  assert.ok(out.wasm.bytes <= BUDGET_BYTES, `wasm module ${out.wasm.bytes} B, budget ${BUDGET_BYTES} B`);
  mkdirSync(path.join(root, 'test-output'), { recursive: true });
  writeFileSync(path.join(root, 'test-output', 'browser-bench.json'), JSON.stringify(out, null, 2) + '\n');
  console.log(`       first result ${out.first_result_ms.median.toFixed(0)} ms; wasm ${out.wasm.bytes} B (${out.wasm.gzip_bytes} B gzip)`);
  for (const r of out.runs) console.log(`       ${r.mesh} ${r.method}: ${r.median_ms.toFixed(1)} ms (${r.unknowns} unknowns), wasm/native ${r.wasm_over_native?.toFixed(2) ?? '-'}`);
  for (const r of out.presets) console.log(`       ${r.preset} ${r.method}: ${r.note ?? `${r.median_in_wasm_ms.toFixed(1)} ms in wasm (${r.unknowns} unknowns), wasm/native ${r.wasm_over_native?.toFixed(2) ?? '-'}`}`);
  for (const r of out.issue_22) console.log(`       ${r.preset} ${r.mesh ? `${r.mesh.strips}x${r.mesh.sections}` : `${r.wind_speed.from}-${r.wind_speed.to} m/s`} full_mode ${r.steps}: ${r.median_in_wasm_ms.toFixed(0)} ms in wasm, native ${r.native_ms?.toFixed(0) ?? '-'} ms, ${r.speeds_solved} speeds solved, U_F ${r.critical_wind_speed}`);
  for (const r of out.study_speedup.rows) console.log(`       study ${STUDY.steps} points, ${r.workers} worker(s): ${r.ms.toFixed(0)} ms, speed-up ${r.speedup.toFixed(2)}`);
  assert.deepEqual(problems, []);
});
