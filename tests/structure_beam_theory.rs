//! Strip frequencies against beam and plate theory (`tests/common/closed_form.rs`, with sources): simply
//! supported heave between the beam and the cylindrical-bending values, approaching the beam as the
//! deck narrows; torsion against Vlasov's torsion with warping; clamped-clamped heave against the
//! clamped beam.

#[path = "common/closed_form.rs"]
mod closed_form;

use closed_form::{clamped_beam_hz, simply_supported_beam_hz, torsion_hz, DeckProperties};
use stripflutter::structure::assembly::DeckModel;
use stripflutter::structure::modal::{natural_modes, Mode};
use stripflutter::model::{Deck, Mesh, NamedSupport, Support, Supports};

/// The strip solution is an upper bound converging like h^4; with 16 sections the first heave is
/// within ~1e-5 of converged, so it may exceed the cylindrical bound only by that much.
const DISCRETISATION: f64 = 1e-4;
/// Vlasov's formula ignores the distortion of the cross-section and Poisson coupling of the warping
/// term (E against E/(1 - nu^2)); for decks with L/B >= 5 these stay well below 1%.
const TORSION_TOLERANCE: f64 = 0.01;
/// A narrow clamped deck (B/L = 1/60) is a beam up to the Poisson effect of the clamped ends,
/// a fraction of (1/sqrt(1 - nu^2) - 1) = 1.4% for nu = 1/6.
const CLAMPED_TOLERANCE: f64 = 0.005;

fn deck(span: f64, width: f64, thickness: f64) -> Deck {
    Deck { span, width, thickness, young_modulus: 3.5e10, poisson_ratio: 1.0 / 6.0, density: 2500.0, ..Deck::default() }
}

fn modes(deck: &Deck, support: NamedSupport, strips: usize, sections: usize) -> Vec<Mode> {
    let mesh = Mesh { strips, sections, nodal_lines: None, knots: None, per_span: None };
    let supports = Supports::ends(Support::Named(support), Support::Named(support));
    natural_modes(&DeckModel::build(deck, &mesh, &supports).unwrap(), 12).unwrap()
}

fn find<'a>(modes: &'a [Mode], shape: &str) -> &'a Mode {
    modes
        .iter()
        .find(|m| m.shape == shape)
        .unwrap_or_else(|| panic!("no {shape} in {:?}", modes.iter().map(|m| &m.shape).collect::<Vec<_>>()))
}

/// Position of the first heave between the beam (0) and cylindrical bending (1) values.
fn heave_position(d: &Deck) -> f64 {
    let p = DeckProperties::of(d);
    let beam = simply_supported_beam_hz(1, d.span, p.beam_rigidity, p.mass);
    let plate = simply_supported_beam_hz(1, d.span, p.plate_rigidity, p.mass);
    let f = find(&modes(d, NamedSupport::SimplySupported, 4, 16), "symmetric heave 1").frequency_hz;
    println!("L {} B {} t {}: heave {f:.6} beam {beam:.6} plate {plate:.6}", d.span, d.width, d.thickness);
    assert!(f >= beam && f <= plate * (1.0 + DISCRETISATION), "{f} outside [{beam}, {plate}]");
    (f - beam) / (plate - beam)
}

#[test]
fn heave_lies_between_beam_and_cylindrical_bending() {
    for d in [deck(300.0, 40.0, 1.0), deck(120.0, 12.0, 0.4), deck(500.0, 30.0, 2.0)] {
        heave_position(&d);
    }
}

#[test]
fn heave_approaches_the_beam_as_the_deck_narrows() {
    let positions: Vec<f64> = [80.0, 40.0, 20.0, 10.0].iter().map(|&b| heave_position(&deck(300.0, b, 1.0))).collect();
    println!("positions {positions:?}");
    assert!(positions.windows(2).all(|p| p[1] < p[0]), "{positions:?}");
}

#[test]
fn torsion_matches_vlasov_with_warping() {
    for d in [deck(300.0, 40.0, 1.0), deck(120.0, 12.0, 0.4), deck(500.0, 30.0, 2.0)] {
        let p = DeckProperties::of(&d);
        let exact = torsion_hz(1, d.span, p.torsion_rigidity, p.warping_rigidity, p.mass_moment);
        let f = find(&modes(&d, NamedSupport::SimplySupported, 4, 16), "torsion 1").frequency_hz;
        println!("L {} B {} t {}: torsion {f:.6} vlasov {exact:.6}", d.span, d.width, d.thickness);
        assert!((f - exact).abs() < TORSION_TOLERANCE * exact, "{f} vs {exact}");
    }
}

#[test]
fn clamped_heave_matches_the_clamped_beam() {
    for d in [deck(300.0, 5.0, 1.0), deck(300.0, 40.0, 1.0)] {
        let p = DeckProperties::of(&d);
        let beam = clamped_beam_hz(1, d.span, p.beam_rigidity, p.mass);
        let plate = clamped_beam_hz(1, d.span, p.plate_rigidity, p.mass);
        let f = find(&modes(&d, NamedSupport::Clamped, 4, 16), "symmetric heave 1").frequency_hz;
        println!("clamped L {} B {}: heave {f:.6} beam {beam:.6} plate {plate:.6}", d.span, d.width);
        assert!(f >= beam && f <= plate * (1.0 + DISCRETISATION));
    }
    let d = deck(300.0, 5.0, 1.0);
    let p = DeckProperties::of(&d);
    let beam = clamped_beam_hz(1, d.span, p.beam_rigidity, p.mass);
    let f = find(&modes(&d, NamedSupport::Clamped, 4, 16), "symmetric heave 1").frequency_hz;
    assert!((f - beam).abs() < CLAMPED_TOLERANCE * beam);
}

/// The oracles themselves against published values (roots to 10 digits from Blevins, Table 8-1;
/// the paper plate's beam values of notes Sec. 8) and against each other.
mod closed_form_checks {
    use super::closed_form::*;
    use stripflutter::structure::deck::Deck;

    /// Published roots are given to 10 digits.
    const ROOT_TOL: f64 = 1e-9;
    /// Notes Sec. 8 quotes four significant digits.
    const NOTES_TOL: f64 = 5e-4;

    #[test]
    fn stepped_beam_of_equal_pieces_is_the_uniform_beam() {
        let piece = |length| BeamPiece { length, rigidity: 1.3e10, mass: 6280.0 };
        let f = stepped_beam_hz(&[piece(40.0), piece(25.0), piece(35.0)], 4);
        for (n, &fn_) in f.iter().enumerate() {
            let exact = simply_supported_beam_hz(n + 1, 100.0, 1.3e10, 6280.0);
            assert!((fn_ / exact - 1.0).abs() < ROOT_TOL, "mode {} {fn_} against {exact}", n + 1);
        }
        // Mirrored pieces give the same beam.
        let stepped = [BeamPiece { length: 40.0, rigidity: 2.0e9, mass: 2000.0 }, piece(60.0)];
        let mirrored = [piece(60.0), stepped[0]];
        for (a, b) in stepped_beam_hz(&stepped, 3).iter().zip(stepped_beam_hz(&mirrored, 3)) {
            assert!((a / b - 1.0).abs() < ROOT_TOL, "{a} against {b}");
        }
    }

    #[test]
    fn clamped_roots() {
        assert!((clamped_beam_root(1) - 4.730_040_745).abs() < ROOT_TOL);
        assert!((clamped_beam_root(2) - 7.853_204_624).abs() < ROOT_TOL);
        assert!((clamped_beam_root(3) - 10.995_607_838).abs() < ROOT_TOL);
    }

    #[test]
    fn paper_plate_beam_values() {
        let deck = Deck {
            span: 300.0,
            width: 40.0,
            thickness: 1.0,
            young_modulus: 3.5e10,
            poisson_ratio: 1.0 / 6.0,
            density: 2500.0,
            ..Deck::default()
        };
        let p = DeckProperties::of(&deck);
        let heave = simply_supported_beam_hz(1, 300.0, p.beam_rigidity, p.mass);
        // Notes Sec. 8: 0.01885 Hz heave; 0.2041 Hz torsion without warping.
        assert!((heave - 0.01885).abs() < NOTES_TOL * 0.01885);
        let torsion = torsion_hz(1, 300.0, p.torsion_rigidity, 0.0, p.mass_moment);
        assert!((torsion - 0.2041).abs() < NOTES_TOL * 0.2041);
    }
}
