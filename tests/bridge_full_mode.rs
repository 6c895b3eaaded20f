//! Full-mode flutter of a whole cable-stayed bridge (issue 22): the Kap Shui Mun preset
//! (`stripflutter example kap-shui-mun`, towers, piers and 176 stays) run full-mode on all the
//! bridge's unknowns against multi-mode on its natural modes. Both solve the same equation of
//! motion; multi-mode truncates it to the modes listed, so as modes are added its critical speed
//! must come to the full-mode one. The preset is rebuilt on another branch, so every number here
//! is computed in the test by both methods, none recorded.

use serde_json::{json, Value};
use stripflutter::analysis::{self, RunResult};
use stripflutter::model::examples;

/// Issue 22: full-mode within 1 % in critical speed of the many-mode multi-mode run on the
/// extended study. Measured on the preset: 80 modes 284.92176 m/s against full-mode 284.92171
/// (1.8e-7); 1e-3 is the bound asserted, ten times inside the 1 %.
const MANY_MODE_AGREEMENT: f64 = 1e-3;
/// The three followed modes alone (symmetric heave 1, lateral 1, torsion 1) and the lowest 8 are
/// coarse truncations: measured 0.60 % (286.618 m/s) and 0.60 % (286.625 m/s) from full-mode; 3 %
/// bounds them (what a few-mode study of a whole bridge is expected to hold, not the 1 %).
const FEW_MODE_AGREEMENT: f64 = 0.03;
/// The lowest 20 modes: measured 0.075 % (285.135 m/s); the 1 % bounds it.
const TWENTY_MODE_AGREEMENT: f64 = 0.01;
/// Below flutter (5 to 95 m/s) each followed branch's frequency, full-mode against multi-mode
/// projected on the lowest 80 modes: they differ by the modes left out of the projection,
/// measured at most 6.9e-10 relative; 1e-7 bounds it. (Projected on the followed modes alone,
/// 3 and 5 before lateral 1 was followed, the difference was 1.6e-3: the truncation, not the
/// solver.)
const FREQUENCY_AGREEMENT: f64 = 1e-7;
/// The decrements there, relative to the decrement: measured at most 3.2e-8; 1e-6 bounds it.
const DECREMENT_AGREEMENT: f64 = 1e-6;
/// The many-mode basis: the lowest 80 of the bridge's modes.
const MANY: usize = 80;

fn preset() -> Value {
    examples::example("kap-shui-mun").expect("the preset exists")
}

fn run(v: &Value) -> RunResult {
    let (model, _) = analysis::parse(v).expect("the model parses");
    analysis::run(&model, &mut |_| true).expect("the run succeeds")
}

/// The preset with `method` and, when given, the modes `modes` followed and projected on.
fn with(method: &str, modes: Option<Vec<usize>>, speeds: Option<(f64, f64, f64)>) -> Value {
    let mut v = preset();
    v["analysis"]["method"] = json!(method);
    if let Some(list) = modes {
        let count = list.iter().copied().max().unwrap_or(0).max(v["modes"].as_u64().unwrap_or(0) as usize);
        v["modes"] = json!(count);
        v["analysis"]["modes"] = json!(list);
    }
    if let Some((from, to, step)) = speeds {
        v["wind_speed"] = json!({"from": from, "to": to, "step": step});
    }
    v
}

/// The preset as it is (5 to 95 m/s): full-mode runs on the whole bridge, finds no flutter as
/// multi-mode does, and every branch it follows agrees in frequency and decrement, at every wind
/// speed, with the same mode's branch of multi-mode projected on the lowest [`MANY`] modes.
#[test]
fn kap_shui_mun_full_mode_runs_on_the_whole_bridge_and_agrees_below_flutter() {
    let full = run(&with("full_mode", None, None));
    let multi = run(&with("multi_mode", Some((1..=MANY).collect()), None));
    assert_eq!(full.unknowns, multi.unknowns);
    assert_eq!((full.flutter.critical_wind_speed, multi.flutter.critical_wind_speed), (None, None));
    assert!(!full.flutter.branches.is_empty());
    let (mut worst_frequency, mut worst_decrement) = (0.0f64, 0.0f64);
    for f in &full.flutter.branches {
        let m = multi.flutter.branches.iter().find(|m| m.mode == f.mode).expect("multi-mode follows every mode");
        assert_eq!(&f.wind_speed, &m.wind_speed);
        for i in 0..f.wind_speed.len() {
            let (ff, fm) = (f.frequency_hz[i].expect("full-mode point"), m.frequency_hz[i].expect("multi-mode point"));
            let (df, dm) = (f.log_decrement[i].unwrap(), m.log_decrement[i].unwrap());
            assert!((ff / fm - 1.0).abs() < FREQUENCY_AGREEMENT, "mode {} at {} m/s: {ff} against {fm} Hz", f.mode, f.wind_speed[i]);
            assert!((df / dm - 1.0).abs() < DECREMENT_AGREEMENT, "mode {} at {} m/s: decrement {df} against {dm}", f.mode, f.wind_speed[i]);
            worst_frequency = worst_frequency.max((ff / fm - 1.0).abs());
            worst_decrement = worst_decrement.max((df / dm - 1.0).abs());
        }
    }
    println!("largest differences: frequency {worst_frequency:.1e}, decrement {worst_decrement:.1e}");
}

/// The extended study (250 to 350 m/s, around the flat-plate flutter near 285 m/s of the
/// branch of lateral 1, which carries torsion): multi-mode on the three followed modes (symmetric
/// heave 1, lateral 1 and torsion 1, found by their shapes), the lowest 8, 20 and [`MANY`]
/// modes, against full-mode. The many-mode run agrees within [`MANY_MODE_AGREEMENT`], closer than
/// the three-mode one; on the heave and torsion pair alone multi-mode finds no flutter there
/// (its flutter is the torsion branch's, near 380 m/s). The table is in docs/performance.md
/// ("Full-mode flutter of whole bridges").
#[test]
fn kap_shui_mun_full_mode_flutter_is_the_limit_of_multi_mode_as_modes_are_added() {
    let study = Some((250.0, 350.0, 5.0));
    let full = run(&with("full_mode", None, study));
    let u_full = full.flutter.critical_wind_speed.expect("full-mode finds flutter in the extended study");
    assert_eq!(full.flutter.critical_source, Some(stripflutter::flutter::CriticalSource::Refined));
    let shape = |name: &str| full.modes.iter().find(|m| m.shape == name).unwrap_or_else(|| panic!("no {name}")).number;
    let (heave, lateral, torsion) = (shape("symmetric heave 1"), shape("symmetric lateral 1"), shape("symmetric torsion 1"));
    assert_eq!(full.flutter.critical_branch, Some(lateral), "the branch of lateral 1 flutters");
    let pair = run(&with("multi_mode", Some(vec![heave, torsion]), study));
    assert_eq!(pair.flutter.critical_wind_speed, None, "the heave and torsion pair alone misses the lateral branch's flutter");
    let critical = |modes: Vec<usize>| run(&with("multi_mode", Some(modes), study)).flutter.critical_wind_speed.expect("flutter");
    let error = |u: f64| (u / u_full - 1.0).abs();
    let three = error(critical(vec![heave, lateral, torsion]));
    let lowest = |n: usize| (1..=n).collect::<Vec<_>>();
    let eight = error(critical(lowest(8)));
    let twenty = error(critical(lowest(20)));
    let many = error(critical(lowest(MANY)));
    assert!(three < FEW_MODE_AGREEMENT, "3 modes: {three:e} from full-mode {u_full} m/s");
    assert!(eight < FEW_MODE_AGREEMENT, "8 modes: {eight:e} from full-mode {u_full} m/s");
    assert!(twenty < TWENTY_MODE_AGREEMENT, "20 modes: {twenty:e} from full-mode {u_full} m/s");
    assert!(many < MANY_MODE_AGREEMENT, "{MANY} modes: {many:e} from full-mode {u_full} m/s");
    assert!(many < three, "{MANY} modes ({many:e}) no closer to full-mode than the three followed ({three:e})");
}

/// Static divergence on all the bridge's unknowns (the suggested study, to 550 m/s): found, at
/// the aerodynamic width of the cross-section (35.7 m; the flat plate's `deck.width` field is not
/// the width of a cross-section deck), and equal to multi-mode's on the lowest [`MANY`] modes
/// (measured: full-mode 434.5143 against 434.5147 m/s, 8.7e-7; on the followed modes 3, 4 and 5
/// alone multi-mode truncates the static flexibility and gives 444.8 m/s).
#[test]
fn kap_shui_mun_full_mode_divergence_is_found_beside_multi_mode() {
    /// Measured 8.7e-7; 1e-4 bounds it.
    const DIVERGENCE_AGREEMENT: f64 = 1e-4;
    let study = Some((350.0, 550.0, 50.0));
    let full = run(&with("full_mode", None, study)).flutter.divergence_wind_speed.expect("full-mode divergence");
    let multi = run(&with("multi_mode", Some((1..=MANY).collect()), study)).flutter.divergence_wind_speed.expect("multi-mode divergence");
    assert!((full / multi - 1.0).abs() < DIVERGENCE_AGREEMENT, "full-mode {full} against multi-mode {multi} m/s");
}

/// Issue 22's adaptive full-mode sweep on the whole bridge (`analysis.steps = "adaptive"`), the
/// study 250 to 450 m/s on a 5 m/s grid: the same critical speed as the grid sweep to
/// [`ADAPTIVE_SAME_CRITICAL`] (both refine the same crossing), so its agreement with the many-mode
/// multi-mode run holds as the grid's does; fewer speeds solved, each a grid speed, the range's
/// ends among them, and every point equal to the grid's at the same speed to
/// [`ADAPTIVE_SAME_POINT`]. Measured: 25 of 41 speeds, U_F 284.921708408 m/s adaptive against
/// 284.921708414 on the grid (2.2e-11).
#[test]
fn kap_shui_mun_adaptive_full_mode_study_finds_the_grid_s_flutter_on_fewer_speeds() {
    /// Issue 22's requirement.
    const ADAPTIVE_SAME_CRITICAL: f64 = 1e-6;
    /// Points of one root converged from different predictions: within the iteration's
    /// convergence (`NEAR_DEFECTIVE_TOLERANCE` 1e-7 at worst, near the heave branch's loss).
    const ADAPTIVE_SAME_POINT: f64 = 1e-7;
    let study = Some((250.0, 450.0, 5.0));
    let grid = run(&with("full_mode", None, study));
    assert_eq!(grid.flutter.critical_source, Some(stripflutter::flutter::CriticalSource::Refined));
    let mut v = with("full_mode", None, study);
    v["analysis"]["steps"] = json!("adaptive");
    let adaptive = run(&v);
    let (ug, ua) = (grid.flutter.critical_wind_speed.unwrap(), adaptive.flutter.critical_wind_speed.unwrap());
    assert!((ua / ug - 1.0).abs() < ADAPTIVE_SAME_CRITICAL, "U_F {ua} adaptive against {ug} on the grid");
    assert_eq!(adaptive.flutter.critical_source, grid.flutter.critical_source);
    assert_eq!(adaptive.flutter.critical_branch, grid.flutter.critical_branch);
    let fg = grid.flutter.critical_frequency_hz.unwrap();
    assert!((adaptive.flutter.critical_frequency_hz.unwrap() / fg - 1.0).abs() < ADAPTIVE_SAME_CRITICAL);
    for (bg, ba) in grid.flutter.branches.iter().zip(&adaptive.flutter.branches) {
        assert!(ba.wind_speed.len() < bg.wind_speed.len(), "mode {}: {} speeds solved of {}", ba.mode, ba.wind_speed.len(), bg.wind_speed.len());
        assert_eq!((ba.wind_speed.first(), ba.wind_speed.last()), (Some(&250.0), Some(&450.0)));
        for (i, u) in ba.wind_speed.iter().enumerate() {
            let k = bg.wind_speed.iter().position(|s| s == u).expect("an adaptive speed is a grid speed");
            match (bg.frequency_hz[k], ba.frequency_hz[i]) {
                (Some(g), Some(a)) => assert!((a / g - 1.0).abs() < ADAPTIVE_SAME_POINT, "mode {} at {u} m/s: {a} against {g} Hz", ba.mode),
                (None, None) => {}
                (g, a) => panic!("mode {} at {u} m/s: grid {g:?}, adaptive {a:?}", ba.mode),
            }
        }
    }
    assert!(adaptive.notes.iter().any(|w| w.contains("requested wind speeds solved")), "{:?}", adaptive.notes);
    println!("{:?}; U_F {ua} adaptive, {ug} grid ({:.1e})", adaptive.notes, ua / ug - 1.0);
}
