//! A deck given by its beam properties (`deck.beam`) behaves as that beam.
//!
//! Simply supported, the built box reproduces the closed forms of the beam it was asked to be:
//!
//! - Euler-Bernoulli bending, vertical and lateral: `f_n = (n^2 pi / (2 L^2)) sqrt(E I / m)`
//!   (e.g. Clough & Penzien, *Dynamics of Structures*, Sec. 18-3; Blevins, *Formulas for Natural
//!   Frequency and Mode Shape*, Table 8-1, pinned-pinned);
//! - Saint-Venant torsion: `f_n = (n / (2 L)) sqrt(G J / I_m)` (Blevins, Table 8-19, the torsion
//!   of a shaft with both ends held against twist; warping ignored).
//!
//! The built walls are real walls: the webs' shear deformation lowers bending frequencies by
//! about `(n pi / L)^2 E I / (G A_s)` (Timoshenko; measured -0.53 % on antisymmetric heave 1,
//! -0.81 % on lateral 1, whose shear the soft bottom flange shares) and the box's warping
//! stiffness raises torsion by about `(n pi / L)^2 E I_w / (2 G J)` (+0.97 % on torsion 2); at
//! L = 600 m both stay below
//! [`BEAM_THEORY`].
//!
//! And a property no box of the tool reaches is refused with its field and the reason.

use serde_json::{json, Value};
use stripflutter::analysis;
use stripflutter::error::{Error, FieldError};

/// Relative agreement with the closed forms: the 2 %; what the built walls add beyond
/// beam theory (shear deformation, warping; measured at most 0.97 %, torsion 2) stays inside it.
const BEAM_THEORY: f64 = 0.02;
/// The section properties of the built box (computed from its strips by the section
/// properties, not by the builder's own equations) against those asked for: the builder's
/// bisection and fixed points converge to 1e-12, a few rounding steps more.
const BUILT_PROPERTIES: f64 = 1e-9;

const SPAN: f64 = 600.0;
const E: f64 = 2.1e11;
const NU: f64 = 0.3;
const MASS: f64 = 20_000.0;
const MASS_MOMENT: f64 = 2.0e6;
const I_VERTICAL: f64 = 2.0;
const I_LATERAL: f64 = 40.0;
const J: f64 = 4.0;

/// The example deck, 600 m long, simply supported.
fn beam_deck() -> Value {
    json!({
        "deck": {"span": SPAN, "width": 30.0,
                 "materials": {"steel": {"young_modulus": E, "poisson_ratio": NU, "density": 7850.0}},
                 "beam": {"material": "steel", "mass": MASS, "mass_moment": MASS_MOMENT,
                          "inertia_vertical": I_VERTICAL, "inertia_lateral": I_LATERAL, "torsion_constant": J}},
        "mesh": {"sections": 40},
        "supports": {"start": "simply_supported", "end": "simply_supported"},
        "modes": 12
    })
}

fn bending_hz(n: f64, inertia: f64) -> f64 {
    n * n * std::f64::consts::PI / (2.0 * SPAN * SPAN) * (E * inertia / MASS).sqrt()
}

fn torsion_hz(n: f64) -> f64 {
    let g = E / (2.0 * (1.0 + NU));
    n / (2.0 * SPAN) * (g * J / MASS_MOMENT).sqrt()
}

#[test]
fn a_simply_supported_beam_deck_has_the_beams_frequencies() {
    let (model, _) = analysis::parse(&beam_deck()).unwrap_or_else(|e| panic!("{e}"));
    let r = analysis::modes(&model).unwrap();
    let find = |shape: &str| r.modes.iter().find(|m| m.shape == shape).unwrap_or_else(|| panic!("no {shape} in {:?}", r.modes.iter().map(|m| &m.shape).collect::<Vec<_>>())).frequency_hz;
    for (shape, exact) in [
        ("symmetric heave 1", bending_hz(1.0, I_VERTICAL)),
        ("antisymmetric heave 1", bending_hz(2.0, I_VERTICAL)),
        ("symmetric lateral 1", bending_hz(1.0, I_LATERAL)),
        ("torsion 1", torsion_hz(1.0)),
        ("torsion 2", torsion_hz(2.0)),
    ] {
        let f = find(shape);
        println!("{shape}: {f:.6} Hz, closed form {exact:.6} Hz ({:+.2} %)", 100.0 * (f / exact - 1.0));
        assert!((f / exact - 1.0).abs() < BEAM_THEORY, "{shape}: {f} Hz against {exact} Hz");
    }
    // The built section as the strips give it: the mass, mass moment and both inertias asked for.
    let p = r.section_properties.expect("a built section has its properties");
    for (name, built, asked) in [
        ("mass", p.mass, MASS),
        ("mass moment", p.mass_moment, MASS_MOMENT),
        ("I vertical", p.second_moment_vertical, I_VERTICAL),
        ("I lateral", p.second_moment_lateral, I_LATERAL),
    ] {
        assert!((built / asked - 1.0).abs() < BUILT_PROPERTIES, "{name}: built {built}, asked {asked}");
    }
}

fn refused(v: &Value) -> Vec<FieldError> {
    match analysis::parse(v) {
        Err(Error::Invalid(list)) => list,
        Err(e) => panic!("not an input error: {e}"),
        Ok(_) => panic!("accepted"),
    }
}

/// A torsion constant above the closed box that carries the two inertias, and a mass moment
/// below what its walls carry, are named with the reachable bound.
#[test]
fn unreachable_beam_properties_are_named() {
    let mut v = beam_deck();
    v["deck"]["beam"]["torsion_constant"] = json!(500.0);
    v["deck"]["beam"]["mass_moment"] = json!(1.0e3);
    let list = refused(&v);
    assert!(list.iter().any(|e| e.field == "deck.beam.torsion_constant" && e.rule.contains("must lie in") && e.rule.contains("never raises it")), "{list:?}");
    // One round: the mass moment is checked only once J is reachable, so give a sound J.
    v["deck"]["beam"]["torsion_constant"] = json!(J);
    let list = refused(&v);
    assert!(list.iter().any(|e| e.field == "deck.beam.mass_moment" && e.rule.contains("must be at least")), "{list:?}");
    // A segment keeps the deck's depth: an inertia_vertical above equal flanges' at that depth.
    let mut v = beam_deck();
    v["deck"]["segments"] = json!([{"from": 0.0, "to": 100.0,
        "beam": {"material": "steel", "mass": MASS, "mass_moment": MASS_MOMENT, "inertia_vertical": 50.0, "inertia_lateral": I_LATERAL, "torsion_constant": J}}]);
    let list = refused(&v);
    assert!(list.iter().any(|e| e.field == "deck.segments[0].beam.inertia_vertical" && e.rule.contains("keeps the deck's depth")), "{list:?}");
    // The shape: a beam beside a cross-section, a plate field on a beam deck, a missing width.
    let mut v = beam_deck();
    v["deck"]["thickness"] = json!(0.3);
    v["deck"].as_object_mut().unwrap().remove("width");
    let list = refused(&v);
    assert!(list.iter().any(|e| e.field == "deck.thickness" && e.rule.contains("flat plate")), "{list:?}");
    assert!(list.iter().any(|e| e.field == "deck.width"), "{list:?}");
}

/// Near the soft wall's G_s = 0 the box opens and warping, not G J, carries its torsion
/// (measured before the refusal: J = 0.1 m4 gave torsion 1 at -7 %, 0.01 at +33 %, 0.001 at
/// +223 % of Saint-Venant's). The built box's Vlasov warping constant here is about 163 m6, so
/// `(pi/L)^2 E Gamma / (G J) = 0.116` at J = 0.1 m4 (beyond 0.0404, 2 % on the frequency): refused
/// with the least J this span accepts.
#[test]
fn a_nearly_open_box_is_refused() {
    for j in [0.1, 0.001] {
        let mut v = beam_deck();
        v["deck"]["beam"]["torsion_constant"] = json!(j);
        let list = refused(&v);
        assert!(list.iter().any(|e| e.field == "deck.beam.torsion_constant" && e.rule.contains("must be at least") && e.rule.contains("warping")), "{list:?}");
    }
    // J = 4 m4 (the closed-form test's) is accepted.
    analysis::parse(&beam_deck()).unwrap_or_else(|e| panic!("{e}"));
}
