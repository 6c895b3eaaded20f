//! A cantilever tower alone as a column strip (CS1): bending about each horizontal axis and the
//! axial mode against Euler-Bernoulli and bar theory, and convergence with the number of sections.

use std::f64::consts::PI;

use nalgebra::DVector;
use stripflutter::structure::column::{Column, ColumnModel, ColumnSegment, U, V, W};

/// Cantilever roots of `cos x cosh x = -1` (Blevins, *Formulas for Natural Frequency and Mode
/// Shape*, 1979, Table 8-1): beta_1 L, beta_2 L.
const CANTILEVER_ROOTS: [f64; 2] = [1.875_104_07, 4.694_091_13];
/// The bound for the first bending frequency about each axis.
const FIRST_BENDING_TOL: f64 = 0.01;
/// With 8 sections the first bending frequency is converged to about 2e-6 (the h^4 rate of
/// `cantilever_tower_converges_with_sections`): 1e-4 is convergence, not luck.
const CONVERGED_TOL: f64 = 1e-4;

const HEIGHT: f64 = 150.0;
const BASE: f64 = -10.0;
const AREA: f64 = 14.0;
const INERTIA_ALONG: f64 = 40.0;
const INERTIA_ACROSS: f64 = 90.0;
const YOUNG: f64 = 3.4e10;
const DENSITY: f64 = 2500.0;

/// The tower of these constants on `knots`, with `segments`.
fn column(knots: Vec<f64>, segments: Vec<ColumnSegment>) -> ColumnModel {
    ColumnModel::new(&Column { segments, knots, area: AREA, inertia_along: INERTIA_ALONG, inertia_across: INERTIA_ACROSS, young_modulus: YOUNG, density: DENSITY })
}

fn tower(sections: usize) -> ColumnModel {
    column((0..=sections).map(|k| BASE + HEIGHT * k as f64 / sections as f64).collect(), vec![])
}

fn bending_hz(root: f64, inertia: f64) -> f64 {
    root * root / (2.0 * PI) * (YOUNG * inertia / (DENSITY * AREA * HEIGHT.powi(4))).sqrt()
}

/// Fixed-free bar: `f_n = (2n - 1)/(4 H) sqrt(E/rho)`.
fn axial_hz(n: usize) -> f64 {
    (2 * n - 1) as f64 / (4.0 * HEIGHT) * (YOUNG / DENSITY).sqrt()
}

/// Modes `(f [Hz], family moving most at the top)` of the tower, lowest first.
fn modes(c: &ColumnModel, count: usize) -> Vec<(f64, usize)> {
    let top = BASE + HEIGHT;
    c.natural_modes(count)
        .unwrap()
        .into_iter()
        .map(|(lambda, x)| {
            let at = |family| c.point_row(family, top, 0).iter().map(|&(j, w)| w * x[j]).sum::<f64>().abs();
            let family = [U, V, W].into_iter().max_by(|&a, &b| at(a).total_cmp(&at(b))).unwrap();
            (lambda.sqrt() / (2.0 * PI), family)
        })
        .collect()
}

fn first_of(modes: &[(f64, usize)], family: usize) -> f64 {
    modes.iter().find(|m| m.1 == family).expect("mode present").0
}

#[test]
fn cantilever_tower_bending_about_both_axes_and_axial() {
    let c = tower(8);
    let m = modes(&c, 12);
    let across = bending_hz(CANTILEVER_ROOTS[0], INERTIA_ACROSS);
    let along = bending_hz(CANTILEVER_ROOTS[0], INERTIA_ALONG);
    let (fu, fv, fw) = (first_of(&m, U), first_of(&m, V), first_of(&m, W));
    assert!((fu / across - 1.0).abs() < FIRST_BENDING_TOL, "sway across {fu} Hz, beam {across} Hz");
    assert!((fv / along - 1.0).abs() < FIRST_BENDING_TOL, "sway along {fv} Hz, beam {along} Hz");
    assert!((fu / across - 1.0).abs() < CONVERGED_TOL && (fv / along - 1.0).abs() < CONVERGED_TOL);
    assert!((fw / axial_hz(1) - 1.0).abs() < CONVERGED_TOL, "axial {fw} Hz, bar {} Hz", axial_hz(1));
    // Second bending mode about the softer axis (v): 4.694^2 / 1.875^2 = 6.27 times the first.
    let second: Vec<f64> = m.iter().filter(|x| x.1 == V).map(|x| x.0).collect();
    let expected = bending_hz(CANTILEVER_ROOTS[1], INERTIA_ALONG);
    assert!((second[1] / expected - 1.0).abs() < 1e-3, "second sway along {} Hz, beam {expected} Hz", second[1]);
}

#[test]
fn cantilever_tower_converges_with_sections() {
    let along = bending_hz(CANTILEVER_ROOTS[0], INERTIA_ALONG);
    let mut errors = Vec::new();
    for sections in [1, 2, 4, 8, 16] {
        let m = modes(&tower(sections), 8);
        errors.push(((first_of(&m, V) / along - 1.0).abs(), (first_of(&m, W) / axial_hz(1) - 1.0).abs()));
    }
    println!("sections  bending error  axial error");
    for (s, e) in [1, 2, 4, 8, 16].iter().zip(&errors) {
        println!("{s:8}  {:13.3e}  {:11.3e}", e.0, e.1);
    }
    // Eigenvalue errors of degree-p splines fall as h^(2 (p + 1 - m)) for an energy with m-th
    // derivatives (Strang & Fix, *An Analysis of the Finite Element Method*, 1973, Sec. 6.3):
    // bending (m = 2) h^4, a factor 16 per halving, axial (m = 1) h^6, 64. From 2 sections on
    // (1 section is not yet asymptotic) every halving must gain at least 12 and 40.
    for w in errors[1..].windows(2) {
        assert!(w[1].0 < w[0].0 / 12.0, "bending {errors:?}");
        assert!(w[1].1 < w[0].1 / 40.0 || w[1].1 < 1e-10, "axial {errors:?}");
    }
    // Rayleigh-Ritz: the discrete frequencies bound the exact ones from above.
    let c = tower(3);
    let m = modes(&c, 4);
    assert!(first_of(&m, V) >= along * (1.0 - 1e-12));
}

/// Height of the stepped cantilever's lower segment, a knot of its 10 equal sections [m]
const STEP: f64 = 0.4 * HEIGHT;
/// Second moments of the lower segment [m^4]: stiffer across, softer along than the leg above.
const LOWER_ACROSS: f64 = 5.0 * INERTIA_ACROSS;
const LOWER_ALONG: f64 = 0.5 * INERTIA_ALONG;
/// Area of the lower segment [m^2]
const LOWER_AREA: f64 = 2.0 * AREA;
/// With the step a double knot the exact deflection under a tip load (piecewise cubic, C1 at the
/// step) is in the spline space: the error is the Cholesky solve's round-off on a stiffness with
/// entries from E I / h^3 to E A / h.
const EXACT_TOL: f64 = 1e-9;
/// The axial tip flexibility with 10 sections and a double knot at the step is 3.1e-3 low (the
/// strain jump smoothed over the sections next to it, which C1 splines converge to at first
/// order only: 3.9e-4 at 80 sections, measured): the bound, with room for nothing else.
const AXIAL_STEP_TOL: f64 = 4e-3;
/// With a single knot at the step the tip flexibility across is 4.5e-2 low (measured): the
/// double knot is what makes it exact.
const SINGLE_KNOT_SHORTFALL: f64 = 0.04;

/// A cantilever of 10 equal sections with a lower segment to `BASE + STEP`; `double`: the step
/// a double knot.
fn stepped(double: bool) -> ColumnModel {
    let mut knots: Vec<f64> = (0..=10).map(|k| BASE + HEIGHT * k as f64 / 10.0).collect();
    if double {
        knots.insert(4, knots[4]);
    }
    column(knots, vec![ColumnSegment { to: BASE + STEP, area: LOWER_AREA, inertia_along: LOWER_ALONG, inertia_across: LOWER_ACROSS }])
}

/// Tip displacement of `family` under a unit tip force in that direction [m/N].
fn tip_flexibility(c: &ColumnModel, family: usize) -> f64 {
    let top = BASE + HEIGHT;
    let (k, _) = c.matrices().unwrap();
    let mut f = DVector::zeros(c.unknowns());
    for (j, w) in c.point_row(family, top, 0) {
        f[j] += w;
    }
    let x = k.cholesky().unwrap().solve(&f);
    c.point_row(family, top, 0).iter().map(|&(j, w)| w * x[j]).sum()
}

/// A cantilever whose lower part `a` has `E I_1` and the rest `E I_0`, a force `P` at the tip:
/// by the unit-load method (virtual work, `delta = int M m / (E I) dz` with `M = P (L - z)`,
/// `m = L - z`; Timoshenko & Gere, *Mechanics of Materials*, 1972, Sec. 11.8)
/// `delta / P = (L^3 - (L - a)^3) / (3 E I_1) + (L - a)^3 / (3 E I_0)`.
fn stepped_bending_flexibility(lower: f64, upper: f64) -> f64 {
    let (l, a) = (HEIGHT, STEP);
    (l.powi(3) - (l - a).powi(3)) / (3.0 * YOUNG * lower) + (l - a).powi(3) / (3.0 * YOUNG * upper)
}

#[test]
fn stepped_cantilever_tip_deflection_is_the_unit_load_methods() {
    let c = stepped(true);
    let across = stepped_bending_flexibility(LOWER_ACROSS, INERTIA_ACROSS);
    let along = stepped_bending_flexibility(LOWER_ALONG, INERTIA_ALONG);
    let (du, dv) = (tip_flexibility(&c, U), tip_flexibility(&c, V));
    assert!((du / across - 1.0).abs() < EXACT_TOL, "across {du:e} m/N, unit load {across:e}");
    assert!((dv / along - 1.0).abs() < EXACT_TOL, "along {dv:e} m/N, unit load {along:e}");
    // A bar in two parts: delta / P = a / (E A_1) + (L - a) / (E A_0). Its strain jumps at the
    // step, which C1 splines only approach (a double knot keeps the slope w' continuous).
    let axial = STEP / (YOUNG * LOWER_AREA) + (HEIGHT - STEP) / (YOUNG * AREA);
    let dw = tip_flexibility(&c, W);
    println!("axial {dw:e} m/N against {axial:e}: {:.2e}", dw / axial - 1.0);
    assert!((dw / axial - 1.0).abs() < AXIAL_STEP_TOL, "axial {dw:e} m/N, bar {axial:e}");
    // With a single knot at the step the curvature cannot jump: the tip moves less.
    let single = tip_flexibility(&stepped(false), U);
    println!("across, single knot: {:.2e}", single / across - 1.0);
    assert!(single / across - 1.0 < -SINGLE_KNOT_SHORTFALL, "single knot {single:e}, unit load {across:e}");
}

#[test]
fn stepped_cantilever_section_mass_is_each_segments_rho_a_h() {
    let c = stepped(true);
    let h = HEIGHT / 10.0;
    // Sections 0-3 lie in the lower segment, 4 is the step's zero-length section, 5-10 above.
    for (section, area, length) in [(0, LOWER_AREA, h), (3, LOWER_AREA, h), (4, AREA, 0.0), (5, AREA, h), (10, AREA, h)] {
        let (_, ms) = c.section_matrices(section);
        let total: f64 = (0..4).flat_map(|a| (0..4).map(move |b| (a, b))).map(|(a, b)| ms[(a * 3 + U, b * 3 + U)]).sum();
        let expected = DENSITY * area * length;
        assert!((total - expected).abs() <= 1e-12 * DENSITY * LOWER_AREA * h, "section {section}: {total} kg, rho A h {expected}");
    }
}
