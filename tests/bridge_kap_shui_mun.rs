//! The Kap Shui Mun preset (the paper's Sec. 6.2) against the paper's Table 5 and its flutter
//! conclusion. Its deck is given by Table 4's beam properties (`deck.beam`, main span and side
//! spans); two numbers are fitted (docs/kap-shui-mun.md): the deck's torsion constant to the
//! first symmetric torsion and the upper legs' inertia across to the towers' first sway; the tests of
//! those are regression guards on the fit. The rest is compared as the model predicts it, each
//! match of a Table 5 row checked against the deck's own motion.

use stripflutter::analysis;
use stripflutter::model::examples;
use stripflutter::structure::modal::{Mode, ModeKind};

/// Table 5, IFSM column (N2019), its ten modes by nature, and the text's first antisymmetric
/// torsion (1.3419 Hz, Sec. 6.2.1), each with the shape this model's classes give it: Table 5's
/// mode 8 "heave mode of the deck" is taken as the next heave mode after the first
/// antisymmetric one (symmetric heave 2), its modes 9-10 as a near-equal pair of tower modes
/// (here each tower's own sway across, the deck at rest).
/// The deck's dominant motion on `modes --modal` (its kinetic energy in heave, lateral and
/// torsion, with its symmetry) gives every one of these the same name (docs/kap-shui-mun.md).
const TABLE_5: [(&str, f64); 11] = [
    ("tower 1", 0.2113),
    ("tower 2", 0.2409),
    ("symmetric heave 1", 0.4250),
    ("symmetric lateral 1", 0.5217),
    ("symmetric torsion 1", 0.7526),
    ("antisymmetric heave 1", 0.8523),
    ("antisymmetric lateral 1", 0.9305),
    ("symmetric heave 2", 1.0032),
    ("tower 3", 1.1381),
    ("tower 4", 1.1391),
    ("antisymmetric torsion 1", 1.3419),
];
/// Issue 22's target ("Done when"): the mean of |f / f_IFSM - 1| over the eleven below 10 %,
/// each of the four key modes within 12 %, none worse than 30 %.
const TARGET_MEAN: f64 = 0.10;
const TARGET_KEY: f64 = 0.12;
const TARGET_WORST: f64 = 0.30;
/// The four key modes of the target.
const KEY_MODES: [&str; 4] = ["symmetric heave 1", "symmetric lateral 1", "symmetric torsion 1", "antisymmetric heave 1"];
/// The fitted torsion: the torsion constant, 29.7 m4, is fitted to three digits (+-0.17 % on
/// J, f ~ sqrt(G J) within +-0.09 % when the deck's share is all of it): the fit put the first
/// symmetric torsion at 0.7526 Hz (+0.01 %); bound 0.5 %.
const FIT_TOL: f64 = 0.005;
/// The towers' sway across, each of the pair within 7 % of its Table 5 value: the upper legs'
/// inertia across (18 m4, fitted to the pair before the rebuild and kept) gives +5.3 % and -3.1 %
/// with the lower legs' own section below the cross-beam under the deck.
const TOWER_TOL: f64 = 0.07;
/// The documented frequencies of this model (docs/kap-shui-mun.md, "The first modes beside
/// Table 5"), to the four digits the document prints: a change of the preset moves them and
/// the document together.
const DOCUMENTED: [(&str, f64); 9] = [
    ("symmetric heave 1", 0.4356),
    ("symmetric lateral 1", 0.5150),
    ("symmetric torsion 1", 0.7526),
    ("antisymmetric heave 1", 0.7829),
    ("antisymmetric lateral 1", 0.8913),
    ("symmetric heave 2", 1.1307),
    ("tower 3", 1.0907),
    ("tower 4", 1.0907),
    ("antisymmetric torsion 1", 1.1478),
];
const DOCUMENTED_DIGITS: f64 = 0.00005;

fn modes() -> Vec<Mode> {
    let (model, _) = analysis::parse(&examples::example("kap-shui-mun").unwrap()).unwrap();
    analysis::modes(&model).unwrap().modes
}

fn first<'a>(modes: &'a [Mode], shape: &str) -> &'a Mode {
    modes.iter().find(|m| m.shape == shape).unwrap_or_else(|| panic!("no {shape}"))
}

/// Each mode of [`TABLE_5`] beside this model's: `(shape, IFSM, this model, relative error)`.
fn beside_table_5(m: &[Mode]) -> Vec<(&'static str, f64, f64, f64)> {
    TABLE_5
        .iter()
        .map(|&(shape, ifsm)| {
            let f = m.iter().find(|x| x.shape == shape).map_or(f64::NAN, |x| x.frequency_hz);
            (shape, ifsm, f, f / ifsm - 1.0)
        })
        .collect()
}

#[test]
fn kap_shui_mun_modes_beside_table_5() {
    let m = modes();
    for x in &m {
        println!("{:2} {:.4} Hz {}", x.number, x.frequency_hz, x.shape);
    }
    for (shape, ifsm, f, e) in beside_table_5(&m) {
        println!("{shape:>26}: IFSM {ifsm:.4}, this model {f:.4} Hz ({:+.1} %)", 100.0 * e);
    }
    // The two lowest are the towers' sway across, in phase and in antiphase (Table 5: Tower, Tower).
    assert_eq!((m[0].kind, m[1].kind), (ModeKind::Tower, ModeKind::Tower));
    for (x, ifsm) in [(&m[0], TABLE_5[0].1), (&m[1], TABLE_5[1].1)] {
        assert!((x.frequency_hz / ifsm - 1.0).abs() < TOWER_TOL, "{} {} Hz against Table 5's {ifsm}", x.shape, x.frequency_hz);
    }
    let torsion = first(&m, "symmetric torsion 1").frequency_hz;
    assert!((torsion / TABLE_5[4].1 - 1.0).abs() < FIT_TOL, "torsion {torsion} Hz (fitted)");
    for (shape, documented) in DOCUMENTED {
        let f = first(&m, shape).frequency_hz;
        assert!((f - documented).abs() < DOCUMENTED_DIGITS, "{shape} {f} Hz, documented {documented}");
    }
    // A near-degenerate pair of tower modes, as Table 5's modes 9-10 (1.1381, 1.1391 Hz): each
    // tower's own sway across, the deck at rest (docs/kap-shui-mun.md).
    let towers: Vec<&Mode> = m.iter().filter(|x| x.kind == ModeKind::Tower).collect();
    assert!(towers.len() >= 4);
    assert!((towers[2].frequency_hz / towers[3].frequency_hz - 1.0).abs() < 1e-3);
}

/// Issue 22's target against Table 5's IFSM column, met: mean 5.5 %, worst -14.5 % (the
/// antisymmetric torsion), the four key modes +2.5 % (symmetric heave), -1.3 % (lateral 1), 0.0 %
/// (symmetric torsion, fitted) and -8.1 % (antisymmetric heave).
#[test]
fn kap_shui_mun_meets_issue_22s_target() {
    let rows = beside_table_5(&modes());
    let mean = rows.iter().map(|r| r.3.abs()).sum::<f64>() / rows.len() as f64;
    for (shape, ifsm, f, e) in &rows {
        assert!(e.abs() < TARGET_WORST, "{shape}: {f} Hz against IFSM {ifsm} Hz");
        if KEY_MODES.contains(shape) {
            assert!(e.abs() < TARGET_KEY, "{shape}: {f} Hz against IFSM {ifsm} Hz");
        }
    }
    assert!(mean < TARGET_MEAN, "mean error {mean}");
}

#[test]
fn kap_shui_mun_deck_has_table_4s_beam_properties() {
    // Table 4's main span (E 2.00e8 kPa, nu 0.3, I 191 and 2530 m4) and side spans (E 3.00e7
    // kPa, nu 0.2, I 363 and 5560 m4), as the preset gives them.
    let v = examples::example("kap-shui-mun").unwrap();
    let d = &v["deck"];
    let beam = |b: &serde_json::Value| (b["inertia_vertical"].as_f64().unwrap(), b["inertia_lateral"].as_f64().unwrap());
    assert_eq!(beam(&d["beam"]), (191.0, 2530.0));
    let segments = d["segments"].as_array().unwrap();
    assert_eq!(segments.len(), 2);
    for (s, range) in segments.iter().zip([(0.0, 160.0), (590.0, 750.0)]) {
        assert_eq!((s["from"].as_f64().unwrap(), s["to"].as_f64().unwrap()), range);
        assert_eq!(beam(&s["beam"]), (363.0, 5560.0));
    }
    let material = |name: &str| {
        let m = &d["materials"][name];
        (m["young_modulus"].as_f64().unwrap(), m["poisson_ratio"].as_f64().unwrap())
    };
    assert_eq!((material("main span"), material("side spans")), ((2.0e11, 0.3), (3.0e10, 0.2)));
    // The built main-span section, through its strips' section properties (independent of the
    // builder's equations): Table 4's two inertias and the mass asked for. The bisection and
    // fixed points of the builder converge to 1e-12, a few rounding steps more.
    const BUILT: f64 = 1e-9;
    let (model, _) = analysis::parse(&v).unwrap();
    let p = analysis::modes(&model).unwrap().section_properties.unwrap();
    for (name, built, asked) in [("I vertical", p.second_moment_vertical, 191.0), ("I lateral", p.second_moment_lateral, 2530.0), ("mass", p.mass, 64.0e3)] {
        assert!((built / asked - 1.0).abs() < BUILT, "{name}: built {built}, asked {asked}");
    }
}

/// The preset's first symmetric heave (mode 3) and torsion (mode 5) as a two-degree-of-freedom
/// section, written out from the preset's modes (`stripflutter modes kap-shui-mun.json --modal`
/// gives each mode's generalised mass M and its shape at 401 nodes; the trapezoidal integrals
/// of the shapes give the mass per length of each): heave 0.43557 Hz, m = M_h / int w_h^2 dy =
/// 1.49650e7 / 215.097 = 69 573 kg/m; torsion 0.75265 Hz, I = M_t / int alpha_t^2 dy = 1.06040e7 /
/// 0.704344 = 1.50551e7 kg m2/m; deck width 35.7 m; damping ratio 0.02 in each (the preset's
/// Rayleigh damping is anchored at exactly these two modes, so each has 0.02).
const SECTION_HEAVE_HZ: f64 = 0.43557;
const SECTION_TORSION_HZ: f64 = 0.75265;
const SECTION_MASS: f64 = 69_573.0;
const SECTION_MASS_MOMENT: f64 = 1.50551e7;
/// The section's frequencies are the preset's modes written to 5 digits.
const WRITTEN_DIGITS: f64 = 2e-5;

/// The bridge's aerodynamic damping of the two branches is the section's: the uncoupled terms
/// (H1 on heave, A2 on torsion) are the same integrals over the span that make the masses per
/// length above, so they agree exactly; the coupling terms do not, since the two shapes differ
/// (the bridge projected on the same two modes, the only heave and torsion modes up to the
/// first torsion). Far below flutter the coupling is a small part of the aerodynamic damping:
/// measured at most 1.9e-4 of the aerodynamic part (torsion at 95 m/s; 5.7e-5 before the deck
/// floated at the towers, whose torsion mode now carries more of the stays' heave). Bound: 3e-4.
const SECTION_AGREEMENT: f64 = 3e-4;

#[test]
fn kap_shui_mun_decrements_are_the_two_mode_sections() {
    // The section has the heave and the torsion mode; the preset also follows lateral 1 (mode
    // 4, which carries some torsion and couples): here the bridge is projected on 3 and 5 alone.
    let mut v = examples::example("kap-shui-mun").unwrap();
    assert_eq!(v["analysis"]["modes"], serde_json::json!([3, 4, 5]));
    v["analysis"]["modes"] = serde_json::json!([3, 5]);
    let (model, _) = analysis::parse(&v).unwrap();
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

/// The deck's share of each mode's kinetic energy in heave, lateral motion and torsion, from
/// the modal model (`modes --modal`): `int m h_c^2 dy`, `int m p^2 dy`, `int I_m alpha^2 dy` over
/// the mode's generalised mass (the whole bridge's, towers and stays included), with the mass
/// `m` and mass moment `I_m` per length of each zone as the preset gives them, trapezoidal at the
/// export's nodes. The heave is taken at mid-width: the export gives `h` at its axis
/// `x_r = (B/2)(1 + a)` (`a` = `modal.elastic_axis` in half-widths) and the section moves as
/// `w(x) = h - alpha (x - x_r)` (src/structure/kinematics.rs), so `h_c = h + alpha a B/2`.
/// Returns `(number, frequency, [heave, lateral, torsion] shares, symmetric)` for each mode, the
/// symmetry that of its dominant motion about mid-length.
fn deck_energy_shares() -> Vec<(usize, f64, [f64; 3], bool)> {
    let v = examples::example("kap-shui-mun").unwrap();
    let (model, _) = analysis::parse(&v).unwrap();
    let e = analysis::export_modal(&model, None).unwrap();
    let modal = &e["modal"];
    let f64s = |x: &serde_json::Value| x.as_array().unwrap().iter().map(|a| a.as_f64().unwrap()).collect::<Vec<f64>>();
    let y = f64s(&modal["positions"]);
    let (width, a) = (modal["width"].as_f64().unwrap(), modal["elastic_axis"].as_f64().unwrap());
    let zone = |at: f64| {
        let beam = v["deck"]["segments"]
            .as_array()
            .unwrap()
            .iter()
            .find(|s| s["from"].as_f64().unwrap() <= at && at <= s["to"].as_f64().unwrap())
            .map_or(&v["deck"]["beam"], |s| &s["beam"]);
        (beam["mass"].as_f64().unwrap(), beam["mass_moment"].as_f64().unwrap())
    };
    let per_length: Vec<(f64, f64)> = y.iter().map(|&at| zone(at)).collect();
    let integral = |f: &dyn Fn(usize) -> f64| (0..y.len() - 1).map(|i| 0.5 * (f(i) + f(i + 1)) * (y[i + 1] - y[i])).sum::<f64>();
    let n = y.len();
    let symmetric = |s: &[f64]| (0..n).map(|i| s[i] * s[n - 1 - i]).sum::<f64>() > 0.0;
    modal["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| {
            let (p, alpha) = (f64s(&m["lateral"]), f64s(&m["torsion"]));
            let h: Vec<f64> = f64s(&m["vertical"]).iter().zip(&alpha).map(|(h, t)| h + t * a * width / 2.0).collect();
            let total = m["generalized_mass"].as_f64().unwrap();
            let shares = [
                integral(&|i| per_length[i].0 * h[i] * h[i]) / total,
                integral(&|i| per_length[i].0 * p[i] * p[i]) / total,
                integral(&|i| per_length[i].1 * alpha[i] * alpha[i]) / total,
            ];
            let dominant = [&h, &p, &alpha][(0..3).max_by(|&i, &j| shares[i].total_cmp(&shares[j])).unwrap()];
            let name = m["name"].as_str().unwrap();
            let number: usize = name.split(' ').next().unwrap().parse().unwrap();
            (number, m["frequency_hz"].as_f64().unwrap(), shares, symmetric(dominant))
        })
        .collect()
}

/// The rows of Table 5 are matched to this model's modes by the engine's class names
/// ([`TABLE_5`]); the deck's own motion agrees with every one of them, and no other mode that
/// moves the deck mostly in heave lies nearer Table 5's mode 8 (1.0032 Hz) than the one matched
/// to it. A deck mode: at least 0.4 of its kinetic energy in the deck (measured: 0.491 for the
/// antisymmetric torsion, whose towers carry the rest, to 0.993); a tower mode: at most 0.1
/// (measured: 0.000-0.034); a mode counts as moving the deck in heave above the tower bound.
const DECK_MODE_SHARE: f64 = 0.4;
const TOWER_MODE_SHARE: f64 = 0.1;

#[test]
fn kap_shui_mun_table_5_matches_agree_with_the_decks_motion() {
    let m = modes();
    let shares = deck_energy_shares();
    let share_of = |number: usize| shares.iter().find(|s| s.0 == number).unwrap();
    for (shape, _) in TABLE_5 {
        let mode = first(&m, shape);
        let (_, _, s, symmetric) = share_of(mode.number);
        let deck: f64 = s.iter().sum();
        println!("{shape:>26}: mode {} deck share {deck:.3} (heave {:.3}, lateral {:.3}, torsion {:.3})", mode.number, s[0], s[1], s[2]);
        if shape.starts_with("tower") {
            assert!(deck < TOWER_MODE_SHARE, "{shape}: deck share {deck}");
            continue;
        }
        assert!(deck > DECK_MODE_SHARE, "{shape}: deck share {deck}");
        let dominant = ["heave", "lateral", "torsion"][(0..3).max_by(|&i, &j| s[i].total_cmp(&s[j])).unwrap()];
        assert!(shape.contains(dominant), "{shape}: the deck moves mostly in {dominant}");
        assert_eq!(shape.starts_with("symmetric"), *symmetric, "{shape}: symmetry of its {dominant}");
    }
    let matched: Vec<usize> = TABLE_5.iter().map(|(shape, _)| first(&m, shape).number).collect();
    let mode_8 = TABLE_5[7].1;
    let distance = (first(&m, TABLE_5[7].0).frequency_hz - mode_8).abs();
    for (number, f, s, _) in &shares {
        let deck: f64 = s.iter().sum();
        if !matched.contains(number) && deck > TOWER_MODE_SHARE && s[0] > s[1] && s[0] > s[2] {
            assert!((f - mode_8).abs() > distance, "mode {number} at {f} Hz moves the deck mostly in heave, nearer Table 5's {mode_8} Hz");
        }
    }
}

/// Without `analysis.modes` the engine follows heave and torsion modes only (3 and 5 here) and
/// leaves lateral 1 out, though its section twists (0.12 of its kinetic energy in the deck's
/// twist, [`deck_energy_shares`]) and its branch is the one that flutters first: the run says
/// so, naming the mode. The preset lists it and gets no such warning.
#[test]
fn kap_shui_mun_default_modes_warn_that_lateral_1_twists() {
    let mut v = examples::example("kap-shui-mun").unwrap();
    v["analysis"].as_object_mut().unwrap().remove("modes");
    let (model, _) = analysis::parse(&v).unwrap();
    let r = analysis::run(&model, &mut |_| true).unwrap();
    let unfollowed: Vec<&String> = r.warnings.iter().filter(|w| w.contains("is not followed")).collect();
    assert_eq!(unfollowed.len(), 1, "{:?}", r.warnings);
    assert!(unfollowed[0].starts_with("mode 4 (symmetric lateral 1,"), "{}", unfollowed[0]);
    assert_eq!(r.flutter.branches.iter().map(|b| b.mode).collect::<Vec<_>>(), vec![3, 5]);
    let (model, _) = analysis::parse(&examples::example("kap-shui-mun").unwrap()).unwrap();
    let r = analysis::run(&model, &mut |_| true).unwrap();
    assert!(!r.warnings.iter().any(|w| w.contains("is not followed")), "{:?}", r.warnings);
}
