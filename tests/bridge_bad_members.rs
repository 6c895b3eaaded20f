//! Bridge members a user can write that the checks got wrong: each problem named by its JSON path
//! and reason, never an internal error, a hang or a message about something else.

mod common;

use serde_json::{json, Value};
use stripflutter::analysis;

use common::{has, refused as errors, stayed_bridge as bridge};

#[test]
fn zero_length_of_a_stay_is_judged_on_its_own_size() {
    // A very deep tower base does not make a 60 m stay "of zero length".
    let mut v = bridge();
    v["towers"][0]["base"] = json!(-1e12);
    v["towers"][0]["connection"] = json!([]);
    match analysis::parse(&v) {
        Err(stripflutter::Error::Invalid(list)) => {
            assert!(!list.iter().any(|e| e.rule.contains("zero length")), "{list:?}");
        }
        Err(e) => panic!("{e}"),
        Ok(_) => {}
    }
    // A stay whose anchors coincide is still refused.
    let mut v = bridge();
    v["cables"] = json!([{"tower": 0, "leg": 0, "height": 0.0, "at": 100.0, "node": 0, "area": 3.0e-3, "material": "strand"}]);
    assert!(has(&errors(&v), "cables[0]", "zero length"));
}

#[test]
fn two_towers_at_the_same_place_are_named() {
    // A copied tower (same position, same nodes): two legs in one place, not a message about modes.
    let mut v = bridge();
    let copy = v["towers"][0].clone();
    v["towers"].as_array_mut().unwrap().push(copy);
    let list = errors(&v);
    assert!(has(&list, "towers[1].legs[0]", "towers[0].legs[0]"), "{list:?}");
    assert!(has(&list, "towers[1].legs[1]", "towers[0].legs[1]"), "{list:?}");
    // Two single-leg towers at one position on different nodes are two pylons: accepted.
    let mut v = bridge();
    v["stay_layouts"] = json!([]);
    v["towers"][0]["legs"] = json!([0]);
    v["towers"][0]["cross_beams"] = json!([]);
    let mut other = v["towers"][0].clone();
    other["legs"] = json!([2]);
    v["towers"].as_array_mut().unwrap().push(other);
    let model = analysis::parse(&v).unwrap_or_else(|e| panic!("{e}")).0;
    analysis::modes(&model).unwrap_or_else(|e| panic!("{e}"));
}

/// A leg's deck level moved by 1e-6 m of a 92 m leg moves its frequencies by O(1e-8); 1e-5 leaves
/// room and still catches a wrong tie.
const NEARBY_TOL: f64 = 1e-5;

#[test]
fn leg_meeting_the_deck_a_hair_below_its_top_or_above_its_base() {
    let modes = |v: &Value| {
        let model = analysis::parse(v).unwrap_or_else(|e| panic!("{e}")).0;
        analysis::modes(&model).unwrap_or_else(|e| panic!("{e}")).modes
    };
    // A pier whose top is 1e-6 m above the deck bears it as one whose top is at the deck.
    let pier = |top: f64| {
        let mut v = bridge();
        v["stay_layouts"] = json!([]);
        v["towers"][0]["top"] = json!(top);
        v["towers"][0]["cross_beams"] = json!([]);
        modes(&v)
    };
    let (hair, level) = (pier(1e-6), pier(0.0));
    for (a, b) in hair.iter().zip(&level).take(8) {
        assert!((a.frequency_hz / b.frequency_hz - 1.0).abs() < NEARBY_TOL, "{}: {} vs {}", a.shape, a.frequency_hz, b.frequency_hz);
    }
    // A leg clamped a hair below the deck would bear it as a support: refused by field.
    let mut v = bridge();
    v["towers"][0]["base"] = json!(-1e-6);
    assert!(has(&errors(&v), "towers[0].legs[0]", "base"));
}

#[test]
fn members_far_stiffer_than_the_deck_are_named() {
    // Each of these ended in "internal error: profile Cholesky: matrix not positive definite" or
    // a stalled modal iteration (a stay of 1e12 m2: 12 s, then "Krylov basis stuck").
    let cases: [(&str, Value, &str); 5] = [
        ("/towers/0/area", json!(1e20), "towers[0].area"),
        ("/towers/0/inertia_along", json!(1e100), "towers[0].inertia_along"),
        ("/towers/0/cross_beams/0/inertia", json!(1e300), "towers[0].cross_beams[0].inertia"),
        ("/stay_layouts/0/area", json!(1e12), "stay_layouts[0].stays[0].area"),
        ("/deck/materials/concrete/young_modulus", json!(1e300), "towers[0].area"),
    ];
    for (pointer, value, field) in cases {
        let mut v = bridge();
        *v.pointer_mut(pointer).unwrap() = value;
        let list = errors(&v);
        assert!(has(&list, field, "times the deck's"), "{pointer}: {list:?}");
    }
    // The bridge itself passes (its stays are 2e-3 of the deck's E A, its legs 4 times it).
    let model = analysis::parse(&bridge()).unwrap_or_else(|e| panic!("{e}")).0;
    analysis::modes(&model).unwrap_or_else(|e| panic!("{e}"));
}

#[test]
fn count_below_zero_says_the_least_the_field_takes() {
    // "count": -1 said "at least 0", and then 0 said "at least 1": say 1 at once.
    for (pointer, field) in [("/stay_layouts/0/count", "stay_layouts[0].count"), ("/towers/0/sections", "towers[0].sections")] {
        for bad in [json!(-1), json!(2.5)] {
            let mut v = bridge();
            *v.pointer_mut(pointer).unwrap() = bad;
            let list = match analysis::parse(&v) {
                Err(stripflutter::Error::Invalid(list)) => list,
                other => panic!("accepted: {other:?}"),
            };
            assert!(has(&list, field, "whole number, at least 1"), "{list:?}");
        }
    }
    // A field that takes 0 still says 0.
    let mut v = bridge();
    v["cables"] = json!([{"tower": -1, "leg": 0, "height": 60.0, "at": 40.0, "node": 0, "area": 3.0e-3, "material": "strand"}]);
    let list = match analysis::parse(&v) {
        Err(stripflutter::Error::Invalid(list)) => list,
        other => panic!("accepted: {other:?}"),
    };
    assert!(has(&list, "cables[0].tower", "whole number, at least 0"), "{list:?}");
}

#[test]
fn stay_layout_of_a_hundred_million_stays_is_refused_before_it_is_generated() {
    // Within the deck (spacing 1e-7 m) nothing stopped it: 4e8 stays to generate and assemble.
    let mut v = bridge();
    v["stay_layouts"][0]["count"] = json!(100_000_000u64);
    v["stay_layouts"][0]["spacing"] = json!(1e-7);
    v["stay_layouts"][0]["tower_spacing"] = json!(1e-7);
    let list = match analysis::parse(&v) {
        Err(stripflutter::Error::Invalid(list)) => list,
        other => panic!("accepted: {other:?}"),
    };
    assert!(has(&list, "stay_layouts[0].count", "at most 10000 stays"), "{list:?}");
    // Layouts each within the limit, together above it: named on the whole.
    let mut v = bridge();
    let layout = v["stay_layouts"][0].clone();
    let mut many = layout.clone();
    many["count"] = json!(2000);
    many["spacing"] = json!(0.01);
    many["tower_spacing"] = json!(0.01);
    v["stay_layouts"] = json!([many.clone(), many.clone()]);
    let list = match analysis::parse(&v) {
        Err(stripflutter::Error::Invalid(list)) => list,
        other => panic!("accepted: {other:?}"),
    };
    assert!(has(&list, "cables", "at most 10000 stays"), "{list:?}");
}

#[test]
fn leg_segments_out_of_place_are_named() {
    // The tower runs from -30 to 62 m with 8 sections (11.5 m): a segment's top must lie above
    // the base, above the segment below and below the top, each by more than 1e-3 of that.
    let cases: [(Value, &str, &str); 5] = [
        (json!([{"to": -30.0, "inertia_across": 40.0}]), "towers[0].segments[0].to", "above the base"),
        (json!([{"to": 62.0, "inertia_across": 40.0}]), "towers[0].segments[0].to", "below the tower's top"),
        (json!([{"to": 10.0}, {"to": 5.0}]), "towers[0].segments[1].to", "above the segment below"),
        (json!([{"to": 10.0, "area": -1.0}]), "towers[0].segments[0].area", "greater than 0"),
        (json!([{"to": 10.0, "inertia_across": 1e300}]), "towers[0].segments[0].inertia_across", "for a leg 92 m high"),
    ];
    for (segments, field, words) in cases {
        let mut v = bridge();
        v["towers"][0]["segments"] = segments.clone();
        let list = errors(&v);
        assert!(has(&list, field, words), "{segments}: {list:?}");
    }
    // Not a list, a misspelt field, a missing top: named by path before the typed check.
    for (segments, field) in [(json!({"to": 1.0}), "towers[0].segments"), (json!([{"to": 1.0, "inertia": 3.0}]), "towers[0].segments[0].inertia"), (json!([{"area": 3.0}]), "towers[0].segments[0].to")] {
        let mut v = bridge();
        v["towers"][0]["segments"] = segments.clone();
        match analysis::parse(&v) {
            Err(stripflutter::Error::Invalid(list)) => assert!(list.iter().any(|e| e.field == field), "{segments}: {list:?}"),
            other => panic!("{segments} accepted: {other:?}"),
        }
    }
}

/// A segment with the leg's own section only moves the legs' knots (its top a double knot, the
/// sections shared out again): the frequencies are the same to the discretisation error of 8
/// sections on the legs (measured: 3.9e-4).
const SAME_SECTION_SPLIT: f64 = 1e-3;

#[test]
fn a_leg_segment_of_the_legs_own_section_changes_nothing_but_the_knots() {
    let plain = analysis::parse(&bridge()).unwrap().0;
    let mut v = bridge();
    v["towers"][0]["segments"] = json!([{"to": 10.0, "area": 8.0, "inertia_along": 12.0, "inertia_across": 20.0}]);
    let split = analysis::parse(&v).unwrap().0;
    let (a, b) = (analysis::modes(&plain).unwrap().modes, analysis::modes(&split).unwrap().modes);
    let worst = a.iter().zip(&b).map(|(x, y)| (y.frequency_hz / x.frequency_hz - 1.0).abs()).fold(0.0, f64::max);
    println!("largest change {worst:.2e}");
    assert!(worst < SAME_SECTION_SPLIT, "largest change {worst}");
    // A real change of section moves them: the legs twice as stiff across below 10 m.
    v["towers"][0]["segments"][0]["inertia_across"] = json!(40.0);
    let stiffer = analysis::modes(&analysis::parse(&v).unwrap().0).unwrap().modes;
    let moved = a.iter().zip(&stiffer).map(|(x, y)| (y.frequency_hz / x.frequency_hz - 1.0).abs()).fold(0.0, f64::max);
    assert!(moved > 100.0 * SAME_SECTION_SPLIT, "largest change {moved}");
}
