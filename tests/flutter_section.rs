//! Section-model flutter against independent references: Hodges and Pierce's typical section
//! (exact Theodorsen) and the notes' two-degree-of-freedom check of the paper's plate.

use stripflutter::analysis;
use stripflutter::model::examples;

fn run(name: &str, edit: impl FnOnce(&mut serde_json::Value)) -> analysis::RunResult {
    let mut v = examples::example(name).unwrap();
    edit(&mut v);
    let (model, _) = analysis::parse(&v).unwrap();
    analysis::run(&model, &mut |_| true).unwrap()
}

#[test]
fn hodges_pierce_typical_section() {
    let r = run("hodges-pierce", |_| {});
    let u = r.flutter.critical_wind_speed.expect("flutters");
    let f = r.flutter.critical_frequency_hz.unwrap();
    // Hodges & Pierce quote U/(b w_alpha) ~ 2.18 and w/w_alpha ~ 0.65 read off a plot; two digits.
    const PLOT_READING: f64 = 0.01;
    let w_alpha = 2.0 * std::f64::consts::PI;
    eprintln!("U/(b w_a) = {}, w/w_a = {}", u / w_alpha, f);
    assert!((u / w_alpha / 2.18 - 1.0).abs() < PLOT_READING * 2.0, "U/(b w_a) = {}", u / w_alpha);
    assert!((f / 0.65 - 1.0).abs() < PLOT_READING * 3.0, "w/w_a = {f}");
}

#[test]
fn plate_section_jones_and_exact() {
    // Notes Sec. 8: 112.1 m/s, 0.1067 Hz (Jones); 112.8 m/s, 0.1039 Hz (exact). Given to four
    // digits, so 0.3% as the issue asks covers rounding with margin.
    const TOL: f64 = 0.003;
    let r = run("plate-section", |_| {});
    let (u, f) = (r.flutter.critical_wind_speed.unwrap(), r.flutter.critical_frequency_hz.unwrap());
    eprintln!("jones {u} {f}");
    assert!((u / 112.1 - 1.0).abs() < TOL, "{u}");
    assert!((f / 0.1067 - 1.0).abs() < TOL, "{f}");
    let r = run("plate-section", |v| v["derivatives"]["theodorsen"] = "exact".into());
    let (u, f) = (r.flutter.critical_wind_speed.unwrap(), r.flutter.critical_frequency_hz.unwrap());
    eprintln!("exact {u} {f}");
    assert!((u / 112.8 - 1.0).abs() < TOL, "{u}");
    assert!((f / 0.1039 - 1.0).abs() < TOL, "{f}");
}

#[test]
fn a_heave_sign_slip_moves_flutter_by_tens_of_percent() {
    // Notes Sec. 1 and 8: the alpha = -theta mapping matters; flipping only H2 and H3 (or only
    // A1 and A4) must move the critical speed by tens of percent. Fed as tables of the flat plate
    // with those columns negated. 20% is well beyond the table's interpolation error (0.5%).
    const SIGN_SLIP: f64 = 0.2;
    let right = run("plate-section", |_| {}).flutter.critical_wind_speed.unwrap();
    let ur: Vec<f64> = (0..40).map(|i| 0.5 * 200f64.powf(i as f64 / 39.0)).collect();
    for flip in [["H2", "H3"], ["A1", "A4"]] {
        let mut table = stripflutter::aero::tabulate_flat_plate(stripflutter::model::TheodorsenKind::Jones, &ur).unwrap();
        for name in flip {
            for v in table.columns.get_mut(name).unwrap() {
                *v = -*v;
            }
        }
        let r = run("plate-section", |v| {
            v["derivatives"] = serde_json::json!({ "table": table });
            v["wind_speed"]["to"] = serde_json::json!(250.0);
        });
        let wrong = r.flutter.critical_wind_speed.unwrap_or(f64::INFINITY);
        eprintln!("{flip:?}: {wrong} m/s (right signs {right})");
        assert!((wrong / right - 1.0).abs() > SIGN_SLIP, "{flip:?}: {wrong} vs {right}");
    }
}
