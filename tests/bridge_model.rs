//! Cable-stayed bridges through the JSON model: towers, stays and stay layouts parsed and checked
//! against the deck by field, the whole bridge's modes, multi-mode flutter on them, and what the
//! page draws of them (the wireframe, the legs in the flutter mode).

mod common;

use serde_json::{json, Value};
use stripflutter::analysis::{self, wireframe::wireframe};
use stripflutter::model::examples;
use stripflutter::structure::modal::ModeKind;

/// The stayed bridge of tests/common (a 200 m plate deck, an H tower at mid-span, semi-fan stays).
fn bridge() -> Value {
    common::stayed_bridge()
}

fn parse(v: &Value) -> stripflutter::model::Model {
    analysis::parse(v).unwrap_or_else(|e| panic!("{e}")).0
}

#[test]
fn stayed_bridge_from_json_has_the_structure_tests_modes() {
    let m = analysis::modes(&parse(&bridge())).unwrap();
    // The same bridge as tests/structure_bridge.rs builds by hand: antisymmetric heave 1 at
    // 0.2339 Hz, the towers' sway across at 0.5446 Hz (regression values of that test's run).
    let first = &m.modes[0];
    assert_eq!(first.shape, "antisymmetric heave 1");
    assert!((first.frequency_hz - 0.2339).abs() < 5e-5, "{}", first.frequency_hz);
    let tower = m.modes.iter().find(|x| x.kind == ModeKind::Tower).unwrap();
    assert!((tower.frequency_hz - 0.5446).abs() < 5e-5, "{}", tower.frequency_hz);
    // Every mode has its legs' shapes: two legs, base to top.
    assert_eq!(m.legs.len(), m.modes.len());
    assert_eq!(m.legs[0].legs.len(), 2);
    let leg = &m.legs[tower.number - 1].legs[0];
    assert_eq!(leg.z.first().copied(), Some(-30.0));
    assert!(leg.u[0].abs() < 1e-12 && leg.u.last().unwrap().abs() > 1e-6);
    assert!(m.unknowns > 4 * 3 * 27, "deck and legs: {}", m.unknowns);
}

#[test]
fn stayed_bridge_flutter_runs_on_the_bridge_modes() {
    let model = parse(&bridge());
    let r = analysis::run(&model, &mut |_| true).unwrap();
    // Multi-mode on the heave and torsion modes below the first torsion (default choice).
    assert!(r.flutter.branches.len() >= 2);
    let torsion = r.modes.iter().find(|m| m.kind == ModeKind::Torsion).unwrap();
    assert!(r.flutter.branches.iter().any(|b| b.mode == torsion.number));
    // At the first speed every branch is damped (zeta = 0.02 Rayleigh at heave 1 and torsion 1).
    for b in &r.flutter.branches {
        assert!(b.log_decrement[0].unwrap() > 0.0, "mode {} {}", b.mode, b.shape);
    }
}

#[test]
fn bad_bridges_are_named_by_field() {
    let mut v = bridge();
    v["towers"][0]["legs"] = json!([0, 7]); // a leg node that does not exist
    v["towers"][0]["area"] = json!(-8.0); // a negative area
    v["cables"] = json!([
        {"tower": 0, "leg": 0, "height": 70.0, "at": 40.0, "node": 0, "area": 3.0e-3, "material": "strand"},
        {"tower": 0, "leg": 0, "height": 0.0, "at": 100.0, "node": 0, "area": 3.0e-3, "material": "strand"}
    ]);
    let mut outside = bridge();
    outside["towers"][0]["at"] = json!(230.0); // a tower outside the deck
    outside["stay_layouts"] = json!([]);
    let list = |v: &Value| match analysis::parse(v) {
        Err(stripflutter::Error::Invalid(list)) => list,
        other => panic!("accepted: {other:?}"),
    };
    let errors = list(&v);
    for e in &errors {
        println!("{e}");
    }
    let has = |errors: &[stripflutter::FieldError], field: &str, words: &str| errors.iter().any(|e| e.field == field && e.rule.contains(words));
    assert!(has(&errors, "towers[0].legs[1]", "no such section node"));
    assert!(has(&errors, "towers[0].area", "greater than 0"));
    assert!(has(&errors, "cables[0].height", "above the top"));
    assert!(has(&errors, "cables[1]", "zero length"));
    let errors = list(&outside);
    assert!(has(&errors, "towers[0].at", "must lie on the deck"), "{errors:?}");
    // A leg too massive to be a column (and whose E A would overflow).
    let mut huge = bridge();
    huge["towers"][0]["area"] = json!(1.0e300);
    assert!(has(&list(&huge), "towers[0].area", "a column is slender"));
    // Layout stays are named by their layout; a typo by its field.
    let mut far = bridge();
    far["stay_layouts"][0]["spacing"] = json!(40.0);
    assert!(has(&list(&far), "stay_layouts[0].spacing", "beyond the deck"));
    let mut typo = bridge();
    typo["towers"][0]["connection"] = json!(["u", "z"]);
    typo["stay_layouts"][0]["layout"] = json!("radial");
    let errors = list(&typo);
    assert!(has(&errors, "towers[0].connection[1]", "must be one of u, v, w"));
    assert!(has(&errors, "stay_layouts[0].layout", "must be one of fan, semi_fan, harp"));
    let mut full = bridge();
    full["analysis"] = json!({"method": "full_mode"});
    // Full-mode of a whole bridge runs (issue 22, tests/bridge_full_mode.rs): not refused.
    assert!(analysis::parse(&full).is_ok(), "{:?}", analysis::parse(&full).err());
}

// ------------------------------------------------------------------ what the page draws
// The wireframe's stays are exactly the stays the analysis builds (layouts expanded), anchored
// where the model says; the flutter mode carries the legs, held by the deck at the bearings.

/// [`bridge`] swept far enough (to 600 m/s) for its flat-plate flutter (about 453 m/s).
fn fluttering_bridge() -> Value {
    let mut v = bridge();
    v["wind_speed"] = json!({"from": 10.0, "to": 600.0, "step": 10.0});
    v
}

#[test]
fn kap_shui_mun_drawing_has_its_176_stays_and_four_towers() {
    let model = parse(&examples::example("kap-shui-mun").unwrap());
    let w = wireframe(&model).unwrap();
    // 2 towers x 2 sides x 2 legs x 22 stays (the count).
    assert_eq!(w.stays.len(), 176);
    assert_eq!(w.towers.len(), 4);
    let piers = w.towers.iter().filter(|t| t.pier).count();
    assert_eq!(piers, 2, "the back-span piers carry no stays");
    assert_eq!(w.length, 750.0);
    // Every stay runs from its tower's position on a leg's line to the deck, within the deck.
    for s in &w.stays {
        let t = &w.towers[s.tower];
        assert_eq!(s.from[1], t.at);
        assert_eq!(s.from[0], t.legs[s.leg].x);
        assert!(s.from[2] <= t.top && s.from[2] > t.base);
        assert!((0.0..=w.length).contains(&s.to[1]));
    }
    // Ends held at the bottom chord's two nodes.
    assert_eq!(w.supports.len(), 2);
    assert_eq!(w.supports[0].nodes, vec![2, 3]);
}

#[test]
fn semi_fan_stays_are_anchored_as_the_layout_says() {
    let model = parse(&fluttering_bridge());
    let w = wireframe(&model).unwrap();
    // 5 stays per leg and side, 2 legs, both sides.
    assert_eq!(w.stays.len(), 20);
    // Deck anchors at 100 -/+ (20 + 14 k); tower anchors from 60 down at 2 m, the outermost at the top.
    let mut ends: Vec<(f64, f64)> = w.stays.iter().filter(|s| s.leg == 0 && s.to[1] > 100.0).map(|s| (s.to[1], s.from[2])).collect();
    ends.sort_by(|a, b| a.0.total_cmp(&b.0));
    let expected: Vec<(f64, f64)> = (0..5).map(|k| (120.0 + 14.0 * k as f64, 60.0 - 2.0 * (4 - k) as f64)).collect();
    assert_eq!(ends, expected);
    // A flat plate: one outline edge to edge, modes sampled at mid-width.
    assert_eq!(w.outline, vec![[0, 2]]);
    assert_eq!(w.reference, [6.0, 0.0]);
}

#[test]
fn a_bad_tower_is_named_in_the_drawing() {
    let mut v = fluttering_bridge();
    v["towers"][0]["legs"] = json!([0, 7]);
    match analysis::parse(&v).and_then(|(m, _)| wireframe(&m)) {
        Err(stripflutter::Error::Invalid(list)) => assert!(list.iter().any(|e| e.field == "towers[0].legs[1]"), "{list:?}"),
        other => panic!("accepted: {other:?}"),
    }
}

/// The flutter mode carries the legs in its own scaling and phase: fixed at the base, moving at
/// the top, and held where the deck bears on them (the legs' w at deck level, tied to the deck,
/// is small against the deck's largest heave, as the deck's own heave at the tower is).
#[test]
fn flutter_mode_carries_the_legs() {
    let model = parse(&fluttering_bridge());
    let r = analysis::run(&model, &mut |_| true).unwrap();
    let fm = r.flutter.flutter_mode.expect("the plate bridge flutters below 600 m/s");
    assert_eq!(fm.legs.len(), 2);
    let norm = |c: &analysis::ComplexValue| c.re.hypot(c.im);
    let hmax = fm.heave_amplitude.iter().cloned().fold(0.0, f64::max);
    let k = fm.y.iter().position(|&y| (y - 100.0).abs() < 1e-9).unwrap();
    // At a bearing the deck hardly heaves: below 1 % of its largest heave, legs and deck alike.
    const HELD: f64 = 0.01;
    assert!(fm.heave_amplitude[k] < HELD * hmax, "deck at the tower {}", fm.heave_amplitude[k]);
    for leg in &fm.legs {
        for c in [&leg.u[0], &leg.v[0], &leg.w[0]] {
            assert!(norm(c) < 1e-12, "the base moves: {c:?}");
        }
        let top = leg.u.last().map(norm).unwrap() + leg.v.last().map(norm).unwrap();
        assert!(top > 1e-6 * hmax, "the top stands still: {top}");
        let j = leg.z.iter().position(|&z| z >= 0.0).unwrap();
        assert!(norm(&leg.w[j]) < HELD * hmax, "leg at deck level {:?}", leg.w[j]);
    }
}
