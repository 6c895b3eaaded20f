//! Selberg, Rocard and van der Put estimates: hand-worked values for the paper's plate, the
//! IABSE TG3.1 section against the public code that implements Selberg and Rocard, limits,
//! scaling, and errors as values.

use std::f64::consts::PI;
use stripflutter::aero::estimates::{rocard, selberg, van_der_put, SectionProperties, ROCARD, SELBERG, VAN_DER_PUT};
use stripflutter::Error;

/// The paper's simply supported plate (notes Sec. 8, Table 2).
fn paper_plate() -> SectionProperties {
    SectionProperties {
        width: 40.0,
        mass: 1.0e5,
        mass_moment: 1.3333e7,
        heave_frequency_hz: 0.0189,
        torsion_frequency_hz: 0.2050,
        air_density: 1.225,
    }
}

/// Hand arithmetic below is carried to 6 significant digits: 0.01 m/s in 120 m/s.
const HAND_TOL: f64 = 0.01;

#[test]
fn selberg_for_the_paper_plate_by_hand() {
    // r = sqrt(1.3333e7/1e5) = 11.5469 m; m r/(rho B^3) = 1.15469e6/78400 = 14.7282;
    // 1 - (0.0189/0.2050)^2 = 0.991500; sqrt(14.7282 * 0.991500) = 3.82139;
    // U = 3.70975 * 0.2050 * 40 * 3.82139 = 116.248 m/s (3.70975 = 0.44 * 2 pi * sqrt(2 sqrt 8 / pi)).
    let u = selberg(&paper_plate()).unwrap();
    eprintln!("Selberg, paper plate: {u:.2} m/s");
    assert!((u - 116.248).abs() < HAND_TOL, "{u}");
    // The rounded textbook form 3.71 f_t B sqrt(m r/(rho B^3) (1 - (f_h/f_t)^2)) agrees to the
    // rounding of its constant (3.71 vs 3.70975: 7e-5 relative).
    let p = paper_plate();
    let r = (p.mass_moment / p.mass).sqrt();
    let textbook = 3.71
        * p.torsion_frequency_hz
        * p.width
        * (p.mass * r / (p.air_density * p.width.powi(3)) * (1.0 - (0.0189f64 / 0.2050).powi(2)))
            .sqrt();
    assert!((u / textbook - 1.0).abs() < 1e-4, "{u} vs {textbook}");
}

#[test]
fn selberg_is_close_to_the_two_degree_of_freedom_flat_plate() {
    // Selberg's formula is a fit to Theodorsen flat-plate flutter; the notes (Sec. 8) give the
    // two-degree-of-freedom flat-plate flutter of this plate with exact C(k) as 112.8 m/s. The
    // formula's usual accuracy for flat plates is a few percent: 5 %.
    const SELBERG_VS_THEODORSEN: f64 = 0.05;
    let u = selberg(&paper_plate()).unwrap();
    assert!((u / 112.8 - 1.0).abs() < SELBERG_VS_THEODORSEN, "{u}");
}

/// The IABSE Task Group 3.1 benchmark's two-degree-of-freedom section (Diana et al., Struct. Eng.
/// Int. 30(3), 2020, Part 1; the data as the `great-belt-modal` preset and tests/modal_model.rs
/// cite them): B = 31 m, m = 22 740 kg/m, I = 2.47e6 kg m^2/m, f_h = 0.100 Hz, f_t = 0.278 Hz,
/// rho = 1.22 kg/m^3. Its exact flat-plate flutter speed is 77.45 m/s.
fn iabse_section() -> SectionProperties {
    SectionProperties {
        width: 31.0,
        mass: 22_740.0,
        mass_moment: 2.47e6,
        heave_frequency_hz: 0.100,
        torsion_frequency_hz: 0.278,
        air_density: 1.22,
    }
}

/// The published numbers have two decimals: half a unit in the last place.
const TWO_DECIMALS: f64 = 0.005;

#[test]
fn rocard_and_selberg_on_the_iabse_section_as_vcrflutter_gives_them() {
    // E. Cheynet's VcrFlutter.m (github.com/ECheynet/FlutterBridge_FD) on this section gives
    // Rocard 76.65 m/s and, with its default 'Selberg1' form (constant rounded to 3.72),
    // Selberg 76.39 m/s. By hand, Rocard: nu = 8 I/(B^2 m) = 0.904218, mu = pi rho B^2/(2 m) =
    // 0.0809865, 1 - (0.1/0.278)^2 = 0.870607; sqrt(0.870607/0.0809865 * 2 nu/(1 + nu)) = 3.19520;
    // U = 0.443 * 2 pi 0.278 * 31 * 3.19520 = 76.646 m/s.
    let p = iabse_section();
    let u = rocard(&p).unwrap();
    eprintln!("Rocard, IABSE section: {u:.3} m/s (exact flat plate 77.45)");
    assert!((u - 76.65).abs() < TWO_DECIMALS, "{u}");
    // Selberg in this crate is the 0.44 form ('Selberg2' there, same nu and mu): 76.17 m/s. The
    // 3.72 form, written out here, is the rounded one: 76.39 m/s, and the two differ by exactly
    // the rounding of the constant, 3.72 / (0.44 * 2 pi sqrt(2 sqrt 8 / pi)).
    let s = selberg(&p).unwrap();
    let r = (p.mass_moment / p.mass).sqrt();
    let rounded = 3.72
        * p.torsion_frequency_hz
        * p.width
        * (p.mass * r / (p.air_density * p.width.powi(3)) * (1.0 - (0.100f64 / 0.278).powi(2))).sqrt();
    eprintln!("Selberg, IABSE section: {s:.3} m/s (0.44 form), {rounded:.3} m/s (3.72 form)");
    assert!((rounded - 76.39).abs() < TWO_DECIMALS, "{rounded}");
    assert!((s - 76.17).abs() < TWO_DECIMALS, "{s}");
    let exact_constant = 0.44 * 2.0 * PI * (2.0 * 8f64.sqrt() / PI).sqrt();
    assert!((rounded / s - 3.72 / exact_constant).abs() < 1e-12, "{rounded} vs {s}");
    // Both within 2 % of the exact two-degree-of-freedom flutter speed, below it (conservative).
    const FLAT_PLATE_FIT: f64 = 0.02;
    for est in [s, u] {
        assert!(est < 77.45 && est / 77.45 > 1.0 - FLAT_PLATE_FIT, "{est}");
    }
}

#[test]
fn each_estimate_states_what_it_assumes_and_whether_it_was_checked() {
    for b in [SELBERG, ROCARD, VAN_DER_PUT] {
        assert!(b.assumes.contains("flat plate") && b.assumes.contains("no structural damping"), "{b:?}");
        assert!(!b.source.is_empty() && !b.check.is_empty());
    }
    assert!(SELBERG.verified && ROCARD.verified);
    // van der Put's constant 0.72 was not found in a source: the result says so.
    assert!(!VAN_DER_PUT.verified && VAN_DER_PUT.check.starts_with("unverified"));
}

#[test]
fn van_der_put_for_the_paper_plate_by_hand() {
    // b = 20 m; mu = 1e5/(pi 1.225 400) = 64.9612; r/b = 0.577343; 0.72 mu r/b = 27.0030,
    // sqrt = 5.19644; epsilon = 0.2050/0.0189 = 10.84656; 1 + 10.34656 * 5.19644 = 54.7653;
    // omega_h b = 2 pi 0.0189 * 20 = 2.375044; U = 130.071 m/s.
    // (The paper's Table 2 quotes 121.9 m/s from its reference 18: 6.7 % lower; see the
    // module docs of `estimates`.)
    // This checks the arithmetic of the formula as quoted, not the formula: its constant 0.72 is
    // unverified (VAN_DER_PUT.verified is false, and the run result says so).
    let u = van_der_put(&paper_plate()).unwrap();
    eprintln!("van der Put, paper plate: {u:.2} m/s (paper quotes 121.9)");
    assert!((u - 130.071).abs() < HAND_TOL, "{u}");
}

#[test]
fn van_der_put_large_frequency_ratio_matches_the_simplified_code_formula() {
    // As f_t/f_h -> inf, U -> pi sqrt(0.72) sqrt(mu r/b) f_t B; JTG/T 3360-01-2018 Eq. 7.5.4-2
    // writes 2.5 sqrt(mu r/b) f_t B, so the ratio tends to pi sqrt(0.72)/2.5 = 1.06629. With
    // f_t/f_h = 1e6 the neglected terms are of relative size 1e-6 (tolerance 1e-5).
    let mut p = paper_plate();
    p.heave_frequency_hz = p.torsion_frequency_hz * 1e-6;
    let b = p.width / 2.0;
    let mu = p.mass / (PI * p.air_density * b * b);
    let r = (p.mass_moment / p.mass).sqrt();
    let code = 2.5 * (mu * r / b).sqrt() * p.torsion_frequency_hz * p.width;
    let ratio = van_der_put(&p).unwrap() / code;
    assert!((ratio - PI * 0.72f64.sqrt() / 2.5).abs() < 1e-5, "{ratio}");
}

#[test]
fn estimates_scale_with_f_t_b_at_fixed_dimensionless_groups() {
    // All three formulas are U = f_t B F(m/(rho B^2), r/B, f_h/f_t): doubling B with m x4 and I x16
    // (same mass ratio and r/B) doubles U; doubling both frequencies doubles U. Exact algebra.
    const SCALE_TOL: f64 = 1e-12;
    let p = paper_plate();
    let mut q = p;
    q.width *= 2.0;
    q.mass *= 4.0;
    q.mass_moment *= 16.0;
    let mut f = p;
    f.heave_frequency_hz *= 2.0;
    f.torsion_frequency_hz *= 2.0;
    for est in [selberg, rocard, van_der_put] {
        let u = est(&p).unwrap();
        assert!((est(&q).unwrap() / u - 2.0).abs() < SCALE_TOL);
        assert!((est(&f).unwrap() / u - 2.0).abs() < SCALE_TOL);
    }
}

#[test]
fn selberg_and_rocard_vanish_as_the_frequencies_coalesce() {
    // The factor sqrt(1 - (f_h/f_t)^2) -> 0: with f_h/f_t = 1 - 1e-8 it is sqrt(2e-8) = 1.4e-4,
    // so U falls below 0.02 % of its value at f_h -> 0.
    let mut p = paper_plate();
    p.heave_frequency_hz = p.torsion_frequency_hz * (1.0 - 1e-8);
    let mut zero = paper_plate();
    zero.heave_frequency_hz = 1e-300;
    assert!(selberg(&p).unwrap() < 2e-4 * selberg(&zero).unwrap());
    assert!(rocard(&p).unwrap() < 2e-4 * rocard(&zero).unwrap());
}

#[test]
fn bad_inputs_are_errors_not_nan() {
    let fields = |r: Result<f64, Error>| match r {
        Err(Error::Invalid(list)) => list.into_iter().map(|e| e.field).collect::<Vec<_>>(),
        other => panic!("expected Invalid, got {other:?}"),
    };
    for est in [selberg, rocard, van_der_put] {
        let mut p = paper_plate();
        p.heave_frequency_hz = 0.3;
        assert_eq!(fields(est(&p)), vec!["heave_frequency_hz"]);
        p.heave_frequency_hz = p.torsion_frequency_hz;
        assert_eq!(fields(est(&p)), vec!["heave_frequency_hz"]);
        let mut p = paper_plate();
        p.mass = -1.0;
        p.air_density = f64::NAN;
        p.width = f64::INFINITY;
        assert_eq!(fields(est(&p)), vec!["width", "mass", "air_density"]);
    }
}

#[test]
fn the_run_result_carries_all_three_and_what_each_assumes() {
    // The paper's plate as a section (the `plate-section` preset): the run's estimates are the
    // formulas' on its data, and the JSON says which formula is unverified.
    let (model, _) = stripflutter::analysis::parse(&stripflutter::model::examples::example("plate-section").unwrap()).unwrap();
    let r = stripflutter::analysis::run(&model, &mut |_| true).unwrap();
    let e = serde_json::to_value(&r.estimates).unwrap();
    for key in ["selberg", "rocard", "van_der_put"] {
        assert!(e[key].as_f64().is_some_and(|u| u > 100.0 && u < 140.0), "{key}: {e}");
        assert!(e["basis"][key]["assumes"].as_str().is_some_and(|s| s.contains("flat plate")), "{e}");
    }
    assert_eq!(e["basis"]["van_der_put"]["verified"], false);
    assert_eq!((e["basis"]["selberg"]["verified"].as_bool(), e["basis"]["rocard"]["verified"].as_bool()), (Some(true), Some(true)));
}

/// Review item 8 of issue 21: an estimate that is `null` says why in the result
/// (`estimates.reasons.<name>`), and one that is a number has no reason (before, a null estimate
/// carried nothing: `.ok()` dropped the formula's problem). A section whose heave frequency is not
/// below its torsion frequency: every formula needs `f_h < f_t`.
#[test]
fn a_null_estimate_says_why() {
    use stripflutter::analysis;
    let run = |v: &serde_json::Value| {
        let (model, _) = analysis::parse(v).unwrap();
        serde_json::to_value(&analysis::run(&model, &mut |_| true).unwrap().estimates).unwrap()
    };
    let mut v = stripflutter::model::examples::example("plate-section").unwrap();
    let ft = v["section"]["torsion_frequency_hz"].as_f64().unwrap();
    v["section"]["heave_frequency_hz"] = serde_json::json!(1.5 * ft);
    let e = run(&v);
    for key in ["selberg", "rocard", "van_der_put"] {
        assert!(e[key].is_null(), "{key}: {e}");
        let reason = e["reasons"][key].as_str().unwrap_or_else(|| panic!("{key} has no reason: {e}"));
        assert!(reason.contains("heave_frequency_hz") && reason.contains("must be below the torsion frequency"), "{key}: {reason}");
    }
    // Computed estimates carry no reasons at all (the result's shape unchanged for them).
    let e = run(&stripflutter::model::examples::example("plate-section").unwrap());
    assert!(e.get("reasons").is_none(), "{e}");
    assert!(e["selberg"].is_number());
}

/// Review item 8: a modal model with no torsion mode has no estimates, each with the reason.
#[test]
fn no_torsion_mode_no_estimates_and_the_reason() {
    use stripflutter::analysis;
    let mut v = stripflutter::model::examples::example("great-belt-modal").unwrap();
    v["modal"]["modes"].as_array_mut().unwrap().truncate(1); // V1 only
    let (model, _) = analysis::parse(&v).unwrap();
    let e = serde_json::to_value(&analysis::run(&model, &mut |_| true).unwrap().estimates).unwrap();
    for key in ["selberg", "rocard", "van_der_put"] {
        assert!(e[key].is_null(), "{key}: {e}");
        assert_eq!(
            e["reasons"][key],
            "not computed: no torsion mode among the 1 modes computed: the estimates need the first heave and torsion frequencies",
            "{key}"
        );
    }
}
