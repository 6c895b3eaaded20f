//! Multi-mode flutter of a single-cell steel box girder (a cross-section of plates with continuous
//! diaphragms, flat-plate derivatives on the top node at mid-width) against the two-degree-of-
//! freedom section with the box's own heave and torsion frequencies, mass and mass moment.
//!
//! Both modes are half sines along the span, so the strip model's two-mode projection is the
//! section model up to what the strips add: the longitudinal (warping and rotary) inertia of the
//! modes and the spline discretisation of the load.

use serde_json::{json, Value};
use stripflutter::analysis;
use stripflutter::structure::modal::ModeKind;

/// The bar; the strips' extra inertia (v motion) and the consistent load on 16 sections
/// differ from the section model by far less (0.04% here). The box is stiff in torsion
/// (f_t/f_h = 12), so it flutters near 197 m/s: a verification case, not a design wind.
const SECTION_TOLERANCE: f64 = 0.01;

fn box_girder() -> Value {
    let plate = |from: usize, to: usize, t: f64, n: usize| json!({"from": from, "to": to, "thickness": t, "material": "steel", "strips": n});
    json!({
        "deck": {
            "span": 400.0,
            "cross_section": {
                "nodes": [[0.0, 0.0], [15.0, 0.0], [30.0, 0.0], [30.0, -3.0], [0.0, -3.0]],
                "plates": [plate(0, 1, 0.020, 2), plate(1, 2, 0.020, 2), plate(2, 3, 0.016, 1), plate(3, 4, 0.020, 4), plate(4, 0, 0.016, 1)],
                "line_masses": [{"node": 0, "mass": 6000.0}, {"node": 2, "mass": 6000.0}, {"node": 1, "mass": 4000.0}]
            },
            "materials": {"steel": {"young_modulus": 2.1e11, "poisson_ratio": 0.3, "density": 7850.0}},
            "diaphragms": "continuous"
        },
        "mesh": {"sections": 16},
        "modes": 12,
        "air_density": 1.225,
        "derivatives": {"theodorsen": "jones"},
        "wind_speed": {"from": 10.0, "to": 600.0, "step": 10.0}
    })
}

#[test]
fn box_girder_flutter_matches_its_two_degree_of_freedom_section() {
    let (model, _) = analysis::parse(&box_girder()).unwrap_or_else(|e| panic!("{e}"));
    let setup = analysis::deck_setup(&model).unwrap();
    let heave = setup.modes.iter().find(|m| m.kind == ModeKind::Heave && m.symmetric == Some(true)).unwrap();
    let torsion = setup.modes.iter().find(|m| m.kind == ModeKind::Torsion).unwrap();
    let p = setup.deck.properties().unwrap();
    let width = setup.deck.width();
    let mut deck = box_girder();
    deck["analysis"] = json!({"method": "multi_mode", "modes": [heave.number, torsion.number]});
    let (deck_model, _) = analysis::parse(&deck).unwrap();
    let strips = analysis::run(&deck_model, &mut |_| true).unwrap();
    // The section: pitch axis at mid-width (the loaded node), the mass centre on it.
    let section = json!({
        "section": {"width": width, "mass": p.mass, "mass_moment": p.mass_moment,
                    "heave_frequency_hz": heave.frequency_hz, "torsion_frequency_hz": torsion.frequency_hz},
        "air_density": 1.225,
        "derivatives": {"theodorsen": "jones"},
        "wind_speed": {"from": 10.0, "to": 600.0, "step": 10.0}
    });
    let (section_model, _) = analysis::parse(&section).unwrap();
    let two = analysis::run(&section_model, &mut |_| true).unwrap();
    let (u, v) = (strips.flutter.critical_wind_speed.unwrap(), two.flutter.critical_wind_speed.unwrap());
    let (f, g) = (strips.flutter.critical_frequency_hz.unwrap(), two.flutter.critical_frequency_hz.unwrap());
    println!(
        "box: m {:.1} kg/m, I {:.4e} kg m2/m, f_h {:.5} Hz, f_t {:.5} Hz; strips {u:.3} m/s at {f:.5} Hz, section {v:.3} m/s at {g:.5} Hz",
        p.mass, p.mass_moment, heave.frequency_hz, torsion.frequency_hz
    );
    assert!((u / v - 1.0).abs() < SECTION_TOLERANCE, "{u} against {v}");
    assert!((f / g - 1.0).abs() < SECTION_TOLERANCE, "{f} against {g}");
}
