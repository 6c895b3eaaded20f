//! Modal models whose deck width changes along the span (`modal.segments`, issue 14): a uniform
//! width given by segments is the scalar width; one torsion and one heave mode on two widths
//! against their closed forms (quasi-steady derivatives, independent of K); a deck on two widths
//! is the sum of two half decks, each on its own width and so its own reduced frequency
//! (Theodorsen and a table); both integration rules converge to the closed form and to each other
//! as the nodes get denser; the table coverage warning over every width; bad segments (JSON and
//! typed, NaN included) named by field.

use std::f64::consts::PI;

use serde_json::{json, Value};
use stripflutter::model::examples;
use stripflutter::{analysis, Error};

mod common;
use common::full_table;

fn parse(v: &Value) -> stripflutter::model::Model {
    analysis::parse(v).unwrap_or_else(|e| panic!("{e}")).0
}

fn run_value(v: &Value) -> analysis::RunResult {
    analysis::run(&parse(v), &mut |_| true).unwrap()
}

fn errors(v: &Value) -> Vec<String> {
    match analysis::parse(v) {
        Err(Error::Invalid(list)) => list.iter().map(|e| e.to_string()).collect(),
        Err(e) => panic!("not a field error: {e}"),
        Ok(_) => panic!("accepted: {v}"),
    }
}

/// Every number of two runs' JSON (elapsed time left out) within `tolerance`, relative to the
/// larger magnitude (absolute below 1).
fn same_numbers(a: &Value, b: &Value, tolerance: f64, path: &str) {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            assert!((x - y).abs() <= tolerance * x.abs().max(y.abs()).max(1.0), "{path}: {x} against {y}");
        }
        (Value::Array(x), Value::Array(y)) => {
            assert_eq!(x.len(), y.len(), "{path}");
            for (i, (x, y)) in x.iter().zip(y).enumerate() {
                same_numbers(x, y, tolerance, &format!("{path}[{i}]"));
            }
        }
        (Value::Object(x), Value::Object(y)) => {
            for (k, v) in x.iter().filter(|(k, _)| k.as_str() != "elapsed_ms") {
                same_numbers(v, &y[k], tolerance, &format!("{path}.{k}"));
            }
        }
        _ => assert_eq!(a, b, "{path}"),
    }
}

/// A uniform width written as segments builds the same single set of integrals: only rounding
/// could differ, and it does not.
const SAME_BITS: f64 = 1e-12;

#[test]
fn uniform_width_given_by_segments_equals_the_scalar_width() {
    let scalar = examples::example("great-belt-modal").unwrap();
    let positions: Vec<f64> = scalar["modal"]["positions"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    let (first, third, last) = (positions[0], positions[positions.len() / 3], positions[positions.len() - 1]);
    let mut segmented = scalar.clone();
    segmented["modal"]["segments"] = json!([
        {"from": first, "to": third, "width": 31.0},
        {"from": third, "to": last, "width": 31.0}
    ]);
    let run = |v: &Value| serde_json::to_value(run_value(v)).unwrap();
    same_numbers(&run(&scalar), &run(&segmented), SAME_BITS, "run");
}

/// A single mode of uniform shape over a 1000 m deck: 400 m of width `B_1`, 600 m of `B_2`.
fn two_width_mode(mode: Value, reference_width: f64, derivatives: Value) -> Value {
    json!({"modal": {"width": reference_width, "positions": [0.0, 100.0, 250.0, 400.0, 700.0, 1000.0],
                     "segments": [{"from": 0.0, "to": 400.0, "width": B1}, {"from": 400.0, "to": 1000.0, "width": B2}],
                     "modes": [mode]},
           "air_density": RHO, "derivatives": derivatives, "wind_speed": {"from": 10.0, "to": 50.0, "step": 10.0}})
}

/// The two widths [m] and their lengths [m] in [`two_width_mode`], and the air density [kg/m3].
const B1: f64 = 20.0;
const B2: f64 = 35.0;
const L1: f64 = 400.0;
const L2: f64 = 600.0;
const RHO: f64 = 1.225;

/// Closed forms of one degree of freedom `x'' + c x' + k x = 0`: damping ratio `c / (2 sqrt k)`,
/// frequency `sqrt(k - c^2/4)`, exact for the eigenvalue the sweep converges to 1e-10; with
/// quasi-steady derivatives the matrices do not depend on K, so nothing else enters.
const CLOSED_FORM: f64 = 1e-8;

#[test]
fn torsion_mode_on_two_widths_softens_as_its_closed_form() {
    // Quasi-steady, moment slope only: the moment is 1/2 rho U^2 B^2 C_M' alpha per unit length
    // (K^2 A3 = C_M'), so with alpha = 1 and generalised mass M the modal stiffness is
    // omega_0^2 - rho U^2 C_M' (B_1^2 L_1 + B_2^2 L_2) / (2 M), and divergence at
    // U_d^2 = 2 M omega_0^2 / (rho C_M' (B_1^2 L_1 + B_2^2 L_2)). The reference width 30 m
    // is neither: it only names the reported K.
    let (f0, mass, zeta, slope) = (0.3, 4.0e9, 0.004, 1.1);
    let qs = json!({"quasi_steady": {"depth_ratio": 0.1, "drag": 0.0, "lift_slope": 0.0, "moment_slope": slope}});
    let mode = json!({"name": "T1", "frequency_hz": f0, "generalized_mass": mass, "damping_ratio": zeta, "torsion": vec![1.0; 6]});
    let mut model = two_width_mode(mode, 30.0, qs);
    let r = run_value(&model);
    let w0 = 2.0 * PI * f0;
    let moment = RHO * slope * (B1 * B1 * L1 + B2 * B2 * L2) / (2.0 * mass);
    let branch = &r.flutter.branches[0];
    for ((u, f), z) in branch.wind_speed.iter().zip(&branch.frequency_hz).zip(&branch.damping_ratio) {
        let (k, c) = (w0 * w0 - moment * u * u, 2.0 * zeta * w0);
        let expected = (k - c * c / 4.0).sqrt() / (2.0 * PI);
        let (f, z) = (f.expect("converged"), z.expect("converged"));
        assert!((f / expected - 1.0).abs() < CLOSED_FORM, "U = {u}: {f} Hz, closed form {expected}");
        assert!((z / (c / (2.0 * k.sqrt())) - 1.0).abs() < CLOSED_FORM, "U = {u}: zeta {z}");
    }
    model["wind_speed"]["to"] = json!(200.0);
    let divergence = run_value(&model).flutter.divergence_wind_speed.expect("diverges in range");
    let expected = (w0 * w0 / moment).sqrt();
    assert!((divergence / expected - 1.0).abs() < CLOSED_FORM, "U_d {divergence}, closed form {expected}");
}

#[test]
fn heave_mode_on_two_widths_is_damped_as_its_closed_form() {
    // Quasi-steady lift slope and drag: K H1 = -(C_L' + (D/B) C_D), so the lift damping per unit
    // length is 1/2 rho U B (C_L' + (D/B) C_D) with D/B the same on both widths, and the modal
    // damping 2 zeta omega_0 + rho U (C_L' + (D/B) C_D) (B_1 L_1 + B_2 L_2) / (2 M).
    let (f0, mass, zeta, slope, cd, ratio) = (0.12, 3.0e7, 0.003, 4.8, 0.6, 0.12);
    let qs = json!({"quasi_steady": {"depth_ratio": ratio, "drag": cd, "lift_slope": slope, "moment_slope": 0.0}});
    let mode = json!({"name": "V1", "frequency_hz": f0, "generalized_mass": mass, "damping_ratio": zeta, "vertical": vec![1.0; 6]});
    let r = run_value(&two_width_mode(mode, 31.0, qs));
    let w0 = 2.0 * PI * f0;
    let branch = &r.flutter.branches[0];
    for (u, z) in branch.wind_speed.iter().zip(&branch.damping_ratio) {
        let c = 2.0 * zeta * w0 + RHO * u * (slope + ratio * cd) * (B1 * L1 + B2 * L2) / (2.0 * mass);
        let z = z.expect("converged");
        assert!((z / (c / (2.0 * w0)) - 1.0).abs() < CLOSED_FORM, "U = {u}: zeta {z}, closed form {}", c / (2.0 * w0));
    }
}

/// Sine shapes over `[a, b]` of a deck of length 1000 m at `nodes` equally spaced nodes, modes
/// V1 (heave, a little sway) and T1 (torsion).
fn sine_modes(a: f64, b: f64, nodes: usize) -> (Vec<f64>, Value) {
    let y: Vec<f64> = (0..nodes).map(|i| a + (b - a) * i as f64 / (nodes - 1) as f64).collect();
    let s = |k: f64| y.iter().map(|y| (k * PI * y / 1000.0).sin()).collect::<Vec<f64>>();
    let lateral: Vec<f64> = s(1.0).iter().map(|v| 0.05 * v).collect();
    let modes = json!([
        {"name": "V1", "frequency_hz": 0.11, "generalized_mass": 1.2e7, "lateral": lateral, "vertical": s(1.0)},
        {"name": "T1", "frequency_hz": 0.29, "generalized_mass": 1.3e9, "torsion": s(1.0)}
    ]);
    (y, modes)
}

/// Sums of a few products of the same numbers in another order: rounding only.
const SUM_OF_PARTS: f64 = 1e-12;

#[test]
fn deck_on_two_widths_is_the_sum_of_two_half_decks() {
    // The whole deck (reference width 30 m, widths 20 m then 35 m) at wind speed U and circular
    // frequency omega, against each half as a deck of its own uniform width, whose reduced
    // frequency is then its own B omega / U: the aerodynamic matrices must add up.
    let (u, omega) = (45.0, 1.3);
    for derivatives in [json!({"theodorsen": "exact"}), full_table()] {
        for rule in ["trapezoidal", "consistent"] {
            let model = |width: f64, (positions, modes): (Vec<f64>, Value), segments: Value| {
                let v = json!({"modal": {"width": width, "elastic_axis": 0.1, "integration": rule, "positions": positions, "modes": modes, "segments": segments},
                               "air_density": RHO, "derivatives": derivatives});
                parse(&v)
            };
            let whole = model(30.0, sine_modes(0.0, 1000.0, 21), json!([{"from": 0.0, "to": 500.0, "width": B1}, {"from": 500.0, "to": 1000.0, "width": B2}]));
            let first = model(B1, sine_modes(0.0, 500.0, 11), json!([]));
            let second = model(B2, sine_modes(500.0, 1000.0, 11), json!([]));
            let matrices = |m: &stripflutter::model::Model, b: f64| analysis::modal_model_matrices(m, m.modal.as_ref().unwrap(), u, b * omega / u).unwrap().1;
            let (w, a, b) = (matrices(&whole, 30.0), matrices(&first, B1), matrices(&second, B2));
            for k in [2, 3] {
                let sum = &a[k] + &b[k];
                let scale = sum.amax();
                assert!(scale > 0.0);
                assert!((&w[k] - &sum).amax() <= SUM_OF_PARTS * scale, "{rule}, matrix {k}: {} against {sum}", w[k]);
            }
        }
    }
}


#[test]
fn rules_converge_on_a_deck_whose_width_changes() {
    // Torsion sin(pi y / L) with widths 20 m and 35 m on the two halves, quasi-steady moment
    // slope: int alpha^2 = L/4 on each half, so U_d^2 = 2 M omega_0^2 / (rho C_M' (B_1^2 + B_2^2) L/4).
    // Both rules are second order at least (errors cut by 3.5 or more per doubling of the nodes)
    // and their gap in the flutter speed with exact Theodorsen shrinks alike.
    let slope = 1.1;
    let qs = json!({"quasi_steady": {"depth_ratio": 0.1, "drag": 0.0, "lift_slope": 0.0, "moment_slope": slope}});
    let segments = json!([{"from": 0.0, "to": 500.0, "width": B1}, {"from": 500.0, "to": 1000.0, "width": B2}]);
    let model = |nodes: usize, rule: &str, derivatives: &Value| {
        let (positions, modes) = sine_modes(0.0, 1000.0, nodes);
        json!({"modal": {"width": 30.0, "integration": rule, "positions": positions, "modes": modes, "segments": segments},
               "air_density": RHO, "derivatives": derivatives, "damping_ratio": 0.003, "wind_speed": {"from": 5.0, "to": 200.0, "step": 5.0}})
    };
    let (w0, mass) = (2.0 * PI * 0.29, 1.3e9);
    let exact = (2.0 * mass * w0 * w0 / (RHO * slope * (B1 * B1 + B2 * B2) * 250.0)).sqrt();
    let theodorsen = json!({"theodorsen": "exact"});
    let mut last = [f64::INFINITY; 2];
    let mut last_gap = f64::INFINITY;
    for nodes in [11, 21, 41, 81] {
        let mut flutter = [0.0; 2];
        for (i, rule) in ["trapezoidal", "consistent"].iter().enumerate() {
            let ud = run_value(&model(nodes, rule, &qs)).flutter.divergence_wind_speed.expect("diverges");
            let e = (ud / exact - 1.0).abs();
            if last[i] > 1e-10 {
                assert!(e < last[i] / 3.5, "{rule} at {nodes} nodes: U_d error {e} after {}", last[i]);
            }
            last[i] = e;
            flutter[i] = run_value(&model(nodes, rule, &theodorsen)).flutter.critical_wind_speed.expect("flutters");
        }
        let gap = (flutter[0] - flutter[1]).abs();
        assert!(gap < last_gap / 3.5, "at {nodes} nodes the rules' U_f differ by {gap} m/s after {last_gap}");
        last_gap = gap;
    }
}

#[test]
fn bad_segments_are_named_by_field() {
    let base = || {
        let (positions, modes) = sine_modes(0.0, 1000.0, 11);
        json!({"modal": {"width": 30.0, "positions": positions, "modes": modes}})
    };
    let with = |segments: Value| {
        let mut v = base();
        v["modal"]["segments"] = segments;
        errors(&v)
    };
    let has = |list: &[String], needle: &str| assert!(list.iter().any(|e| e.contains(needle)), "{needle} not in {list:?}");
    has(&with(json!([{"from": 0.0, "to": 450.0, "width": 20.0}])), "modal.segments[0].to = 450: must be a node position");
    has(&with(json!([{"from": 0.0, "to": 500.0, "width": 0.0}])), "modal.segments[0].width = 0.0: must be greater than 0");
    has(&with(json!([{"from": 500.0, "to": 200.0, "width": 20.0}])), "modal.segments[0].to = 200: must be greater than from (500)");
    has(
        &with(json!([{"from": 0.0, "to": 500.0, "width": 20.0}, {"from": 400.0, "to": 1000.0, "width": 35.0}])),
        "modal.segments[1].from = 400: must not lie before the end of the segment before (500)",
    );
    has(&with(json!([{"from": 0.0, "to": 500.0}])), "modal.segments[0].width = missing: is required");
    has(&with(json!([{"from": 0.0, "to": 500.0, "width": 20.0, "depth": 3.0}])), "modal.segments[0].depth");
    has(&with(json!({"from": 0.0})), "modal.segments = ");
    // NaN and infinity cannot be written in JSON; a typed model (the page, the wasm) can hold them.
    let mut v = base();
    v["modal"]["segments"] = json!([{"from": 0.0, "to": 500.0, "width": 20.0}]);
    for (bad, field) in [(f64::NAN, "modal.segments[0].width"), (f64::INFINITY, "modal.segments[0].width"), (f64::NAN, "modal.segments[0].to")] {
        let mut typed = parse(&v);
        let segment = &mut typed.modal.as_mut().unwrap().segments[0];
        if field.ends_with("width") {
            segment.width = bad;
        } else {
            segment.to = bad;
        }
        match analysis::run(&typed, &mut |_| true) {
            Err(Error::Invalid(list)) => assert!(list.iter().any(|e| e.field == field), "{field}: {list:?}"),
            other => panic!("{field} = {bad}: {:?}", other.map(|r| r.flutter.critical_wind_speed)),
        }
    }
}

#[test]
fn table_coverage_is_read_over_every_width() {
    // The table covers U/(f B) 2 to 30; at 5 m/s the heave mode (0.11 Hz) on the 35 m stretch
    // reads it at 1.3, below its first row, while the 20 m stretch reads 2.3: the warning must
    // count the point as extrapolated, and name the critical point's range over both widths.
    let (positions, modes) = sine_modes(0.0, 1000.0, 21);
    let v = json!({"modal": {"width": 30.0, "positions": positions, "modes": modes,
                             "segments": [{"from": 0.0, "to": 500.0, "width": B1}, {"from": 500.0, "to": 1000.0, "width": B2}]},
                   "air_density": RHO, "derivatives": full_table(), "wind_speed": {"from": 5.0, "to": 150.0, "step": 5.0}});
    let r = run_value(&v);
    // The heave branch reads extrapolated rows at 5 m/s, below U_F: the stability below U_F rests
    // on them, so the message is a warning (review M2), never a note.
    assert!(!r.notes.iter().any(|w| w.starts_with("derivatives.table covers")), "{:?}", r.notes);
    let warning = r.warnings.iter().find(|w| w.starts_with("derivatives.table covers")).expect("a coverage warning");
    assert!(warning.contains("stability below U_F = ") && warning.contains("rests on extrapolated rows from U = 5 m/s"), "{warning}");
    assert!(warning.contains("mode 1 (V1) below it at U = 5 m/s"), "{warning}");
    let (u, f) = (r.flutter.critical_wind_speed.expect("flutters"), r.flutter.critical_frequency_hz.unwrap());
    let range = format!("U/(f B) = {:.3} to {:.3} over the deck's widths", u / (f * B2), u / (f * B1));
    assert!(warning.contains(&range), "{range} not in {warning}");
}
