//! Physical-plausibility warnings: each one is given for its case, names the field and the value,
//! does not stop the run, and is absent for the presets.

use serde_json::{json, Value};
use stripflutter::analysis;

fn small() -> Value {
    let mut v = stripflutter::model::examples::example("seed-plate").unwrap();
    v["mesh"] = json!({"strips": 2, "sections": 4});
    v["wind_speed"] = json!({"from": 10.0, "to": 150.0, "step": 10.0});
    v
}

fn warnings(v: &Value) -> Vec<String> {
    analysis::parse(v).expect("a warning does not make the model invalid").1
}

fn has(list: &[String], start: &str, phrase: &str) -> bool {
    list.iter().any(|w| w.starts_with(start) && w.contains(phrase))
}

#[test]
fn presets_give_no_warnings() {
    for name in stripflutter::model::examples::NAMES {
        let w = warnings(&stripflutter::model::examples::example(name).unwrap());
        assert!(w.is_empty(), "{name}: {w:?}");
    }
}

#[test]
fn each_plausibility_warning() {
    let cases: [(&str, Value, &str, &str); 6] = [
        ("thin deck", json!({"deck": {"thickness": 0.039}}), "deck.thickness = 0.039", "thinner than 1/1000 of the width"),
        ("Poisson ratio", json!({"deck": {"poisson_ratio": 0.46}}), "deck.poisson_ratio = 0.46", "above 0.45"),
        ("thin air", json!({"air_density": 0.6}), "air_density = 0.6 kg/m3", "far from air at sea level (1.2 kg/m3)"),
        ("dense air", json!({"air_density": 1.8}), "air_density = 1.8 kg/m3", "far from air"),
        ("wind above 200 m/s", json!({"wind_speed": {"to": 250.0}}), "wind_speed.to = 250 m/s", "above 200 m/s"),
        ("wind at 200 m/s is fine", json!({"wind_speed": {"to": 200.0}}), "", ""),
    ];
    for (name, patch, start, phrase) in cases {
        let mut v = small();
        merge(&mut v, &patch);
        let w = warnings(&v);
        if start.is_empty() {
            assert!(w.is_empty(), "{name}: {w:?}");
        } else {
            assert!(has(&w, start, phrase), "{name}: {w:?}");
            assert_eq!(w.len(), 1, "{name}: only its own warning: {w:?}");
        }
    }
}

#[test]
fn a_stay_stress_given_in_megapascals_is_warned_about() {
    let mut v = stripflutter::model::examples::example("kap-shui-mun").unwrap();
    let layout = v["stay_layouts"].as_array().map(|a| a.iter().position(|l| l.get("stress").is_some()));
    let Some(Some(i)) = layout else { panic!("kap-shui-mun has no stay layout with a stress") };
    v["stay_layouts"][i]["stress"] = json!(550.0);
    let w = warnings(&v);
    assert!(has(&w, &format!("stay_layouts[{i}].stress = 550 Pa"), "given in MPa"), "{w:?}");
    assert_eq!(w.len(), 1, "only its own warning: {w:?}");
}

#[test]
fn boundaries_of_the_warnings() {
    // Exactly B/1000 and exactly 0.45 are not warned about (the rules are strict inequalities).
    let mut v = small();
    merge(&mut v, &json!({"deck": {"thickness": 0.04, "poisson_ratio": 0.45}, "air_density": 1.225 + 0.5}));
    assert!(warnings(&v).is_empty(), "{:?}", warnings(&v));
}

#[test]
fn warnings_do_not_stop_the_run_and_are_in_its_result() {
    let mut v = small();
    merge(&mut v, &json!({"deck": {"poisson_ratio": 0.46}, "wind_speed": {"to": 210.0}}));
    let (model, w) = analysis::parse(&v).unwrap();
    assert_eq!(w.len(), 2, "{w:?}");
    let r = analysis::run(&model, &mut |_| true).unwrap();
    assert_eq!(r.flutter.branches[0].wind_speed.last(), Some(&210.0));
}

#[test]
fn derivative_table_not_covering_the_sweep() {
    // A flat-plate table over U/(f B) from 2 to 4 only: the sweep from 10 m/s reaches well
    // beyond it (U/(f B) = 150 / (0.1 * 40) = 37 near flutter), so it is extrapolated and said so,
    // with the critical point and the branches that left it.
    let table = stripflutter::aero::tabulate_flat_plate(stripflutter::model::TheodorsenKind::Jones, &[2.0, 3.0, 4.0]).unwrap();
    let mut v = small();
    v["derivatives"] = json!({ "table": serde_json::to_value(&table).unwrap() });
    let (model, w) = analysis::parse(&v).unwrap();
    assert!(w.is_empty(), "the coverage is only known after the sweep: {w:?}");
    let r = analysis::run(&model, &mut |_| true).unwrap();
    assert!(
        r.warnings.iter().any(|w| w.starts_with("derivatives.table covers U/(f B) = 2 to 4: the critical point")
            && w.contains("lies above it, so U_f rests on extrapolated derivatives")
            && w.contains("reduced coefficients held")
            && w.contains("mode 4 (torsion 1) above it at U = ")),
        "{:?}",
        r.warnings
    );
    // A table covering the whole sweep gives no such warning.
    let wide: Vec<f64> = (0..=200).map(|i| 0.5 + 2.5 * i as f64).collect(); // 0.5 to 500.5
    let table = stripflutter::aero::tabulate_flat_plate(stripflutter::model::TheodorsenKind::Jones, &wide).unwrap();
    v["derivatives"] = json!({ "table": serde_json::to_value(&table).unwrap() });
    let (model, _) = analysis::parse(&v).unwrap();
    let r = analysis::run(&model, &mut |_| true).unwrap();
    assert!(!r.warnings.iter().chain(&r.notes).any(|w| w.starts_with("derivatives.table covers")), "{:?}", r.warnings);
}

fn merge(v: &mut Value, patch: &Value) {
    match (v, patch) {
        (Value::Object(a), Value::Object(b)) => {
            for (k, x) in b {
                merge(a.entry(k.clone()).or_insert(Value::Null), x);
            }
        }
        (slot, x) => *slot = x.clone(),
    }
}

/// A listed `analysis.modes` without a torsion mode (or without a heave mode) cannot show coupled
/// flutter: the run says so, naming the field and the modes; a mode number above `modes` is
/// computed to be followed, and the run says that too (the modal table lists more modes than asked).
#[test]
fn listed_modes_without_torsion_or_heave_or_above_modes_are_named() {
    let run = |modes: Value| {
        let mut v = small();
        v["analysis"]["modes"] = modes;
        let (model, _) = analysis::parse(&v).unwrap();
        analysis::run(&model, &mut |_| true).unwrap()
    };
    let r = run(json!([1, 2]));
    assert!(has(&r.warnings, "analysis.modes holds no torsion mode (1 (symmetric heave 1), 2 (antisymmetric heave 1))", "no coupled heave-torsion flutter"), "{:?}", r.warnings);
    assert!(r.flutter.critical_wind_speed.is_none());
    let r = run(json!([4]));
    assert!(has(&r.warnings, "analysis.modes holds no heave mode (4 (torsion 1))", "no coupled heave-torsion flutter"), "{:?}", r.warnings);
    let r = run(json!([1, 12]));
    assert!(has(&r.warnings, "analysis.modes[1] = 12 is above modes = 10", "12 modes were computed"), "{:?}", r.warnings);
    assert_eq!(r.modes.len(), 12);
    // The preset's own choice (heave 1 and torsion 1) gives none of these.
    let r = run(json!([1, 4]));
    assert!(!r.warnings.iter().any(|w| w.starts_with("analysis.modes")), "{:?}", r.warnings);
}
