//! The Kap Shui Mun preset (the paper's Sec. 6.2) against the paper's Table 5 and its flutter
//! conclusion, with Table 4's main-span and side-span sections. Two numbers are fitted (docs/kap-shui-mun.md): the side panels' shear modulus to
//! the first symmetric torsion and the legs' inertia across to the towers' first sway; the tests
//! of those are regression guards on the fit. The rest is compared as the model predicts it.

use stripflutter::analysis;
use stripflutter::model::examples;
use stripflutter::structure::modal::{Mode, ModeKind};

/// Table 5, IFSM column (N2019): towers 0.2113 and 0.2409, first symmetric heave 0.4250,
/// lateral 0.5217, first symmetric torsion 0.7526, first antisymmetric heave 0.8523 Hz.
const IFSM: [f64; 6] = [0.2113, 0.2409, 0.4250, 0.5217, 0.7526, 0.8523];
/// The fitted torsion: the side panels' shear modulus, 3.05 GPa, is fitted to three digits
/// (+-0.17 % on G), which holds f ~ sqrt(G) to +-0.08 %: the fit put it at 0.7523 Hz (-0.04 %).
const FIT_TOL: f64 = 0.001;
/// The towers' sway across, each of the pair within 3 % of its Table 5 value: the legs' inertia
/// across (18 m4, two digits) is fitted to the pair, which it cannot split (+2.8 %, -2.7 %).
const TOWER_TOL: f64 = 0.03;
/// The known gaps of the heave family against Table 5 (docs/kap-shui-mun.md, "The first modes
/// beside Table 5": first symmetric heave -22.0 %, first lateral -26.2 %, torsion / heave 2.27
/// against IFSM's 1.77), which issue 22's rebuild of the preset is to close. They are asserted
/// as the documented values, to the last digit the document prints (0.05 % of a frequency,
/// 0.005 of the ratio), so that a change of the preset moves them and the document together.
const HEAVE_GAP: f64 = -0.220;
const LATERAL_GAP: f64 = -0.262;
const TORSION_OVER_HEAVE: f64 = 2.27;
const DOCUMENTED_DIGITS: f64 = 0.0005;

fn modes() -> Vec<Mode> {
    let (model, _) = analysis::parse(&examples::example("kap-shui-mun").unwrap()).unwrap();
    analysis::modes(&model).unwrap().modes
}

fn first<'a>(modes: &'a [Mode], shape: &str) -> &'a Mode {
    modes.iter().find(|m| m.shape == shape).unwrap_or_else(|| panic!("no {shape}"))
}

#[test]
fn kap_shui_mun_modes_beside_table_5() {
    let m = modes();
    for x in &m {
        println!("{:2} {:.4} Hz {}", x.number, x.frequency_hz, x.shape);
    }
    // The two lowest are the towers' sway across, in phase and in antiphase (Table 5: Tower, Tower).
    assert_eq!((m[0].kind, m[1].kind), (ModeKind::Tower, ModeKind::Tower));
    for (x, ifsm) in [(&m[0], IFSM[0]), (&m[1], IFSM[1])] {
        assert!((x.frequency_hz / ifsm - 1.0).abs() < TOWER_TOL, "{} {} Hz against Table 5's {ifsm}", x.shape, x.frequency_hz);
    }
    let torsion = first(&m, "symmetric torsion 1").frequency_hz;
    assert!((torsion / IFSM[4] - 1.0).abs() < FIT_TOL, "torsion {torsion} Hz (fitted)");
    // Predicted, not fitted, and known to be wrong: the first symmetric heave and the lateral mode
    // are far below Table 5; docs/kap-shui-mun.md explains why (the side panels soft enough for
    // the torsion also let the two decks slide in bending; the side spans, with Table 4's own
    // concrete section, are twice as heavy and a third as stiff across as the main span).
    for (shape, ifsm, gap) in [("symmetric heave 1", IFSM[2], HEAVE_GAP), ("symmetric lateral 1", IFSM[3], LATERAL_GAP)] {
        let f = first(&m, shape).frequency_hz;
        let ours = f / ifsm - 1.0;
        println!("{shape}: {f:.4} Hz against IFSM {ifsm} Hz ({:+.1} %, the known gap)", 100.0 * ours);
        assert!((ours - gap).abs() < DOCUMENTED_DIGITS, "{shape} {f} Hz: {ours:+.4} against Table 5, documented {gap:+.3}");
    }
    // Torsion over heave: IFSM 1.77, field 2.13 (0.83 / 0.39), this model 2.27 (documented).
    let ratio = torsion / first(&m, "symmetric heave 1").frequency_hz;
    println!("torsion / heave {ratio:.3} (IFSM 1.77, field 2.13)");
    assert!((ratio - TORSION_OVER_HEAVE).abs() < 10.0 * DOCUMENTED_DIGITS, "{ratio}");
    // The towers' sway along the span: a near-degenerate pair, as Table 5's modes 9-10 (1.1381,
    // 1.1391 Hz): each tower's own, the deck held at its ends.
    let towers: Vec<&Mode> = m.iter().filter(|x| x.kind == ModeKind::Tower).collect();
    assert!(towers.len() >= 4);
    assert!((towers[2].frequency_hz / towers[3].frequency_hz - 1.0).abs() < 1e-3);
}

#[test]
fn kap_shui_mun_side_spans_have_table_4s_section() {
    // Table 4's side spans: E 3.00e7 kPa, 3630 kg/m3, nu 0.2, I 363 m4 (vertical) and 5560 m4
    // (lateral), from the two flanges of the preset's box (independent of the code: the parallel
    // axis theorem on two thin flanges of width B a depth d apart, about their own neutral axis).
    let v = examples::example("kap-shui-mun").unwrap();
    let d = &v["deck"];
    let nodes = d["cross_section"]["nodes"].as_array().unwrap();
    let (b, depth) = (nodes[1][0].as_f64().unwrap(), -nodes[2][1].as_f64().unwrap());
    /// The closed forms are exact for thin flanges; the flanges' own b t^3/12 is left out, as in
    /// the fit.
    const SECTION_TOL: f64 = 1e-9;
    let segments = d["segments"].as_array().unwrap();
    assert_eq!(segments.len(), 2);
    for (s, range) in segments.iter().zip([(0.0, 160.0), (590.0, 750.0)]) {
        assert_eq!((s["from"].as_f64().unwrap(), s["to"].as_f64().unwrap()), range);
        let t: Vec<f64> = s["plates"].as_array().unwrap().iter().map(|p| p["thickness"].as_f64().unwrap()).collect();
        let lateral = (t[0] + t[1]) * b.powi(3) / 12.0;
        let vertical = b * depth * depth * t[0] * t[1] / (t[0] + t[1]);
        assert!((lateral / 5560.0 - 1.0).abs() < SECTION_TOL, "{lateral}");
        assert!((vertical / 363.0 - 1.0).abs() < SECTION_TOL, "{vertical}");
    }
    let side = &d["materials"]["side spans"];
    assert_eq!((side["young_modulus"].as_f64(), side["density"].as_f64(), side["poisson_ratio"].as_f64()), (Some(3.0e10), Some(3630.0), Some(0.2)));
}

/// The preset's first symmetric heave (mode 3) and torsion (mode 8) as a two-degree-of-freedom
/// section, written out from the preset's modes (`stripflutter modes kap-shui-mun.json --modal`
/// gives each mode's generalised mass M and its shape at 401 nodes; the trapezoidal integrals
/// of the shapes give the mass per length of each): heave 0.33163 Hz, m = M_h / int w_h^2 dy =
/// 1.5965e7 / 155.44 = 102 706 kg/m; torsion 0.75228 Hz, I = M_t / int alpha_t^2 dy = 7.9898e6 /
/// 0.60730 = 1.31564e7 kg m2/m; deck width 35.7 m; damping ratio 0.02 in each (the preset's
/// Rayleigh damping is anchored at exactly these two modes, so each has 0.02). Issue 22 rebuilds
/// the preset: these numbers are then to be read again from its modes (the test checks the two
/// frequencies first, so it says so).
const SECTION_HEAVE_HZ: f64 = 0.33163;
const SECTION_TORSION_HZ: f64 = 0.75228;
const SECTION_MASS: f64 = 102_706.0;
const SECTION_MASS_MOMENT: f64 = 1.31564e7;
/// The section's frequencies are the preset's modes written to 5 digits.
const WRITTEN_DIGITS: f64 = 2e-5;

/// The bridge's aerodynamic damping of the two branches is the section's: the uncoupled terms
/// (H1 on heave, A2 on torsion) are the same integrals over the span that make the masses per
/// length above, so they agree exactly; the coupling terms do not, since the two shapes differ
/// (int w_h alpha_t / sqrt(int w_h^2 int alpha_t^2) = 0.988, so the bridge's coupling is c^2 =
/// 0.976 of the section's) and the bridge keeps two more heave modes (symmetric heave 2, whose
/// coupling with the torsion is 0.026; the antisymmetric one is orthogonal to it). Far below
/// flutter (which the section puts past 400 m/s) the coupling is a few percent of the
/// aerodynamic damping, so 2.4 % of it is a few parts in 1e4: measured at most 8e-4 of the
/// aerodynamic part (at 95 m/s). Bound: 2e-3 of the aerodynamic part of the decrement.
const SECTION_AGREEMENT: f64 = 2e-3;

#[test]
fn kap_shui_mun_decrements_are_the_two_mode_sections() {
    let (model, _) = analysis::parse(&examples::example("kap-shui-mun").unwrap()).unwrap();
    let r = analysis::run(&model, &mut |_| true).unwrap();
    let section = serde_json::json!({
        "section": {"width": 35.7, "mass": SECTION_MASS, "mass_moment": SECTION_MASS_MOMENT,
                    "heave_frequency_hz": SECTION_HEAVE_HZ, "torsion_frequency_hz": SECTION_TORSION_HZ,
                    "heave_damping_ratio": 0.02, "torsion_damping_ratio": 0.02},
        "air_density": 1.225, "derivatives": {"theodorsen": "jones"}, "wind_speed": {"from": 5.0, "to": 95.0, "step": 5.0}
    });
    let (section_model, _) = analysis::parse(&section).unwrap();
    let s = analysis::run(&section_model, &mut |_| true).unwrap();
    // The section is this preset's (else the numbers above are stale).
    for (shape, hz) in [("symmetric heave 1", SECTION_HEAVE_HZ), ("symmetric torsion 1", SECTION_TORSION_HZ)] {
        let f = first(&r.modes, shape).frequency_hz;
        assert!((f / hz - 1.0).abs() < WRITTEN_DIGITS, "{shape} is {f} Hz, the section has {hz}: write the section again from the preset's modes");
    }
    // Structural decrement of a ratio 0.02: 2 pi zeta / sqrt(1 - zeta^2).
    let structural = 2.0 * std::f64::consts::PI * 0.02 / (1.0f64 - 0.02 * 0.02).sqrt();
    for (bridge_shape, section_shape) in [("symmetric heave 1", "heave 1"), ("symmetric torsion 1", "torsion 1")] {
        let b = r.flutter.branches.iter().find(|b| b.shape == bridge_shape).expect("bridge branch");
        let t = s.flutter.branches.iter().find(|b| b.shape == section_shape).expect("section branch");
        assert_eq!(b.wind_speed, t.wind_speed);
        for (i, u) in b.wind_speed.iter().enumerate() {
            let (db, ds) = (b.log_decrement[i].unwrap(), t.log_decrement[i].unwrap());
            let aero = ds - structural;
            println!("{bridge_shape} at {u} m/s: bridge {db:.5}, section {ds:.5} ({:+.1e} of the aerodynamic part)", (db - ds) / aero);
            assert!(aero > 0.0, "{section_shape} at {u} m/s: the flat plate damps both branches below flutter");
            assert!((db - ds).abs() < SECTION_AGREEMENT * aero, "{bridge_shape} at {u} m/s: bridge {db}, section {ds}");
        }
    }
    // Neither flutters by 95 m/s (the paper: "the logarithmic decrement never becomes zero" up to
    // 95 m/s, Sec. 6.2.3, with its measured derivatives; here flat-plate ones, so this is a
    // consequence of the decrements above, not an independent check).
    assert_eq!((r.flutter.critical_wind_speed, s.flutter.critical_wind_speed), (None, None));
    // 176 stays and four columns (two towers, two piers) make the bridge.
    assert_eq!(model.stay_layouts.iter().map(|l| 2 * l.count).sum::<usize>(), 176);
    assert_eq!(model.towers.len(), 4);
}
