//! Parameter studies: a study is the ordinary analysis repeated, so its points equal single runs;
//! and the trends it shows are the known physics of coupled flutter (coalescence, damping, the
//! Selberg scaling of a plate's thickness).

use serde_json::{json, Value};
use std::process::Command;
use stripflutter::analysis::study::{self, StudyResult};
use stripflutter::model::examples;
use stripflutter::Error;

fn preset(name: &str) -> Value {
    examples::example(name).unwrap()
}

fn run_study(base: &Value, vary: &str, from: f64, to: f64, steps: usize) -> StudyResult {
    study::study(base, vary, from, to, steps, &mut |_| true).unwrap_or_else(|e| panic!("{e}"))
}

fn speeds(r: &StudyResult) -> Vec<f64> {
    r.points
        .iter()
        .map(|p| p.critical_wind_speed.unwrap_or_else(|| panic!("no flutter at {} = {}: {:?}", r.vary, p.value, p.reason)))
        .collect()
}

/// `stripflutter run` on a model file; returns (U_f, f_f).
fn cli_run(model: &Value) -> (f64, f64) {
    let path = std::env::temp_dir().join(format!("study-cli-{}-{}.json", std::process::id(), rand_tag(model)));
    std::fs::write(&path, serde_json::to_string(model).unwrap()).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_stripflutter")).arg("run").arg(&path).output().unwrap();
    let _ = std::fs::remove_file(&path);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    (v["flutter"]["critical_wind_speed"].as_f64().unwrap(), v["flutter"]["critical_frequency_hz"].as_f64().unwrap())
}

fn rand_tag(v: &Value) -> u64 {
    use std::hash::{Hash, Hasher};
    let mut h = std::collections::hash_map::DefaultHasher::new();
    v.to_string().hash(&mut h);
    h.finish()
}

/// The study and `stripflutter run` are the same code on the same numbers: the study writes the
/// value into the model JSON and calls `analysis::run`; the command line reads the same JSON from
/// a file (serde_json prints the shortest text that reads back to the same f64), so both compute
/// with bit-identical inputs and the results should agree exactly. 1e-9 leaves room for nothing
/// but a difference of code path, which is what the test is there to catch.
const SAME_CODE: f64 = 1e-9;

#[test]
fn thickness_study_matches_single_command_line_runs() {
    let base = preset("seed-plate");
    let r = run_study(&base, "deck.thickness", 0.5, 1.1, 7);
    assert_eq!(r.points.len(), 7);
    assert!(!r.integer);
    assert_eq!(r.base_value, 1.0);
    let u = speeds(&r);
    let one = r.points.iter().position(|p| (p.value - 1.0).abs() < 1e-12).expect("t = 1 is a point");
    for i in [0, 3, 6] {
        let p = &r.points[i];
        let mut m = base.clone();
        m["deck"]["thickness"] = json!(p.value);
        let (cu, cf) = cli_run(&m);
        let (su, sf) = (p.critical_wind_speed.unwrap(), p.critical_frequency_hz.unwrap());
        assert!((su / cu - 1.0).abs() <= SAME_CODE, "t = {}: study {su}, run {cu}", p.value);
        assert!((sf / cf - 1.0).abs() <= SAME_CODE, "t = {}: study {sf} Hz, run {cf} Hz", p.value);
    }
    // The base value (t = 1) is the paper's plate: Table 2, 113.1 m/s within the 2% of
    // tests/flutter_plate.rs.
    assert!((u[one] / 113.1 - 1.0).abs() < 0.02, "U_f(t = 1) = {}", u[one]);
}

/// Selberg's estimate depends on the thickness only through the torsion frequency (plate bending
/// and twisting stiffness ~ t^3 over mass ~ t: every bending frequency ~ t, so the frequency ratio
/// is fixed) and the mass per length ~ t: U_f ~ omega_t sqrt(m) ~ t^1.5. Selberg is a
/// large-mass-ratio form (mu = m/(pi rho b^2) ~ 160 here), so the full solution follows it to
/// within about 1% over t = 0.5..1.1.
const SELBERG_SCALING: f64 = 0.01;

#[test]
fn thickness_study_follows_selberg_scaling() {
    let r = run_study(&preset("seed-plate"), "deck.thickness", 0.5, 1.1, 7);
    let u = speeds(&r);
    let (t1, u1) = (r.points[5].value, u[5]);
    for (p, u) in r.points.iter().zip(&u) {
        let expected = u1 * (p.value / t1).powf(1.5);
        assert!((u / expected - 1.0).abs() < SELBERG_SCALING, "t = {}: {u} vs {expected}", p.value);
    }
    assert!(u.windows(2).all(|w| w[1] > w[0]), "U_f not rising with t: {u:?}");
}

/// Coupled flutter is the coalescence of the heave and torsion branches: bringing f_h towards
/// f_alpha leaves less frequency separation for the aerodynamic coupling to bridge, so the
/// critical speed falls monotonically (Selberg: U_f ~ sqrt(1 - (f_h/f_t)^2)). The first point is
/// the notes' two-degree-of-freedom check: 112.1 m/s (Jones' C), notes Sec. 8, given to 4 digits.
#[test]
fn frequency_ratio_study_falls_as_frequencies_approach() {
    let base = preset("plate-section");
    let r = run_study(&base, "section.heave_frequency_hz", 0.0189, 0.1589, 8);
    let u = speeds(&r);
    assert!((u[0] / 112.1 - 1.0).abs() < 0.001, "U_f at f_h = 0.0189 Hz: {}", u[0]);
    assert!(u.windows(2).all(|w| w[1] < w[0]), "U_f not falling: {u:?}");
    // Over ratio 0.09 to 0.78 the fall is large (Selberg's factor alone gives 37%), not noise.
    assert!(u[7] < 0.75 * u[0], "{u:?}");
    // Hodges and Pierce's section shows the same trend with exact C(k).
    let hp = run_study(&preset("hodges-pierce"), "section.heave_frequency_hz", 0.1, 0.8, 8);
    let u = speeds(&hp);
    assert!(u.windows(2).all(|w| w[1] < w[0]), "Hodges-Pierce U_f not falling: {u:?}");
    // sigma = 0.4 is their textbook case: U/(b omega_alpha) ~ 2.18 (b = 1 m, f_alpha = 1 Hz),
    // read off their plot to 2% (as in tests/flutter_section.rs).
    let at = hp.points.iter().position(|p| (p.value - 0.4).abs() < 1e-12).unwrap();
    let reduced = u[at] / (2.0 * std::f64::consts::PI);
    assert!((reduced / 2.18 - 1.0).abs() < 0.02, "U/(b omega_alpha) = {reduced}");
}

/// Structural damping adds a positive decrement to every branch, so the aerodynamic negative
/// damping must grow larger before the flutter branch crosses zero: U_f rises with zeta.
#[test]
fn damping_study_raises_the_critical_speed() {
    let r = run_study(&preset("seed-plate"), "damping_ratio", 0.0, 0.02, 5);
    let u = speeds(&r);
    assert!(u.windows(2).all(|w| w[1] > w[0]), "U_f not rising with damping: {u:?}");
    // The undamped point is the paper's plate, as above.
    assert!((u[0] / 113.1 - 1.0).abs() < 0.02);
    // Section: torsional damping likewise.
    let s = run_study(&preset("plate-section"), "section.torsion_damping_ratio", 0.0, 0.02, 5);
    let u = speeds(&s);
    assert!(u.windows(2).all(|w| w[1] > w[0]), "section U_f not rising with damping: {u:?}");
}

#[test]
fn invalid_points_are_reported_per_point() {
    // damping_ratio must lie in [0, 1): 0 and 0.5 run, 1.0 and 1.5 are invalid points.
    let r = run_study(&preset("plate-section"), "damping_ratio", 0.0, 1.5, 4);
    assert_eq!(r.points.len(), 4);
    assert!(r.points[0].critical_wind_speed.is_some() && r.points[0].errors.is_empty());
    for p in &r.points[2..] {
        assert!(p.critical_wind_speed.is_none());
        assert_eq!(p.errors.len(), 1, "{:?}", p.errors);
        assert_eq!(p.errors[0].field, "damping_ratio");
        assert!(p.reason.as_deref().unwrap().contains("invalid"));
    }
    // A mass ratio pushed to zero: section.mass must be > 0.
    let r = run_study(&preset("plate-section"), "section.mass", 0.0, 1.0e5, 2);
    assert_eq!(r.points[0].errors[0].field, "section.mass");
    assert!(r.points[1].critical_wind_speed.is_some());
}

#[test]
fn no_flutter_points_say_why() {
    // A thick plate flutters far above 150 m/s (~ t^1.5: 113 m/s x 1.5^1.5 = 208 m/s).
    let r = run_study(&preset("seed-plate"), "deck.thickness", 1.0, 1.5, 2);
    assert!(r.points[0].critical_wind_speed.is_some());
    assert_eq!(r.points[1].critical_wind_speed, None);
    assert_eq!(r.points[1].reason.as_deref(), Some("no flutter in range up to 150 m/s"));
    // Serialised: null, never NaN.
    let v = serde_json::to_value(&r).unwrap();
    assert!(v["points"][1]["critical_wind_speed"].is_null());
}

fn field_of(e: Error) -> Vec<String> {
    match e {
        Error::Invalid(list) => list.into_iter().map(|f| f.field).collect(),
        other => panic!("expected invalid input, got {other}"),
    }
}

#[test]
fn bad_study_input_is_an_error_with_field_paths() {
    let base = preset("seed-plate");
    let err = |vary: &str, from: f64, to: f64, steps: usize| {
        field_of(study::study(&base, vary, from, to, steps, &mut |_| true).unwrap_err())
    };
    assert_eq!(err("deck.stiffness", 0.5, 1.0, 5), ["vary"]);
    assert_eq!(err("deck", 0.5, 1.0, 5), ["vary"]);
    assert_eq!(err("supports.start", 0.5, 1.0, 5), ["vary"]);
    assert_eq!(err("section.mass", 0.5, 1.0, 5), ["vary"]); // a deck has no section
    assert_eq!(err("deck..width", 0.5, 1.0, 5), ["vary"]);
    assert_eq!(err("deck.thickness", 0.5, 1.0, 1), ["steps"]);
    assert_eq!(err("deck.thickness", 0.5, 1.0, 201), ["steps"]);
    assert_eq!(err("deck.thickness", f64::NAN, f64::INFINITY, 5), ["from", "to"]);
    // An invalid base model is refused with its own paths.
    let mut bad = base.clone();
    bad["deck"]["span"] = json!(-1.0);
    assert_eq!(field_of(study::study(&bad, "deck.thickness", 0.5, 1.0, 3, &mut |_| true).unwrap_err()), ["deck.span"]);
}

#[test]
fn documented_defaults_may_be_varied() {
    // Without air_density the model uses the documented 1.225 kg/m3, and a study may start there.
    let mut base = preset("plate-section");
    base.as_object_mut().unwrap().remove("air_density");
    let r = run_study(&base, "air_density", 1.0, 1.225, 2);
    assert_eq!(r.base_value, 1.225);
    // Flutter speed falls as the air gets denser (mass ratio m/(rho b^2) falls).
    let u = speeds(&r);
    assert!(u[1] < u[0], "{u:?}");
    // Absent mesh on a deck: the default mesh (2 x 10) is written out, then sections varied.
    let mut plate = preset("seed-plate");
    plate.as_object_mut().unwrap().remove("mesh");
    let r = run_study(&plate, "mesh.sections", 9.6, 10.4, 3);
    assert!(r.integer);
    assert_eq!(r.points.iter().map(|p| p.value).collect::<Vec<_>>(), [10.0]);
    let direct = run_study(&preset("seed-plate"), "deck.thickness", 1.0, 1.0, 2);
    assert_eq!(r.points[0].critical_wind_speed, direct.points[0].critical_wind_speed);
}

#[test]
fn whole_number_fields_round_and_drop_repeats() {
    let r = run_study(&preset("seed-plate"), "mesh.sections", 3.6, 5.4, 6);
    assert!(r.integer);
    assert_eq!(r.points.iter().map(|p| p.value).collect::<Vec<_>>(), [4.0, 5.0]);
    assert!(r.points.iter().all(|p| p.critical_wind_speed.is_some()));
}

/// Widening the paper's plate lowers torsion 1 (GJ ~ B, I ~ B^3: f_t ~ 1/B) while the heave
/// frequencies stay (EI ~ B, m ~ B); at B = 50 m symmetric heave 2 falls below torsion 1 and
/// becomes mode 4. Matching listed modes by name keeps the heave 1 - torsion 1 pair; by number the
/// study would silently follow heave 2 instead (and see no flutter).
#[test]
fn listed_modes_are_followed_by_name() {
    let base = preset("seed-plate");
    let r = run_study(&base, "deck.width", 48.0, 50.0, 2);
    for p in &r.points {
        assert!(p.branches.iter().any(|b| b.shape == "torsion 1"), "{:?}", p.branches);
        assert!(p.critical_wind_speed.is_some());
    }
    assert!(r.notes.is_empty(), "{:?}", r.notes);
    let options = study::StudyOptions { keep_shapes: false, ..Default::default() };
    let by_number = study::study_with(&base, "deck.width", 48.0, 50.0, 2, &options, &mut |_| true).unwrap();
    assert!(by_number.points[1].branches.iter().any(|b| b.shape == "symmetric heave 2"));
    assert_eq!(by_number.notes.len(), 1, "the change of shapes is noted");
}

#[test]
fn suggested_studies_run_on_their_presets() {
    for name in examples::NAMES {
        let list = study::suggested_studies(name);
        assert!(!list.is_empty(), "{name} has no suggested study");
        if name == "seed-plate-full" {
            // The same plate, full-mode (seconds per run): the same studies as the multi-mode one.
            assert_eq!(list, study::suggested_studies("seed-plate"));
            continue;
        }
        let base = preset(name);
        for s in list {
            let r = study::study(&base, s.vary, s.from, s.to, s.steps, &mut |_| true)
                .unwrap_or_else(|e| panic!("{name} {}: {e}", s.vary));
            assert!(r.points.iter().all(|p| p.errors.is_empty()), "{name} {}", s.vary);
            assert!(
                r.points.iter().filter(|p| p.critical_wind_speed.is_some()).count() >= 2,
                "{name} {}: fewer than two points flutter",
                s.vary
            );
        }
    }
    assert!(study::suggested_studies("no-such-preset").is_empty());
}

/// Progress advances through each point's sweep; cancelling inside the third of seven points
/// keeps the two done and drops the partial one.
#[test]
fn cancelling_stops_inside_the_current_point() {
    let mut seen = Vec::new();
    let r = study::study(&preset("plate-section"), "section.mass", 0.5e5, 2.0e5, 7, &mut |f| {
        seen.push(f);
        f < 2.5 / 7.0
    })
    .unwrap();
    assert!(r.cancelled);
    assert_eq!(r.points.len(), 2);
    assert!(seen.windows(2).all(|w| w[1] >= w[0]), "progress not monotone");
    assert!(seen.len() > 300, "progress only per point: {} calls", seen.len());
    let all = study::study(&preset("plate-section"), "section.mass", 0.5e5, 2.0e5, 7, &mut |_| true).unwrap();
    assert!(!all.cancelled);
    assert_eq!(all.points.len(), 7);
}

#[test]
fn command_line_study_prints_json_and_csv_and_exits_2_on_bad_input() {
    let path = std::env::temp_dir().join(format!("study-cli-section-{}.json", std::process::id()));
    std::fs::write(&path, serde_json::to_string(&preset("plate-section")).unwrap()).unwrap();
    let bin = env!("CARGO_BIN_EXE_stripflutter");
    let args = ["study", path.to_str().unwrap(), "--vary", "section.mass", "--from", "5e4", "--to", "2e5", "--steps", "4"];
    let out = Command::new(bin).args(args).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["points"].as_array().unwrap().len(), 4);
    let out = Command::new(bin).args(args).arg("--csv").output().unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 5, "header + 4 rows: {text}");
    assert!(lines[0].starts_with("section.mass,critical_wind_speed_m_s"));
    let out = Command::new(bin)
        .args(["study", path.to_str().unwrap(), "--vary", "section.nope", "--from", "1", "--to", "2", "--steps", "3"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("vary = section.nope"));
    let out = Command::new(bin).args(["study", path.to_str().unwrap(), "--vary", "section.mass"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let _ = std::fs::remove_file(&path);
}

/// A study point says how its U_f was found, as a single run does: varying where the sweep starts
/// across the seed plate's flutter speed (112.09 m/s; its 2-DOF section 112.1, notes Sec. 8), the
/// points that start below it refine the crossing, the one that starts above (120 m/s) can only
/// bound it (U_f <= 120 m/s, `upper_bound`).
#[test]
fn study_points_say_how_their_critical_speed_was_found() {
    use stripflutter::flutter::CriticalSource;
    let r = run_study(&preset("seed-plate"), "wind_speed.from", 80.0, 120.0, 3);
    let sources: Vec<_> = r.points.iter().map(|p| p.critical_source).collect();
    assert_eq!(sources, [Some(CriticalSource::Refined), Some(CriticalSource::Refined), Some(CriticalSource::UpperBound)]);
    assert_eq!(r.points[2].critical_wind_speed, Some(120.0));
    // The refined points are the seed plate's own crossing, whatever the start: the refinement
    // stops at a bracket of 1e-4 m/s (flutter::SPEED_TOLERANCE), so two starts agree within 2e-4.
    const TWO_BRACKETS: f64 = 2e-4;
    assert!((r.points[0].critical_wind_speed.unwrap() - r.points[1].critical_wind_speed.unwrap()).abs() < TWO_BRACKETS);
}
