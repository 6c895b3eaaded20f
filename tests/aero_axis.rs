//! Where a table was measured (`derivatives.table.axis`): the shift of all 18 derivatives from the
//! table's axis to the model's (`aero::shift_axis`) against an independent rigid-body transfer of
//! the aeroelastic matrices, its group property, Theodorsen's flat plate about the quarter chord,
//! and the field itself (parse, defaults, bad values, non-finite offsets).

use std::f64::consts::PI;

use nalgebra::Matrix3;
use serde_json::json;
use stripflutter::aero::{flat_plate, shift_axis, tabulate_flat_plate, AeroError, FlutterDerivatives, Reference};
use stripflutter::analysis;
use stripflutter::model::{examples, TheodorsenKind::Exact};
use stripflutter::Error;

/// `T^T K T` and the shifted derivatives are the same sums of products of O(1) numbers (offsets
/// up to 0.6 widths, derivatives up to 5) in another order: rounding only.
const ALGEBRA_TOL: f64 = 1e-12;

/// Eighteen derivatives, none zero, with no structure (so that a term on the wrong derivative
/// cannot cancel): H1..H6, A1..A6, P1..P6.
fn general() -> FlutterDerivatives {
    FlutterDerivatives {
        h: [-2.3, 1.7, 4.1, 0.9, -0.6, 0.35],
        a: [-0.45, -0.21, 1.3, 0.27, 0.18, -0.12],
        p: [-0.8, 0.44, 0.29, -0.15, 0.52, -0.33],
    }
}

/// Scanlan's forces per unit span (notes Sec. 5), written out here: with `q = 1/2 rho U^2`,
/// `(D, L, M) = q K^2 S q_vec + q (B K / U) R q_vec'` on `q_vec = (p, h, alpha)`, where per unit
/// `q K^2` the stiffness is
/// `S = [[P4, P6, B P3], [H6, H4, B H3], [B A6, B A4, B^2 A3]]` (from `K^2 P4 p/B` times `B`, ...)
/// and per unit `q B K / U` the damping is
/// `R = [[P1, P5, B P2], [H5, H1, B H2], [B A5, B A1, B^2 A2]]`.
fn scanlan(d: &FlutterDerivatives, b: f64) -> (Matrix3<f64>, Matrix3<f64>) {
    let (h, a, p) = (&d.h, &d.a, &d.p);
    let s = Matrix3::new(p[3], p[5], b * p[2], h[5], h[3], b * h[2], b * a[5], b * a[3], b * b * a[2]);
    let r = Matrix3::new(p[0], p[4], b * p[1], h[4], h[0], b * h[1], b * a[4], b * a[0], b * b * a[1]);
    (s, r)
}

/// The rigid-body transfer from the model's axis to the table's, on `(p, h, alpha)`: the model's
/// axis at `(x_r, z_r)`, the table's at `(x_t, z_t) = (x_r - e_x, z_r - e_z)`. A nose-up rotation
/// `alpha` (leading edge, small `x`, up; wind towards `+x`) moves the point at `r = (x, z) - (x_r,
/// z_r)` by `alpha (r_z, -r_x)` (check: the leading edge `r_x < 0` rises), so the table's axis,
/// `r = (-e_x, -e_z)`, moves by `p_t = p - e_z alpha`, `h_t = h + e_x alpha`.
fn transfer(ex: f64, ez: f64) -> Matrix3<f64> {
    Matrix3::new(1.0, 0.0, -ez, 0.0, 1.0, ex, 0.0, 0.0, 1.0)
}

fn largest(m: &Matrix3<f64>) -> f64 {
    m.iter().fold(0.0_f64, |a, v| a.max(v.abs()))
}

#[test]
fn shift_is_the_rigid_body_transfer_of_the_aeroelastic_matrices() {
    // Forces at the table's axis on its motion q_t = T q; virtual work D dp_t + L dh_t + M_t da =
    // (T^T f_t) . dq, so the model's matrices are T^T S T and T^T R T. Compared with the matrices
    // of the shifted derivatives, built by the same `scanlan` above.
    let d = general();
    let b = 31.0;
    for (ex, ez) in [(0.0, 0.0), (4.0, 0.0), (0.0, -2.5), (-7.3, 3.1), (12.0, 18.6), (-18.6, -9.0)] {
        let (s, r) = scanlan(&d, b);
        let t = transfer(ex, ez);
        let (want_s, want_r) = (t.transpose() * s * t, t.transpose() * r * t);
        let shifted = shift_axis(&d, [ex / b, ez / b]).unwrap();
        let (got_s, got_r) = scanlan(&shifted, b);
        for (got, want, what) in [(got_s, want_s, "stiffness"), (got_r, want_r, "damping")] {
            let err = largest(&(got - want));
            assert!(err <= ALGEBRA_TOL * largest(&want), "{what} at e = ({ex}, {ez}): error {err}\n{got}\n{want}");
        }
    }
}

#[test]
fn the_moment_gains_lift_times_the_horizontal_offset_and_loses_drag_times_the_vertical() {
    // Only lift stiffness (H4) and drag stiffness (P4): the moment about an axis e_x downwind of
    // the table's is M = M_t + e_x L, about an axis e_z above it M = M_t - e_z D (drag below the
    // axis pitches nose-down). Per unit q K^2 on heave and sway: A4' B = e_x H4, A6' B = -e_z P4.
    let mut d = FlutterDerivatives::default();
    d.h[3] = 1.5;
    d.p[3] = 0.7;
    let b = 20.0;
    let (ex, ez) = (3.0, 2.0);
    let s = shift_axis(&d, [ex / b, ez / b]).unwrap();
    assert!((b * s.a[3] - ex * d.h[3]).abs() < ALGEBRA_TOL);
    assert!((b * s.a[5] + ez * d.p[3]).abs() < ALGEBRA_TOL);
    // and the rotation at the table's axis carries its translation: K^2 H3' B = e_x H4 (lift per
    // unit alpha: h_t = h + e_x alpha), K^2 P3' B = -e_z P4 (p_t = p - e_z alpha).
    assert!((b * s.h[2] - ex * d.h[3]).abs() < ALGEBRA_TOL);
    assert!((b * s.p[2] + ez * d.p[3]).abs() < ALGEBRA_TOL);
}

#[test]
fn shifting_there_and_back_is_the_identity_and_a_zero_offset_changes_no_bit() {
    let d = general();
    for offset in [[0.3, 0.0], [0.0, -0.2], [0.17, 0.41], [-0.6, 0.25]] {
        let there = shift_axis(&d, offset).unwrap();
        let back = shift_axis(&there, [-offset[0], -offset[1]]).unwrap();
        for (g, w) in back.h.iter().chain(&back.a).chain(&back.p).zip(d.h.iter().chain(&d.a).chain(&d.p)) {
            assert!((g - w).abs() <= ALGEBRA_TOL * w.abs().max(1.0), "{offset:?}: {g} vs {w}");
        }
        // Two steps equal one step by the sum (translations compose).
        let half = shift_axis(&shift_axis(&d, [0.5 * offset[0], 0.5 * offset[1]]).unwrap(), [0.5 * offset[0], 0.5 * offset[1]]).unwrap();
        for (g, w) in half.h.iter().chain(&half.a).chain(&half.p).zip(there.h.iter().chain(&there.a).chain(&there.p)) {
            assert!((g - w).abs() <= ALGEBRA_TOL * w.abs().max(1.0), "{offset:?} in halves: {g} vs {w}");
        }
    }
    let bits = |d: &FlutterDerivatives| d.h.iter().chain(&d.a).chain(&d.p).map(|v| v.to_bits()).collect::<Vec<u64>>();
    let mut signed = general();
    signed.a[4] = -0.0;
    assert_eq!(bits(&shift_axis(&signed, [0.0, 0.0]).unwrap()), bits(&signed));
    assert_eq!(bits(&shift_axis(&signed, [0.0, -0.0]).unwrap()), bits(&signed));
    // The horizontal shift is the code's former `shift_pitch_axis(d, a)` bit for bit (its
    // formulas, copied here from before issue 21, with s = a/2).
    let a = 0.37;
    let old = {
        let s = 0.5 * a;
        let (h, am, p) = (&d.h, &d.a, &d.p);
        let mut out = d;
        out.h[1] = h[1] + s * h[0];
        out.h[2] = h[2] + s * h[3];
        out.a[0] = am[0] + s * h[0];
        out.a[3] = am[3] + s * h[3];
        out.a[4] = am[4] + s * h[4];
        out.a[5] = am[5] + s * h[5];
        out.a[1] = am[1] + s * (h[1] + am[0]) + s * s * h[0];
        out.a[2] = am[2] + s * (h[2] + am[3]) + s * s * h[3];
        out.p[1] = p[1] + s * p[4];
        out.p[2] = p[2] + s * p[5];
        out
    };
    let reference = Reference { width: 40.0, offset: a, mid_width: None, height: 0.0 };
    assert_eq!(bits(&shift_axis(&d, reference.offset_from(None, 40.0)).unwrap()), bits(&old));
    // A table axis given at the default place (mid-width, the axis' height) changes nothing either.
    assert_eq!(reference.offset_from(Some([20.0, 0.0]), 40.0), reference.offset_from(None, 40.0));
    let deck = Reference { width: 25.0, offset: a, mid_width: Some(12.5), height: -1.75 };
    assert_eq!(deck.offset_from(Some([12.5, -1.75]), 25.0), deck.offset_from(None, 25.0));
}

/// Theodorsen's flat plate about the quarter chord has no circulatory moment: there the moment is
/// the added-mass part alone, independent of C(k). From Theodorsen's lift and moment about
/// mid-chord (h up, `b = B/2`; notes Sec. 5 and `aero::flat_plate`'s docs),
/// `M_qc = M_mid - (b/2) L` with `h_mid = h_qc - (b/2) alpha`, which gives
/// `M_qc = pi rho b^3 (h''/2 - U alpha' - 3 b alpha''/8)`; harmonic motion in Scanlan's form
/// (`1/2 rho U^2 B^2 [K A1 h'/U + K A2 B a'/U + K^2 A3 a + K^2 A4 h/B]`, `U K = B omega`) then reads
/// `A1 = 0`, `A2 = -pi/(4K)`, `A3 = 3 pi/64`, `A4 = -pi/8` at every K.
#[test]
fn flat_plate_moved_to_the_quarter_chord_has_only_its_added_mass_moment() {
    // The model's axis a quarter chord ahead of mid-chord: e_x = x_r - x_t = -B/4.
    for kk in [0.05, 0.3, 1.0, 2.5, 8.0] {
        let d = shift_axis(&flat_plate(Exact, kk).unwrap(), [-0.25, 0.0]).unwrap();
        let want = [0.0, -PI / (4.0 * kk), 3.0 * PI / 64.0, -PI / 8.0];
        for (j, w) in want.iter().enumerate() {
            // Cancellation of the circulatory terms, each ~ 2 pi F / K: rounding of those.
            let scale = 2.0 * PI / (kk * kk) + 1.0;
            assert!((d.a[j] - w).abs() <= ALGEBRA_TOL * scale, "K = {kk}: A{} = {} vs {w}", j + 1, d.a[j]);
        }
    }
    // The same through a table measured at mid-chord, given its axis, on a section whose elastic
    // axis is the quarter chord (a = -1/2): the run's working panel shows the moved derivatives.
    let width = 40.0;
    let ur: Vec<f64> = (0..60).map(|i| 0.5 * 400f64.powf(i as f64 / 59.0)).collect();
    let mut table = serde_json::to_value(tabulate_flat_plate(Exact, &ur).unwrap()).unwrap();
    table["axis"] = json!([width / 2.0, 0.0]);
    let mut v = examples::example("plate-section").unwrap();
    v["derivatives"] = json!({ "table": table });
    v["section"]["elastic_axis"] = json!(-0.5);
    v["section"]["mass_offset"] = json!(0.5);
    let (model, _) = analysis::parse(&v).unwrap();
    let forces = analysis::Forces::new(&model, Reference { width: 40.0, offset: -0.5, mid_width: None, height: 0.0 }).unwrap();
    let kk = 2.0 * PI / ur[20]; // a row: the table is exact there
    let d = forces.derivatives(width, 50.0, kk).unwrap();
    let want = [0.0, -PI / (4.0 * kk), 3.0 * PI / 64.0, -PI / 8.0];
    for (j, w) in want.iter().enumerate() {
        let scale = 2.0 * PI / (kk * kk) + 1.0;
        assert!((d.a[j] - w).abs() <= ALGEBRA_TOL * scale, "table row: A{} = {} vs {w}", j + 1, d.a[j]);
    }
}

#[test]
fn a_table_axis_at_its_default_place_changes_no_result() {
    // plate-section with a tabulated flat plate: without `axis`, and with `axis` at mid-width and
    // the elastic axis' height (section models: x from the leading edge, z from the axis).
    let ur: Vec<f64> = (0..40).map(|i| 0.5 * 400f64.powf(i as f64 / 39.0)).collect();
    let table = serde_json::to_value(tabulate_flat_plate(Exact, &ur).unwrap()).unwrap();
    let run = |axis: Option<serde_json::Value>| {
        let mut t = table.clone();
        if let Some(a) = axis {
            t["axis"] = a;
        }
        let mut v = examples::example("plate-section").unwrap();
        v["derivatives"] = json!({ "table": t });
        let (model, _) = analysis::parse(&v).unwrap();
        serde_json::to_value(analysis::run(&model, &mut |_| true).unwrap()).unwrap()
    };
    let width = examples::example("plate-section").unwrap()["section"]["width"].as_f64().unwrap();
    let none = run(None);
    assert!(none["flutter"]["critical_wind_speed"].is_number());
    assert_eq!(run(Some(json!([width / 2.0, 0.0]))), none);
    // Elsewhere it does change the result.
    let moved = run(Some(json!([width / 2.0 + 4.0, 0.0])));
    assert_ne!(moved["flutter"]["critical_wind_speed"], none["flutter"]["critical_wind_speed"]);
}

#[test]
fn a_bad_table_axis_is_named_with_its_path() {
    let table = |axis: serde_json::Value| {
        let mut v = examples::example("plate-section").unwrap();
        v["derivatives"] = json!({"table": {"convention": "this_tool", "reduced_velocity": [1, 2], "columns": {"H1": [-1, -2]}, "axis": axis}});
        analysis::parse(&v).map(|_| ()).unwrap_err()
    };
    let fields = |e: Error| match e {
        Error::Invalid(list) => list.into_iter().map(|f| format!("{} = {}: {}", f.field, f.value, f.rule)).collect::<Vec<_>>(),
        other => panic!("{other:?}"),
    };
    let three = fields(table(json!([1.0, 2.0, 3.0])));
    assert!(three.iter().any(|m| m.starts_with("derivatives.table.axis = 3 numbers: must be [x, z]")), "{three:?}");
    let text = fields(table(json!(["a", 0.0])));
    assert!(text.iter().any(|m| m.starts_with("derivatives.table.axis[0]")), "{text:?}");
    // A typed model (built in code) with a non-finite axis: the check names the entry.
    let ur = [1.0, 2.0];
    let mut t = tabulate_flat_plate(Exact, &ur).unwrap();
    t.axis = Some(vec![20.0, f64::NAN]);
    let (mut model, _) = analysis::parse(&examples::example("plate-section").unwrap()).unwrap();
    model.derivatives = stripflutter::model::Derivatives::Table(t);
    let err = fields(analysis::run(&model, &mut |_| true).map(|_| ()).unwrap_err());
    assert!(err.iter().any(|m| m.starts_with("derivatives.table.axis[1] = NaN: must be a finite number")), "{err:?}");
}

#[test]
fn a_non_finite_axis_offset_is_an_error_naming_it() {
    // Before issue 21 a non-finite pitch-axis offset returned the derivatives unchanged.
    let d = general();
    for offset in [[f64::NAN, 0.0], [0.0, f64::INFINITY], [f64::NEG_INFINITY, f64::NAN]] {
        match shift_axis(&d, offset) {
            Err(AeroError::AxisOffset(o)) => assert_eq!(o.map(f64::to_bits), offset.map(f64::to_bits)),
            other => panic!("{offset:?}: {other:?}"),
        }
    }
    let message = Error::from(shift_axis(&d, [f64::NAN, 0.0]).unwrap_err()).to_string();
    assert!(message.contains("e_x/B = NaN") && message.contains("not finite"), "{message}");
    // Through the analysis: a reduced frequency that is not a number names the wind speed.
    let (model, _) = analysis::parse(&examples::example("plate-section").unwrap()).unwrap();
    let forces = analysis::Forces::new(&model, Reference { width: 40.0, offset: 0.0, mid_width: None, height: 0.0 }).unwrap();
    let message = forces.matrices(40.0, 37.5, f64::NAN).unwrap_err().to_string();
    assert!(message.contains("U = 37.5 m/s") && message.contains("K = B omega / U is NaN"), "{message}");
    let reference = Reference { width: 40.0, offset: f64::NAN, mid_width: None, height: 0.0 };
    let forces = analysis::Forces::new(&model, reference).unwrap();
    let message = forces.derivatives(40.0, 12.0, 0.5).unwrap_err().to_string();
    assert!(message.contains("U = 12 m/s") && message.contains("e_x/B = NaN"), "{message}");
}

/// Review item 2 of issue 21: a table's `axis` is where the moment was measured on the model, so
/// each coordinate lies within one width B of the section (mid-width, the model's axis height);
/// farther is a unit slip, refused at its path. Before, `[20000, 0]` (mm for m) ran to
/// "U_F = null" with only a warning about a non-oscillatory mode, and `[20, 1e200]` failed every
/// point with "non-finite numbers in the matrices", the axis never named.
#[test]
fn a_table_axis_off_the_section_is_refused_naming_its_units() {
    let ur: Vec<f64> = (0..40).map(|i| 0.5 * 400f64.powf(i as f64 / 39.0)).collect();
    let table = serde_json::to_value(tabulate_flat_plate(Exact, &ur).unwrap()).unwrap();
    let run = |axis: serde_json::Value| {
        let mut t = table.clone();
        t["axis"] = axis;
        let mut v = examples::example("plate-section").unwrap();
        v["derivatives"] = json!({ "table": t });
        let (model, _) = analysis::parse(&v).unwrap();
        analysis::run(&model, &mut |_| true).map(|r| serde_json::to_value(r).unwrap())
    };
    let width = examples::example("plate-section").unwrap()["section"]["width"].as_f64().unwrap();
    assert_eq!(width, 40.0, "the messages below are written for the 40 m plate");
    let problems = |axis: serde_json::Value| match run(axis.clone()) {
        Err(Error::Invalid(list)) => list.into_iter().map(|f| f.to_string()).collect::<Vec<_>>(),
        other => panic!("axis {axis}: {other:?}"),
    };
    assert_eq!(
        problems(json!([20000.0, 0.0])),
        ["derivatives.table.axis[0] = 20000: must lie within one width (B = 40 m) of mid-width x = 20 m: on the section (check units: m)"]
    );
    assert_eq!(
        problems(json!([20.0, 1e200])),
        ["derivatives.table.axis[1] = 1e200: must lie within one width (B = 40 m) of the height of the model's axis z = 0 m: on the section (check units: m)"]
    );
    assert_eq!(problems(json!([-20.5, -40.5])).len(), 2);
    // One width away on both sides is still on the model (a wind-tunnel axis at an edge or a
    // tall girder's bottom flange): accepted, and a flutter speed comes out.
    for axis in [json!([60.0, -40.0]), json!([-20.0, 40.0])] {
        let r = run(axis.clone()).unwrap_or_else(|e| panic!("axis {axis}: {e}"));
        assert!(r["flutter"].is_object(), "axis {axis}");
    }
}

/// Review item 2: derivatives that overflow when moved (finite table values near f64::MAX, a
/// finite offset) are an error carrying the offset, not infinities passed on to the matrices.
#[test]
fn derivatives_that_overflow_when_moved_are_an_error() {
    let mut d = general();
    d.h[0] = f64::MAX;
    // A1' = A1 + s_x H1 = 2 f64::MAX: overflow.
    match shift_axis(&d, [2.0, 0.0]) {
        Err(AeroError::AxisOffset(o)) => assert_eq!(o, [2.0, 0.0]),
        other => panic!("{other:?}"),
    }
    d = general();
    d.p[0] = f64::MAX;
    // A5' = A5 - s_z P1: overflow from the vertical shift alone.
    assert_eq!(shift_axis(&d, [0.0, -2.0]).unwrap_err(), AeroError::AxisOffset([0.0, -2.0]));
    // The same derivatives with no offset are returned as they are.
    assert_eq!(shift_axis(&d, [0.0, 0.0]).unwrap(), d);
}

/// Two runs of the same deck in other coordinates: the critical speed is refined to
/// `flutter::SPEED_TOLERANCE` (1e-4 m/s), 7e-7 of the box's 135 m/s, so they agree to 1e-6.
const SAME_RUN: f64 = 1e-6;

/// A box deck with a measured table holding drag derivatives, measured at the box's mid-height:
/// moving the whole cross-section (nodes and the table's axis) to other coordinates changes
/// nothing; leaving the axis out (mid-width at the top flange, where the deck's axis is) does;
/// and the deck exported as a modal model carries the axis over (the two exports are the same
/// model, and each reproduces its deck's run to the round trip's integration error).
#[test]
fn a_box_decks_table_axis_moves_with_its_coordinates_and_survives_the_modal_export() {
    let ur: Vec<f64> = (0..50).map(|i| 0.5 * 600f64.powf(i as f64 / 49.0)).collect();
    let mut table = serde_json::to_value(tabulate_flat_plate(Exact, &ur).unwrap()).unwrap();
    // Drag damping and a drag-moment coupling of a bluff box (invented, O(0.1) of the lift's).
    table["columns"]["P1"] = json!(ur.iter().map(|u| -0.08 * u).collect::<Vec<f64>>());
    table["columns"]["P3"] = json!(ur.iter().map(|u| 0.004 * u * u).collect::<Vec<f64>>());
    let deck = |shift: [f64; 2], axis: Option<[f64; 2]>| {
        let mut v = examples::example("box-girder").unwrap();
        for node in v["deck"]["cross_section"]["nodes"].as_array_mut().unwrap() {
            node[0] = json!(node[0].as_f64().unwrap() + shift[0]);
            node[1] = json!(node[1].as_f64().unwrap() + shift[1]);
        }
        let mut t = table.clone();
        if let Some(a) = axis {
            t["axis"] = json!([a[0] + shift[0], a[1] + shift[1]]);
        }
        v["derivatives"] = json!({ "table": t });
        v
    };
    let critical = |v: &serde_json::Value| {
        let (m, _) = analysis::parse(v).unwrap();
        analysis::run(&m, &mut |_| true).unwrap().flutter.critical_wind_speed.expect("flutters")
    };
    let exported = |v: &serde_json::Value| {
        let (m, _) = analysis::parse(v).unwrap();
        analysis::export_modal(&m, None).unwrap()
    };
    let mid_height = Some([15.0, -1.5]);
    let here = deck([0.0, 0.0], mid_height);
    let there = deck([5.0, 2.0], mid_height);
    let (u_here, u_there) = (critical(&here), critical(&there));
    assert!((u_there / u_here - 1.0).abs() < SAME_RUN, "moved coordinates: {u_there} against {u_here}");
    let at_flange = critical(&deck([0.0, 0.0], None));
    println!("box girder: U_f {u_here} m/s with the table at mid-height, {at_flange} m/s at the top flange");
    assert!((at_flange / u_here - 1.0).abs() > 100.0 * SAME_RUN, "the drag's arm changes nothing: {at_flange} vs {u_here}");
    println!("moved coordinates: {u_there} m/s");
    let (e_here, e_there) = (exported(&here), exported(&there));
    assert_eq!(e_here["derivatives"]["table"]["axis"], json!([15.0, -1.5]));
    assert_eq!(e_there["derivatives"]["table"]["axis"], e_here["derivatives"]["table"]["axis"]);
    let u_modal = critical(&e_here);
    // tests/modal_model.rs: the round trip differs by the integration rule only, within 0.5 %.
    assert!((u_modal / u_here - 1.0).abs() < 0.005, "modal export {u_modal} against the deck's {u_here}");
}

/// A system whose aerodynamic forces cannot be evaluated above 3 m/s (as a source with a NaN
/// reduced frequency there would be): two undamped oscillators at 1 and 2 rad/s.
struct FailsAbove3;

impl stripflutter::flutter::Aeroelastic for FailsAbove3 {
    fn dim(&self) -> usize {
        2
    }
    fn width(&self) -> f64 {
        10.0
    }
    fn matrices(&self, wind_speed: f64, k: f64) -> stripflutter::Result<stripflutter::flutter::Matrices> {
        if wind_speed > 3.0 {
            return Err(AeroError::ReducedFrequency(f64::NAN).at(format!("aerodynamic forces at U = {wind_speed} m/s (K = {k})")));
        }
        let damping = nalgebra::DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![0.02, 0.04]));
        let stiffness = nalgebra::DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![1.0, 4.0]));
        Ok(stripflutter::flutter::Matrices { mass: nalgebra::DMatrix::identity(2, 2), damping, stiffness })
    }
}

#[test]
fn forces_that_cannot_be_evaluated_are_a_named_failure_of_their_points() {
    use stripflutter::flutter::{sweep, BranchStart};
    let starts: Vec<BranchStart> = [(1, 1.0), (2, 2.0)]
        .iter()
        .map(|&(mode, w)| {
            let mut vector = nalgebra::DVector::zeros(2);
            vector[mode - 1] = 1.0;
            BranchStart { mode, shape: format!("mode {mode}"), angular_frequency: w, vector }
        })
        .collect();
    let s = sweep(&FailsAbove3, &starts, &[1.0, 2.0, 3.0, 4.0, 5.0], &mut |_| true);
    for b in &s.branches {
        assert!(b.points[..3].iter().all(Option::is_some) && b.points[3..].iter().all(Option::is_none), "mode {}", b.mode);
    }
    for mode in [1, 2] {
        assert!(
            s.warnings.iter().any(|w| w.starts_with(&format!("branch of mode {mode}: no converged point at 2 wind speed(s), the first at U = 4.000 m/s"))
                // the speed named is where the evaluation failed (continuation halves its steps)
                && w.contains("aerodynamic forces at U = 3.00")
                && w.contains("reduced frequency K = B omega / U is NaN")),
            "{:?}",
            s.warnings
        );
    }
}
