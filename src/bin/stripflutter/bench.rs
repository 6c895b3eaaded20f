//! `stripflutter bench`: wall-clock cost of the modal analysis, the multi-mode and the full-mode
//! sweep of the paper's plate (`example seed-plate`) on growing meshes, against a dense
//! state-space eigen-solve of the same mesh measured in the same run.
//!
//! Each figure is the median of `repeats` runs, the runs of one mesh interleaved (modal,
//! multi-mode, full-mode, dense; then again) so that a change of the machine's load hits all
//! alike. Times are the thread's CPU time (`CLOCK_THREAD_CPUTIME_ID` on 64-bit Linux; wall-clock
//! elsewhere), which other processes on a shared machine disturb far less than wall-clock time;
//! the wall-clock medians are reported too. The figures that count are ratios within one run:
//! full-mode over multi-mode (the multi-mode run includes its modal analysis, as the paper's
//! comparison does), full-mode over one dense eigen-solve, and the growth exponents
//! `log(t2 / t1) / log(n2 / n1)` between two meshes.
//!
//! The yardstick is what a state-space method does at least once per wind speed and iteration:
//! the eigenvalues of `A = [[-M^-1 C, -M^-1 K], [I, 0]]` (order `2n`) by the real Schur form
//! ([`nalgebra::linalg::Schur::try_new`] with an iteration limit). Only the Schur form and its
//! eigenvalues are timed, not forming `A`. Its cost grows as `n^3`; a mesh whose predicted time
//! exceeds [`DenseOptions::limit_s`] is skipped and says so.

use std::time::Instant;

use nalgebra::DMatrix;
use serde::Serialize;
use serde_json::{json, Value};

use stripflutter::analysis;
use stripflutter::model::validate::{self, Limits};
use stripflutter::model::Method;
use stripflutter::Error;
use stripflutter::Result;

/// Meshes with at most this many unknowns get [`SMALL_MESH_REPEATS`] times the runs.
const SMALL_MESH: usize = 500;
/// Factor on the runs of a small mesh.
const SMALL_MESH_REPEATS: usize = 4;
/// Meshes of the issue, strips x sections.
pub const MESHES: [(usize, usize); 4] = [(2, 10), (4, 20), (8, 40), (8, 80)];
/// Natural modes computed per run (heave 1 and torsion 1 are among them on these meshes).
const MODES: usize = 10;
/// Iteration limit of the dense Schur decomposition: 30 QR sweeps per eigenvalue is well
/// beyond the ~2-4 the Francis double-shift step needs.
const SCHUR_ITERATIONS_PER_ORDER: usize = 30;

/// Options of the dense yardstick.
#[derive(Clone, Debug)]
pub struct DenseOptions {
    /// Skip the dense eigen-solve of a mesh whose predicted time exceeds this [s].
    pub limit_s: f64,
}

/// What to measure.
#[derive(Clone, Debug)]
pub struct Options {
    /// Meshes (strips, sections).
    pub meshes: Vec<(usize, usize)>,
    /// Runs per figure (the median is reported).
    pub repeats: usize,
    /// The dense yardstick.
    pub dense: DenseOptions,
    /// Size guards of the models (`--max-unknowns` lifts the mesh's).
    pub limits: Limits,
    /// Presets timed by name, one row each; `None`: [`default_presets`].
    pub presets: Option<Vec<String>>,
}

impl Default for Options {
    fn default() -> Self {
        Options { meshes: MESHES.to_vec(), repeats: 5, dense: DenseOptions { limit_s: 30.0 }, limits: Limits::default(), presets: None }
    }
}

/// One mesh.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    /// `strips x sections`.
    pub mesh: String,
    /// Free unknowns n.
    pub unknowns: usize,
    /// Modal analysis (`modes`: assembly, 10 natural modes, classification) [ms].
    pub modal_ms: f64,
    /// Multi-mode run on heave 1 and torsion 1, 1 to 150 m/s by 1 m/s, modal analysis included [ms].
    pub multi_mode_ms: f64,
    /// Full-mode run, the same branches and speeds, modal analysis included [ms].
    pub full_mode_ms: f64,
    /// One dense eigen-solve of the `2n x 2n` state matrix [ms], `null` where skipped.
    pub dense_eigen_ms: Option<f64>,
    /// Why the dense eigen-solve was skipped, or how it ended.
    pub dense_eigen_note: Option<String>,
    /// Critical wind speed, multi-mode [m/s].
    pub critical_wind_speed_multi: Option<f64>,
    /// Critical wind speed, full-mode [m/s].
    pub critical_wind_speed_full: Option<f64>,
    /// Mode numbers of `symmetric heave 1` and `torsion 1` on this mesh.
    pub branches: [usize; 2],
    /// Runs behind each median.
    pub repeats: usize,
    /// Median over the runs of `full_mode_ms / multi_mode_ms` [-], each pair from one run.
    pub full_over_multi: f64,
    /// Median over the runs of `full_mode_ms / dense_eigen_ms` [-], `null` where not run.
    pub full_over_dense_eigen: Option<f64>,
    /// Wall-clock medians `[modal, multi, full, dense]` [ms] (`null` where not run).
    pub wall_ms: [Option<f64>; 4],
    /// What the `_ms` fields measure: `thread_cpu` or `wall`.
    pub clock: &'static str,
}

/// One preset (`stripflutter example NAME`) as it is, timed.
#[derive(Clone, Debug, Serialize)]
pub struct PresetRow {
    /// Preset name.
    pub preset: String,
    /// Free unknowns n of its structure.
    pub unknowns: Option<usize>,
    /// Modal analysis (`modes`) [ms].
    pub modal_ms: Option<f64>,
    /// `run` with `analysis.method = multi_mode` (its modal analysis included) [ms].
    pub multi_mode_ms: Option<f64>,
    /// `run` with `analysis.method = full_mode` [ms], `null` where it does not run (see `notes`).
    pub full_mode_ms: Option<f64>,
    /// Critical wind speed, multi-mode [m/s].
    pub critical_wind_speed_multi: Option<f64>,
    /// Critical wind speed, full-mode [m/s].
    pub critical_wind_speed_full: Option<f64>,
    /// Runs behind each median.
    pub repeats: usize,
    /// What was skipped and why.
    pub notes: Vec<String>,
}

/// One buffeting case of the IABSE 2a suspension bridge (tests/reference/iabse_2a.json), timed.
#[derive(Clone, Debug, Serialize)]
pub struct BuffetingRow {
    /// Modes used (the first of the model's 12).
    pub modes: usize,
    /// Wind speeds.
    pub wind_speeds: usize,
    /// Frequencies.
    pub frequencies: usize,
    /// Response positions.
    pub positions: usize,
    /// The buffeting part [ms]: the run with the block less the run without it (medians).
    pub buffeting_ms: f64,
    /// The run without the block (modes and the flutter sweep) [ms].
    pub flutter_ms: f64,
    /// Runs behind each median.
    pub repeats: usize,
}

/// Native budget of the issue-23 case (12 modes, 4 speeds, 3000 frequencies, 2 positions) [ms].
pub const BUFFETING_BUDGET_MS: f64 = 200.0;

/// The whole measurement.
#[derive(Clone, Debug, Serialize)]
pub struct Report {
    /// One row per mesh.
    pub rows: Vec<Row>,
    /// One row per preset timed.
    pub presets: Vec<PresetRow>,
    /// The buffeting of the IABSE 2a bridge, the case first, then each of modes,
    /// positions and frequencies doubled or halved.
    pub buffeting: Vec<BuffetingRow>,
    /// Ratios within one mesh and growth exponents between meshes.
    pub summary: Value,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n == 0 {
        f64::NAN
    } else if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// CPU time of the calling thread [s].
#[cfg(all(target_os = "linux", target_pointer_width = "64"))]
fn thread_cpu_seconds() -> Option<f64> {
    #[repr(C)]
    struct Timespec {
        tv_sec: i64,
        tv_nsec: i64,
    }
    extern "C" {
        fn clock_gettime(clock: i32, tp: *mut Timespec) -> i32;
    }
    const CLOCK_THREAD_CPUTIME_ID: i32 = 3;
    let mut t = Timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: clock_gettime (libc, linked by std on Linux) writes one timespec, of this 64-bit
    // layout, through a pointer to a live local.
    let rc = unsafe { clock_gettime(CLOCK_THREAD_CPUTIME_ID, &mut t) };
    (rc == 0).then_some(t.tv_sec as f64 + t.tv_nsec as f64 * 1e-9)
}

#[cfg(not(all(target_os = "linux", target_pointer_width = "64")))]
fn thread_cpu_seconds() -> Option<f64> {
    None
}

/// Which clock the `_ms` figures use.
fn clock_name() -> &'static str {
    if thread_cpu_seconds().is_some() {
        "thread_cpu"
    } else {
        "wall"
    }
}

/// `(cpu or wall ms, wall ms, value)` of `f`.
fn timed<T>(f: impl FnOnce() -> Result<T>) -> Result<(f64, f64, T)> {
    let cpu = thread_cpu_seconds();
    let start = Instant::now();
    let value = f()?;
    let wall = start.elapsed().as_secs_f64() * 1e3;
    let used = match (cpu, thread_cpu_seconds()) {
        (Some(a), Some(b)) => (b - a) * 1e3,
        _ => wall,
    };
    Ok((used, wall, value))
}

fn plate(strips: usize, sections: usize) -> Result<Value> {
    let mut v = stripflutter::model::examples::example("seed-plate")
        .ok_or_else(|| Error::numerical("bench", "example seed-plate is missing"))?;
    v["mesh"] = json!({ "strips": strips, "sections": sections });
    v["modes"] = json!(MODES);
    Ok(v)
}

fn parse(v: &Value, limits: &Limits) -> Result<stripflutter::model::Model> {
    validate::parse(v, limits).map(|(m, _)| m)
}

/// Eigenvalues of the dense state matrix of `model` at 100 m/s (reduced frequency of a 0.2 Hz
/// motion): `(time, wall time)` of the Schur form [ms], or `None` if it did not converge within
/// its limit.
fn dense_eigen(model: &stripflutter::model::Model) -> Result<Option<(f64, f64)>> {
    let wind_speed = 100.0;
    let width = model.deck.as_ref().map_or(1.0, |d| d.width);
    let k = width * 2.0 * std::f64::consts::PI * 0.2 / wind_speed;
    let m = analysis::full_mode_matrices(model, wind_speed, k)?;
    let n = m.mass.nrows();
    let chol = m
        .mass
        .clone()
        .cholesky()
        .ok_or_else(|| Error::numerical("bench", "mass matrix is not positive definite"))?;
    let mc = chol.solve(&m.damping);
    let mk = chol.solve(&m.stiffness);
    drop(m);
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, 0), (n, n)).copy_from(&(-mc));
    a.view_mut((0, n), (n, n)).copy_from(&(-mk));
    for i in 0..n {
        a[(n + i, i)] = 1.0;
    }
    let (ms, wall, eigenvalues) = timed(|| {
        let schur = nalgebra::linalg::Schur::try_new(a, f64::EPSILON, SCHUR_ITERATIONS_PER_ORDER * 2 * n);
        Ok(schur.map(|s| s.complex_eigenvalues()))
    })?;
    Ok(eigenvalues.filter(|e| e.iter().all(|c| c.re.is_finite() && c.im.is_finite())).map(|_| (ms, wall)))
}

/// Measure every mesh of `options`; `progress` receives a line per finished figure.
pub fn run(options: &Options, progress: &mut dyn FnMut(&str)) -> Result<Report> {
    let mut rows = Vec::new();
    // Dense eigen-solve time per (order)^3 of the last mesh measured, to predict the next.
    let mut dense_rate: Option<f64> = None;
    for &(strips, sections) in &options.meshes {
        let mesh = format!("{strips}x{sections}");
        let base = plate(strips, sections)?;
        let model = parse(&base, &options.limits)?;
        let (_, _, modes) = timed(|| analysis::modes(&model))?;
        let find = |name: &str| {
            modes.modes.iter().find(|m| m.shape == name).map(|m| m.number).ok_or_else(|| {
                Error::numerical("bench", format!("{mesh}: no mode named {name:?} among the lowest {MODES}"))
            })
        };
        let branches = [find("symmetric heave 1")?, find("torsion 1")?];
        let with = |method: Method| {
            let mut v = base.clone();
            v["analysis"] = json!({ "method": method, "modes": branches });
            parse(&v, &options.limits)
        };
        let (multi, full) = (with(Method::MultiMode)?, with(Method::FullMode)?);
        let order = 2.0 * modes.unknowns as f64;
        let predicted_s = dense_rate.map(|r| r * order.powi(3) / 1e3);
        let mut dense_eigen_note = match predicted_s {
            Some(p) if p > options.dense.limit_s => Some(format!(
                "skipped: predicted {p:.0} s (order^3 from the last mesh solved) exceeds {} s",
                options.dense.limit_s
            )),
            _ => None,
        };
        let mut samples: [Vec<(f64, f64)>; 4] = Default::default();
        let (mut rm, mut rf) = (None, None);
        // Small meshes take well under a second per run: more runs for a steadier median.
        let repeats = if modes.unknowns <= SMALL_MESH { SMALL_MESH_REPEATS * options.repeats.max(1) } else { options.repeats.max(1) };
        for run in 0..repeats {
            let (t, w, _) = timed(|| analysis::modes(&model))?;
            samples[0].push((t, w));
            let (t, w, r) = timed(|| analysis::run(&multi, &mut |_| true))?;
            samples[1].push((t, w));
            rm = Some(r);
            let (t, w, r) = timed(|| analysis::run(&full, &mut |_| true))?;
            samples[2].push((t, w));
            rf = Some(r);
            if dense_eigen_note.is_none() {
                match dense_eigen(&full)? {
                    Some(tw) => samples[3].push(tw),
                    None => dense_eigen_note = Some("Schur iteration limit reached".to_string()),
                }
            }
            progress(&format!(
                "{mesh} run {}: modal {:.1}, multi {:.1}, full {:.1}, dense {} ms",
                run + 1,
                samples[0][run].0,
                samples[1][run].0,
                samples[2][run].0,
                samples[3].get(run).map_or("-".to_string(), |d| format!("{:.1}", d.0))
            ));
        }
        let med = |i: usize| (!samples[i].is_empty()).then(|| median(samples[i].iter().map(|s| s.0).collect()));
        let wall = |i: usize| (!samples[i].is_empty()).then(|| median(samples[i].iter().map(|s| s.1).collect()));
        let dense_eigen_ms = if dense_eigen_note.is_some() { None } else { med(3) };
        if let Some(t) = dense_eigen_ms {
            dense_rate = Some(t / order.powi(3));
        }
        let (rm, rf) = (rm.ok_or_else(|| Error::numerical("bench", "no run"))?, rf.ok_or_else(|| Error::numerical("bench", "no run"))?);
        let (modal_ms, multi_mode_ms, full_mode_ms) = (med(0).unwrap_or(f64::NAN), med(1).unwrap_or(f64::NAN), med(2).unwrap_or(f64::NAN));
        let ratio = |i: usize| median(samples[2].iter().zip(&samples[i]).map(|(f, o)| f.0 / o.0).collect());
        let full_over_multi = ratio(1);
        let full_over_dense_eigen = dense_eigen_ms.map(|_| ratio(3));
        rows.push(Row {
            mesh,
            unknowns: modes.unknowns,
            modal_ms,
            multi_mode_ms,
            full_mode_ms,
            dense_eigen_ms,
            dense_eigen_note,
            critical_wind_speed_multi: rm.flutter.critical_wind_speed,
            critical_wind_speed_full: rf.flutter.critical_wind_speed,
            branches,
            repeats,
            full_over_multi,
            full_over_dense_eigen,
            wall_ms: [wall(0), wall(1), wall(2), if dense_eigen_ms.is_some() { wall(3) } else { None }],
            clock: clock_name(),
        });
    }
    let summary = summary(&rows);
    let names = options.presets.clone().unwrap_or_else(default_presets);
    let mut presets = Vec::new();
    for name in &names {
        presets.push(preset_row(name, options.repeats.max(1), &options.limits, progress)?);
    }
    let buffeting = buffeting_rows(options.repeats.max(1), &options.limits, progress)?;
    Ok(Report { rows, presets, summary, buffeting })
}

/// The IABSE 2a bridge's buffeting: the case (12 modes, 4 wind speeds, 3000 frequencies,
/// 2 positions), then with 6 modes, 8 positions, 1500 and 6000 frequencies, each timed as the
/// run with the `buffeting` block less the run without it (medians of `repeats`, at least 3).
pub fn buffeting_rows(repeats: usize, limits: &Limits, progress: &mut dyn FnMut(&str)) -> Result<Vec<BuffetingRow>> {
    let base: Value = serde_json::from_str(include_str!("../../../tests/reference/iabse_2a.json"))
        .map_err(|e| Error::numerical("bench", format!("tests/reference/iabse_2a.json: {e}")))?;
    let repeats = repeats.max(3);
    let mut rows = Vec::new();
    for (modes, positions, frequencies) in [(12, 2, 3000), (6, 2, 3000), (12, 8, 3000), (12, 2, 1500), (12, 2, 6000)] {
        let mut v = base.clone();
        v["analysis"] = json!({ "modes": (1..=modes).collect::<Vec<usize>>() });
        v["buffeting"]["frequency_hz"]["count"] = json!(frequencies);
        v["buffeting"]["positions"] = json!((0..positions).map(|k| -1200.0 + 2400.0 * k as f64 / (positions - 1) as f64).collect::<Vec<f64>>());
        let with = parse(&v, limits)?;
        if let Some(o) = v.as_object_mut() {
            o.remove("buffeting");
        }
        let without = parse(&v, limits)?;
        let (mut a, mut b) = (Vec::new(), Vec::new());
        for _ in 0..repeats {
            a.push(timed(|| analysis::run(&with, &mut |_| true))?.0);
            b.push(timed(|| analysis::run(&without, &mut |_| true))?.0);
        }
        let (ta, tb) = (median(a), median(b));
        progress(&format!("buffeting {modes} modes, {positions} positions, {frequencies} frequencies: {:.1} ms", ta - tb));
        rows.push(BuffetingRow { modes, wind_speeds: 4, frequencies, positions, buffeting_ms: ta - tb, flutter_ms: tb, repeats });
    }
    Ok(rows)
}

/// A preset's full-mode sweep is timed up to this many unknowns (8x80 of the plate, seconds
/// natively); larger ones are skipped with a note.
pub const FULL_MODE_UNKNOWNS: usize = 3000;

/// The presets `bench` times by default: every preset that is not a two-degree-of-freedom
/// section (those take microseconds), except the paper's plate, which the mesh rows cover.
pub fn default_presets() -> Vec<String> {
    stripflutter::model::examples::NAMES
        .iter()
        .filter(|n| !n.starts_with("seed-plate"))
        .filter(|n| stripflutter::model::examples::example(n).is_some_and(|v| v.get("section").is_none()))
        .map(|n| n.to_string())
        .collect()
}

/// Time preset `name` as it is: its modal analysis, its multi-mode run and, where it has a deck
/// of at most [`FULL_MODE_UNKNOWNS`] unknowns, its full-mode run (medians of `repeats`
/// interleaved runs). An unknown name is an error; an analysis that fails is a note.
pub fn preset_row(name: &str, repeats: usize, limits: &Limits, progress: &mut dyn FnMut(&str)) -> Result<PresetRow> {
    let base = stripflutter::model::examples::example(name).ok_or_else(|| {
        Error::field("presets", name, format!("is not a preset (one of {})", stripflutter::model::examples::NAMES.join(", ")))
    })?;
    let mut row = PresetRow {
        preset: name.to_string(),
        unknowns: None,
        modal_ms: None,
        multi_mode_ms: None,
        full_mode_ms: None,
        critical_wind_speed_multi: None,
        critical_wind_speed_full: None,
        repeats,
        notes: Vec::new(),
    };
    let with = |method: &str| {
        let mut v = base.clone();
        v["analysis"]["method"] = json!(method);
        parse(&v, limits)
    };
    let model = parse(&base, limits)?;
    let modes = match analysis::modes(&model) {
        Ok(m) => Some(m),
        Err(e) => {
            row.notes.push(format!("modal analysis: {e}"));
            None
        }
    };
    row.unknowns = modes.as_ref().map(|m| m.unknowns);
    let multi = with("multi_mode").map_err(|e| row.notes.push(format!("multi-mode: {e}"))).ok();
    let full = match row.unknowns {
        Some(n) if n <= FULL_MODE_UNKNOWNS && model.deck.is_some() => {
            with("full_mode").map_err(|e| row.notes.push(format!("full-mode: {e}"))).ok()
        }
        Some(n) => {
            row.notes.push(format!("full-mode skipped: {n} unknowns (timed up to {FULL_MODE_UNKNOWNS}, or no deck)"));
            None
        }
        None => None,
    };
    let mut samples: [Vec<f64>; 3] = Default::default();
    for run in 0..repeats {
        if modes.is_some() {
            samples[0].push(timed(|| analysis::modes(&model))?.0);
        }
        for (i, m) in [(1, &multi), (2, &full)] {
            let Some(m) = m else { continue };
            match timed(|| analysis::run(m, &mut |_| true)) {
                Ok((t, _, r)) => {
                    samples[i].push(t);
                    let u = r.flutter.critical_wind_speed;
                    if i == 1 { row.critical_wind_speed_multi = u } else { row.critical_wind_speed_full = u }
                }
                Err(e) if run == 0 => row.notes.push(format!("{}: {e}", if i == 1 { "multi-mode" } else { "full-mode" })),
                Err(_) => {}
            }
        }
        progress(&format!("{name} run {}: modal {:?}, multi {:?}, full {:?} ms", run + 1, samples[0].last(), samples[1].last(), samples[2].last()));
    }
    let med = |v: &Vec<f64>| (!v.is_empty()).then(|| median(v.clone()));
    (row.modal_ms, row.multi_mode_ms, row.full_mode_ms) = (med(&samples[0]), med(&samples[1]), med(&samples[2]));
    Ok(row)
}

/// `log(t2 / t1) / log(n2 / n1)`.
fn exponent(t1: f64, t2: f64, n1: usize, n2: usize) -> Option<f64> {
    let e = (t2 / t1).ln() / (n2 as f64 / n1 as f64).ln();
    e.is_finite().then_some(e)
}

/// The budgets: full-mode at most 10 times multi-mode (with its modal analysis) and 3
/// times one dense eigen-solve on the first mesh, critical speeds within 0.5%, cost growing no
/// faster than about `n^2` (exponent up to 2.2) from 4x20 to 8x80.
pub const BUDGETS: [(&str, f64); 5] = [
    ("full_over_multi", 10.0),
    ("full_over_dense_eigen", 3.0),
    ("full_vs_multi_critical_abs", 0.005),
    ("modal_exponent", 2.2),
    ("full_mode_exponent", 2.2),
];

fn summary(rows: &[Row]) -> Value {
    let mut s = serde_json::Map::new();
    if let Some(r) = rows.first() {
        s.insert("mesh".into(), json!(r.mesh));
        s.insert("full_over_multi".into(), json!(r.full_over_multi));
        s.insert("full_over_dense_eigen".into(), json!(r.full_over_dense_eigen));
        let agree = match (r.critical_wind_speed_full, r.critical_wind_speed_multi) {
            (Some(f), Some(m)) => Some(f / m - 1.0),
            _ => None,
        };
        s.insert("full_vs_multi_critical".into(), json!(agree));
        s.insert("full_vs_multi_critical_abs".into(), json!(agree.map(f64::abs)));
    }
    let find = |m: &str| rows.iter().find(|r| r.mesh == m);
    if let (Some(a), Some(b)) = (find("4x20"), find("8x80")) {
        s.insert("fit".into(), json!(format!("{} -> {}", a.mesh, b.mesh)));
        s.insert("modal_exponent".into(), json!(exponent(a.modal_ms, b.modal_ms, a.unknowns, b.unknowns)));
        s.insert(
            "full_mode_exponent".into(),
            json!(exponent(a.full_mode_ms, b.full_mode_ms, a.unknowns, b.unknowns)),
        );
        s.insert(
            "multi_mode_exponent".into(),
            json!(exponent(a.multi_mode_ms, b.multi_mode_ms, a.unknowns, b.unknowns)),
        );
    }
    let met: serde_json::Map<String, Value> = BUDGETS
        .iter()
        .filter_map(|(name, limit)| {
            let value = s.get(*name)?.as_f64()?;
            Some((name.to_string(), json!(format!("{value:.4} <= {limit}: {}", if value <= *limit { "met" } else { "NOT met" }))))
        })
        .collect();
    s.insert("budgets".into(), Value::Object(met));
    Value::Object(s)
}

/// The report as a text table.
pub fn table(report: &Report) -> String {
    let mut out = String::new();
    out.push_str(&format!(
        "{:<6} {:>8} {:>10} {:>12} {:>12} {:>14} {:>10} {:>10}\n",
        "mesh", "unknowns", "modal ms", "multi ms", "full ms", "dense eig ms", "U_f multi", "U_f full"
    ));
    let opt = |v: Option<f64>, d: usize| v.map_or("-".to_string(), |x| format!("{x:.d$}"));
    for r in &report.rows {
        out.push_str(&format!(
            "{:<6} {:>8} {:>10.1} {:>12.1} {:>12.1} {:>14} {:>10} {:>10}\n",
            r.mesh,
            r.unknowns,
            r.modal_ms,
            r.multi_mode_ms,
            r.full_mode_ms,
            opt(r.dense_eigen_ms, 1),
            opt(r.critical_wind_speed_multi, 3),
            opt(r.critical_wind_speed_full, 3),
        ));
    }
    for r in &report.rows {
        if let Some(note) = &r.dense_eigen_note {
            out.push_str(&format!("{}: dense eigen-solve {note}\n", r.mesh));
        }
    }
    if !report.presets.is_empty() {
        out.push_str(&format!("{:<22} {:>8} {:>10} {:>12} {:>12} {:>10} {:>10}\n", "preset", "unknowns", "modal ms", "multi ms", "full ms", "U_f multi", "U_f full"));
    }
    for r in &report.presets {
        out.push_str(&format!(
            "{:<22} {:>8} {:>10} {:>12} {:>12} {:>10} {:>10}\n",
            r.preset,
            r.unknowns.map_or("-".to_string(), |n| n.to_string()),
            opt(r.modal_ms, 1),
            opt(r.multi_mode_ms, 1),
            opt(r.full_mode_ms, 1),
            opt(r.critical_wind_speed_multi, 3),
            opt(r.critical_wind_speed_full, 3),
        ));
        for note in &r.notes {
            out.push_str(&format!("{}: {note}\n", r.preset));
        }
    }
    if !report.buffeting.is_empty() {
        out.push_str(&format!("{:<36} {:>6} {:>8} {:>10} {:>14} {:>12}\n", "buffeting, IABSE 2a bridge", "modes", "points", "freqs", "buffeting ms", "flutter ms"));
    }
    for (i, r) in report.buffeting.iter().enumerate() {
        out.push_str(&format!(
            "{:<36} {:>6} {:>8} {:>10} {:>14.1} {:>12.1}\n",
            if i == 0 { format!("4 speeds (budget {BUFFETING_BUDGET_MS} ms)") } else { String::new() },
            r.modes,
            r.positions,
            r.frequencies,
            r.buffeting_ms,
            r.flutter_ms
        ));
    }
    let runs: Vec<String> = report.rows.iter().map(|r| format!("{} {}", r.mesh, r.repeats)).collect();
    out.push_str(&format!(
        "medians of interleaved runs ({}), {} time; multi and full include the modal analysis;\n\
         ratios are medians of the per-run ratios\n",
        runs.join(", "),
        clock_name()
    ));
    if let Value::Object(s) = &report.summary {
        for (k, v) in s {
            match v {
                Value::Object(budgets) => {
                    for (b, text) in budgets {
                        out.push_str(&format!("budget {b}: {}\n", text.as_str().unwrap_or_default()));
                    }
                }
                other => out.push_str(&format!("{k}: {other}\n")),
            }
        }
    }
    out
}
