//! Under-restrained decks are allowed: their rigid-body modes are reported as `rigid` at 0 Hz, and
//! the flutter analysis then follows the elastic modes and gives a meaningful result (or a clear
//! message), never a crash or a non-finite number.

use serde_json::{json, Value};
use stripflutter::analysis;
use stripflutter::structure::modal::ModeKind;

/// A rigid-body mode's frequency is zero to rounding: below this [Hz] (the elastic modes of these
/// decks are above 0.05 Hz).
const RIGID_HZ: f64 = 1e-6;

fn model(supports: Value, method: &str, modes: Option<Value>) -> stripflutter::model::Model {
    let mut v = stripflutter::model::examples::example("seed-plate").unwrap();
    v["mesh"] = json!({"strips": 2, "sections": 6});
    v["supports"] = supports;
    v["modes"] = json!(14);
    v["wind_speed"] = json!({"from": 5.0, "to": 150.0, "step": 5.0});
    v["analysis"] = json!({ "method": method });
    if let Some(m) = modes {
        v["analysis"]["modes"] = m;
    }
    analysis::parse(&v).expect("an under-restrained deck is valid input").0
}

/// Every number in a serialised result is finite (serde_json would print NaN and infinity as null
/// where a number is expected; `Option` fields print null on purpose and are allowed).
fn all_finite(v: &Value) -> bool {
    match v {
        Value::Number(n) => n.as_f64().is_some_and(f64::is_finite),
        Value::Array(a) => a.iter().all(all_finite),
        Value::Object(o) => o.values().all(all_finite),
        _ => true,
    }
}

fn check_run(m: &stripflutter::model::Model, rigid: usize) -> analysis::RunResult {
    let r = analysis::run(m, &mut |_| true).expect("the run gives a result");
    let kinds: Vec<ModeKind> = r.modes.iter().map(|m| m.kind).collect();
    let n_rigid = kinds.iter().filter(|k| **k == ModeKind::Rigid).count();
    assert_eq!(n_rigid, rigid, "rigid-body modes: {kinds:?}");
    for m in r.modes.iter().take(rigid) {
        assert_eq!(m.kind, ModeKind::Rigid, "rigid modes come first");
        assert!(m.frequency_hz.abs() < RIGID_HZ, "rigid mode {} at {} Hz", m.number, m.frequency_hz);
        assert_eq!(m.shape, "rigid");
    }
    assert!(r.modes[rigid..].iter().all(|m| m.frequency_hz > RIGID_HZ), "elastic modes above 0 Hz");
    // The branches followed are elastic modes only.
    for b in &r.flutter.branches {
        assert_ne!(r.modes[b.mode - 1].kind, ModeKind::Rigid, "branch of rigid mode {}", b.mode);
        assert!(b.frequency_hz.iter().flatten().all(|f| f.is_finite() && *f > 0.0));
    }
    assert!(!r.flutter.branches.is_empty());
    let v = serde_json::to_value(&r).unwrap();
    assert!(all_finite(&v), "non-finite number in {v}");
    r
}

/// The notes' two-degree-of-freedom check of this plate (heave 1 and torsion 1 as a section, Jones'
/// C): 112.1 m/s at 0.1067 Hz, to its 4 digits; the 2 x 6 mesh's heave 1 and torsion 1 are within
/// 1e-4 of the converged ones, and the critical speed is refined to 1e-4 m/s whatever the 5 m/s
/// grid.
const TWO_DOF: f64 = 0.001;

#[test]
fn v_free_at_both_ends_has_one_rigid_mode_and_flutters_like_the_two_dof_section() {
    let supports = json!({"start": "simply_supported_v_free", "end": "simply_supported_v_free"});
    for method in ["multi_mode", "full_mode"] {
        let r = check_run(&model(supports.clone(), method, None), 1);
        // The longitudinal slide does not touch heave or torsion.
        let (uf, ff) = (r.flutter.critical_wind_speed.expect("the plate flutters in range"), r.flutter.critical_frequency_hz.unwrap());
        assert!((uf / 112.1 - 1.0).abs() < TWO_DOF && (ff / 0.1067 - 1.0).abs() < TWO_DOF, "{method}: {uf} m/s at {ff} Hz");
    }
}

#[test]
fn v_free_result_equals_simply_supported_for_heave_and_torsion() {
    // The same heave and torsion branches with and without the longitudinal restraint at the start.
    let ss = json!({"start": "simply_supported", "end": "simply_supported"});
    let vf = json!({"start": "simply_supported_v_free", "end": "simply_supported_v_free"});
    let a = check_run(&model(ss, "multi_mode", None), 0);
    let b = check_run(&model(vf, "multi_mode", None), 1);
    let (ua, ub) = (a.flutter.critical_wind_speed.unwrap(), b.flutter.critical_wind_speed.unwrap());
    // Relative tolerance 1e-6: the v restraint is decoupled from w and theta in a flat plate.
    assert!((ua - ub).abs() <= 1e-6 * ua, "{ua} vs {ub}");
}

/// Static divergence of a rigid flat-plate section on the torsion spring of the deck's torsion 1
/// (closed form, see tests/flutter_plate.rs): `U_d = omega_t sqrt(I / (1/2 rho B^2 pi/2))`. The
/// plate's torsion mode is a rigid rotation of the section to ~1e-4 (the fit of the forces
/// ignores its distortion), so 0.1%.
const TORSIONAL_DIVERGENCE: f64 = 0.001;
/// Regression guard, not a physics reference: the full-mode critical speed of the free plate as
/// this code computed it when the test was written (its rigid-body heave and pitch take part in
/// full-mode, which no independent value covers here).
const FREE_FULL_MODE_GUARD: f64 = 113.3517;

#[test]
fn free_free_deck_reports_six_rigid_modes_and_diverges_in_torsion() {
    let supports = json!({"start": "free", "end": "free"});
    let multi = check_run(&model(supports.clone(), "multi_mode", None), 6);
    // On its elastic modes the free plate diverges in torsion before it flutters (multi-mode):
    // no critical speed, the torsional divergence, and the torsion branch loses its frequency
    // just beyond it.
    assert!(multi.flutter.critical_wind_speed.is_none(), "{:?}", multi.flutter.critical_wind_speed);
    let torsion = multi.modes.iter().find(|m| m.shape == "torsion 1").unwrap();
    let (rho, b, inertia) = (1.225, 40.0, 2500.0 * 1.0 * 40f64.powi(3) / 12.0);
    let closed_form = torsion.angular_frequency * (inertia / (0.5 * rho * b * b * std::f64::consts::FRAC_PI_2)).sqrt();
    let ud = multi.flutter.divergence_wind_speed.expect("a divergence speed in range");
    assert!((ud / closed_form - 1.0).abs() < TORSIONAL_DIVERGENCE, "U_d = {ud}, closed form {closed_form}");
    // The torsion branch was damped up to there: its loss is a note (issue 24), the divergence
    // itself the result's U_d above.
    assert!(
        multi.notes.iter().any(|w| w.starts_with(&format!("branch of mode {} becomes non-oscillatory", torsion.number))),
        "{:?}",
        multi.notes
    );
    // Full-mode: the same elastic divergence (rigid-body motions left out) and one critical branch.
    let full = check_run(&model(supports, "full_mode", None), 6);
    let udf = full.flutter.divergence_wind_speed.unwrap();
    assert!((udf / ud - 1.0).abs() < 1e-6, "full {udf}, multi {ud}");
    let uf = full.flutter.critical_wind_speed.expect("full-mode: flutter in range");
    assert!((uf / FREE_FULL_MODE_GUARD - 1.0).abs() < 1e-5, "regression guard: U_f = {uf}");
    for b in &full.flutter.branches {
        assert_eq!(b.wind_speed.len(), b.frequency_hz.len());
    }
}

#[test]
fn free_free_deck_rejects_following_a_rigid_mode_by_name() {
    let m = model(json!({"start": "free", "end": "free"}), "multi_mode", Some(json!([3, 7])));
    match analysis::run(&m, &mut |_| true) {
        Err(stripflutter::Error::Invalid(list)) => {
            assert_eq!(list.len(), 1, "{list:?}");
            assert_eq!(list[0].field, "analysis.modes[0]");
            assert!(list[0].rule.contains("rigid-body mode"), "{}", list[0].rule);
        }
        other => panic!("expected an input error, got {:?}", other.map(|r| r.flutter.critical_wind_speed)),
    }
}

#[test]
fn modes_of_a_free_free_deck_are_finite() {
    let m = model(json!({"start": "free", "end": "free"}), "multi_mode", None);
    let r = analysis::modes(&m).unwrap();
    assert_eq!(r.modes.iter().filter(|m| m.kind == ModeKind::Rigid).count(), 6);
    assert!(all_finite(&serde_json::to_value(&r).unwrap()));
}

/// Full-mode divergence on all unknowns leaves the rigid-body motions out (as multi-mode does):
/// the deck deforms under the self-equilibrated part of the load (inertia relief). Checked against
/// a dense solve on the M-orthogonal complement `V` of the rigid modes,
/// `det(V^T K_s V - U^2 V^T K_1 V) = 0`, and, with v free (a rigid slide that no aerodynamic force
/// touches), against the simply supported deck. Tolerance: round-off of the eigen-solves and of
/// the inertia-relief fixed point (1e-13 per solve).
const RELIEF: f64 = 1e-8;

#[test]
fn full_mode_divergence_leaves_rigid_motions_out() {
    use nalgebra::DMatrix;
    use stripflutter::structure::assembly::DeckModel;
    use stripflutter::structure::kinematics::SectionKinematics;
    use stripflutter::structure::section_load::SectionLoad;
    let divergence = |supports: Value| {
        let m = model(supports, "full_mode", None);
        analysis::run(&m, &mut |_| true).unwrap().flutter.divergence_wind_speed.unwrap()
    };
    let ss = divergence(json!({"start": "simply_supported", "end": "simply_supported"}));
    let vf = divergence(json!({"start": "simply_supported_v_free", "end": "simply_supported_v_free"}));
    assert!((vf / ss - 1.0).abs() < RELIEF, "v free {vf}, simply supported {ss}");
    let free = json!({"start": "free", "end": "free"});
    let run = divergence(free.clone());
    let m = model(free, "full_mode", None);
    let deck = DeckModel::build(m.deck.as_ref().unwrap(), &m.mesh, &m.supports).unwrap();
    let (a1, _) = analysis::Forces::new(&m, stripflutter::aero::Reference { width: 40.0, offset: 0.0, mid_width: None, height: 0.0 }).unwrap().matrices(40.0, 1.0, 1e-6).unwrap();
    let k1 = SectionLoad::new(&deck, &SectionKinematics::flat(&deck.nodal_lines, 20.0), m.aero_load).matrix(&a1);
    let r = deck.rigid_body_modes().unwrap();
    let mr = deck.mass_dense() * &r;
    let p = DMatrix::identity(deck.unknowns(), deck.unknowns()) - &r * (r.transpose() * &mr).try_inverse().unwrap() * mr.transpose();
    let svd = p.svd(true, false);
    let u = svd.u.unwrap();
    let order: Vec<usize> = (0..svd.singular_values.len()).filter(|&i| svd.singular_values[i] > 1e-8).collect();
    assert_eq!(order.len(), deck.unknowns() - r.ncols());
    let v = DMatrix::from_columns(&order.iter().map(|&i| u.column(i).into_owned()).collect::<Vec<_>>());
    let a = (v.transpose() * deck.stiffness_dense() * &v).lu().solve(&(v.transpose() * &k1 * &v)).unwrap();
    let dense = a
        .complex_eigenvalues()
        .iter()
        .filter(|e| e.re > 0.0 && e.im.abs() < 1e-9 * e.re)
        .map(|e| 1.0 / e.re.sqrt())
        .fold(f64::INFINITY, f64::min);
    assert!((run / dense - 1.0).abs() < RELIEF, "free-free: run {run}, dense {dense}");
}
