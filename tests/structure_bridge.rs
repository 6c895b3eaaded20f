//! Whole-bridge assembly: towers as column strips, stays as cable strips, coupled to the deck at
//! their true positions. Checked against a Rayleigh quotient, beam theory, symmetry and named
//! input errors.

use std::f64::consts::PI;

use stripflutter::structure::assembly::DeckModel;
use stripflutter::structure::bridge::{deck_knots, BridgeModel, Cable, Elastic, Tower, Translation};
#[path = "common/closed_form.rs"]
mod closed_form;

use closed_form::simply_supported_beam_hz;
use stripflutter::structure::deck::{Deck, Mesh, NamedSupport, Support, Supports};
use stripflutter::structure::modal::ModeKind;
use stripflutter::Error;

/// The bound on the heave frequency shift against the Rayleigh quotient.
const RAYLEIGH_TOL: f64 = 0.02;

/// A narrow plate with nu = 0 bends exactly as a beam (no anticlastic curvature): L 100 m,
/// B 4 m, t 0.5 m, E 30 GPa, rho 2500 kg/m3.
fn beam_deck() -> Deck {
    Deck { span: 100.0, width: 4.0, thickness: 0.5, young_modulus: 3.0e10, poisson_ratio: 0.0, density: 2500.0, ..Default::default() }
}

fn build_deck(deck: &Deck, strips: usize, sections: usize, towers: &[Tower], ends: NamedSupport) -> DeckModel {
    let knots = deck_knots(deck.span, sections, towers);
    let mesh = Mesh { strips, sections: knots.len() - 1, nodal_lines: None, knots: Some(knots), per_span: None };
    let supports = Supports { start: Support::Named(ends), end: Support::Named(ends), interior: None };
    DeckModel::build(deck, &mesh, &supports).unwrap()
}

fn materials(name: &str) -> Option<Elastic> {
    match name {
        "rigid" => Some(Elastic { young_modulus: 1.0e16, density: 2500.0 }),
        "strand" => Some(Elastic { young_modulus: 2.0e11, density: 7850.0 }),
        "concrete" => Some(Elastic { young_modulus: 3.5e10, density: 2500.0 }),
        _ => None,
    }
}

/// A very stiff single-leg tower at `at` through nodal line 1, not tied to the deck.
fn stiff_tower(at: f64) -> Tower {
    Tower {
        name: "stiff".into(),
        at,
        legs: vec![1],
        base: -40.0,
        top: 60.0,
        area: 10.0,
        inertia_along: 50.0,
        inertia_across: 50.0,
        material: "rigid".into(),
        sections: 6,
        connection: vec![],
        cross_beams: vec![],
        segments: vec![],
    }
}

/// First heave frequency of the beam deck with a stay of axial stiffness `k` at mid-span, its
/// direction making `sin_z` with the horizontal and mass `stay_mass`, by the Rayleigh quotient
/// of the unstayed beam's first mode `sin(pi y / L)` (amplitude 1 at mid-span):
/// `omega^2 = (omega_0^2 M_1 + k sin_z^2) / (M_1 + stay_mass / 3)`, `M_1 = m L / 2`; a stay whose
/// upper end is fixed moves with the deck at its lower end, so its consistent mass adds a third.
fn rayleigh_hz(k: f64, sin_z: f64, stay_mass: f64) -> (f64, f64) {
    let d = beam_deck();
    let (m, ei) = (d.density * d.thickness * d.width, d.young_modulus * d.width * d.thickness.powi(3) / 12.0);
    let f0 = simply_supported_beam_hz(1, d.span, ei, m);
    let w0 = 2.0 * PI * f0;
    let m1 = m * d.span / 2.0;
    let w2 = (w0 * w0 * m1 + k * sin_z * sin_z) / (m1 + stay_mass / 3.0);
    (f0, w2.sqrt() / (2.0 * PI))
}

#[test]
fn mid_span_stay_raises_heave_by_the_rayleigh_quotient() {
    // Stay stiffness E A / L chosen to raise omega^2 by about 30 %: the Rayleigh quotient of the
    // unstayed mode is then within ~0.5 % of the shift (its error is second order in the
    // coupling to the third mode, (0.3 omega_0^2)^2 / (81 - 1) omega_0^2 of the shift 0.3 omega_0^2).
    for (tower_at, label) in [(50.0, "vertical"), (20.0, "inclined")] {
        let height = 50.0;
        let tower = stiff_tower(tower_at);
        let deck = build_deck(&beam_deck(), 2, 20, std::slice::from_ref(&tower), NamedSupport::SimplySupported);
        let area = 5.0e-6;
        let cable = Cable { tower: 0, leg: 0, height, at: 50.0, node: 1, area, material: "strand".into(), stress: None };
        let bridge = BridgeModel::build(&deck, &[tower], &[cable], &materials).unwrap();
        let length = ((50.0 - tower_at).powi(2) + height * height).sqrt();
        let k = 2.0e11 * area / length;
        let (f0_beam, expected) = rayleigh_hz(k, height / length, 7850.0 * area * length);
        let modes = bridge.natural_modes(&deck, 4).unwrap();
        let heave = modes.iter().find(|m| m.kind == ModeKind::Heave).expect("a heave mode");
        let f0 = stripflutter::structure::modal::natural_modes(&deck, 1).unwrap()[0].frequency_hz;
        assert!((f0 / f0_beam - 1.0).abs() < 1e-5, "the deck alone is the beam: {f0} against {f0_beam} Hz");
        let shift = heave.frequency_hz - f0_beam;
        let predicted = expected - f0_beam;
        println!("{label} stay: f0 {f0_beam:.6} Hz, stayed {:.6} Hz, Rayleigh {expected:.6} Hz, shift {shift:.6} vs {predicted:.6}", heave.frequency_hz);
        assert!((shift / predicted - 1.0).abs() < RAYLEIGH_TOL, "{label}: shift {shift} Hz, Rayleigh {predicted} Hz");
        // An upper bound: the Rayleigh quotient of any trial vector is at least the eigenvalue.
        assert!(heave.frequency_hz <= expected * (1.0 + 1e-9));
    }
}

/// A small cable-stayed bridge: a 12 m wide plate deck over 200 m on end bearings that let it
/// slide along the span (v free, so the supports are symmetric), an H tower (two legs at the
/// deck's edges, a cross-beam near the top) at `tower_at` on fixed bearings (u, v, w tied), and
/// semi-fan stays per leg: `count.0` towards y = 0 and
/// `count.1` towards y = L, anchored 14 m apart on the deck, 2 m apart on the tower.
fn small_bridge(tower_at: f64, count: (usize, usize), stay_area: f64, mirrored: bool) -> (DeckModel, BridgeModel) {
    let deck = Deck { span: 200.0, width: 12.0, thickness: 0.6, young_modulus: 3.5e10, poisson_ratio: 0.2, density: 2500.0, ..Default::default() };
    let (length, edge) = (deck.span, 2usize);
    let at = |y: f64| if mirrored { length - y } else { y };
    let node = |n: usize| if mirrored { edge - n } else { n };
    let tower = Tower {
        name: "middle".into(),
        at: at(tower_at),
        legs: vec![node(0), node(2)],
        base: -30.0,
        top: 62.0,
        area: 8.0,
        inertia_along: 12.0,
        inertia_across: 20.0,
        material: "concrete".into(),
        sections: 8,
        connection: vec![Translation::U, Translation::V, Translation::W],
        cross_beams: vec![stripflutter::structure::bridge::CrossBeam { height: 56.0, area: 4.0, inertia: 3.0 }],
        segments: vec![],
    };
    let mut cables = Vec::new();
    for leg in 0..2 {
        for (side, n) in [(-1.0, count.0), (1.0, count.1)] {
            let side = if mirrored { -side } else { side };
            for k in 0..n {
                cables.push(Cable {
                    tower: 0,
                    leg,
                    height: 60.0 - 2.0 * (n - 1 - k) as f64,
                    at: at(tower_at) + side * (20.0 + 14.0 * k as f64),
                    node: tower.legs[leg],
                    area: stay_area,
                    material: "strand".into(),
                    stress: Some(5.0e8),
                });
            }
        }
    }
    let model = build_deck(&deck, 2, 24, std::slice::from_ref(&tower), NamedSupport::SimplySupportedVFree);
    let bridge = BridgeModel::build(&model, &[tower], &cables, &materials).unwrap();
    (model, bridge)
}

#[test]
fn symmetric_cable_stayed_bridge_modes_come_in_their_classes() {
    let (deck, bridge) = small_bridge(100.0, (5, 5), 3.0e-3, false);
    let modes = bridge.natural_modes(&deck, 14).unwrap();
    for m in &modes {
        println!("{:2} {:8.4} Hz  {:<26} tower share {:.3}", m.number, m.frequency_hz, m.shape, bridge.tower_share(&m.vector));
    }
    // Every deck mode of a bridge symmetric about mid-span is symmetric or antisymmetric.
    for m in modes.iter().filter(|m| m.kind != ModeKind::Tower) {
        assert!(m.symmetric.is_some(), "mode {} ({}) neither symmetric nor antisymmetric", m.number, m.shape);
    }
    // The tower at mid-span bears the deck: two stayed spans of 100 m, whose first heave mode is
    // antisymmetric (each span as if simply supported at the tower), then symmetric; both present.
    let heave: Vec<_> = modes.iter().filter(|m| m.kind == ModeKind::Heave).collect();
    assert!(heave.iter().any(|m| m.symmetric == Some(true)) && heave.iter().any(|m| m.symmetric == Some(false)));
    assert!(modes.iter().any(|m| m.kind == ModeKind::Tower), "no tower mode among the first {}", modes.len());
    assert!(modes.iter().any(|m| m.kind == ModeKind::Torsion));
    assert!(modes.iter().any(|m| m.kind == ModeKind::Lateral));
}

#[test]
fn mirrored_bridge_has_the_same_frequencies() {
    // An unsymmetric bridge (tower off-centre, 4 and 6 stays per side) and its mirror image
    // about mid-span and mid-width: the same structure, so the same spectrum to round-off.
    let modes = |mirrored| {
        let (deck, bridge) = small_bridge(90.0, (4, 6), 3.0e-3, mirrored);
        bridge.natural_modes(&deck, 10).unwrap()
    };
    let (a, b) = (modes(false), modes(true));
    for (x, y) in a.iter().zip(&b) {
        assert!((x.frequency_hz / y.frequency_hz - 1.0).abs() < 1e-8, "mode {}: {} against {} Hz", x.number, x.frequency_hz, y.frequency_hz);
        assert_eq!(x.kind, y.kind, "mode {}", x.number);
    }
}

#[test]
fn doubling_stay_areas_stiffens_heave_not_the_towers_own_sway() {
    let modes = |area| {
        let (deck, bridge) = small_bridge(100.0, (5, 5), area, false);
        bridge.natural_modes(&deck, 14).unwrap()
    };
    let (a, b) = (modes(3.0e-3), modes(6.0e-3));
    let first = |modes: &[stripflutter::structure::modal::Mode], kind: ModeKind, symmetric: Option<bool>| {
        modes.iter().find(|m| m.kind == kind && (symmetric.is_none() || m.symmetric == symmetric)).map(|m| m.frequency_hz).unwrap()
    };
    for symmetric in [Some(true), Some(false)] {
        let (fa, fb) = (first(&a, ModeKind::Heave, symmetric), first(&b, ModeKind::Heave, symmetric));
        println!("heave ({symmetric:?}): {fa:.4} -> {fb:.4} Hz ({:+.2} %)", 100.0 * (fb / fa - 1.0));
        assert!(fb > fa * 1.02, "doubled stays must stiffen heave: {fa} -> {fb} Hz");
    }
    let (ta, tb) = (first(&a, ModeKind::Tower, None), first(&b, ModeKind::Tower, None));
    println!("first tower mode: {ta:.4} -> {tb:.4} Hz ({:+.2} %)", 100.0 * (tb / ta - 1.0));
    // The towers sway across the bridge, perpendicular to the stays (which lie in the legs'
    // vertical planes): the stays add mass there, not stiffness, so the frequency barely moves.
    assert!((tb / ta - 1.0).abs() < 0.01, "tower sway moved {ta} -> {tb} Hz");
}

#[test]
fn bad_towers_and_stays_are_named_by_field() {
    let deck = build_deck(&beam_deck(), 2, 10, &[], NamedSupport::SimplySupported);
    let mut outside = stiff_tower(130.0);
    outside.legs = vec![1, 7];
    outside.area = -2.0;
    let good = stiff_tower(50.0);
    let cable = |height: f64, at: f64, node: usize, area: f64| Cable { tower: 1, leg: 0, height, at, node, area, material: "strand".into(), stress: None };
    let cables = [
        cable(75.0, 20.0, 1, 1e-3),  // above the top (60 m)
        cable(0.0, 50.0, 1, 1e-3),   // leg node 1 at (2, 0) on the deck, tower at y = 50: zero length
        cable(40.0, 20.0, 1, -1e-3), // negative area
        Cable { tower: 3, ..cable(40.0, 20.0, 1, 1e-3) },
        Cable { material: "unobtainium".into(), ..cable(40.0, 20.0, 5, 1e-3) },
    ];
    let Err(Error::Invalid(list)) = BridgeModel::build(&deck, &[outside, good], &cables, &materials) else { panic!("accepted") };
    for e in &list {
        println!("{e}");
    }
    let has = |field: &str, words: &str| list.iter().any(|e| e.field == field && e.rule.contains(words));
    assert!(has("towers[0].at", "must lie on the deck"));
    assert!(has("towers[0].legs[1]", "no such section node"));
    assert!(has("towers[0].area", "greater than 0"));
    assert!(has("cables[0].height", "above the top"));
    assert!(has("cables[1]", "zero length"));
    assert!(has("cables[2].area", "greater than 0"));
    assert!(has("cables[3].tower", "no such tower"));
    assert!(has("cables[4].material", "no such material"));
    assert!(has("cables[4].node", "no such section node"));
}

/// Clamped-sliding (guided) beam root of `tan x + tanh x = 0` (Blevins, *Formulas for Natural
/// Frequency and Mode Shape*, 1979, Table 8-1).
const GUIDED_ROOT: f64 = 2.365_020_37;
/// The portal's beam is 2250 times as stiff in rotation as a leg (4 E I_b / L_b against
/// 4 E I / H) and its legs 2000 times as stiff axially as in bending: each leaves about 1e-4
/// of the guided frequency; 8 sections leave about 1e-5.
const PORTAL_TOL: f64 = 1e-3;

#[test]
fn portal_tower_sways_across_as_clamped_guided_legs() {
    // Two legs 40 m apart, 90 m tall (E 35 GPa, rho 2500, A 10 m2, I 1 m4), a stiff, light
    // cross-beam at the top, standing free of the deck (connection []).
    let deck = Deck { span: 100.0, width: 40.0, thickness: 1.0, young_modulus: 3.5e10, poisson_ratio: 0.2, density: 2500.0, ..Default::default() };
    let tower = Tower {
        name: "portal".into(),
        at: 50.0,
        legs: vec![0, 2],
        base: -10.0,
        top: 80.0,
        area: 10.0,
        inertia_along: 1.0,
        inertia_across: 1.0,
        material: "concrete".into(),
        sections: 8,
        connection: vec![],
        cross_beams: vec![stripflutter::structure::bridge::CrossBeam { height: 80.0, area: 1.0e-3, inertia: 1.0e3 }],
        segments: vec![],
    };
    let model = build_deck(&deck, 2, 10, std::slice::from_ref(&tower), NamedSupport::SimplySupported);
    let bridge = BridgeModel::build(&model, &[tower], &[], &materials).unwrap();
    let modes = bridge.natural_modes(&model, 16).unwrap();
    let sway = modes
        .iter()
        .filter(|m| m.kind == ModeKind::Tower)
        .find(|m| {
            let [u, v, _] = bridge.legs[0].displacement(&m.vector, 80.0);
            u.abs() > 10.0 * v.abs()
        })
        .expect("a sway across");
    let guided = GUIDED_ROOT * GUIDED_ROOT / (2.0 * PI) * (3.5e10 * 1.0 / (2500.0 * 10.0 * 90.0f64.powi(4))).sqrt();
    println!("portal sway across {:.6} Hz, clamped-guided legs {guided:.6} Hz", sway.frequency_hz);
    assert!((sway.frequency_hz / guided - 1.0).abs() < PORTAL_TOL);
    // Both legs sway together (the beam keeps their tops at one distance).
    let (a, b) = (bridge.legs[0].displacement(&sway.vector, 80.0), bridge.legs[1].displacement(&sway.vector, 80.0));
    assert!((a[0] / b[0] - 1.0).abs() < 1e-3);
    // The leg's shape runs from the fixed base to the swaying top.
    let shape = bridge.legs[0].shape(&sway.vector, 11);
    assert_eq!((shape.z[0], shape.z[10]), (-10.0, 80.0));
    assert!(shape.u[0].abs() < 1e-12 * a[0].abs() && (shape.u[10] - a[0]).abs() < 1e-12 * a[0].abs());
}
