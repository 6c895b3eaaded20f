//! Computed values or errors instead of substitutes in the cross-section's properties, the mode
//! classification and the reference axis (issue 21). Before, walls all on one line gave the shear
//! centre at the centroid (a failed 2x2 solve read as a zero shift), a failed warping solve a zero warping
//! function, a singular rigid fit a zero inverse, and a `loaded_line` beyond the section the
//! default axis.
//!
//! Walls on one line: the shear centre's two coordinates solve `A s = r` with
//! `A ~ [[I_xz, -I_l], [I_v, -I_xz]]` of the walls' lines, `det A = I_v I_l - I_xz^2 = 0`, so
//! thin-walled theory leaves it undetermined along the line (the walls' lines carry no shear
//! across it); the plates' own bending, `b t^3/12` each at one curvature, does, so the shear
//! centre is the `b t^3`-weighted mean of their mid-points (tests/deck_cross_section.rs runs a
//! flat plate written as a cross-section).
//!
//! Not reachable from a model the validation accepts, so not built here: a warping system that
//! cannot be factored (the section in more than one piece, which `deck.cross_section.plates`
//! refuses: checked below) and a singular rigid fit (every nodal line at the shear centre).

use serde_json::{json, Value};
use stripflutter::analysis;
use stripflutter::model::examples;
use stripflutter::structure::assembly::DeckModel;

/// The box-girder preset with its cross-section replaced by `nodes` joined in a chain of plates.
fn chain(nodes: Value) -> Value {
    let mut v = examples::example("box-girder").unwrap();
    let count = nodes.as_array().unwrap().len();
    let plates: Vec<Value> =
        (0..count - 1).map(|i| json!({"from": i, "to": i + 1, "material": "steel", "strips": 2, "thickness": 0.02})).collect();
    v["deck"]["cross_section"] = json!({"nodes": nodes, "plates": plates});
    v["wind_speed"] = json!({"from": 2.0, "to": 6.0, "step": 2.0});
    v
}

/// Walls on one line: the shear centre at the `b t^3`-weighted mean of the plates' mid-points.
/// Plates 0-10 m (t = 0.02 m, mid-point 5 m) and 10-30 m (t = 0.04 m, mid-point 20 m):
/// `x_s = (10 0.02^3 5 + 20 0.04^3 20) / (10 0.02^3 + 20 0.04^3) = 19.1176... m`, not the
/// centroid `(0.2 5 + 0.8 20) / 1.0 = 17 m` the old zero shift gave; with a warning.
#[test]
fn walls_on_one_line_have_their_shear_centre_where_the_plates_bend() {
    let expected = (10.0 * 0.02f64.powi(3) * 5.0 + 20.0 * 0.04f64.powi(3) * 20.0) / (10.0 * 0.02f64.powi(3) + 20.0 * 0.04f64.powi(3));
    for (angle, name) in [(0.0f64, "horizontal"), (0.3, "inclined")] {
        let (c, s) = (angle.cos(), angle.sin());
        let at = |x: f64| json!([x * c, x * s]);
        let mut v = chain(json!([at(0.0), at(10.0), at(30.0)]));
        v["deck"]["cross_section"]["plates"][1]["thickness"] = json!(0.04);
        let (model, _) = analysis::parse(&v).expect("a valid model");
        let r = analysis::run(&model, &mut |_| true).unwrap();
        let centre = r.section_properties.unwrap().shear_centre;
        println!("{name}: shear centre {centre:?}, expected {expected} along the line");
        assert!((centre[0] - expected * c).abs() < 1e-9 && (centre[1] - expected * s).abs() < 1e-9, "{name}: {centre:?}");
        assert!(r.warnings.iter().any(|w| w.starts_with("deck.cross_section: all walls lie on one line")), "{:?}", r.warnings);
    }
    // With one wall off the line the thin-walled shear centre stands, without the warning.
    let (model, _) = analysis::parse(&chain(json!([[0.0, 0.0], [15.0, 0.0], [30.0, 0.0], [30.0, -3.0]]))).unwrap();
    let r = analysis::run(&model, &mut |_| true).unwrap();
    assert!(!r.warnings.iter().any(|w| w.contains("all walls lie on one line")), "{:?}", r.warnings);
}

#[test]
fn a_section_in_two_pieces_is_refused_before_its_warping_is_solved() {
    let mut v = chain(json!([[0.0, 0.0], [30.0, 0.0]]));
    v["deck"]["cross_section"]["nodes"] = json!([[0.0, 0.0], [30.0, 0.0], [0.0, -3.0], [30.0, -3.0]]);
    v["deck"]["cross_section"]["plates"] = json!([
        {"from": 0, "to": 1, "material": "steel", "strips": 2, "thickness": 0.02},
        {"from": 2, "to": 3, "material": "steel", "strips": 2, "thickness": 0.02}
    ]);
    let e = analysis::parse(&v).unwrap_err().to_string();
    assert!(e.contains("deck.cross_section.plates") && e.contains("more than one piece"), "{e}");
}

/// A `loaded_line` beyond the nodal lines (a model built in Rust, past the validation) is an
/// error naming it, for a flat deck and for a cross-section; before, the default axis.
#[test]
fn a_loaded_line_beyond_the_section_is_an_error() {
    for (name, line) in [("seed-plate", 999), ("box-girder", 99)] {
        let (mut model, _) = analysis::parse(&examples::example(name).unwrap()).unwrap();
        let deck = DeckModel::build(model.deck.as_ref().unwrap(), &model.mesh, &model.supports).unwrap();
        assert!(analysis::section_kinematics(&model, &deck).is_ok());
        model.loaded_line = Some(line);
        let e = analysis::section_kinematics(&model, &deck).unwrap_err().to_string();
        assert!(e.starts_with(&format!("loaded_line = {line}: must name a nodal line")), "{name}: {e}");
    }
}
