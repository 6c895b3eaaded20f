//! A deck of two materials (`deck.segments`): a narrow flat plate, 100 m simply supported, steel
//! from 40 to 100 m and concrete from 0 to 40 m (the bending rigidity jumps by 6, the mass by 3.1),
//! against the stepped Euler beam's frequency equation (transfer matrices of the two uniform
//! pieces, roots by bisection: `tests/common/closed_form.rs`, `stepped_beam_hz`). With nu = 0 and one strip the
//! Kirchhoff plate in heave is that beam (no Poisson coupling, no rotary inertia).
//!
//! Where `E I` jumps, `E I w''` is continuous and so `w''` jumps. With a single knot at the
//! change the C2 splines cannot follow: the energy error near the change is `O(h)` and so is the
//! frequency error. A double knot (C1, curvature free) restores the `h^4` of a uniform deck (Strang
//! & Fix, Sec. 6.3); a triple knot with the slopes of w and theta tied is the same space for w.

use serde_json::json;
use stripflutter::analysis;
#[path = "common/closed_form.rs"]
mod closed_form;

use closed_form::{stepped_beam_hz, BeamPiece};
use stripflutter::structure::modal::ModeKind;

/// Sections of the study: multiples of 5, so the knots are equally spaced (the change at 0.4 L).
const SECTIONS: [usize; 4] = [5, 10, 20, 40];
/// Order with a single knot at the change: about 1 (the energy error of a C2 fit of a curvature
/// jump); measured 1.0-1.1. Asserted below this bound, far below the repeated knots' 4.
const SINGLE_MAX_ORDER: f64 = 2.0;
/// Order with a repeated knot: 4 for cubic splines on a fourth-order problem; measured above
/// 3.9 on the pairs used. Asserted above this, one below the theory, for the pre-asymptotic
/// first pairs.
const REPEATED_MIN_ORDER: f64 = 3.5;
/// Pairs of the finest meshes where the repeated knots' error is still well above rounding (the
/// eigen-solve and the reference are good to about 1e-12).
const ROUNDING_FLOOR: f64 = 1e-10;

fn model(knots: &str, sections: usize) -> serde_json::Value {
    json!({
        "deck": {"span": 100.0, "width": 2.0, "thickness": 0.4, "young_modulus": 2.1e11, "poisson_ratio": 0.0, "density": 7850.0,
                 "segments": [{"name": "concrete", "from": 0.0, "to": 40.0, "young_modulus": 3.5e10, "density": 2500.0}],
                 "knots_at_changes": knots},
        "mesh": {"strips": 1, "sections": sections},
        "modes": 12
    })
}

fn heave(value: &serde_json::Value, count: usize) -> Vec<f64> {
    let (m, _) = analysis::parse(value).unwrap_or_else(|e| panic!("{e}"));
    let modes = analysis::modes(&m).unwrap().modes;
    let f: Vec<f64> = modes.iter().filter(|m| m.kind == ModeKind::Heave).map(|m| m.frequency_hz).take(count).collect();
    assert_eq!(f.len(), count, "{:?}", modes.iter().map(|m| (&m.shape, m.frequency_hz)).collect::<Vec<_>>());
    f
}

fn reference(count: usize) -> Vec<f64> {
    let piece = |length: f64, e: f64, rho: f64| BeamPiece { length, rigidity: e * 2.0 * 0.4f64.powi(3) / 12.0, mass: rho * 0.4 * 2.0 };
    stepped_beam_hz(&[piece(40.0, 3.5e10, 2500.0), piece(60.0, 2.1e11, 7850.0)], count)
}

/// Relative errors of the first `count` heave modes at each of [`SECTIONS`], and the observed
/// orders log2(e_h / e_h/2) of each mode, printed.
fn study(knots: &str, count: usize) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let exact = reference(count);
    let errors: Vec<Vec<f64>> =
        SECTIONS.iter().map(|&n| heave(&model(knots, n), count).iter().zip(&exact).map(|(f, e)| f / e - 1.0).collect()).collect();
    let orders: Vec<Vec<f64>> =
        (0..count).map(|m| errors.windows(2).map(|w| (w[0][m] / w[1][m]).log2()).collect()).collect();
    println!("knots_at_changes = {knots}; reference {exact:?} Hz");
    println!("sections | relative error of heave 1, 2, 3");
    for (n, e) in SECTIONS.iter().zip(&errors) {
        println!("{n:8} | {}", e.iter().map(|x| format!("{x:+.3e}")).collect::<Vec<_>>().join("  "));
    }
    for (m, o) in orders.iter().enumerate() {
        println!("heave {}: observed orders {:?}", m + 1, o.iter().map(|p| format!("{p:.2}")).collect::<Vec<_>>());
    }
    (errors, orders)
}

#[test]
fn a_single_knot_at_the_change_converges_as_h() {
    let (errors, orders) = study("single", 3);
    for (m, o) in orders.iter().enumerate() {
        // Conforming: from above.
        assert!(errors.iter().all(|e| e[m] > 0.0), "heave {} below the exact", m + 1);
        let last = o[o.len() - 1];
        assert!(last > 0.5 && last < SINGLE_MAX_ORDER, "heave {}: order {last}", m + 1);
    }
}

#[test]
fn a_double_knot_at_the_change_restores_fourth_order() {
    let (errors, orders) = study("double", 3);
    for (m, o) in orders.iter().enumerate() {
        assert!(errors.iter().all(|e| e[m] > 0.0), "heave {} below the exact", m + 1);
        for (k, &p) in o.iter().enumerate() {
            if errors[k + 1][m] > ROUNDING_FLOOR {
                assert!(p > REPEATED_MIN_ORDER, "heave {}: orders {o:?}", m + 1);
            }
        }
    }
    // On the finest mesh the double knot is far nearer than the single: measured 1/500 of the
    // single's error on heave 1 and 3, 1/60 on heave 2 (whose moment is small at the change, so
    // its single-knot error is small too).
    const GAIN: f64 = 20.0;
    let (single, _) = study("single", 3);
    let last = SECTIONS.len() - 1;
    for m in 0..3 {
        assert!(errors[last][m] * GAIN < single[last][m], "heave {}: {} against {}", m + 1, errors[last][m], single[last][m]);
    }
}

#[test]
fn a_triple_knot_with_the_slopes_tied_bends_as_the_double() {
    // In heave only w bends: a triple knot with w and theta's slopes tied spans the same w as a
    // double knot (C1 piecewise cubics), so the heave frequencies agree to the eigen-solve's
    // rounding. (The membrane families keep a kink: in-plane modes differ.) That rounding is
    // relative to the stiffest (membrane) eigenvalue, about eps (f_max / f_1)^2 of f_1^2: the
    // axial and in-plane modes of this narrow plate lie 1e3-1e4 times above the first heave, so
    // 1e-16 x 1e8; measured 2.6e-8 at 5 sections (and 3.8e-8 with all four families' slopes
    // tied, which is exactly the double knot's space: the difference is the solver's).
    const SAME_SPACE: f64 = 1e-7;
    for n in [5, 20] {
        let (double, triple) = (heave(&model("double", n), 3), heave(&model("triple", n), 3));
        for (a, b) in double.iter().zip(&triple) {
            println!("{n} sections: double {a:.12} Hz, triple {b:.12} Hz, {:+.1e}", b / a - 1.0);
            assert!((a / b - 1.0).abs() < SAME_SPACE, "{n} sections: double {a}, triple {b}");
        }
    }
}
