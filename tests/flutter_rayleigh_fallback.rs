//! Rayleigh damping without the paper's anchors (issue 21). Eq. 21-22 fit `C_s = a M + b K` to
//! the ratio `zeta` at the first symmetric heave and torsion modes, `a = 2 zeta w1 w2/(w1 + w2)`,
//! `b = 2 zeta/(w1 + w2)`, and mode `i` then has `zeta_i = a/(2 w_i) + b w_i/2`. Without a
//! symmetric torsion mode among the computed modes, the anchors are the lowest and highest
//! frequency among the followed modes (so `zeta_i <= zeta` between them); when every followed mode
//! has one frequency `w` they coincide: full-mode takes the limit `a = zeta w`, `b = zeta / w`,
//! multi-mode the modal `2 zeta w_i`, both the ratio `zeta` there, with a warning.
//!
//! In (nearly) still air a mode's decrement is its structural one, `2 pi zeta_i / sqrt(1 - zeta_i^2)`
//! (a damped oscillator's, `delta = 2 pi zeta / sqrt(1 - zeta^2)`), which both methods must give.

use serde_json::json;
use stripflutter::analysis::{self, RunResult};
use stripflutter::model::examples;

/// The branch iteration converges eigenvalues to 1e-10, and air at 1e-9 kg/m3 adds 1e-11 of
/// damping ratio (as tests/flutter_damping.rs).
const STILL_AIR_TOL: f64 = 1e-8;
const ZETA: f64 = 0.02;

/// Seed-plate in still air with `computed` modes (3 or fewer: no torsion mode among them; its
/// modes are symmetric heave 1, antisymmetric heave 1, symmetric heave 2, torsion 1 at 0.019,
/// 0.076, 0.170, 0.205 Hz) and `followed` of them followed.
fn run(method: &str, damping: Option<&str>, computed: usize, followed: &[usize]) -> RunResult {
    let mut v = examples::example("seed-plate").unwrap();
    v["air_density"] = json!(1e-9);
    v["damping_ratio"] = json!(ZETA);
    v["modes"] = json!(computed);
    v["analysis"] = json!({"method": method, "modes": followed});
    if let Some(d) = damping {
        v["analysis"]["damping"] = json!(d);
    }
    v["wind_speed"] = json!({"from": 1.0, "to": 3.0, "step": 1.0});
    let (model, _) = analysis::parse(&v).unwrap();
    analysis::run(&model, &mut |_| true).unwrap()
}

/// A damped oscillator's logarithmic decrement at damping ratio `zeta`.
fn decrement_of(zeta: f64) -> f64 {
    2.0 * std::f64::consts::PI * zeta / (1.0 - zeta * zeta).sqrt()
}

/// The still-air decrement of the branch of natural mode `mode` at the first speed.
fn decrement(r: &RunResult, mode: usize) -> f64 {
    r.flutter.branches.iter().find(|b| b.mode == mode).unwrap().log_decrement[0].unwrap()
}

const RAYLEIGH_RUNS: [(&str, Option<&str>); 2] = [("full_mode", None), ("multi_mode", Some("rayleigh"))];

#[test]
fn rayleigh_with_one_followed_frequency_gives_the_ratio_at_that_mode() {
    let expected = decrement_of(ZETA);
    for (method, damping) in RAYLEIGH_RUNS {
        let r = run(method, damping, 1, &[1]);
        assert_eq!(r.modes[0].shape, "symmetric heave 1");
        let delta = decrement(&r, 1);
        eprintln!("{method}: decrement {delta:.10}, expected {expected:.10}; {:?}", r.warnings);
        assert!((delta / expected - 1.0).abs() < STILL_AIR_TOL, "{method}: {delta} against {expected}");
        let said = if method == "full_mode" { "both anchors are mode 1" } else { "modal damping 2 zeta omega_i" };
        assert!(
            r.warnings.iter().any(|w| w.starts_with("Rayleigh damping") && w.contains("one frequency") && w.contains(said)),
            "{method}: {:?}",
            r.warnings
        );
    }
    // Modal damping needs no anchors and says nothing.
    let modal = run("multi_mode", None, 1, &[1]);
    assert!(!modal.warnings.iter().any(|w| w.starts_with("Rayleigh damping")), "{:?}", modal.warnings);
}

/// Anchored at the lowest and highest followed frequencies: `zeta` there, Eq. 22's `zeta_i` (less)
/// at a mode between. With modes 2 and 3 followed the anchors are those two, not the unfollowed
/// heave mode 1 (which gave mode 2 less than `zeta`).
#[test]
fn rayleigh_without_torsion_anchors_at_the_followed_extremes() {
    for followed in [&[1, 2, 3][..], &[2, 3][..]] {
        for (method, damping) in RAYLEIGH_RUNS {
            let r = run(method, damping, 3, followed);
            assert!(r.modes.iter().all(|m| !m.shape.contains("torsion")), "{:?}", r.modes);
            let w = |n: usize| r.modes[n - 1].angular_frequency;
            let (w1, w2) = (w(followed[0]), w(followed[followed.len() - 1]));
            let (a, b) = (2.0 * ZETA * w1 * w2 / (w1 + w2), 2.0 * ZETA / (w1 + w2));
            for &mode in followed {
                let zeta_i = a / (2.0 * w(mode)) + b * w(mode) / 2.0;
                let (delta, expected) = (decrement(&r, mode), decrement_of(zeta_i));
                eprintln!("{method} {followed:?} mode {mode}: zeta_i {zeta_i:.6}, decrement {delta:.10}, expected {expected:.10}");
                assert!((delta / expected - 1.0).abs() < STILL_AIR_TOL, "{method} {followed:?} mode {mode}: {delta} against {expected}");
                assert!(zeta_i <= ZETA * (1.0 + 1e-12));
            }
            let anchors = format!("its anchors are modes {} ", followed[0]);
            assert!(
                r.warnings.iter().any(|w| w.starts_with("Rayleigh damping: the computed modes hold no symmetric torsion mode") && w.contains(&anchors)),
                "{method}: {:?}",
                r.warnings
            );
        }
    }
}
