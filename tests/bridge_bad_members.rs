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
    let cases: [(Value, &str, &str); 7] = [
        (json!([{"to": -30.0, "inertia_across": 40.0}]), "towers[0].segments[0].to", "above the base"),
        // Below the highest top so far, not only the one before it.
        (json!([{"to": 10.0, "area": 9.0}, {"to": 5.0, "area": 9.0}, {"to": 7.0, "area": 9.0}]), "towers[0].segments[2].to", "above the segments below (10 m)"),
        (json!([{"to": 10.0}]), "towers[0].segments[0]", "sets no section"),
        (json!([{"to": 62.0, "inertia_across": 40.0}]), "towers[0].segments[0].to", "below the tower's top"),
        (json!([{"to": 10.0, "area": 9.0}, {"to": 5.0, "area": 9.0}]), "towers[0].segments[1].to", "above the segments below"),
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

/// Two segment tops either side of the deck level, each nearer it than 1e-3 of a leg section
/// (11.5 mm here) but farther apart than that: both are taken at the deck level, one double knot
/// there (before: a triple knot, a hinge, the tower's sway 44 % low on Kap Shui Mun). The 18 mm
/// segment between them has no section of its own, so the modes are those of one top at the
/// deck level, to round-off.
const SNAPPED_SAME: f64 = 1e-12;

#[test]
fn segment_tops_either_side_of_the_deck_level_make_one_double_knot() {
    let modes = |segments: Value| {
        let mut v = bridge();
        v["towers"][0]["segments"] = segments;
        analysis::modes(&analysis::parse(&v).unwrap_or_else(|e| panic!("{e}")).0).unwrap_or_else(|e| panic!("{e}")).modes
    };
    let one = modes(json!([{"to": 0.0, "inertia_across": 60.0}]));
    let two = modes(json!([{"to": -0.009, "inertia_across": 60.0}, {"to": 0.009, "inertia_across": 5.0}]));
    for (a, b) in one.iter().zip(&two) {
        assert!((b.frequency_hz / a.frequency_hz - 1.0).abs() < SNAPPED_SAME, "mode {}: {} against {} Hz", a.number, b.frequency_hz, a.frequency_hz);
    }
}

/// A leg whose top is within 1e-3 of a section of the deck level it bears (so the deck level is
/// no knot of its own) and a segment top just below: the top is not snapped to a deck level that
/// is no knot (before: "internal error: profile Cholesky"), and the model runs.
#[test]
fn a_segment_top_near_a_deck_level_that_is_no_knot_is_kept_where_it_is() {
    let mut v = bridge();
    v.as_object_mut().unwrap().remove("stay_layouts");
    // Base -30 m, 8 sections: 1e-3 of a section is 3.75 mm; the deck (z = 0) 3 mm below the top.
    v["towers"][0]["top"] = json!(0.003);
    v["towers"][0]["cross_beams"] = json!([{"height": -1.0, "area": 4.0, "inertia": 3.0}]);
    v["towers"][0]["segments"] = json!([{"to": -0.002, "inertia_across": 60.0}]);
    let model = analysis::parse(&v).unwrap_or_else(|e| panic!("{e}")).0;
    let modes = analysis::modes(&model).unwrap_or_else(|e| panic!("{e}")).modes;
    assert!(modes.iter().all(|m| m.frequency_hz.is_finite()));
}

#[test]
fn a_stepped_legs_sway_converges_at_the_splines_rate() {
    // A tower standing free of the deck (no bearing, no stays), its legs three times as stiff
    // below 10 m: its first sway, with 4 to 32 sections per leg against 64. The double knot at the
    // step keeps the spline space holding the exact solution's kink in curvature, so the error
    // falls as h^4 (Strang & Fix, as for the uniform column in tests/structure_column.rs): at
    // least 12 times per halving (measured 1.4e-4, 1.1e-5, 2.7e-7, 1.7e-8). With a single knot
    // there it falls only about twice per halving (measured 1.7e-2, 7.7e-3, 4.0e-3, 1.3e-3).
    let sway = |sections: usize| {
        let mut v = bridge();
        v.as_object_mut().unwrap().remove("stay_layouts");
        v["towers"][0]["connection"] = json!([]);
        v["towers"][0]["sections"] = json!(sections);
        v["towers"][0]["segments"] = json!([{"to": 10.0, "inertia_across": 60.0, "inertia_along": 36.0}]);
        let modes = analysis::modes(&analysis::parse(&v).unwrap_or_else(|e| panic!("{e}")).0).unwrap_or_else(|e| panic!("{e}")).modes;
        modes.iter().find(|m| m.kind == stripflutter::structure::modal::ModeKind::Tower).expect("a tower mode").frequency_hz
    };
    let reference = sway(64);
    let errors: Vec<f64> = [4, 8, 16, 32].iter().map(|&s| (sway(s) / reference - 1.0).abs()).collect();
    println!("errors against 64 sections: {errors:?}");
    for w in errors.windows(2) {
        assert!(w[1] < w[0] / 12.0, "{errors:?}");
    }
}
