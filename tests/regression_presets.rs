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
/// more or less moves them by up to a few 1e-10, which 1e-8 forgives with a margin; a wrong
/// number moves them by far more. (Near a double root a flutter point converges only to 1e-7,
/// `NEAR_DEFECTIVE_TOLERANCE`: a change of its path there can show here, and is then re-recorded
/// with the reason.)
const ITERATED: f64 = 1e-8;
/// Absolute difference below which two numbers are the same rounding noise: quantities that are
/// zero to rounding (a phase of 5e-17 rad along a mode with no twist, the real part of the critical
/// eigenvalue at the refined crossing, ~1e-14 1/s) change at this level when sums are reordered.
/// It forgives nothing on a number that is not itself near zero (a 0.1 Hz frequency differing by
/// 1e-15 is already within EXACT).
const NOISE: f64 = 1e-15;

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

fn compare(path: &str, recorded: &Value, now: &Value, diffs: &mut Vec<String>) {
    match (recorded, now) {
        (Value::Number(a), Value::Number(b)) => {
            let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
            let relative = if is_iterated(path) { ITERATED } else { EXACT };
            if (a - b).abs() > (relative * a.abs().max(b.abs())).max(NOISE) {
                diffs.push(format!("{path}: recorded {a:e}, now {b:e}"));
            }
        }
        (Value::Array(a), Value::Array(b)) if a.len() == b.len() => {
            for (i, (x, y)) in a.iter().zip(b).enumerate() {
                compare(&format!("{path}[{i}]"), x, y, diffs);
            }
        }
        (Value::Object(a), Value::Object(b)) if a.len() == b.len() => {
            for (k, x) in a {
                match b.get(k) {
                    Some(y) => compare(&format!("{path}.{k}"), x, y, diffs),
                    None => diffs.push(format!("{path}.{k}: missing now")),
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
