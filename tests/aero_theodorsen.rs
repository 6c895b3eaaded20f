//! Theodorsen's function and the Bessel functions beneath it, against tabulated values.

use std::f64::consts::PI;
use stripflutter::aero::{theodorsen, AeroError};
use stripflutter::model::TheodorsenKind::{Exact, Jones};
use stripflutter::aero::bessel::{bessel_j0, bessel_j1, bessel_y0, bessel_y1, hankel_pq};

/// Abramowitz & Stegun Table 9.1 gives 10 decimals (rounding up to 5e-11); libm's functions are
/// good to about 2e-15 and Hankel's factors from x = 20 on to 1e-17 (`aero::bessel`), so 1e-9 is
/// the brief's check with an order of margin on the table's rounding.
const BESSEL_TABLE_TOL: f64 = 1e-9;

/// The 16-digit references below are rounded to 5e-17 relative; the functions are good to a few
/// ulps of values of order 0.1 (libm) and Hankel's phase `x - ...` is rounded to `x eps`: 1e-14
/// covers x up to 1000 with a margin.
const SIXTEEN_DIGIT_TOL: f64 = 1e-14;

/// The reference C(k) values are given to 5 decimals (rounding up to 5e-6).
const THEODORSEN_TABLE_TOL: f64 = 5e-6;

/// The Wronskian holds to the combined function errors (each ~2e-15, libm) times values of order
/// 1, relative to `1 + |Y1|` (Y1 ~ -2/(pi x) near the origin): 1e-13 leaves a margin for the
/// products and `pi x / 2`.
const WRONSKIAN_TOL: f64 = 1e-13;

/// (x, J0, J1, Y0, Y1), Abramowitz & Stegun (1964) Table 9.1.
const TABLE_9_1: [(f64, f64, f64, f64, f64); 6] = [
    (0.1, 0.9975015620, 0.0499375260, -1.5342386514, -6.4589510947),
    (1.0, 0.7651976866, 0.4400505857, 0.0882569642, -0.7812128213),
    (2.0, 0.2238907791, 0.5767248078, 0.5103756726, -0.1070324315),
    (5.0, -0.1775967713, -0.3275791376, -0.3085176252, 0.1478631434),
    (10.0, -0.2459357645, 0.0434727462, 0.0556711673, 0.2490154242),
    (20.0, 0.1670246643, 0.0668331242, 0.0626405968, -0.1655116144),
];

/// (x, J0, J1, Y0, Y1) beyond the table, where Theodorsen's function uses Hankel's factors:
/// 30-digit values from `mpmath` (an independent implementation), rounded to 16 digits.
const BEYOND_TABLE: [(f64, f64, f64, f64, f64); 4] = [
    (30.0, -0.08636798358104021, -0.1187510626166229, -0.117295731686664, 0.08442557066174723),
    (50.0, 0.05581232766925182, -0.09751182812517514, -0.09806499547007708, -0.05679566856201477),
    (100.0, 0.01998585030422312, -0.07714535201411216, -0.07724431336508315, -0.02037231200275979),
    (1000.0, 0.02478668615242017, 0.004728311907089524, 0.004715917977622813, -0.02478433129235178),
];

/// `(J0, J1, Y0, Y1)` at `x >= 20` from Hankel's factors: `J_nu = sqrt(2/(pi x)) (P cos chi - Q sin chi)`,
/// `Y_nu = sqrt(2/(pi x)) (P sin chi + Q cos chi)`, `chi = x - (nu/2 + 1/4) pi` (A&S 9.2.5-9.2.6).
fn from_hankel(x: f64) -> [f64; 4] {
    let amp = (2.0 / (PI * x)).sqrt();
    let [(j0, y0), (j1, y1)] = [0.0, 1.0].map(|nu| {
        let (p, q) = hankel_pq(nu, x);
        let (s, c) = (x - (0.5 * nu + 0.25) * PI).sin_cos();
        (amp * (p * c - q * s), amp * (p * s + q * c))
    });
    [j0, j1, y0, y1]
}

#[test]
fn bessel_functions_match_abramowitz_stegun_table_9_1() {
    for &(x, j0, j1, y0, y1) in &TABLE_9_1 {
        let got = [bessel_j0(x), bessel_j1(x), bessel_y0(x), bessel_y1(x)].map(Option::unwrap);
        for (g, want) in got.iter().zip([j0, j1, y0, y1]) {
            assert!((g - want).abs() < BESSEL_TABLE_TOL, "x = {x}: {g} vs table {want}");
        }
    }
}

#[test]
fn hankel_factors_match_the_same_table_from_20_on() {
    // The kept asymptotic code against the same Abramowitz & Stegun values (its rows at x >= 20).
    for &(x, j0, j1, y0, y1) in TABLE_9_1.iter().filter(|r| r.0 >= 20.0) {
        for (g, want) in from_hankel(x).iter().zip([j0, j1, y0, y1]) {
            assert!((g - want).abs() < BESSEL_TABLE_TOL, "x = {x}: {g} vs table {want}");
        }
    }
}

#[test]
fn libm_and_hankel_match_sixteen_digit_values_beyond_the_table() {
    for &(x, j0, j1, y0, y1) in &BEYOND_TABLE {
        let libm = [bessel_j0(x), bessel_j1(x), bessel_y0(x), bessel_y1(x)].map(Option::unwrap);
        for (name, got) in [("libm", libm), ("Hankel", from_hankel(x))] {
            for (g, want) in got.iter().zip([j0, j1, y0, y1]) {
                assert!((g - want).abs() < SIXTEEN_DIGIT_TOL, "{name} x = {x}: {g} vs {want}");
            }
        }
    }
}

#[test]
fn bessel_wronskian_holds_across_the_range() {
    // J1 Y0 - J0 Y1 = 2 / (pi x) (DLMF 10.5.2 with J0' = -J1, Y0' = -Y1), near the origin and far.
    let mut x: f64 = 0.01;
    while x < 200.0 {
        let (j0, j1) = (bessel_j0(x).unwrap(), bessel_j1(x).unwrap());
        let (y0, y1) = (bessel_y0(x).unwrap(), bessel_y1(x).unwrap());
        let w = (j1 * y0 - j0 * y1) * PI * x / 2.0;
        assert!((w - 1.0).abs() < WRONSKIAN_TOL * (1.0 + y1.abs()), "x = {x}: {w}");
        x *= 1.07;
    }
}

#[test]
fn bessel_symmetry_for_negative_arguments() {
    assert_eq!(bessel_j0(-3.0), bessel_j0(3.0));
    assert_eq!(bessel_j1(-3.0).map(|v| -v), bessel_j1(3.0));
}

#[test]
fn exact_theodorsen_matches_tabulated_values() {
    // Notes Sec. 5 (five decimals).
    let table = [
        (0.05, 0.90901, -0.13064),
        (0.1, 0.83192, -0.17230),
        (0.2, 0.72758, -0.18862),
        (0.5, 0.59794, -0.15071),
        (1.0, 0.53943, -0.10027),
    ];
    for (k, f, g) in table {
        let (cf, cg) = theodorsen(Exact, k).unwrap();
        eprintln!("k = {k}: F err {:.2e}, G err {:.2e}", cf - f, cg - g);
        assert!((cf - f).abs() < THEODORSEN_TABLE_TOL, "k = {k}: F = {cf}, table {f}");
        assert!((cg - g).abs() < THEODORSEN_TABLE_TOL, "k = {k}: G = {cg}, table {g}");
    }
}

/// Nine-decimal values of C(k), evaluated independently of this crate: the A&S 9.1.10-11 series in
/// 80-digit decimal arithmetic (Python `decimal`), no cancellation at these k. They agree with the
/// five-decimal table above; the code should match them to its own accuracy (2e-16, see
/// `aero::theodorsen`), so 1e-8 allows for the last printed digit only.
const NINE_DIGIT_TOL: f64 = 1e-8;

#[test]
fn exact_theodorsen_matches_nine_digit_values() {
    let table = [
        (0.01, 0.982421503, -0.045652093),
        (0.05, 0.909008997, -0.130644390),
        (0.2, 0.727579921, -0.188624212),
        (1.0, 0.539434871, -0.100272903),
        (2.0, 0.512954812, -0.057691283),
        (10.0, 0.500617885, -0.012446622),
    ];
    for (k, f, g) in table {
        let (cf, cg) = theodorsen(Exact, k).unwrap();
        assert!((cf - f).abs() < NINE_DIGIT_TOL, "k = {k}: F = {cf}, reference {f}");
        assert!((cg - g).abs() < NINE_DIGIT_TOL, "k = {k}: G = {cg}, reference {g}");
    }
}

#[test]
fn exact_theodorsen_large_k_follows_the_asymptote() {
    // C(k) = 1/2 - i/(8k) + O(1/k^2) (from P ~ 1, Q0 ~ -1/(8k), Q1 ~ 3/(8k)); the O(1/k^2) terms
    // are below 1/k^2, so the tolerance 1/k^2 is the size of what the asymptote neglects.
    for k in [20.0, 100.0, 1e4, 1e8, 1e200] {
        let (f, g) = theodorsen(Exact, k).unwrap();
        assert!((f - 0.5).abs() <= 1.0 / (k * k), "k = {k}: F = {f}");
        assert!((g + 1.0 / (8.0 * k)).abs() <= 1.0 / (k * k), "k = {k}: G = {g}");
    }
    // Both sides of the switch from libm's Bessel functions to Hankel's factors (k = 20) agree to
    // rounding: each is good to about 1e-16 there (measured; `aero::theodorsen`), 1e-14 allows for
    // the division and the step of 1e-12 in k (dC/dk ~ 1/(8 k^2) ~ 3e-4: a change of 3e-16).
    let (a, b) = (theodorsen(Exact, 20.0).unwrap(), theodorsen(Exact, 20.0 + 1e-12).unwrap());
    assert!((a.0 - b.0).abs() < 1e-14 && (a.1 - b.1).abs() < 1e-14, "{a:?} {b:?}");
}

#[test]
fn theodorsen_limits_and_special_arguments() {
    for kind in [Exact, Jones] {
        assert_eq!(theodorsen(kind, 0.0).unwrap(), (1.0, 0.0));
        // No value at NaN: an error carrying the argument (it was C = 1 before issue 21).
        match theodorsen(kind, f64::NAN) {
            Err(AeroError::Theodorsen(k)) => assert!(k.is_nan()),
            other => panic!("{kind:?}: C(NaN) = {other:?}"),
        }
        let message = stripflutter::Error::from(theodorsen(kind, f64::NAN).unwrap_err()).to_string();
        assert!(message.contains("Theodorsen") && message.contains("NaN"), "{message}");
        assert_eq!(theodorsen(kind, f64::INFINITY).unwrap(), (0.5, 0.0));
        assert_eq!(theodorsen(kind, f64::NEG_INFINITY).unwrap(), (0.5, 0.0));
        // Conjugate symmetry for negative frequency.
        let (f, g) = theodorsen(kind, 0.3).unwrap();
        assert_eq!(theodorsen(kind, -0.3).unwrap(), (f, -g));
        // k -> 0: C -> 1 continuously (|C - 1| = O(k ln k)); k -> inf: C -> 1/2.
        for k in [1e-300, 1e-100, 1e-12, 1e-8] {
            let (f, g) = theodorsen(kind, k).unwrap();
            assert!(f.is_finite() && g.is_finite());
            assert!((f - 1.0).abs() < 1e-6 && g.abs() < 1e-6, "{kind:?} k = {k}: {f} {g}");
        }
        for k in [1e8, 1e150, 1e300, f64::MAX] {
            let (f, g) = theodorsen(kind, k).unwrap();
            assert!((f - 0.5).abs() < 1e-7 && g.abs() < 1e-7, "{kind:?} k = {k}: {f} {g}");
        }
    }
}

#[test]
fn jones_approximation_is_close_to_exact() {
    // Jones' two-lag fit is an engineering approximation, good to a percent or two of |C| (0.5..1);
    // 0.02 absolute admits that and still catches a wrong constant or sign in Eq. 54-55, which
    // moves F or G by more than 0.05 somewhere in 0.001 <= k <= 50. (Measured: 0.0145.)
    const JONES_TOL: f64 = 0.02;
    let mut worst: f64 = 0.0;
    let mut k = 0.001;
    while k < 50.0 {
        let (fe, ge) = theodorsen(Exact, k).unwrap();
        let (fj, gj) = theodorsen(Jones, k).unwrap();
        worst = worst.max((fe - fj).abs()).max((ge - gj).abs());
        k *= 1.05;
    }
    eprintln!("Jones vs exact: worst |dF|, |dG| = {worst:.4}");
    assert!(worst < JONES_TOL, "Jones departs from C(k) by {worst}");
}
