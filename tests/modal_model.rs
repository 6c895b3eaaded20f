//! Modal models (issue 14): a deck's modes exported and run again, a modal model against the
//! section model it reduces to (2-DOF and 3-DOF, Theodorsen, a table and quasi-steady
//! derivatives), invariants of the input (shape scaling, node order, the wind side of the FE axis
//! mapping), the drag damping of the sway degree of freedom against its closed form, and bad input.

use serde_json::{json, Value};
use stripflutter::model::modal::{import_csv, Axis, AxisMapping, ModeProperties, RotationSense};
use stripflutter::model::examples;
use stripflutter::{analysis, Error};

mod common;
use common::full_table;

fn run_value(v: &Value) -> analysis::RunResult {
    let (model, _) = analysis::parse(v).unwrap_or_else(|e| panic!("{e}"));
    analysis::run(&model, &mut |_| true).unwrap()
}

fn critical(v: &Value) -> (f64, f64) {
    let r = run_value(v);
    (r.flutter.critical_wind_speed.expect("flutters"), r.flutter.critical_frequency_hz.unwrap())
}

fn errors(v: &Value) -> Vec<String> {
    match analysis::parse(v) {
        Err(Error::Invalid(list)) => list.iter().map(|e| e.to_string()).collect(),
        Err(e) => panic!("not a field error: {e}"),
        Ok(_) => panic!("accepted: {v}"),
    }
}

fn exported(model: &Value, nodes: usize, rule: &str) -> Value {
    let (m, _) = analysis::parse(model).unwrap();
    let mut v = analysis::export_modal(&m, Some(nodes)).unwrap();
    v["modal"]["integration"] = json!(rule);
    v
}

/// The bound for the round trip: the integration rule between the nodes is the only
/// difference from the strip deck's consistent spline integration.
const ROUND_TRIP_TOLERANCE: f64 = 0.005;

#[test]
fn seed_plate_modes_exported_reproduce_the_strip_critical_speed() {
    let seed = examples::example("seed-plate").unwrap();
    let (u_strip, f_strip) = critical(&seed);
    let mut last = [f64::INFINITY; 2];
    for nodes in [11, 21, 41, 81] {
        for (i, rule) in ["trapezoidal", "consistent"].iter().enumerate() {
            let (u, f) = critical(&exported(&seed, nodes, rule));
            let e = (u / u_strip - 1.0).abs();
            if nodes >= 21 {
                assert!(e < ROUND_TRIP_TOLERANCE, "{rule} at {nodes} nodes: {u} against {u_strip}");
                assert!((f / f_strip - 1.0).abs() < ROUND_TRIP_TOLERANCE, "{rule} at {nodes} nodes: {f} Hz");
            }
            // Both rules are second order at least: doubling the nodes cuts the error by 3.5 or
            // more (4 for h^2; the trapezoidal rule does better on these shapes, see docs).
            if last[i].is_finite() && last[i] > 1e-9 {
                assert!(e < last[i] / 3.5, "{rule} at {nodes} nodes: error {e} after {}", last[i]);
            }
            last[i] = e;
        }
    }
}

#[test]
fn trapezoidal_and_consistent_rules_agree_as_nodes_get_denser() {
    let seed = examples::example("seed-plate").unwrap();
    let gap = |n| (critical(&exported(&seed, n, "trapezoidal")).0 - critical(&exported(&seed, n, "consistent")).0).abs();
    let (coarse, fine) = (gap(11), gap(41));
    // Second order: 4 times the nodes, about 16 times closer (15 allows for the higher terms).
    assert!(fine < coarse / 15.0, "gap {coarse} m/s at 11 nodes, {fine} m/s at 41");
}

/// A section with sway and a modal model of three uniform modes (lateral, vertical, torsion)
/// over a span `L` with the same frequencies and generalised masses `m L`, `I L`, `m L`.
fn section_and_modal(derivatives: Value, lateral: bool) -> (Value, Value) {
    let (b, m, i, span) = (40.0, 1.0e5, 1.0e5 * 40.0 * 40.0 / 12.0, 300.0);
    let (fh, ft, fp) = (0.0189, 0.2050, 0.12);
    let mut section = json!({
        "section": { "width": b, "mass": m, "mass_moment": i, "heave_frequency_hz": fh, "torsion_frequency_hz": ft,
                     "heave_damping_ratio": 0.004, "torsion_damping_ratio": 0.006 },
        "air_density": 1.225, "derivatives": derivatives.clone(),
        "wind_speed": { "from": 1.0, "to": 150.0, "step": 1.0 }
    });
    let nodes = [0.0, 100.0, 250.0, span];
    let ones = vec![1.0; 4];
    let zeros = vec![0.0; 4];
    let mut modes = vec![
        json!({"name": "V1", "frequency_hz": fh, "generalized_mass": m * span, "damping_ratio": 0.004, "vertical": ones, "torsion": zeros}),
        json!({"name": "T1", "frequency_hz": ft, "generalized_mass": i * span, "damping_ratio": 0.006, "torsion": ones}),
    ];
    if lateral {
        section["section"]["lateral_frequency_hz"] = json!(fp);
        section["section"]["lateral_damping_ratio"] = json!(0.003);
        modes.push(json!({"name": "L1", "frequency_hz": fp, "generalized_mass": m * span, "damping_ratio": 0.003, "lateral": ones}));
    }
    let modal = json!({
        "modal": { "width": b, "positions": nodes, "modes": modes },
        "air_density": 1.225, "derivatives": derivatives,
        "wind_speed": { "from": 1.0, "to": 150.0, "step": 1.0 }
    });
    (section, modal)
}


/// Equality of two runs of one physical system in two sets of coordinates: the sweeps converge
/// each eigenvalue to 1e-10 and refine U_f to 1e-4 m/s along the same brackets, so the critical
/// points agree far below this.
const SAME_SYSTEM: f64 = 1e-6;

#[test]
fn uniform_mode_pair_equals_the_section_model() {
    let sources = [
        ("theodorsen", json!({"theodorsen": "jones"})),
        ("table", full_table()),
        ("quasi-steady", json!({"quasi_steady": {"depth_ratio": 0.1, "drag": 0.8, "drag_slope": 0.2, "lift": -0.1,
                                                 "lift_slope": 5.5, "moment": 0.02, "moment_slope": 1.3}})),
    ];
    for (name, d) in sources {
        for lateral in [false, true] {
            let (section, modal) = section_and_modal(d.clone(), lateral);
            let (us, fs) = critical(&section);
            let (um, fm) = critical(&modal);
            assert!((um / us - 1.0).abs() < SAME_SYSTEM, "{name}, lateral {lateral}: modal {um} m/s, section {us} m/s");
            assert!((fm / fs - 1.0).abs() < SAME_SYSTEM, "{name}, lateral {lateral}: modal {fm} Hz, section {fs} Hz");
        }
    }
}

#[test]
fn sway_couples_only_through_the_p_and_sway_derivatives() {
    // With the flat plate (all sway derivatives zero) the 3-DOF section flutters as the 2-DOF one.
    let (two, _) = section_and_modal(json!({"theodorsen": "jones"}), false);
    let (three, _) = section_and_modal(json!({"theodorsen": "jones"}), true);
    let (u2, f2) = critical(&two);
    let (u3, f3) = critical(&three);
    assert!((u3 / u2 - 1.0).abs() < SAME_SYSTEM && (f3 / f2 - 1.0).abs() < SAME_SYSTEM, "{u2} {u3}");
    // With the full table the sway terms move it.
    let (two, _) = section_and_modal(full_table(), false);
    let (three, _) = section_and_modal(full_table(), true);
    assert!((critical(&three).0 / critical(&two).0 - 1.0).abs() > 1e-3);
}

/// Damping ratio of a single degree of freedom `m x'' + c x' + k x = 0`: `c / (2 sqrt(k m))`,
/// exactly `-Re(lambda)/|lambda|`; the sweep converges lambda to 1e-10.
const DAMPING_TOLERANCE: f64 = 1e-8;

#[test]
fn quasi_steady_drag_damps_sway_by_rho_u_d_cd() {
    // Only drag: C_L = C_M = 0 and all slopes 0, so sway decouples and the drag damping
    // c = rho U D C_D per unit length adds to the structural 2 zeta m omega.
    let (rho, b, depth_ratio, cd, m, fp, zeta) = (1.225, 31.0, 0.14, 0.7, 2.274e4, 0.05, 0.003);
    let qs = json!({"quasi_steady": {"depth_ratio": depth_ratio, "drag": cd, "lift_slope": 0.0, "moment_slope": 0.0}});
    let model = json!({
        "section": {"width": b, "mass": m, "mass_moment": 2.47e6, "heave_frequency_hz": 0.1, "torsion_frequency_hz": 0.278,
                    "lateral_frequency_hz": fp, "lateral_damping_ratio": zeta},
        "air_density": rho, "derivatives": qs, "wind_speed": {"from": 10.0, "to": 60.0, "step": 10.0}
    });
    let r = run_value(&model);
    let sway = r.flutter.branches.iter().find(|br| br.shape == "lateral 1").expect("a sway branch");
    let w = 2.0 * std::f64::consts::PI * fp;
    for (u, z) in sway.wind_speed.iter().zip(&sway.damping_ratio) {
        let c = 2.0 * zeta * m * w + rho * u * depth_ratio * b * cd;
        let expected = c / (2.0 * m * w);
        let z = z.expect("converged");
        assert!((z - expected).abs() < DAMPING_TOLERANCE, "U = {u}: zeta {z}, expected {expected}");
    }
}

/// Width average of the lateral displacement u at span position y, by Simpson's rule on 41
/// points across the 40 m plate (exact: u is linear in each 20 m strip, whose edges fall on
/// panel ends).
fn sway(deck: &stripflutter::structure::assembly::DeckModel, v: &nalgebra::DVector<f64>, y: f64) -> f64 {
    let (n, b) = (40, deck.deck.width);
    let h = b / n as f64;
    let sum: f64 = (0..=n)
        .map(|i| {
            let weight = if i == 0 || i == n { 1.0 } else if i % 2 == 1 { 4.0 } else { 2.0 };
            weight * deck.displacement_at(v, i as f64 * h, y)[0]
        })
        .sum();
    sum * h / 3.0 / b
}

#[test]
fn strip_deck_drag_acts_on_the_lateral_unknown() {
    // The seed plate's first lateral mode alone, under quasi-steady drag only: its branch damping
    // is c / (2 omega) with c = rho U D C_D int p^2 dy (mass-normalised mode), p(y) the sway of
    // the section, the width average of u (notes Sec. 1; the rigid-body fit's sway), both
    // integrals by Simpson's rule on samples of the mode (not the spline Gram matrix).
    let (rho, depth_ratio, cd) = (1.225, 0.025, 1.1);
    let mut v = examples::example("seed-plate").unwrap();
    v["modes"] = json!(30);
    v["derivatives"] = json!({"quasi_steady": {"depth_ratio": depth_ratio, "drag": cd, "lift_slope": 0.0, "moment_slope": 0.0}});
    v["wind_speed"] = json!({"from": 20.0, "to": 100.0, "step": 40.0});
    let (model, _) = analysis::parse(&v).unwrap();
    let number = analysis::modes(&model).unwrap().modes.iter().find(|m| m.shape == "symmetric lateral 1").expect("a lateral mode").number;
    v["analysis"]["modes"] = json!([number]);
    let (model, _) = analysis::parse(&v).unwrap();
    let setup = analysis::deck_setup(&model).unwrap();
    let mode = &setup.modes[number - 1];
    assert_eq!(mode.shape, "symmetric lateral 1");
    let n = 2000;
    let span = setup.deck.deck.span;
    let h = span / n as f64;
    let u2: f64 = (0..=n)
        .map(|k| {
            let u = sway(&setup.deck, &mode.vector, k as f64 * h);
            let weight = if k == 0 || k == n { 1.0 } else if k % 2 == 1 { 4.0 } else { 2.0 };
            weight * u * u
        })
        .sum::<f64>()
        * h
        / 3.0;
    let r = analysis::run(&model, &mut |_| true).unwrap();
    let branch = &r.flutter.branches[0];
    for (u, z) in branch.wind_speed.iter().zip(&branch.damping_ratio) {
        let c = rho * u * depth_ratio * 40.0 * cd * u2;
        let expected = c / (2.0 * mode.angular_frequency);
        let z = z.expect("converged");
        // Simpson's error on 2001 samples of a cubic spline product: far below 1e-8 relative.
        assert!((z / expected - 1.0).abs() < 1e-6, "U = {u}: zeta {z}, expected {expected}");
    }
}

#[test]
fn scaling_a_mode_and_its_generalised_mass_changes_nothing() {
    let seed = examples::example("seed-plate").unwrap();
    let base = exported(&seed, 21, "consistent");
    let mut scaled = base.clone();
    let c = -3.7;
    for mode in scaled["modal"]["modes"].as_array_mut().unwrap() {
        for k in ["lateral", "vertical", "torsion"] {
            let v: Vec<f64> = mode[k].as_array().unwrap().iter().map(|x| c * x.as_f64().unwrap()).collect();
            mode[k] = json!(v);
        }
        mode["generalized_mass"] = json!(c * c * mode["generalized_mass"].as_f64().unwrap());
    }
    let (a, b) = (critical(&base), critical(&scaled));
    assert!((a.0 / b.0 - 1.0).abs() < SAME_SYSTEM && (a.1 / b.1 - 1.0).abs() < SAME_SYSTEM, "{a:?} {b:?}");
}

#[test]
fn reversing_the_node_order_with_mirrored_positions_changes_nothing() {
    let seed = examples::example("seed-plate").unwrap();
    for rule in ["trapezoidal", "consistent"] {
        let base = exported(&seed, 21, rule);
        let mut mirrored = base.clone();
        let y: Vec<f64> = base["modal"]["positions"].as_array().unwrap().iter().rev().map(|x| -x.as_f64().unwrap()).collect();
        mirrored["modal"]["positions"] = json!(y);
        for mode in mirrored["modal"]["modes"].as_array_mut().unwrap() {
            for k in ["lateral", "vertical", "torsion"] {
                let v: Vec<Value> = mode[k].as_array().unwrap().iter().rev().cloned().collect();
                mode[k] = json!(v);
            }
        }
        let (a, b) = (critical(&base), critical(&mirrored));
        assert!((a.0 / b.0 - 1.0).abs() < SAME_SYSTEM && (a.1 / b.1 - 1.0).abs() < SAME_SYSTEM, "{rule}: {a:?} {b:?}");
    }
}

/// A two-mode FE node table in SAP2000-like axes: X along the deck, Z up, the wind along Y.
const FE_TABLE: &str = "x, V1:uy, V1:uz, V1:rx, T1:uy, T1:uz, T1:rx
0, 0, 0, 0, 0, 0, 0
75, 0.02, 0.70, 0.001, -0.01, 0.05, 0.70
150, 0.03, 1.00, 0.002, -0.02, 0.08, 1.00
225, 0.02, 0.70, 0.001, -0.01, 0.05, 0.70
300, 0, 0, 0, 0, 0, 0";

fn fe_model(wind_towards: Axis, derivatives: Value) -> Value {
    let props = [
        ModeProperties { name: "V1".into(), frequency_hz: 0.0189, generalized_mass: 1.5e7, damping_ratio: None },
        ModeProperties { name: "T1".into(), frequency_hz: 0.205, generalized_mass: 2.0e9, damping_ratio: None },
    ];
    let axes = AxisMapping { along: Axis::PlusX, up: Axis::PlusZ, wind_towards, rotation: RotationSense::RightHand };
    let modal = import_csv(FE_TABLE, &props, axes, 40.0).unwrap().model;
    json!({"modal": serde_json::to_value(&modal).unwrap(), "air_density": 1.225, "derivatives": derivatives,
           "wind_speed": {"from": 1.0, "to": 200.0, "step": 1.0}})
}

#[test]
fn flipping_the_wind_side_is_the_sign_change_of_the_coupling_derivatives() {
    // Wind towards -Y instead of +Y flips p and alpha (h unchanged): the same as flipping every
    // derivative that couples the vertical to sway or pitch: H2 H3 H5 H6, A1 A4, P5 P6.
    let table = full_table();
    let mut flipped = table.clone();
    for name in ["H2", "H3", "H5", "H6", "A1", "A4", "P5", "P6"] {
        let v: Vec<f64> = table["table"]["columns"][name].as_array().unwrap().iter().map(|x| -x.as_f64().unwrap()).collect();
        flipped["table"]["columns"][name] = json!(v);
    }
    let a = critical(&fe_model(Axis::PlusY, table));
    let b = critical(&fe_model(Axis::MinusY, flipped));
    assert!((a.0 / b.0 - 1.0).abs() < SAME_SYSTEM && (a.1 / b.1 - 1.0).abs() < SAME_SYSTEM, "{a:?} {b:?}");
    // And not flipping them does matter (the check has teeth).
    let c = critical(&fe_model(Axis::MinusY, full_table()));
    assert!((a.0 / c.0 - 1.0).abs() > 1e-3, "{a:?} {c:?}");
}

#[test]
fn axis_mapping_reads_sway_heave_and_nose_up_pitch() {
    // SAP2000-like: X along, Z up, wind towards +Y. Then e_s = e_h x e_p = Z x Y = -X: a
    // right-hand rotation about -X lifts the windward (-Y) edge.
    let m = AxisMapping { along: Axis::PlusX, up: Axis::PlusZ, wind_towards: Axis::PlusY, rotation: RotationSense::RightHand };
    assert_eq!(m.to_deck([0.1, 0.2, 0.3], [0.4, 0.5, 0.6]), [0.2, 0.3, -0.4]);
    // A rotation rx = -a about X: the point at y = -1 (windward) moves by (-a X) x (-Y) = a Z: up.
    let left = AxisMapping { rotation: RotationSense::LeftHand, ..m };
    assert_eq!(left.to_deck([0.0; 3], [0.4, 0.0, 0.0]), [0.0, 0.0, 0.4]);
    // Y up (Abaqus-like), wind towards +X, Z along: e_s = Y x X = -Z.
    let abaqus = AxisMapping { along: Axis::PlusZ, up: Axis::PlusY, wind_towards: Axis::PlusX, rotation: RotationSense::RightHand };
    assert_eq!(abaqus.to_deck([1.0, 2.0, 3.0], [0.0, 0.0, 0.5]), [1.0, 2.0, -0.5]);
    assert!(!AxisMapping { up: Axis::MinusX, ..m }.check("modal.axes").is_empty());
}

fn small_modal() -> Value {
    json!({"modal": {"width": 20.0, "positions": [0.0, 50.0, 100.0],
                     "modes": [{"name": "V1", "frequency_hz": 0.3, "generalized_mass": 1e6, "vertical": [0.0, 1.0, 0.0]},
                               {"name": "T1", "frequency_hz": 0.8, "generalized_mass": 1e7, "torsion": [0.0, 1.0, 0.0]}]},
           "derivatives": {"theodorsen": "jones"}, "analysis": {"modes": ["T1", "V1"]}})
}

fn has(list: &[String], needle: &str) -> bool {
    list.iter().any(|e| e.contains(needle))
}

#[test]
fn bad_modal_input_is_named_by_field() {
    let ok = small_modal();
    let (model, _) = analysis::parse(&ok).unwrap();
    assert_eq!(model.analysis.modes, Some(vec![2, 1]), "names resolve to numbers");

    let mut v = ok.clone();
    v["modal"]["positions"] = json!([0.0, 60.0, 50.0]);
    assert!(has(&errors(&v), "modal.positions[2] = 50: must be greater than the node before (60)"), "{:?}", errors(&v));

    let mut v = ok.clone();
    v["modal"]["modes"][0]["vertical"] = json!([0.0, 1.0]);
    assert!(has(&errors(&v), "modal.modes[0].vertical"), "{:?}", errors(&v));
    assert!(has(&errors(&v), "must have one value per node: 3"), "{:?}", errors(&v));

    let mut v = ok.clone();
    v["modal"]["modes"][1]["generalized_mass"] = json!(0.0);
    assert!(has(&errors(&v), "modal.modes[1].generalized_mass = 0.0: must be greater than 0"), "{:?}", errors(&v));

    let mut v = ok.clone();
    v["analysis"]["modes"] = json!(["T1", "T9"]);
    assert!(has(&errors(&v), "analysis.modes[1] = \"T9\": no mode of that name"), "{:?}", errors(&v));

    let mut v = ok.clone();
    v["derivatives"] = json!({"table": {"convention": "this_tool", "reduced_velocity": [2.0, 4.0], "columns": {"H9": [1.0, 2.0]}}});
    assert!(has(&errors(&v), "derivatives.table.columns.H9"), "{:?}", errors(&v));

    let mut v = ok.clone();
    v["modal"]["modes"][0]["vertical"] = json!([0.0, 0.0, 0.0]);
    assert!(has(&errors(&v), "modal.modes[0] = V1: has no motion"), "{:?}", errors(&v));

    let mut v = ok.clone();
    v["section"] = json!({"width": 1.0});
    assert!(has(&errors(&v), "give one of deck, section or modal: section and modal given, not both"), "{:?}", errors(&v));

    // NaN cannot be written in JSON; it comes from a node table or a typed model.
    let props = [ModeProperties { name: "V1".into(), frequency_hz: 0.3, generalized_mass: 1e6, damping_ratio: None }];
    let axes = AxisMapping { along: Axis::PlusX, up: Axis::PlusZ, wind_towards: Axis::PlusY, rotation: RotationSense::RightHand };
    match import_csv("x,V1:uz\n0,0\n50,NaN\n100,0", &props, axes, 20.0) {
        Err(Error::Invalid(list)) => {
            let text: Vec<String> = list.iter().map(|e| e.to_string()).collect();
            assert!(has(&text, "modal.csv line 3, column 2 = \"NaN\": must be a finite number"), "{text:?}");
        }
        other => panic!("{other:?}"),
    }
    // Axes are named as the model writes them ("+x"), not by the code's variant names.
    let same = AxisMapping { along: Axis::PlusX, up: Axis::PlusX, wind_towards: Axis::PlusY, rotation: RotationSense::RightHand };
    let text: Vec<String> = same.check("modal.axes").iter().map(|e| e.to_string()).collect();
    assert!(has(&text, "modal.axes.up = \"+x\": must be another FE axis than along"), "{text:?}");
    let (mut typed, _) = analysis::parse(&ok).unwrap();
    typed.modal.as_mut().unwrap().modes[1].torsion[1] = f64::NAN;
    match analysis::run(&typed, &mut |_| true) {
        Err(Error::Invalid(list)) => assert!(list.iter().any(|e| e.field == "modal.modes[1].torsion[1]"), "{list:?}"),
        other => panic!("{:?}", other.map(|r| r.flutter.critical_wind_speed)),
    }
}

/// The flat-plate 2-DOF flutter of the Great Belt data set by an independent K-sweep (scipy,
/// exact Theodorsen; /tmp/research/presets.md Sec. 1.4): 77.2 m/s at 0.194 Hz, K = 0.488, given
/// to three digits, hence half a unit of the last digit.
const GREAT_BELT_FLAT_PLATE: (f64, f64, f64) = (77.2, 0.194, 0.488);

#[test]
fn great_belt_preset_is_its_section_and_the_independent_flat_plate_value() {
    let preset = examples::example("great-belt-modal").unwrap();
    let r = run_value(&preset);
    let (u, f, k) = (
        r.flutter.critical_wind_speed.unwrap(),
        r.flutter.critical_frequency_hz.unwrap(),
        r.flutter.critical_reduced_frequency.unwrap(),
    );
    let (u0, f0, k0) = GREAT_BELT_FLAT_PLATE;
    assert!((u - u0).abs() <= 0.05 && (f - f0).abs() <= 0.0005 && (k - k0).abs() <= 0.0005, "{u} m/s, {f} Hz, K {k}");
    // Half sines of equal shape: the section with the per-metre data, exactly.
    let section = json!({
        "section": {"width": 31.0, "mass": 22740.0, "mass_moment": 2.47e6, "heave_frequency_hz": 0.1, "torsion_frequency_hz": 0.278,
                    "heave_damping_ratio": 0.003, "torsion_damping_ratio": 0.003},
        "air_density": 1.22, "derivatives": {"theodorsen": "exact"}, "wind_speed": {"from": 5.0, "to": 120.0, "step": 1.0}
    });
    let (us, fs) = critical(&section);
    assert!((u / us - 1.0).abs() < SAME_SYSTEM && (f / fs - 1.0).abs() < SAME_SYSTEM, "{u} {us}");
}

/// The IABSE Task Group 3.1 benchmark's two-degree-of-freedom Great Belt section with Theodorsen's
/// derivatives (the preset's data: Diana et al., Struct. Eng. Int. 30(3) 2020, Part 1) flutters
/// at 77.45 m/s. Read in the benchmark tests of the open WAWI package (knutankv/wawi,
/// `tests/test_IABSE_step11a.py`, its step "11a", values from the "IABSE report"), not in the
/// report itself.
const IABSE_STEP_11A_FLUTTER_SPEED: f64 = 77.45;

/// WAWI's own test of this step accepts 1 %. The value has four digits, and codes differ in how
/// they locate the zero crossing of the damping (speed step, interpolation), so a closer bound
/// would test the benchmark's rounding and search, not the physics.
const IABSE_BENCHMARK_AGREEMENT: f64 = 0.01;

#[test]
fn great_belt_preset_flutters_at_the_iabse_benchmark_speed() {
    let u = run_value(&examples::example("great-belt-modal").unwrap()).flutter.critical_wind_speed.unwrap();
    let gap = (u / IABSE_STEP_11A_FLUTTER_SPEED - 1.0).abs();
    assert!(gap < IABSE_BENCHMARK_AGREEMENT, "{u} m/s against the benchmark's {IABSE_STEP_11A_FLUTTER_SPEED}");
    println!("great-belt-modal U_f = {u:.3} m/s, IABSE TG3.1 step 11a {IABSE_STEP_11A_FLUTTER_SPEED} m/s ({:+.2} %)", 100.0 * (u / IABSE_STEP_11A_FLUTTER_SPEED - 1.0));
}

#[test]
fn working_of_a_modal_model_shows_its_modal_matrices() {
    let (model, _) = analysis::parse(&examples::example("great-belt-modal").unwrap()).unwrap();
    let r = analysis::run(&model, &mut |_| true).unwrap();
    let w = analysis::working::working(&model, &r).unwrap();
    assert_eq!(w.model_kind, "modal");
    let f = w.flutter.expect("flutters");
    assert_eq!((f.aero_stiffness.len(), f.aero_damping[0].len()), (2, 2));
    // Unit generalised mass: K_s = diag(omega_i^2).
    let w1 = 2.0 * std::f64::consts::PI * 0.1;
    assert!((f.structural_stiffness[0][0] / (w1 * w1) - 1.0).abs() < 1e-12);
}

// ---------------------------------------------------------------- the import's report (issue 24)

fn half_sine_props() -> Vec<ModeProperties> {
    vec![
        ModeProperties { name: "V1".into(), frequency_hz: 0.1, generalized_mass: 1e7, damping_ratio: None },
        ModeProperties { name: "T1".into(), frequency_hz: 0.3, generalized_mass: 1e9, damping_ratio: None },
    ]
}
fn sap_axes() -> AxisMapping {
    AxisMapping { along: Axis::PlusX, up: Axis::PlusZ, wind_towards: Axis::PlusY, rotation: RotationSense::RightHand }
}
/// V1: uz = sin(pi x / 300), T1: rx = 0.01 sin(pi x / 300), at x = 0, 25, ..., 300, written with
/// `sep` between cells and `point` as the decimal mark.
fn half_sine_table(sep: &str, point: &str) -> String {
    let mut t = format!("x{sep}V1:uz{sep}T1:rx\n");
    for i in 0..=12 {
        let x = 25.0 * i as f64;
        let s = (std::f64::consts::PI * x / 300.0).sin();
        let cells = [format!("{x}"), format!("{s:.6}"), format!("{:.8}", 0.01 * s)];
        t += &cells.map(|c| c.replace('.', point)).join(sep);
        t.push('\n');
    }
    t
}

#[test]
fn a_mistyped_first_coordinate_is_reported_as_the_line_moved() {
    // The case: the first node's x typed 900 instead of 0. The sort moves that one line
    // (line 2: the header is line 1), and the report says so with the span it now covers.
    let table = half_sine_table(",", ".").replacen("\n0,", "\n900,", 1);
    let imported = import_csv(&table, &half_sine_props(), sap_axes(), 20.0).unwrap();
    let r = &imported.report;
    assert_eq!(r.reordered.len(), 1, "{:?}", r.reordered);
    assert_eq!((r.reordered[0].line, r.reordered[0].position), (2, 900.0));
    assert_eq!(r.span, [25.0, 900.0]);
    assert!(r.lines.iter().any(|l| l.contains("1 line(s) out of order") && l.contains("line 2 (y = 900 m)")), "{:?}", r.lines);
    // In order: nothing moved.
    let ok = import_csv(&half_sine_table(",", "."), &half_sine_props(), sap_axes(), 20.0).unwrap();
    assert!(ok.report.reordered.is_empty());
    assert_eq!(ok.report.span, [0.0, 300.0]);
}

#[test]
fn a_european_table_reads_as_the_same_table_with_points() {
    // Semicolons between cells and decimal commas: the same numbers as the comma table.
    let plain = import_csv(&half_sine_table(",", "."), &half_sine_props(), sap_axes(), 20.0).unwrap();
    let euro = import_csv(&half_sine_table(";", ","), &half_sine_props(), sap_axes(), 20.0).unwrap();
    assert_eq!(plain.model, euro.model);
    assert_eq!(euro.report.separator, "semicolons, decimal commas read");
    // A bad cell there names the separator once per cell, not a flood of split halves.
    let bad = half_sine_table(";", ",").replacen("0,258819", "0,25x", 1);
    match import_csv(&bad, &half_sine_props(), sap_axes(), 20.0) {
        Err(Error::Invalid(list)) => {
            assert_eq!(list.len(), 1, "{list:?}");
            assert!(list[0].to_string().contains("cells split at semicolons, decimal commas read"), "{}", list[0]);
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn each_mode_kind_and_an_open_end_are_found() {
    // Pure uz and pure rx: all of the squared amplitude in one component.
    let r = import_csv(&half_sine_table(",", "."), &half_sine_props(), sap_axes(), 20.0).unwrap().report;
    assert_eq!((r.modes[0].name.as_str(), r.modes[0].kind.as_str()), ("V1", "vertical"));
    assert_eq!(r.modes[0].shares, [0.0, 1.0, 0.0]);
    assert_eq!(r.modes[1].kind, "torsion");
    assert!(r.open_ends.is_empty(), "sines vanish at both ends: {:?}", r.open_ends);
    // A mode with h = b alpha at every node (b = 10 m: uz = 10 rx) is half and half: mixed.
    let mixed = "x,M:uz,M:rx\n0,0,0\n100,1,0.1\n200,1,0.1\n300,0,0\n";
    let props = [ModeProperties { name: "M".into(), frequency_hz: 0.2, generalized_mass: 1e7, damping_ratio: None }];
    let m = import_csv(mixed, &props, sap_axes(), 20.0).unwrap().report;
    assert_eq!(m.modes[0].kind, "mixed");
    assert!((m.modes[0].shares[1] - 0.5).abs() < 1e-12 && (m.modes[0].shares[2] - 0.5).abs() < 1e-12, "{:?}", m.modes[0].shares);
    // The table cut at x = 250 of the 300 m half sine: V1 is sin(5 pi / 6) = 0.5 of its largest
    // (1 at x = 150) at the last node.
    let cut: String = half_sine_table(",", ".").lines().take(12).map(|l| format!("{l}\n")).collect();
    let r = import_csv(&cut, &half_sine_props(), sap_axes(), 20.0).unwrap().report;
    let v1 = r.open_ends.iter().find(|o| o.mode == "V1").expect("V1 moves at x = 250");
    assert_eq!(v1.position, 250.0);
    assert!((v1.ratio - 0.5).abs() < 1e-6, "{}", v1.ratio);
}

#[test]
fn a_width_column_gives_the_segments() {
    // Widths 20 m from 0 to 100, 26 m from 100 to 200, 20 m after: one segment 100..200 of 26 m
    // (the width in a row is the element's from that node to the next; the last row's is unused).
    let mut t = String::from("x,width,V1:uz\n");
    for (x, w) in [(0, 20), (50, 20), (100, 26), (150, 26), (200, 20), (250, 20), (300, 20)] {
        let s = (std::f64::consts::PI * x as f64 / 300.0).sin();
        t += &format!("{x},{w},{s}\n");
    }
    let props = [half_sine_props()[0].clone()];
    let imported = import_csv(&t, &props, sap_axes(), 20.0).unwrap();
    let segs: Vec<(f64, f64, f64)> = imported.model.segments.iter().map(|s| (s.from, s.to, s.width)).collect();
    assert_eq!(segs, vec![(100.0, 200.0, 26.0)]);
    assert_eq!(imported.model.element_widths(), vec![20.0, 20.0, 26.0, 26.0, 20.0, 20.0]);
    assert_eq!(imported.report.segments, 1);
}

/// A cell that may hold a thousands separator is refused with both readings where decimal commas
/// are read (review M3), as the page's number rule refuses `1,250`: an en-US tab table with the
/// coordinate 1,275 (#,##0) and a European semicolon table with 1.275. Before, both read 1.275
/// silently (the sort then moved the line).
#[test]
fn a_thousands_separator_in_a_decimal_comma_table_is_refused_with_both_readings() {
    for (sep, point, cell) in [("\t", ".", "1,275"), (";", ",", "1.275")] {
        let table = half_sine_table(sep, point).replacen(&format!("\n275{sep}"), &format!("\n{cell}{sep}"), 1);
        assert!(table.contains(cell), "{table}");
        match import_csv(&table, &half_sine_props(), sap_axes(), 20.0) {
            Err(Error::Invalid(list)) => {
                assert_eq!(list.len(), 1, "{list:?}");
                let m = list[0].to_string();
                assert!(m.contains("line 13, column 1") && m.contains("is ambiguous: write 1275 or 1.275"), "{m}");
            }
            other => panic!("{cell}: {:?}", other.map(|i| i.model.positions)),
        }
    }
    // A decimal comma led by a zero, or with other than three digits after it, is read.
    let table = half_sine_table(";", ",");
    assert!(table.contains("0,258819") && import_csv(&table, &half_sine_props(), sap_axes(), 20.0).is_ok());
}

/// A header split at semicolons over lines split at commas (review L3): one message naming the
/// header's separator and a line, not one "must have N cells" per line (13 before).
#[test]
fn a_header_split_otherwise_than_its_lines_is_one_message() {
    let table = half_sine_table(",", ".").replacen("x,V1:uz,T1:rx", "x;V1:uz;T1:rx", 1);
    match import_csv(&table, &half_sine_props(), sap_axes(), 20.0) {
        Err(Error::Invalid(list)) => {
            assert_eq!(list.len(), 1, "{list:?}");
            let m = list[0].to_string();
            assert!(m.contains("13 of 13 lines") && m.contains("split at semicolons") && m.contains("line 2 has 1"), "{m}");
        }
        other => panic!("{:?}", other.map(|i| i.model.positions)),
    }
}
