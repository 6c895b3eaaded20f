//! Rayleigh damping whose two anchors coincide (issue 21): with no symmetric torsion mode among
//! the computed modes, both anchors are the one followed mode, and Eq. 21-22 (`w1 = w2`) used to
//! give no damping at all. The fallback is their limit `a = zeta w`, `b = zeta / w`, the ratio
//! `zeta` at that mode, with a warning. In (nearly) still air a mode's decrement is its
//! structural one, `2 pi zeta / sqrt(1 - zeta^2)` (a damped oscillator's), which both methods must
//! give.

use serde_json::json;
use stripflutter::analysis::{self, RunResult};
use stripflutter::model::examples;

/// The branch iteration converges eigenvalues to 1e-10, and air at 1e-9 kg/m3 adds 1e-11 of
/// damping ratio (as tests/flutter_damping.rs).
const STILL_AIR_TOL: f64 = 1e-8;
const ZETA: f64 = 0.02;

fn run(method: &str, damping: Option<&str>) -> RunResult {
    let mut v = examples::example("seed-plate").unwrap();
    v["air_density"] = json!(1e-9);
    v["damping_ratio"] = json!(ZETA);
    // One mode computed, the first symmetric heave: no torsion mode to anchor at.
    v["modes"] = json!(1);
    v["analysis"] = json!({"method": method, "modes": [1]});
    if let Some(d) = damping {
        v["analysis"]["damping"] = json!(d);
    }
    v["wind_speed"] = json!({"from": 1.0, "to": 3.0, "step": 1.0});
    let (model, _) = analysis::parse(&v).unwrap();
    analysis::run(&model, &mut |_| true).unwrap()
}

#[test]
fn rayleigh_with_one_anchor_gives_the_ratio_at_that_mode() {
    let expected = 2.0 * std::f64::consts::PI * ZETA / (1.0 - ZETA * ZETA).sqrt();
    for (method, damping) in [("full_mode", None), ("multi_mode", Some("rayleigh"))] {
        let r = run(method, damping);
        assert_eq!(r.modes[0].shape, "symmetric heave 1");
        let delta = r.flutter.branches[0].log_decrement[0].unwrap();
        eprintln!("{method}: decrement {delta:.10}, expected {expected:.10}; {:?}", r.warnings);
        assert!((delta / expected - 1.0).abs() < STILL_AIR_TOL, "{method}: {delta} against {expected}");
        assert!(
            r.warnings.iter().any(|w| w.starts_with("Rayleigh damping") && w.contains("both anchors are mode 1")),
            "{method}: {:?}",
            r.warnings
        );
    }
    // Modal damping needs no anchors and says nothing.
    let modal = run("multi_mode", None);
    assert!(!modal.warnings.iter().any(|w| w.starts_with("Rayleigh damping")), "{:?}", modal.warnings);
}
