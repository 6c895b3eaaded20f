//! Regression guard (not a physics check): every preset's `run` JSON is compared with the output
//! recorded in `tests/reference/presets/NAME.json`, each number to the precision its computation
//! has (`EXACT`, `ITERATED` below).
//!
//! The physics of each preset is proven elsewhere against independent references (Table 1,
//! closed forms, the 2-DOF section); this test only proves that a change meant to keep behaviour
//! (a restructuring, a speed-up) kept it. A change that is meant to move results re-records the
//! files with `STRIPFLUTTER_RECORD=1 cargo test --test regression_presets` and says why in its
//! commit.

use std::path::PathBuf;
use std::process::{Command, Stdio};

use serde_json::Value;

/// Relative tolerance of a number computed directly: section properties (sums over strips),
/// mesh sizes, counts. 1e-12 leaves room for the last bits of a reordered sum and nothing more.
const EXACT: f64 = 1e-12;
/// Relative tolerance of everything that comes out of an iteration. The flutter iteration
/// (`flutter.*`: each branch's eigenvalue, frequency, damping and decrement, the critical speed
/// and frequency, the refinement, the flutter mode, divergence) stops each point at a relative
/// eigenvalue change of 1e-10 (`flutter::EIGEN_TOLERANCE`; 3e-10 estimated error when a
/// factorisation is kept, `KEPT_TOLERANCE`); the natural modes of a deck or bridge (`modes.*`,
/// and the closed-form `estimates.*` computed from them) come from shift-invert Lanczos stopped at
/// a relative residual of 1e-10 (`linalg::lanczos`). A change that takes one iteration or restart
/// more or less moves them by up to a few 1e-10 (of themselves, or for numbers computed from an
/// eigenvalue, of its modulus: [`scale`]), which 1e-8 forgives with a margin; a wrong number moves
/// them by far more (a decrement 1e-6 off is caught:
/// `the_guard_catches_a_wrong_decrement_and_forgives_an_iteration`). (Near a double root a flutter point converges only to 1e-7,
/// `NEAR_DEFECTIVE_TOLERANCE`: a change of its path there can show here, and is then re-recorded
/// with the reason.)
const ITERATED: f64 = 1e-8;
/// Absolute difference below which two numbers are the same rounding noise: quantities that are
/// zero to rounding in a number computed directly (a coordinate of 5e-17 m on a symmetric
/// section) change at this level when sums are reordered. It forgives nothing on a number that is
/// not itself near zero (a 0.1 Hz frequency differing by 1e-15 is already within EXACT).
/// Iterated numbers near zero are held to the scale of their iteration instead ([`scale`]).
const NOISE: f64 = 1e-15;

/// The scale `s` whose relative error the iteration controls, for a number whose absolute error
/// is not proportional to itself: it is then compared to `ITERATED * s` (absolute), and `None`
/// means its own size is the scale. The flutter iteration stops at a relative change of the
/// eigenvalue `lambda = mu + i omega`, so every quantity computed from it carries an absolute
/// error `~ 1e-10 |lambda|` in `mu` and `omega`:
/// - the real part of an eigenvalue (`critical_eigenvalue.re`, ~0 at the crossing): `|lambda|`;
/// - a branch's damping ratio `zeta = -mu / |lambda|`: 1 (absolute);
/// - a branch's decrement `delta = -2 pi mu / omega`: `2 pi |lambda| / omega = 2 pi / sqrt(1 - zeta^2)`;
/// - a branch's frequency `omega / 2 pi` [Hz]: `|lambda| / 2 pi = f / sqrt(1 - zeta^2)`;
///
/// with `zeta` the recorded damping ratio at that speed. The flutter mode's shape is the eigenvector, normalised: an amplitude's error is relative to
/// the largest amplitude of its array, a phase's (rad) is that over its own amplitude.
fn scale(object: &serde_json::Map<String, Value>, key: &str, index: usize) -> Option<f64> {
    let at = |k: &str| object.get(k).and_then(|v| v.get(index)).and_then(Value::as_f64);
    let largest = |k: &str| {
        object.get(k).and_then(Value::as_array).map(|a| a.iter().filter_map(Value::as_f64).fold(0.0f64, |m, v| m.max(v.abs())))
    };
    let root = || at("damping_ratio").map(|zeta| (1.0 - zeta * zeta).sqrt());
    match key {
        "re" if object.contains_key("im") => Some(object["re"].as_f64()?.hypot(object["im"].as_f64()?)),
        "damping_ratio" if object.contains_key("log_decrement") => Some(1.0),
        "log_decrement" => Some(2.0 * std::f64::consts::PI / root()?),
        "frequency_hz" if object.contains_key("log_decrement") => Some(at("frequency_hz")?.abs() / root()?),
        "heave_amplitude" | "rotation_amplitude" => largest(key),
        "heave_phase" => Some(largest("heave_amplitude")? / at("heave_amplitude")?),
        "rotation_phase" => Some(largest("rotation_amplitude")? / at("rotation_amplitude")?),
        _ => None,
    }
}

fn cli(args: &[&str], input: Option<&str>) -> String {
    let mut child = Command::new(env!("CARGO_BIN_EXE_stripflutter"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    if let Some(text) = input {
        use std::io::Write;
        child.stdin.take().unwrap().write_all(text.as_bytes()).unwrap();
    }
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success(), "stripflutter {args:?}: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

/// The preset's run result, without the wall time.
fn run_preset(name: &str) -> Value {
    let model = cli(&["example", name], None);
    let mut v: Value = serde_json::from_str(&cli(&["run", "-"], Some(&model))).unwrap();
    v.as_object_mut().unwrap().remove("elapsed_ms");
    v
}

/// `NAME.flutter...`, `NAME.modes...`, `NAME.estimates...`: a number that comes out of an
/// iteration (see [`ITERATED`]).
fn is_iterated(path: &str) -> bool {
    path.split_once('.').is_some_and(|(_, rest)| ["flutter", "modes", "estimates"].iter().any(|k| rest.starts_with(k)))
}

/// Every difference between `recorded` and `now` under `path`, each number to its tolerance:
/// `EXACT` or `ITERATED` relative to its size, or `ITERATED` times its [`scale`] when it has one.
fn compare(path: &str, recorded: &Value, now: &Value, diffs: &mut Vec<String>) {
    compare_at(path, recorded, now, None, diffs);
}

fn compare_at(path: &str, recorded: &Value, now: &Value, scale_here: Option<f64>, diffs: &mut Vec<String>) {
    match (recorded, now) {
        (Value::Number(a), Value::Number(b)) => {
            let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
            let relative = if is_iterated(path) { ITERATED } else { EXACT };
            let allowed = match scale_here.filter(|_| is_iterated(path)) {
                Some(s) => ITERATED * s.max(a.abs()).max(b.abs()),
                None => (relative * a.abs().max(b.abs())).max(NOISE),
            };
            if !((a - b).abs() <= allowed) {
                diffs.push(format!("{path}: recorded {a:e}, now {b:e}"));
            }
        }
        (Value::Array(a), Value::Array(b)) if a.len() == b.len() => {
            for (i, (x, y)) in a.iter().zip(b).enumerate() {
                compare_at(&format!("{path}[{i}]"), x, y, scale_here, diffs);
            }
        }
        (Value::Object(a), Value::Object(b)) if a.len() == b.len() => {
            for (k, x) in a {
                let Some(y) = b.get(k) else {
                    diffs.push(format!("{path}.{k}: missing now"));
                    continue;
                };
                let here = format!("{path}.{k}");
                match (x, y) {
                    (Value::Array(xs), Value::Array(ys)) if xs.len() == ys.len() => {
                        for (i, (xi, yi)) in xs.iter().zip(ys).enumerate() {
                            compare_at(&format!("{here}[{i}]"), xi, yi, scale(a, k, i), diffs);
                        }
                    }
                    _ => compare_at(&here, x, y, scale(a, k, 0), diffs),
                }
            }
        }
        (a, b) if a == b => {}
        (a, b) => diffs.push(format!("{path}: recorded {a}, now {b}")),
    }
}

#[test]
fn iterated_numbers_are_the_flutter_results() {
    assert!(is_iterated("seed-plate.flutter.branches[0].log_decrement[3]"));
    assert!(is_iterated("kap-shui-mun.flutter.critical_wind_speed"));
    assert!(is_iterated("seed-plate.modes[3].frequency_hz") && is_iterated("seed-plate.estimates.selberg"));
    assert!(!is_iterated("box-girder.section_properties.mass") && !is_iterated("seed-plate.unknowns"));
}

#[test]
fn every_preset_gives_its_recorded_result() {
    // Every preset the command line's `example` offers (its possible values are this list).
    let names: Vec<String> = stripflutter::model::examples::NAMES.iter().map(|n| n.to_string()).collect();
    assert!(names.len() >= 6, "preset list from the CLI: {names:?}");
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/reference/presets");
    let record = std::env::var_os("STRIPFLUTTER_RECORD").is_some();
    let mut diffs = Vec::new();
    for name in &names {
        let now = run_preset(name);
        let file = dir.join(format!("{name}.json"));
        if record {
            std::fs::create_dir_all(&dir).unwrap();
            std::fs::write(&file, serde_json::to_string_pretty(&now).unwrap() + "\n").unwrap();
            continue;
        }
        let text = std::fs::read_to_string(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        compare(name, &serde_json::from_str(&text).unwrap(), &now, &mut diffs);
    }
    assert!(diffs.is_empty(), "{} differences:\n{}", diffs.len(), diffs[..diffs.len().min(40)].join("\n"));
}

/// The guard catches a wrong number and forgives a changed iteration count, on the recorded
/// seed-plate result itself (no run): a branch's decrement moved by 1e-6 of itself (a wrong
/// number) is caught; moved by the `3e-10 |lambda|` of a kept factorisation's error in `mu`
/// (`2 pi 3e-10 |lambda| / omega`, 3e-8 of a decrement of 0.02, which a comparison relative to the
/// decrement would refuse), it is forgiven; so is the critical eigenvalue's real part moved by
/// `3e-10 |lambda|`, while `1e-6 |lambda|` there is caught.
#[test]
fn the_guard_catches_a_wrong_decrement_and_forgives_an_iteration() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/reference/presets/seed-plate.json");
    let recorded: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let decrement = recorded["flutter"]["branches"][0]["log_decrement"][3].as_f64().unwrap();
    let zeta = recorded["flutter"]["branches"][0]["damping_ratio"][3].as_f64().unwrap();
    let (re, im) = (recorded["flutter"]["critical_eigenvalue"]["re"].as_f64().unwrap(), recorded["flutter"]["critical_eigenvalue"]["im"].as_f64().unwrap());
    // |lambda| / omega = 1 / sqrt(1 - zeta^2).
    let iteration = 2.0 * std::f64::consts::PI * 3e-10 / (1.0 - zeta * zeta).sqrt();
    assert!(iteration > ITERATED * decrement.abs(), "the case must be one a relative comparison refuses");
    let differences = |edit: &dyn Fn(&mut Value)| {
        let mut now = recorded.clone();
        edit(&mut now);
        let mut diffs = Vec::new();
        compare("seed-plate", &recorded, &now, &mut diffs);
        diffs
    };
    let wrong = differences(&|v| v["flutter"]["branches"][0]["log_decrement"][3] = (decrement * (1.0 + 1e-6)).into()).len();
    assert_eq!(wrong, 1, "a decrement 1e-6 off must be caught");
    assert!(differences(&|v| v["flutter"]["branches"][0]["log_decrement"][3] = (decrement + iteration).into()).is_empty());
    let modulus = re.hypot(im);
    assert!(differences(&|v| v["flutter"]["critical_eigenvalue"]["re"] = (re + 3e-10 * modulus).into()).is_empty());
    assert_eq!(differences(&|v| v["flutter"]["critical_eigenvalue"]["re"] = (re + 1e-6 * modulus).into()).len(), 1);
    assert!(differences(&|_| {}).is_empty());
}
