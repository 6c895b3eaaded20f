//! Flutter of the paper's simply supported plate (Sec. 6.1, Table 2) and the invariants of the
//! sweep: strip count, structural damping, tabulated derivatives inside and outside their rows,
//! divergence, branch continuity and identity.

use serde_json::{json, Value};
use stripflutter::model::{examples, AeroLoad, TheodorsenKind};
use stripflutter::structure::assembly::DeckModel;
use stripflutter::structure::kinematics::SectionKinematics;
use stripflutter::structure::section_load::SectionLoad;
use stripflutter::structure::strip::{THETA, U, W};
use stripflutter::{aero, analysis};

fn run_value(v: &Value) -> analysis::RunResult {
    let (model, _) = analysis::parse(v).unwrap_or_else(|e| panic!("{e}"));
    analysis::run(&model, &mut |_| true).unwrap()
}

fn seed(edit: impl FnOnce(&mut Value)) -> Value {
    let mut v = examples::example("seed-plate").unwrap();
    edit(&mut v);
    v
}

/// Table 2: 113.1 m/s at 0.1055 Hz (multi-mode, heave 1 + torsion 1). The issue allows 2%:
/// the paper's own figures differ by 2% to 11% from other methods, and its load discretisation
/// (lumped) differs from our default (consistent).
const PAPER_TOLERANCE: f64 = 0.02;

#[test]
fn table2_multi_mode_critical_speed() {
    let r = run_value(&seed(|_| {}));
    let u = r.flutter.critical_wind_speed.unwrap();
    let f = r.flutter.critical_frequency_hz.unwrap();
    assert!((u / 113.1 - 1.0).abs() < PAPER_TOLERANCE, "U_f = {u}");
    assert!((f / 0.1055 - 1.0).abs() < PAPER_TOLERANCE, "f_f = {f}");
    assert_eq!(r.flutter.critical_branch, Some(4), "the torsion branch flutters");
}

/// The self-excited forces follow the rigid-body motion of the cross-section, so the strip count
/// and the line chosen to measure heave at must not move the result (issue 12). References:
/// the independent spline strip code, 111.93 m/s on this plate (measured +0.13 to
/// +0.15 %; 0.2 %, the bound for a code that differs in its load discretisation), and
/// the notes' two-degree-of-freedom section of heave 1 and torsion 1 with Jones' C, 112.1 m/s at
/// 0.1067 Hz (given to 4 digits, +-4.7e-4, plus the strips' own spread: 0.1%).
const INDEPENDENT_CODE: f64 = 0.002;
const TWO_DOF: f64 = 0.001;
/// 1, 3 and 4 strips against 2 strips: measured +9.1e-5, -8.9e-5, -1.07e-4 (the torsion mode's
/// stiffness across the width; the same in tests/study_table3.rs on every mesh). Bound 2e-4,
/// the "0.02 %" of docs/model-format.md.
const STRIP_PARITY: f64 = 2e-4;
/// Static divergence of a rigid flat-plate section on the torsion spring of torsion 1 (closed
/// form): the moment slope about mid-chord is K^2 A3 -> pi/2, so
/// `U_d = omega_t sqrt(I / (1/2 rho B^2 pi/2))`, with `I = rho_s t B^3/12 = 1.3333e7 kg m` and
/// Table 1's torsion 1, 0.2050 Hz: 119.88 m/s. 0.1%: Table 1's rounding (0.025%) and the small
/// distortion of the plate's torsion mode.
const DIVERGENCE_CLOSED_FORM: f64 = 0.001;
/// Moving the reference line is a change of coordinates (heave measured elsewhere, derivatives
/// moved there by shift_pitch_axis): the same result up to the iteration's tolerance.
const SAME_RESULT: f64 = 1e-8;

fn torsional_divergence(torsion_hz: f64) -> f64 {
    let (rho, b, inertia) = (1.225, 40.0, 2500.0 * 1.0 * 40f64.powi(3) / 12.0);
    2.0 * std::f64::consts::PI * torsion_hz * (inertia / (0.5 * rho * b * b * std::f64::consts::FRAC_PI_2)).sqrt()
}

#[test]
fn strip_parity_and_reference_line_do_not_move_flutter_or_divergence() {
    let closed_form = torsional_divergence(0.2050);
    for strips in 1..=4 {
        let r = run_value(&seed(|v| v["mesh"]["strips"] = json!(strips)));
        let (u, f) = (r.flutter.critical_wind_speed.unwrap(), r.flutter.critical_frequency_hz.unwrap());
        let d = r.flutter.divergence_wind_speed.unwrap();
        println!("{strips} strips: U_f {u:.3} m/s at {f:.5} Hz, U_d {d:.3} m/s (closed form {closed_form:.3})");
        assert!((u / 111.93 - 1.0).abs() < INDEPENDENT_CODE, "{strips} strips: U_f = {u}");
        let two = run_value(&seed(|v| v["mesh"]["strips"] = json!(2))).flutter.critical_wind_speed.unwrap();
        assert!((u / two - 1.0).abs() < STRIP_PARITY, "{strips} strips: U_f = {u}, 2 strips {two}");
        assert!((u / 112.1 - 1.0).abs() < TWO_DOF && (f / 0.1067 - 1.0).abs() < TWO_DOF, "{strips} strips: {u} m/s at {f} Hz");
        assert!((d / closed_form - 1.0).abs() < DIVERGENCE_CLOSED_FORM, "{strips} strips: U_d = {d}");
        assert_eq!(r.flutter.critical_branch, Some(4), "{strips} strips: torsion 1 flutters");
        for line in 0..=strips {
            let moved = run_value(&seed(|v| {
                v["mesh"]["strips"] = json!(strips);
                v["loaded_line"] = json!(line);
            }));
            let um = moved.flutter.critical_wind_speed.unwrap();
            let dm = moved.flutter.divergence_wind_speed.unwrap();
            assert!((um / u - 1.0).abs() < SAME_RESULT, "{strips} strips, line {line}: {um} vs {u}");
            assert!((dm / d - 1.0).abs() < SAME_RESULT, "{strips} strips, line {line}: U_d {dm} vs {d}");
        }
    }
}

#[test]
fn table2_full_mode_agrees_with_multi_mode() {
    let multi = run_value(&seed(|_| {}));
    let full = run_value(&seed(|v| v["analysis"]["method"] = json!("full_mode")));
    let (um, uf) = (multi.flutter.critical_wind_speed.unwrap(), full.flutter.critical_wind_speed.unwrap());
    // The paper: 113.1 vs 113.2 m/s; the issue asks 0.5%: the other modes only perturb the
    // two-mode coupling slightly.
    const MODE_TRUNCATION: f64 = 0.005;
    assert!((uf / um - 1.0).abs() < MODE_TRUNCATION, "multi {um}, full {uf}");
    let (fm, ff) = (multi.flutter.critical_frequency_hz.unwrap(), full.flutter.critical_frequency_hz.unwrap());
    assert!((ff / fm - 1.0).abs() < MODE_TRUNCATION * 2.0, "multi {fm} Hz, full {ff} Hz");
}

/// Static divergence on all unknowns against a dense generalised eigen-solve of
/// `det(K_s - U^2 K_1) = 0` with the dense matrices (`K_1` the section load at the static
/// reduced frequency): the run's full-mode value to the eigen-solves' round-off. With the
/// single-line kinematics of the earlier code (h = w, alpha = -theta of the middle nodal line),
/// the same dense solve gives 118.58 m/s, the independent value for that model (its
/// concentrated moment distorts the cross-section); the section fit's rigid load does not, so on
/// all unknowns it stays at the two-mode value, 119.86 m/s.
const DENSE_DIVERGENCE: f64 = 1e-8;

fn dense_divergence(deck: &DeckModel, kinematics: &SectionKinematics, model: &stripflutter::model::Model) -> f64 {
    let (a1, _) = analysis::Forces::new(model, stripflutter::aero::Reference { width: 40.0, offset: 0.0, mid_width: None, height: 0.0 }).unwrap().matrices(40.0, 1.0, 1e-6).unwrap();
    let k1 = SectionLoad::new(deck, kinematics, AeroLoad::Consistent).matrix(&a1);
    let a = deck.stiffness_dense().lu().solve(&k1).unwrap();
    a.complex_eigenvalues()
        .iter()
        .filter(|e| e.re > 0.0 && e.im.abs() < 1e-9 * e.re)
        .map(|e| 1.0 / e.re.sqrt())
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn full_mode_divergence_is_on_all_unknowns() {
    let full = run_value(&examples::example("seed-plate-full").unwrap());
    let multi = run_value(&seed(|_| {}));
    let (uf, um) = (full.flutter.divergence_wind_speed.unwrap(), multi.flutter.divergence_wind_speed.unwrap());
    let (model, _) = analysis::parse(&examples::example("seed-plate-full").unwrap()).unwrap();
    let deck = DeckModel::build(model.deck.as_ref().unwrap(), &model.mesh, &model.supports).unwrap();
    let fit = dense_divergence(&deck, &SectionKinematics::flat(&deck.nodal_lines, 20.0), &model);
    println!("full-mode U_d {uf}, dense {fit}, multi-mode {um}");
    assert!((uf / fit - 1.0).abs() < DENSE_DIVERGENCE, "full-mode {uf}, dense {fit}");
    let line = SectionKinematics { axis: 20.0, height: 0.0, centroid: 20.0, rows: [vec![(1, U, 1.0)], vec![(1, W, 1.0)], vec![(1, THETA, -1.0)]] };
    let single = dense_divergence(&deck, &line, &model);
    println!("dense, single-line kinematics: U_d {single}");
    assert!((single / 118.58 - 1.0).abs() < 1e-4, "single-line kinematics on all unknowns: {single}");
    assert!((uf / um - 1.0).abs() < 1e-6, "full {uf}, multi {um}");
}

#[test]
fn critical_speed_is_a_zero_of_the_decrement() {
    // Re-running the sweep exactly at U_f (one speed) gives a decrement of zero to the
    // refinement tolerance: |d delta/dU| ~ 0.08 per m/s here, times 1e-4 m/s.
    let r = run_value(&seed(|_| {}));
    let u = r.flutter.critical_wind_speed.unwrap();
    let at = run_value(&seed(|v| v["wind_speed"] = json!({"from": u, "to": u, "step": 1.0})));
    let b = at.flutter.branches.iter().find(|b| b.mode == 4).unwrap();
    let delta = b.log_decrement[0].unwrap();
    assert!(delta.abs() < 1e-4, "delta(U_f) = {delta}");
}

#[test]
fn decrement_tends_to_structural_value_at_low_speed() {
    // With damping ratio zeta on every mode the structural root is mu = -zeta omega_n. As U -> 0
    // the aerodynamic damping (proportional to U) vanishes, so mu -> -zeta omega_n, i.e.
    // delta f = -mu -> 2 pi zeta f_n. (Still air keeps its added mass, which the p-k form carries
    // as a frequency-dependent stiffness: f drops below f_n by ~0.7%, and delta = 2 pi zeta f_n / f
    // rises by the same ratio; their product is the structural value.) At U = 1e-4 m/s the
    // aerodynamic damping is ~1e-4 of the structural one, hence 1e-3.
    const LOW_SPEED: f64 = 1e-3;
    let pi = std::f64::consts::PI;
    for zeta in [0.005, 0.02] {
        let r = run_value(&seed(|v| {
            v["damping_ratio"] = json!(zeta);
            v["wind_speed"] = json!({"from": 1e-4, "to": 1e-4, "step": 1.0});
        }));
        for b in &r.flutter.branches {
            let f_n = r.modes[b.mode - 1].frequency_hz;
            let (d, f) = (b.log_decrement[0].unwrap(), b.frequency_hz[0].unwrap());
            let structural = 2.0 * pi * zeta * f_n;
            assert!((d * f / structural - 1.0).abs() < LOW_SPEED, "mode {}: delta f = {} vs {structural}", b.mode, d * f);
            // Added mass lowers the frequency, by at most the heave ratio rho pi b^2 / (rho_s t B) = 1.5%.
            assert!(f < f_n && f > f_n * (1.0 - 0.0155), "mode {}: f = {f}, f_n = {f_n}", b.mode);
        }
    }
}

#[test]
fn critical_speed_rises_with_damping() {
    let speeds: Vec<f64> = [0.0, 0.005, 0.01, 0.02]
        .iter()
        .map(|&z| run_value(&seed(|v| v["damping_ratio"] = json!(z))).flutter.critical_wind_speed.unwrap())
        .collect();
    assert!(speeds.windows(2).all(|w| w[1] > w[0]), "{speeds:?}");
}

/// The notes' five exact values of Theodorsen's C(k) (k = 0.05, 0.1, 0.2, 0.5, 1; notes Sec. 5,
/// independent of this code's Hankel functions) as a table of the flat-plate derivatives (the
/// notes' formulas, written out here), monotone cubic between its rows: the plate flutters as
/// the notes' two-degree-of-freedom check with exact C(k), 112.8 m/s at 0.1039 Hz. 0.5%: the
/// interpolation across five rows (U_f lies between the rows at U/(f B) = 15.7 and 31.4) and
/// the 4 digits of the reference.
const FIVE_ROW_TABLE: f64 = 0.005;

fn notes_exact_table(interpolation: &str) -> Value {
    use std::f64::consts::PI;
    let fg = [(1.0, 0.53943, -0.10027), (0.5, 0.59794, -0.15071), (0.2, 0.72758, -0.18862), (0.1, 0.83192, -0.17230), (0.05, 0.90901, -0.13064)];
    let mut columns = serde_json::Map::new();
    let mut ur = Vec::new();
    let mut rows: Vec<[f64; 8]> = Vec::new();
    for (k, f, g) in fg {
        let kk = 2.0 * k;
        ur.push(2.0 * PI / kk);
        rows.push([
            -2.0 * PI * f / kk,
            PI / (2.0 * kk) * (1.0 + f + 4.0 * g / kk),
            2.0 * PI / (kk * kk) * (f - kk * g / 4.0),
            PI / 2.0 * (1.0 + 4.0 * g / kk),
            -PI * f / (2.0 * kk),
            -PI / (8.0 * kk) * (1.0 - f - 4.0 * g / kk),
            PI / (kk * kk) * (f / 2.0 - kk * g / 8.0 + kk * kk / 64.0),
            PI * g / (2.0 * kk),
        ]);
    }
    for (c, name) in ["H1", "H2", "H3", "H4", "A1", "A2", "A3", "A4"].iter().enumerate() {
        columns.insert(name.to_string(), json!(rows.iter().map(|r| r[c]).collect::<Vec<f64>>()));
    }
    json!({"table": {"convention": "this_tool", "interpolation": interpolation, "reduced_velocity": ur, "columns": columns}})
}

#[test]
fn five_rows_of_exact_theodorsen_flutter_as_the_two_dof_check() {
    let r = run_value(&seed(|v| v["derivatives"] = notes_exact_table("monotone_cubic")));
    let (u, f) = (r.flutter.critical_wind_speed.unwrap(), r.flutter.critical_frequency_hz.unwrap());
    println!("five rows of the notes' exact C(k): U_f {u} m/s at {f} Hz (notes' 2-DOF: 112.8 at 0.1039)");
    assert!((u / 112.8 - 1.0).abs() < FIVE_ROW_TABLE && (f / 0.1039 - 1.0).abs() < FIVE_ROW_TABLE, "{u} m/s at {f} Hz");
    assert_eq!(r.flutter.critical_branch, Some(4));
    // The coverage message says where the critical point lies and which branches left the table;
    // the critical point is inside the table, but the torsion branch reads extrapolated rows
    // below U_F (from 1 m/s), so the stability below U_F rests on them: a warning (review M2).
    assert!(!r.notes.iter().any(|w| w.starts_with("derivatives.table covers")), "{:?}", r.notes);
    let w = r.warnings.iter().find(|w| w.starts_with("derivatives.table covers")).expect("a coverage warning");
    assert!(w.contains("rests on extrapolated rows from U = 1 m/s"), "{w}");
    assert!(w.contains("the critical point (U/(f B) = 27.") && w.contains("lies inside it"), "{w}");
    assert!(w.contains("mode 4 (torsion 1) below it at U = 1 to"), "{w}");
}

/// A table that covers the critical point but starts at U/(f B) = 20: below its first row the
/// torsion branch (U/(f B) = U/(0.2 Hz x 40 m) < 20 up to U = 160 m/s) runs on extrapolated
/// derivatives. Holding the reduced coefficients, the forces there scale with U^2 as they should,
/// and the plate flutters as with the analytic derivatives (the issue asks 0.5%; holding the
/// first row itself gave no flutter at all). Rows up to U/(f B) = 1e5 make its top row static,
/// so the divergence speed agrees too (the issue asks 1%; K^2 A3 at K = 6e-5 is pi/2 to 1e-6).
const TABLE_FROM_20: f64 = 0.005;
const TABLE_DIVERGENCE: f64 = 0.01;

#[test]
fn tabulated_flat_plate_from_reduced_velocity_20_flutters_and_diverges_as_the_analytic_one() {
    let analytic = run_value(&seed(|_| {}));
    let ur: Vec<f64> = (0..40).map(|i| 20.0 * 5000f64.powf(i as f64 / 39.0)).collect();
    let table = aero::tabulate_flat_plate(TheodorsenKind::Jones, &ur).unwrap();
    let tabulated = run_value(&seed(|v| v["derivatives"] = json!({ "table": table })));
    let (ua, ut) = (analytic.flutter.critical_wind_speed.unwrap(), tabulated.flutter.critical_wind_speed.unwrap());
    println!("table from U/(f B) = 20: U_f {ut} (analytic {ua}), U_d {:?} (analytic {:?})", tabulated.flutter.divergence_wind_speed, analytic.flutter.divergence_wind_speed);
    assert!((ut / ua - 1.0).abs() < TABLE_FROM_20, "table {ut}, analytic {ua}");
    assert_eq!(tabulated.flutter.critical_branch, Some(4));
    let (da, dt) = (analytic.flutter.divergence_wind_speed.unwrap(), tabulated.flutter.divergence_wind_speed.unwrap());
    assert!((dt / da - 1.0).abs() < TABLE_DIVERGENCE, "table {dt}, analytic {da}");
    assert!(tabulated.warnings.iter().any(|w| w.contains("divergence speed") && w.contains("top row")), "{:?}", tabulated.warnings);
    // The plain hold has no static limit: no divergence speed, and the run says why.
    let mut held = serde_json::to_value(aero::tabulate_flat_plate(TheodorsenKind::Jones, &ur).unwrap()).unwrap();
    held["extrapolation"] = json!("hold");
    let r = run_value(&seed(|v| v["derivatives"] = json!({ "table": held })));
    assert!(r.flutter.divergence_wind_speed.is_none());
    assert!(r.warnings.iter().any(|w| w.contains("no divergence speed") && w.contains("extrapolation = hold")), "{:?}", r.warnings);
    // Nor has a table without the static columns.
    let no_static = json!({"table": {"convention": "this_tool", "reduced_velocity": [1.0, 100.0], "columns": {"H1": [-1.0, -100.0]}}});
    let r = run_value(&seed(|v| v["derivatives"] = no_static));
    assert!(r.flutter.divergence_wind_speed.is_none());
    assert!(r.warnings.iter().any(|w| w.contains("no A3, H3 or P3")), "{:?}", r.warnings);
}

/// Holding the end rows of a table that stops at U/(f B) = 1000 (40 rows from 1) stalls the heave
/// branch at 79 m/s; its iteration later converges on the torsion branch's root (the issue: it
/// then took the critical branch's name). A branch that has lost its root ends there; the
/// critical branch is the torsion branch, whose own continuation crosses zero, at the analytic
/// speed (0.5%).
#[test]
fn a_branch_that_lost_its_root_does_not_take_another_branchs() {
    let ur: Vec<f64> = (0..40).map(|i| 1000f64.powf(i as f64 / 39.0)).collect();
    let mut table = serde_json::to_value(aero::tabulate_flat_plate(TheodorsenKind::Jones, &ur).unwrap()).unwrap();
    table["extrapolation"] = json!("hold");
    let r = run_value(&seed(|v| v["derivatives"] = json!({ "table": table })));
    assert_eq!(r.flutter.critical_branch, Some(4), "{:?}", r.warnings);
    let analytic = run_value(&seed(|_| {})).flutter.critical_wind_speed.unwrap();
    assert!((r.flutter.critical_wind_speed.unwrap() / analytic - 1.0).abs() < TABLE_FROM_20);
    assert!(r.warnings.iter().any(|w| w.starts_with("branch of mode 1 ends after U = 78")), "{:?}", r.warnings);
    // No two branches share a root at any speed.
    let (heave, torsion) = (&r.flutter.branches[0], &r.flutter.branches[1]);
    for (a, b) in heave.frequency_hz.iter().zip(&torsion.frequency_hz) {
        if let (Some(a), Some(b)) = (a, b) {
            assert!((a - b).abs() > 1e-6 * b, "shared root at {a} Hz");
        }
    }
}

#[test]
fn branches_stay_continuous_when_heave_2_nears_torsion_1() {
    // B = 48 m brings torsion 1 down next to symmetric heave 2 (0.170 Hz); follow every heave
    // and torsion mode up to 0.25 Hz. A branch that jumped at the 1 m/s step would differ from
    // the same sweep at a quarter of the step at the shared speeds.
    let base = |step: f64| {
        seed(|v| {
            v["deck"]["width"] = json!(48.0);
            v["analysis"] = json!({"method": "multi_mode", "cutoff_hz": 0.25});
            v["wind_speed"] = json!({"from": 1.0, "to": 120.0, "step": step});
        })
    };
    let coarse = run_value(&base(1.0));
    let fine = run_value(&base(0.25));
    let modes: Vec<(usize, String, f64)> =
        coarse.modes.iter().map(|m| (m.number, m.shape.clone(), m.frequency_hz)).collect();
    let h2 = modes.iter().find(|m| m.1 == "symmetric heave 2").unwrap().2;
    let t1 = modes.iter().find(|m| m.1 == "torsion 1").unwrap().2;
    assert!((t1 / h2 - 1.0).abs() < 0.05, "heave 2 {h2} Hz and torsion 1 {t1} Hz should be close");
    assert!(coarse.flutter.branches.len() >= 3);
    for (bc, bf) in coarse.flutter.branches.iter().zip(&fine.flutter.branches) {
        for (i, u) in bc.wind_speed.iter().enumerate() {
            let j = bf.wind_speed.iter().position(|x| (x - u).abs() < 1e-9).unwrap();
            if let (Some(a), Some(b)) = (bc.frequency_hz[i], bf.frequency_hz[j]) {
                // Both solved to 1e-10: equal up to round-off when on the same branch.
                assert!((a - b).abs() < 1e-6 * a, "mode {} at {u} m/s: {a} vs {b}", bc.mode);
            } else {
                assert_eq!(bc.frequency_hz[i].is_some(), bf.frequency_hz[j].is_some(), "mode {} at {u}", bc.mode);
            }
        }
    }
    assert!(!coarse.warnings.iter().any(|w| w.contains("merged") || w.contains("uncertain")), "{:?}", coarse.warnings);
}

#[test]
fn no_flutter_in_range_is_a_result() {
    let r = run_value(&examples::example("stiff-deck").unwrap());
    assert!(r.flutter.critical_wind_speed.is_none());
    assert!(r.flutter.critical_frequency_hz.is_none());
    assert!(r.flutter.branches.iter().all(|b| b.log_decrement.iter().flatten().all(|d| *d > 0.0)));
}
