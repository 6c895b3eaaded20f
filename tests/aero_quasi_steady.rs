//! Quasi-steady derivatives from static coefficients (`src/aero/quasi_steady.rs`): the flat
//! plate's limit against Theodorsen as `K -> 0`, and the force law term by term.

use stripflutter::aero::{flat_plate, quasi_steady, StaticCoefficients, TheodorsenKind};

const PI: f64 = std::f64::consts::PI;

fn flat_plate_coefficients() -> StaticCoefficients {
    // Thin flat plate: lift slope 2 pi, lift at the quarter chord, so C_M' = 2 pi / 4 about
    // mid-width; no drag.
    StaticCoefficients { depth_ratio: 0.01, drag: 0.0, drag_slope: 0.0, lift: 0.0, lift_slope: 2.0 * PI, moment: 0.0, moment_slope: PI / 2.0 }
}

#[test]
fn flat_plate_quasi_steady_is_theodorsen_at_low_reduced_frequency() {
    let qs = flat_plate_coefficients();
    // The force terms K H1, K^2 H3, K A1, K^2 A3: Theodorsen's approach the quasi-steady ones as
    // C(k) -> 1, i.e. as 1 - F ~ k (pi/2 - ...) shrinks; the gap must shrink with K, and at
    // K = 1e-4 (k = 5e-5) be below 1e-3 relative (1 - F(5e-5) is about 4e-4).
    let mut last = f64::INFINITY;
    for k in [1e-1, 1e-2, 1e-3, 1e-4] {
        let t = flat_plate(TheodorsenKind::Exact, k).unwrap();
        let q = quasi_steady(&qs, k).unwrap();
        let pairs = [(k * t.h[0], k * q.h[0]), (k * k * t.h[2], k * k * q.h[2]), (k * t.a[0], k * q.a[0]), (k * k * t.a[2], k * k * q.a[2])];
        let gap = pairs.iter().map(|(a, b)| (a / b - 1.0).abs()).fold(0.0, f64::max);
        assert!(gap < last, "K = {k}: gap {gap} after {last}");
        last = gap;
    }
    assert!(last < 1e-3, "K = 1e-4: gap {last}");
    // The quasi-steady limits themselves: -2 pi, 2 pi, -pi/2, pi/2.
    let q = quasi_steady(&qs, 0.3).unwrap();
    assert!((0.3 * q.h[0] + 2.0 * PI).abs() < 1e-12 && (0.09 * q.h[2] - 2.0 * PI).abs() < 1e-12);
    assert!((0.3 * q.a[0] + PI / 2.0).abs() < 1e-12 && (0.09 * q.a[2] - PI / 2.0).abs() < 1e-12);
}

#[test]
fn quasi_steady_forces_follow_the_relative_wind() {
    // Evaluate the forces of Scanlan's form from the derivatives for unit motions and compare
    // with the relative-wind force law written out directly (module docs), per q B = 1.
    let c = StaticCoefficients { depth_ratio: 0.15, drag: 0.9, drag_slope: -0.4, lift: -0.2, lift_slope: 4.8, moment: 0.03, moment_slope: 1.1 };
    let (k, r) = (0.7, c.depth_ratio);
    let d = quasi_steady(&c, k).unwrap();
    // Per unit p'/U: drag -2 (D/B) C_D (dynamic pressure), lift -2 C_L, moment -2 C_M.
    assert!((k * d.p[0] + 2.0 * r * c.drag).abs() < 1e-12);
    assert!((k * d.h[4] + 2.0 * c.lift).abs() < 1e-12);
    assert!((k * d.a[4] + 2.0 * c.moment).abs() < 1e-12);
    // Per unit h'/U (relative wind from above, beta = -h'/U): drag (C_L - (D/B) C_D'), lift
    // -(C_L' + (D/B) C_D), moment -C_M'.
    assert!((k * d.p[4] - (c.lift - r * c.drag_slope)).abs() < 1e-12);
    assert!((k * d.h[0] + (c.lift_slope + r * c.drag)).abs() < 1e-12);
    assert!((k * d.a[0] + c.moment_slope).abs() < 1e-12);
    // Per unit alpha: the slopes.
    assert!((k * k * d.p[2] - r * c.drag_slope).abs() < 1e-12);
    assert!((k * k * d.h[2] - c.lift_slope).abs() < 1e-12);
    assert!((k * k * d.a[2] - c.moment_slope).abs() < 1e-12);
    // No rate-of-rotation, no displacement-stiffness terms.
    for i in [1, 3, 5] {
        assert_eq!((d.h[i], d.a[i], d.p[i]), (0.0, 0.0, 0.0));
    }
    assert_eq!(d.p[3], 0.0);
}

#[test]
fn a_reduced_frequency_that_is_not_a_number_is_an_error() {
    // Before issue 21, K = NaN gave all-zero derivatives; now an error carrying the value, and
    // the model's source says so when evaluated.
    let c = flat_plate_coefficients();
    match quasi_steady(&c, f64::NAN) {
        Err(stripflutter::aero::AeroError::ReducedFrequency(k)) => assert!(k.is_nan()),
        other => panic!("derivatives at K = NaN: {other:?}"),
    }
    let src = stripflutter::model::Derivatives::QuasiSteady(c);
    let source = stripflutter::aero::Source::new(&src).unwrap();
    let message = stripflutter::Error::from(source.at(f64::NAN).unwrap_err()).to_string();
    assert!(message.contains("K = B omega / U is NaN"), "{message}");
    // K = 0 is not an error: the forces are their K -> 0 limits (K raised to 1e-100).
    assert!(quasi_steady(&c, 0.0).is_ok());
}
