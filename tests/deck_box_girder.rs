//! A thin-walled rectangular steel box girder as a cross-section of plates, simply supported,
//! against thin-walled beam theory: with continuous diaphragms its first vertical, lateral and
//! torsion frequencies match Timoshenko bending (the walls' shear areas, `E/(1 - nu^2)` since the
//! held section cannot contract) and Saint-Venant torsion with Bredt's constant and warping;
//! without diaphragms the same box's lowest modes are distortion modes, named as such.

use serde_json::{json, Value};
use std::f64::consts::PI;
use stripflutter::analysis;
use stripflutter::structure::modal::{Mode, ModeKind};

/// Thin-walled beam theory leaves out shear lag in the flanges, the Timoshenko shear coefficient
/// of the box is taken as the walls' area, and the strips converge from above like h^4; on this
/// box (L/b = 33) these stay below 0.5% (the bar); at L = 120 m the lateral mode, whose
/// shear flow across the 6 m flanges is far from uniform, is 0.66% below (see the note of issue 15).
const BEAM_TOLERANCE: f64 = 0.005;

// The box: flanges b x t_f, webs h x t_w, steel, span L.
const B: f64 = 6.0;
const H: f64 = 3.0;
const TF: f64 = 0.020;
const TW: f64 = 0.016;
const L: f64 = 200.0;
const E: f64 = 2.1e11;
const NU: f64 = 0.3;
const RHO: f64 = 7850.0;

fn box_model(strips: [usize; 2], sections: usize, diaphragms: &str) -> Value {
    let plate = |from: usize, to: usize, t: f64, n: usize| json!({"from": from, "to": to, "thickness": t, "material": "steel", "strips": n});
    json!({
        "deck": {
            "span": L,
            "cross_section": {
                "nodes": [[0.0, 0.0], [B, 0.0], [B, -H], [0.0, -H]],
                "plates": [plate(0, 1, TF, strips[0]), plate(1, 2, TW, strips[1]), plate(2, 3, TF, strips[0]), plate(3, 0, TW, strips[1])]
            },
            "materials": {"steel": {"young_modulus": E, "poisson_ratio": NU, "density": RHO}},
            "diaphragms": diaphragms
        },
        "mesh": {"sections": sections},
        "modes": 12
    })
}

fn modes(model: &Value) -> Vec<Mode> {
    let (m, _) = analysis::parse(model).unwrap();
    analysis::modes(&m).unwrap().modes
}

fn first(modes: &[Mode], kind: ModeKind) -> &Mode {
    modes
        .iter()
        .find(|m| m.kind == kind && (m.symmetric == Some(true) || kind == ModeKind::Torsion))
        .unwrap_or_else(|| panic!("no {kind:?} in {:?}", modes.iter().map(|m| &m.shape).collect::<Vec<_>>()))
}

/// First simply supported Timoshenko frequency [Hz]: with `k = pi/L`, `S = G A_s`, `m = rho A`,
/// `J = rho I`, the lower root of `(S k^2 - m w^2)(E I k^2 + S - J w^2) - S^2 k^2 = 0`.
fn timoshenko_hz(rigidity: f64, shear: f64, mass: f64, rotary: f64) -> f64 {
    let k = PI / L;
    let a = mass * rotary;
    let b = -(mass * (rigidity * k * k + shear) + rotary * shear * k * k);
    let c = shear * rigidity * k.powi(4);
    let w2 = (-b - (b * b - 4.0 * a * c).sqrt()) / (2.0 * a);
    w2.sqrt() / (2.0 * PI)
}

/// Beam theory of the box: (vertical, lateral, torsion) [Hz].
fn beam_theory() -> [f64; 3] {
    let e_held = E / (1.0 - NU * NU);
    let g = E / (2.0 * (1.0 + NU));
    let area = 2.0 * B * TF + 2.0 * H * TW;
    let mass = RHO * area;
    // Second moments: flanges at +-h/2 and the webs' own h^3/12 (vertical); webs at +-b/2 and
    // the flanges' own b^3/12 (lateral); each plate's own t^3 term too.
    let vertical = 2.0 * B * TF * (H / 2.0).powi(2) + 2.0 * TW * H.powi(3) / 12.0 + 2.0 * B * TF.powi(3) / 12.0;
    let lateral = 2.0 * H * TW * (B / 2.0).powi(2) + 2.0 * TF * B.powi(3) / 12.0 + 2.0 * H * TW.powi(3) / 12.0;
    let fv = timoshenko_hz(e_held * vertical, g * 2.0 * H * TW, mass, RHO * vertical);
    let fl = timoshenko_hz(e_held * lateral, g * 2.0 * B * TF, mass, RHO * lateral);
    // Bredt: J = 4 A^2 / sum(b/t) + sum b t^3/3. Warping of the box (q = 2A / sum(b/t) constant,
    // omega' = q/t - r along each wall, zero at the walls' middles):
    // I_w = b^2 h^2 (b t_w - h t_f)^2 (b t_f + h t_w) / (24 (b t_w + h t_f)^2).
    let enclosed = B * H;
    let j = 4.0 * enclosed * enclosed / (2.0 * B / TF + 2.0 * H / TW) + (2.0 * B * TF.powi(3) + 2.0 * H * TW.powi(3)) / 3.0;
    let iw = (B * H).powi(2) * (B * TW - H * TF).powi(2) * (B * TF + H * TW) / (24.0 * (B * TW + H * TF).powi(2));
    let polar = RHO * (2.0 * B * TF * (H / 2.0).powi(2) + 2.0 * TF * B.powi(3) / 12.0 + 2.0 * H * TW * (B / 2.0).powi(2) + 2.0 * TW * H.powi(3) / 12.0);
    let ft = (1.0 / (2.0 * L)) * ((g * j + e_held * iw * (PI / L).powi(2)) / polar).sqrt();
    [fv, fl, ft]
}

#[test]
fn box_with_continuous_diaphragms_matches_thin_walled_beam_theory() {
    let beam = beam_theory();
    println!("beam theory: vertical {:.6} Hz, lateral {:.6} Hz, torsion {:.6} Hz", beam[0], beam[1], beam[2]);
    println!("strips (flange, web) | sections | vertical      | lateral       | torsion");
    let mut last = [0.0; 3];
    for strips in [[1, 1], [2, 1], [4, 2]] {
        for sections in [8, 16, 24] {
            let m = modes(&box_model(strips, sections, "continuous"));
            let f = [first(&m, ModeKind::Heave), first(&m, ModeKind::Lateral), first(&m, ModeKind::Torsion)].map(|m| m.frequency_hz);
            let err: Vec<String> = (0..3).map(|i| format!("{:.6} ({:+.3}%)", f[i], 100.0 * (f[i] / beam[i] - 1.0))).collect();
            println!("{strips:?} | {sections} | {}", err.join(" | "));
            last = f;
        }
    }
    for i in 0..3 {
        assert!((last[i] / beam[i] - 1.0).abs() < BEAM_TOLERANCE, "mode {i}: {} against {}", last[i], beam[i]);
    }
}

#[test]
fn box_without_diaphragms_shows_distortion_modes() {
    let held = modes(&box_model([4, 2], 16, "continuous"));
    let free = modes(&box_model([4, 2], 16, "none"));
    let distortion: Vec<&Mode> = free.iter().filter(|m| m.kind == ModeKind::Distortion).collect();
    for m in &free {
        println!("no diaphragms: {} {:.5} Hz", m.shape, m.frequency_hz);
    }
    assert!(!distortion.is_empty(), "no distortion mode named");
    assert!(distortion[0].shape.contains("distortion"));
    // Distortion comes below the held box's torsion: the box without diaphragms is softer.
    let torsion = first(&held, ModeKind::Torsion).frequency_hz;
    assert!(distortion[0].frequency_hz < torsion, "{} vs torsion {torsion}", distortion[0].frequency_hz);
    assert!(held.iter().all(|m| m.kind != ModeKind::Distortion));
}

/// Relative round-off of the properties' sums and the small least-squares solve.
const PROPERTY_TOLERANCE: f64 = 1e-9;

fn properties(model: &Value) -> stripflutter::structure::section::SectionProperties {
    let (m, _) = analysis::parse(model).unwrap();
    stripflutter::structure::assembly::DeckModel::build(m.deck.as_ref().unwrap(), &m.mesh, &m.supports).unwrap().properties().unwrap()
}

fn close(a: f64, b: f64, what: &str) {
    assert!((a - b).abs() <= PROPERTY_TOLERANCE * b.abs().max(1e-12), "{what}: {a} against {b}");
}

#[test]
fn bredt_box_torsion_and_section_properties() {
    let p = properties(&box_model([4, 2], 8, "continuous"));
    close(p.area, 2.0 * B * TF + 2.0 * H * TW, "area");
    close(p.mass, RHO * p.area, "mass");
    close(p.centroid[0], B / 2.0, "centroid x");
    close(p.centroid[1], -H / 2.0, "centroid z");
    close(p.shear_centre[0], B / 2.0, "shear centre x");
    close(p.shear_centre[1], -H / 2.0, "shear centre z");
    let j = 4.0 * (B * H).powi(2) / (2.0 * B / TF + 2.0 * H / TW) + (2.0 * B * TF.powi(3) + 2.0 * H * TW.powi(3)) / 3.0;
    close(p.torsion_constant, j, "Bredt torsion constant");
    let iw = (B * H).powi(2) * (B * TW - H * TF).powi(2) * (B * TF + H * TW) / (24.0 * (B * TW + H * TF).powi(2));
    close(p.warping_constant, iw, "warping constant");
    close(p.second_moment_vertical, 2.0 * B * TF * (H / 2.0).powi(2) + 2.0 * TW * H.powi(3) / 12.0 + 2.0 * B * TF.powi(3) / 12.0, "I vertical");
    println!("{p:?}");
}

#[test]
fn channel_shear_centre_and_open_torsion() {
    // A channel of equal thickness t: web h from (0, 0) to (0, -h), flanges b towards +x. Thin-walled
    // theory: shear centre at e = 3 b^2 / (6 b + h) behind the web, J = (2 b + h) t^3/3,
    // I_w = t b^3 h^2 (3 b + 2 h) / (12 (6 b + h)).
    let (b, h, t): (f64, f64, f64) = (1.0, 2.0, 0.01);
    let model = json!({
        "deck": {"span": 20.0, "cross_section": {
            "nodes": [[b, 0.0], [0.0, 0.0], [0.0, -h], [b, -h]],
            "plates": [{"from": 0, "to": 1, "thickness": t, "material": "s", "strips": 3},
                       {"from": 1, "to": 2, "thickness": t, "material": "s", "strips": 5},
                       {"from": 2, "to": 3, "thickness": t, "material": "s", "strips": 3}]},
            "materials": {"s": {"young_modulus": E, "poisson_ratio": NU, "density": RHO}}},
        "mesh": {"sections": 4}
    });
    let p = properties(&model);
    close(p.shear_centre[0], -3.0 * b * b / (6.0 * b + h), "shear centre x");
    close(p.shear_centre[1], -h / 2.0, "shear centre z");
    close(p.torsion_constant, (2.0 * b + h) * t.powi(3) / 3.0, "open torsion constant");
    close(p.warping_constant, t * b.powi(3) * h * h * (3.0 * b + 2.0 * h) / (12.0 * (6.0 * b + h)), "warping constant");
}
