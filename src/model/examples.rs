//! Ready-made models (presets): the paper's plate (Sec. 6.1), Hodges and Pierce's typical section,
//! decks for the classroom, the Great Belt East Bridge as a modal model and as a section with
//! the IABSE benchmark's measured derivatives, cross-section decks and the Kap Shui Mun bridge.
//! Each is the JSON the page and the command line read.

use serde_json::{json, Value};

/// Names of the examples, in the order the page lists them (those of [`EXAMPLES`]).
pub const NAMES: [&str; EXAMPLES.len()] = {
    let mut names = [""; EXAMPLES.len()];
    let mut i = 0;
    while i < EXAMPLES.len() {
        names[i] = EXAMPLES[i].0;
        i += 1;
    }
    names
};

/// A plate of a cross-section in steel.
fn steel_plate(from: usize, to: usize, thickness: f64, strips: usize) -> Value {
    json!({ "from": from, "to": to, "thickness": thickness, "material": "steel", "strips": strips })
}

/// Structural steel: E = 210 GPa, nu = 0.3, 7850 kg/m3.
fn steel() -> Value {
    json!({ "steel": { "young_modulus": 2.1e11, "poisson_ratio": 0.3, "density": 7850.0 } })
}

/// The paper's simply supported plate (Sec. 6.1): L = 300 m, B = 40 m, t = 1 m, E = 35 GPa,
/// rho = 2500 kg/m3, nu = 1/6, 2 strips x 10 sections, air 1.225 kg/m3, no structural damping,
/// multi-mode on the first symmetric heave and first torsion modes.
fn seed_plate(method: &str) -> Value {
    json!({
        "description": if method == "full_mode" {
            "The paper's simply supported thin plate (Naderian et al. 2019, Sec. 6.1) by full-mode flutter on all its unknowns (the paper's Table 2: 113.2 m/s at 0.1055 Hz). Unlike the paper's plate, it cannot slide along the span (v held at mid-width of the start end), so Table 1's 0 Hz mode is absent; no other frequency changes."
        } else {
            "The paper's simply supported thin plate (Naderian et al. 2019, Sec. 6.1): coupled heave-torsion flutter near 113 m/s, multi-mode on symmetric heave 1 and torsion 1. Unlike the paper's plate, it cannot slide along the span (v held at mid-width of the start end), so Table 1's 0 Hz mode is absent; no other frequency changes."
        },
        "deck": { "span": 300.0, "width": 40.0, "thickness": 1.0,
                  "young_modulus": 3.5e10, "poisson_ratio": 1.0 / 6.0, "density": 2500.0 },
        "mesh": { "strips": 2, "sections": 10 },
        "supports": { "start": "simply_supported", "end": "simply_supported" },
        "modes": 10,
        "air_density": 1.225,
        "damping_ratio": 0.0,
        "derivatives": { "theodorsen": "jones" },
        "aero_load": "consistent",
        "analysis": { "method": method, "modes": [1, 4] },
        "wind_speed": { "from": 1.0, "to": 150.0, "step": 1.0 },
        "buffeting": teaching_buffeting([20.0, 40.0, 60.0, 80.0], 1.0 / 40.0, Some((10.0, 6.5)))
    })
}

/// A classroom's buffeting block: the thin flat plate's static coefficients (notes Sec. 5:
/// `C_L' = 2 pi`, `C_M' = pi/2` about mid-width, nose-up, the high-reduced-velocity limits of
/// Theodorsen's `K^2 H3`, `K^2 A3`; no drag), the IABSE benchmark's wind field (von Karman, I_u
/// 0.10, I_w 0.05, L_u 200 m, L_w 20 m, the exponential admittance with c = 7), the coherence
/// decays `coherence` along the span (none for a section) and the tool's default frequency grid
/// (from the modes: it follows a student's changes of the model).
fn teaching_buffeting(speeds: [f64; 4], depth_ratio: f64, coherence: Option<(f64, f64)>) -> Value {
    let mut b = great_belt_buffeting([depth_ratio, FLAT_PLATE_STATIC[1], 0.0, 0.0, FLAT_PLATE_STATIC[4], 0.0, FLAT_PLATE_STATIC[6]], coherence);
    b["wind_speeds"] = json!(speeds);
    if let Some(o) = b.as_object_mut() {
        o.remove("spectra_wind_speed");
        o.remove("frequency_hz");
    }
    b
}

/// Great Belt East Bridge (Storebaelt, 535 + 1624 + 535 m suspension bridge, deck width 31 m) as a
/// modal model of its main span's first symmetric vertical and torsional modes.
///
/// Sources: the deck's equivalent mass 22 740 kg/m, mass moment 2.47e6 kg m2/m, frequencies
/// 0.100 Hz (vertical) and 0.278 Hz (torsion) and damping 0.3 % with air at 1.22 kg/m3 are the data
/// set of the IABSE Task Group 3.1 two-degree-of-freedom benchmark (Diana et al., Struct. Eng.
/// Int. 30(3) (2020) 401-410), as typed in the public repository
/// AakashR003/Efficient_Identification_of_Flutter_Derivatives_from_Multi_Frequency_Forced_Motion_Simulations,
/// file MultiFrequency_Study/ConstantAmplitude_M3_A2/Bridge_Properties.py ("G.Diana Benchmarks");
/// the main span 1624 m and width 31 m: Larsen, J. Wind Eng. Ind. Aerodyn. 48 (1993) 261-285.
/// Chosen here (no published FE mode shapes were found): both modes half sines over the main
/// span, 33 nodes, side spans and cables left out, so the generalised masses are
/// `m L/2 = 1.8465e7 kg` and `I L/2 = 2.0056e9 kg m2`; derivatives of the flat plate (exact
/// Theodorsen), as the benchmark's analytical aerodynamics.
fn great_belt_modal() -> Value {
    let (span, nodes) = (1624.0_f64, 33);
    let positions: Vec<f64> = (0..nodes).map(|i| span * i as f64 / (nodes - 1) as f64).collect();
    let sine: Vec<f64> = positions.iter().map(|y| (std::f64::consts::PI * y / span).sin()).collect();
    let (mass, moment) = (22_740.0, 2.47e6);
    json!({
        "description": "Great Belt East Bridge main span (1624 m, B = 31 m) as a modal model: first symmetric vertical (0.100 Hz) and torsional (0.278 Hz) modes, mass 22740 kg/m and 2.47e6 kg m2/m, damping 0.3 %, air 1.22 kg/m3 (IABSE TG3.1 benchmark data set, Diana et al. 2020). Chosen here: half-sine shapes over the main span (no published FE shapes were found), flat-plate derivatives (exact Theodorsen).",
        "modal": {
            "width": 31.0,
            "positions": positions,
            "integration": "trapezoidal",
            "modes": [
                { "name": "V1", "frequency_hz": 0.100, "generalized_mass": mass * span / 2.0, "vertical": sine.clone() },
                { "name": "T1", "frequency_hz": 0.278, "generalized_mass": moment * span / 2.0, "torsion": sine }
            ]
        },
        "air_density": 1.22,
        "damping_ratio": 0.003,
        "derivatives": { "theodorsen": "exact" },
        "wind_speed": { "from": 5.0, "to": 120.0, "step": 1.0 }
    })
}

/// Reduced velocities `U/(f B)` of the measured derivative rows of [`great_belt_section`].
const GREAT_BELT_REDUCED_VELOCITY: [f64; 7] = [5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0];

/// The Great Belt deck's measured derivatives of the IABSE TG3.1 benchmark, Part 2, in the
/// benchmark's (Politecnico di Milano) form, one row per [`GREAT_BELT_REDUCED_VELOCITY`]:
/// `h1*..h6*` (lift), `a1*..a6*` (moment), `p1*..p6*` (drag), each force's columns in the order of
/// the motions z', theta', theta, z, y', y (heave velocity and so on; y is the sway). Typed in from
/// the arrays `HH`, `AA`, `PP` of `tests/models/model_11c/AD_funs_SB_scanlan.pkl` in the WAWI
/// package (github.com/knutankv/wawi, MIT licence), which holds them for its test of the
/// benchmark's 3-DOF step; read from the file's opcode listing (`python3 -m pickletools`), the file
/// itself was never loaded.
const GREAT_BELT_POLIMI: [[[f64; 6]; 7]; 3] = [
    [
        [5.354, -0.111, 5.098, 0.847, 0.264, -0.247],
        [4.372, 0.600, 4.383, -1.035, 0.124, -0.265],
        [4.396, 1.079, 4.478, -1.656, 0.108, -0.221],
        [4.494, 1.380, 4.600, -2.094, 0.079, -0.147],
        [4.567, 1.645, 4.688, -2.195, 0.176, 0.111],
        [4.640, 1.726, 4.720, -2.663, 0.004, -0.086],
        [4.752, 1.827, 4.756, -3.009, 0.130, 0.365],
    ],
    [
        [1.174, 0.527, 1.345, -0.050, 0.050, -0.008],
        [1.100, 0.525, 1.121, -0.201, 0.046, 0.004],
        [1.156, 0.622, 1.161, -0.295, 0.051, 0.009],
        [1.194, 0.699, 1.199, -0.380, 0.048, 0.026],
        [1.221, 0.752, 1.223, -0.430, 0.061, 0.038],
        [1.235, 0.776, 1.233, -0.493, 0.043, 0.063],
        [1.245, 0.787, 1.249, -0.600, 0.042, 0.091],
    ],
    [
        [0.048, -0.056, 0.067, 0.042, 0.672, 0.160],
        [0.021, -0.061, 0.248, 0.068, 0.436, 0.006],
        [0.008, -0.076, 0.267, 0.100, 0.277, -0.030],
        [-0.001, -0.091, 0.271, 0.106, 0.230, 0.006],
        [0.003, -0.099, 0.269, 0.138, 0.195, -0.010],
        [-0.013, -0.106, 0.270, 0.133, 0.193, 0.044],
        [-0.011, -0.116, 0.272, 0.214, 0.181, 0.019],
    ],
];

/// The Great Belt East Bridge deck as a three-degree-of-freedom section with measured
/// derivatives: the IABSE Task Group 3.1 benchmark, Part 2 (Diana et al., "IABSE Task Group 3.1
/// benchmark results. Part 2: numerical analysis of a three-degree-of-freedom bridge deck section
/// based on experimental aerodynamics", Struct. Eng. Int. 30(3), 2020). Section data as WAWI's
/// model of that step (tests/models/model_11c: mass 22740 kg/m, 2.47e6 kg m2/m, stiffnesses
/// giving 0.052, 0.100 and 0.278 Hz, damping 0.3 %, B 31 m, air 1.22 kg/m3).
///
/// From the benchmark's form ([`GREAT_BELT_POLIMI`]) to Scanlan's with `v = U/(omega B) =
/// (U/(f B))/(2 pi)`, as WAWI's conversion (`convert_polimi_to_scanlan`, disassembled from the same
/// file): damping terms `X = -v x*` (H1 = -v h1*, H2 = -v h2*, H5 = -v h5*, the same for A; P1 =
/// -v p5*, P2 = -v p2*, P5 = -v p1*), `X3 = v^2 x3*`, displacement terms `(pi/2) x*` (H4, H6, A4,
/// A6 from the 4th and 6th columns; P4 = (pi/2) p6*, P6 = (pi/2) p4*). The result has this tool's
/// signs (h up, alpha nose-up, p downwind): K^2 H3, K^2 A3 and K^2 P3 of the last row (4.75, 1.25,
/// 0.27) are the benchmark's static slopes dC_L/dalpha = 4.37, dC_M/dalpha = 1.17 and
/// (D/B) dC_D/dalpha = 0.27 (WAWI's aero_sections.json) with the right signs, and H1..A4 have
/// the flat plate's signs (tests/aero_table.rs checks both).
fn great_belt_section() -> Value {
    use std::f64::consts::FRAC_PI_2;
    let mut columns = serde_json::Map::new();
    for (force, letter) in ["H", "A", "P"].iter().enumerate() {
        // Scanlan's index k (1..6) takes the benchmark's column COLUMN[k - 1] times its factor.
        let column: [usize; 6] = if force == 2 { [4, 1, 2, 5, 0, 3] } else { [0, 1, 2, 3, 4, 5] };
        for (k, &c) in column.iter().enumerate() {
            let values: Vec<f64> = GREAT_BELT_REDUCED_VELOCITY
                .iter()
                .zip(&GREAT_BELT_POLIMI[force])
                .map(|(ur, row)| {
                    let v = ur / (2.0 * std::f64::consts::PI);
                    match k {
                        0 | 1 | 4 => -v * row[c],
                        2 => v * v * row[c],
                        _ => FRAC_PI_2 * row[c],
                    }
                })
                .collect();
            columns.insert(format!("{letter}{}", k + 1), json!(values));
        }
    }
    let (mass, moment) = (22_740.0, 2.47e6);
    json!({
        "description": "Great Belt East Bridge deck section with measured flutter derivatives (all 18, U/(f B) = 5 to 35): the IABSE Task Group 3.1 benchmark, Part 2 (Diana et al., Struct. Eng. Int. 30(3), 2020), which finds flutter at 72.3 m/s. B = 31 m, 22740 kg/m, 2.47e6 kg m2/m, sway 0.052 Hz, heave 0.100 Hz, torsion 0.278 Hz, damping 0.3 %, air 1.22 kg/m3. Numbers typed in from the open WAWI package's test of this benchmark step (github.com/knutankv/wawi, MIT licence), converted from the benchmark's Politecnico di Milano form to Scanlan's (h up, alpha nose-up, p downwind). Chosen here: derivatives and masses about mid-width, monotone cubic interpolation between the rows.",
        "section": { "width": 31.0, "mass": mass, "mass_moment": moment,
                     "lateral_frequency_hz": 0.052, "heave_frequency_hz": 0.100, "torsion_frequency_hz": 0.278,
                     "lateral_damping_ratio": 0.003, "heave_damping_ratio": 0.003, "torsion_damping_ratio": 0.003 },
        "air_density": 1.22,
        "derivatives": { "table": { "convention": "this_tool", "interpolation": "monotone_cubic",
                                    "reduced_velocity": GREAT_BELT_REDUCED_VELOCITY, "columns": columns } },
        "wind_speed": { "from": 5.0, "to": 85.0, "step": 1.0 },
        "buffeting": great_belt_buffeting(GREAT_BELT_STATIC, None)
    })
}

/// The Great Belt deck's static coefficients at 0 deg of the IABSE TG3.1 benchmark (Diana et
/// al. 2020, Part 2), as the open wawi package types them for its test of step 11c
/// (knutankv/wawi, tests/models/model_11c/aero_sections.json, commit 395f0fd): D = 4 m on
/// B = 31 m, C_D 0.59675 and its slope 2.0925 /rad, C_L 0.067 and 4.37 /rad, C_M 0.028 and
/// 1.17 /rad, in this tool's convention (h up, alpha nose-up: the moment slope's sign agrees
/// with the measured derivatives' K^2 A3 of the last row, 1.25).
const GREAT_BELT_STATIC: [f64; 7] = [4.0 / 31.0, 0.59675, 2.0925, 0.067, 4.37, 0.028, 1.17];

/// The thin flat plate's static coefficients (notes Sec. 5): `C_L' = 2 pi` and, about mid-width
/// with the lift at the quarter chord, `C_M' = pi/2` (nose-up positive: the high-reduced-velocity
/// limits `K^2 H3 -> 2 pi`, `K^2 A3 -> pi/2` of Theodorsen's derivatives), no drag; the depth
/// ratio only scales the drag, here the Great Belt's 4/31.
const FLAT_PLATE_STATIC: [f64; 7] = [4.0 / 31.0, 0.0, 0.0, 0.0, 2.0 * std::f64::consts::PI, 0.0, std::f64::consts::FRAC_PI_2];

/// The wind field of the IABSE TG3.1 buffeting steps (Diana et al. 2020; as the wawi tests of
/// steps 11c and 2a give it, knutankv/wawi tests/test_IABSE_step11c.py and _step2a.py, commit
/// 395f0fd): von Karman, I_u 0.10, I_w 0.05, L_u 200 m, L_w 20 m, the exponential admittance
/// with c = 7, at 15, 30, 45 and 60 m/s; `coherence` the decays C_u, C_w along the span (2a:
/// 10 and 6.5; a section has none). Frequencies 0.001 to 1 Hz every 0.125 mHz (7993), fine
/// enough for the sway mode's resonance (0.052 Hz, in-wind damping about 0.6 %: half-power
/// width 0.6 mHz).
fn great_belt_buffeting(c: [f64; 7], coherence: Option<(f64, f64)>) -> Value {
    let mut turbulence = json!({ "spectrum": "von_karman", "intensity": { "u": 0.10, "w": 0.05 }, "length_scale": { "u": 200.0, "w": 20.0 } });
    if let Some((u, w)) = coherence {
        turbulence["coherence_decay"] = json!({ "u": u, "w": w });
    }
    json!({
        "wind_speeds": [15.0, 30.0, 45.0, 60.0],
        "turbulence": turbulence,
        "static_coefficients": { "depth_ratio": c[0], "drag": c[1], "drag_slope": c[2], "lift": c[3], "lift_slope": c[4], "moment": c[5], "moment_slope": c[6] },
        "admittance": { "kind": "exponential", "decay": 7.0 },
        "frequency_hz": { "from": 0.001, "to": 1.0, "count": 7993 },
        "spectra_wind_speed": 45.0,
        "duration_s": 600.0
    })
}

/// The Kap Shui Mun deck's torsion constant J [m^4], fitted to Table 5's first symmetric
/// torsion (0.7526 Hz): the first of the preset's two fitted numbers.
pub const KSM_TORSION_CONSTANT: f64 = 29.7;
/// The Kap Shui Mun towers' upper legs' second moment across the bridge [m^4] (above the
/// cross-beam under the deck), fitted to Table 5's first tower sway (0.2113, 0.2409 Hz): the
/// second fitted number.
pub const KSM_LEG_INERTIA_ACROSS: f64 = 18.0;
/// The Kap Shui Mun towers' chosen leg section, a hollow rectangle 9 m along the bridge by 6 m
/// across with 0.8 m walls: `(A [m^2], I_along [m^4], I_across [m^4])` =
/// `(9 x 6 - 7.4 x 4.4, (6 x 9^3 - 4.4 x 7.4^3) / 12, (9 x 6^3 - 7.4 x 4.4^3) / 12)`, rounded.
pub const KSM_LEG_SECTION: (f64, f64, f64) = (21.44, 215.9, 109.5);
/// Height of the cross-beam under the deck z [m], the top of the towers' lower legs.
pub const KSM_LOWER_LEGS_TOP: f64 = -8.0;

/// The Kap Shui Mun bridge, the paper's second case (Sec. 6.2, Tables 4 and 5): a cable-stayed
/// bridge of 80 + 80 + 430 + 80 + 80 m, as one strip model of deck, towers, piers and 176 stays.
/// Sources: N2019 = the paper (Naderian et al., Computers and Structures 212 (2019) 145-161);
/// W = the public record (Wikipedia "Kap Shui Mun Bridge"; hongkongmark.com; sinobanknote.net).
/// Every number below is cited or marked as chosen; docs/kap-shui-mun.md says how each choice
/// moves the frequencies and compares the modes with Table 5.
fn kap_shui_mun() -> Value {
    // Deck (`deck.beam`, the tool builds its box): width B = 35.7 m (N2019 6.2.2); main span E
    // 2.00e8 kPa, nu 0.3, I = 191 m4 (vertical) and 2530 m4 (lateral) (N2019 Table 4, the second
    // "vertical" row read as lateral). Mass: the erected units weigh 500 t per 8.7 m with their
    // deck slabs (W: sinobanknote.net), 57.5 t/m, plus surfacing (75 mm of asphalt on the 24 m
    // roadway, 4.1 t/m, chosen) and the railway's two tracks (1.2 t/m each, chosen): 64 t/m.
    // Mass moment: radius of gyration 12.5 m (chosen: the steel Vierendeel trusses at the deck's
    // edges carry much of the steel; the built box's walls alone give 12.3 m). Torsion constant
    // fitted to the first symmetric torsion, 0.7526 Hz (N2019 Table 5): fitted number 1 of 2.
    let b: f64 = 35.7;
    let (i_vert, i_lat) = (191.0, 2530.0);
    let main_mass = 64.0e3;
    let main_moment = main_mass * 12.5 * 12.5;
    let torsion = KSM_TORSION_CONSTANT;
    let depth = crate::structure::section::beam::deck_depth(b, i_vert, i_lat).expect("Table 4's inertias give a box");
    // Side spans, 0-160 m and 590-750 m (N2019 Table 4: E 3.00e7 kPa, nu 0.2, I 363 and 5560
    // m4), a prestressed concrete box (W) at the main span's depth (the nodal lines run straight
    // along the deck). Mass: 40 m2 of concrete at 2500 kg/m3 (chosen: two slabs 0.4 m thick
    // across B and four 0.5 m webs) plus the main span's 6.5 t/m of surfacing and rail, 106.5
    // t/m; radius of gyration 12.5 m (chosen, at least what the built box's walls carry). Table 4
    // gives no J: the side spans keep the main span's G J (chosen, so that the one torsion fit
    // sets both; concrete's G = E / 2.4).
    let side_mass = 106.5e3;
    let side_moment = side_mass * 12.5 * 12.5;
    let side_torsion = torsion * (2.0e11 / 2.6) / (3.0e10 / 2.4);
    let side_span = |from: f64, to: f64| {
        json!({"name": "side spans", "from": from, "to": to,
               "beam": {"material": "side spans", "mass": side_mass, "mass_moment": side_moment,
                        "inertia_vertical": 363.0, "inertia_lateral": 5560.0, "torsion_constant": side_torsion}})
    };
    // Stays: 176 (W) = 2 towers x 2 planes x 2 sides x 22; each sized for its dead load (a plane
    // carries half the deck's weight) at 550 MPa, about 0.3 of the strands' 1860 MPa (chosen);
    // main-span anchors every 8.7 m, the length of the erected deck units (W), back-span anchors
    // every 6.4 m (chosen, to reach the end pier), tower anchors 2 m apart below z = 95 m (chosen).
    let stress = 5.5e8;
    let plane = |mass: f64| mass * crate::structure::cable::GRAVITY / 2.0;
    let layout = |tower: usize, side: &str, spacing: f64, mass: f64| {
        json!({"tower": tower, "layout": "semi_fan", "side": side, "count": 22, "first": 20.0, "spacing": spacing,
               "top": 95.0, "tower_spacing": 2.0, "dead_load": plane(mass), "material": "strand", "stress": stress})
    };
    // Towers: H-shaped, 150 m tall (W), at 160 and 590 m (80 + 80 and 750 - 160, W); the deck's
    // top at z = 0, so with the 47 m navigation clearance (W) and the box depth the pile caps are
    // at z = -53 m and the tops at 97 m. Legs through the deck's top edges (nodes 0 and 1) of a
    // chosen section (KSM_LEG_SECTION); below the cross-beam under the deck (the lower legs,
    // `segments`) its own inertia across, above it the inertia across fitted to the towers'
    // first sway (N2019 Table 5 modes 1-2): fitted number 2 of 2; G50 concrete (W), E 34 GPa
    // (chosen). Cross-beams under the deck and at the top (chosen). At the towers the deck is held across only (wind bearings), carried vertically
    // by the stays alone (a floating deck, chosen: no record of the bearings was found; with
    // vertical bearings at the towers Table 5's mode 8, a heave mode near 1.0 Hz, has no
    // counterpart below 2.0 Hz, docs/kap-shui-mun.md).
    let (leg_area, leg_along, leg_across) = KSM_LEG_SECTION;
    let tower = |name: &str, at: f64| {
        json!({"name": name, "at": at, "legs": [0, 1], "base": -53.0, "top": 97.0, "area": leg_area,
               "inertia_along": leg_along, "inertia_across": KSM_LEG_INERTIA_ACROSS, "material": "concrete", "sections": 10,
               "connection": ["u"],
               "segments": [{"to": KSM_LOWER_LEGS_TOP, "inertia_across": leg_across}],
               "cross_beams": [{"height": KSM_LOWER_LEGS_TOP, "area": 10.0, "inertia": 20.0}, {"height": 90.0, "area": 8.0, "inertia": 10.0}]})
    };
    // Piers: one in each back span, 80 m from each tower (W), under the bottom flange (nodes 3
    // and 2), 12 m2 and 40 m4 (chosen), bearings holding the deck vertically and across,
    // free along and in rotation (chosen: guided bearings; vertical only lowers lateral 1 by 1 %).
    let pier = |name: &str, at: f64| {
        json!({"name": name, "at": at, "legs": [3, 2], "base": -53.0, "top": -depth, "area": 12.0,
               "inertia_along": 40.0, "inertia_across": 40.0, "material": "concrete", "sections": 4, "connection": ["u", "w"]})
    };
    json!({
        "description": "The Kap Shui Mun cable-stayed bridge (Naderian et al. 2019, Sec. 6.2): 80 + 80 + 430 + 80 + 80 m, \
            H towers 150 m high, 176 stays, B = 35.7 m, Table 4's main-span and side-span decks. Cited: spans, towers, stays, \
            clearance, B, Table 4, the erected units' 500 t per 8.7 m. Chosen (docs/kap-shui-mun.md): the deck by its beam \
            properties (deck.beam: Table 4's E, nu and inertias, 64 t/m main span, 106.5 t/m side spans), its torsion constant \
            fitted to the torsion (0.7526 Hz), stays sized for dead load at 550 MPa, the towers' lower legs of a chosen hollow section \
            (towers[].segments), the upper legs fitted to the towers' sway (0.21 Hz), piers, \
            bearings (the deck floating vertically at the towers). Flutter uses flat-plate derivatives, not the measured ones (the paper gives no numbers): \
            no flutter to 95 m/s, as the paper finds.",
        "deck": {
            "span": 750.0,
            "width": b,
            "beam": {"material": "main span", "mass": main_mass, "mass_moment": main_moment,
                     "inertia_vertical": i_vert, "inertia_lateral": i_lat, "torsion_constant": torsion},
            "materials": {
                "main span": {"young_modulus": 2.0e11, "poisson_ratio": 0.3, "density": 3880.0},
                "side spans": {"young_modulus": 3.0e10, "poisson_ratio": 0.2, "density": 3630.0},
                "concrete": {"young_modulus": 3.4e10, "poisson_ratio": 0.2, "density": 2500.0},
                "strand": {"young_modulus": 1.95e11, "poisson_ratio": 0.3, "density": 7850.0}
            },
            "segments": [side_span(0.0, 160.0), side_span(590.0, 750.0)]
        },
        "mesh": {"sections": 100},
        // Held along the span at both ends (abutments, chosen), on the bottom flange's corners.
        "supports": {"start": {"restrain": ["u", "v", "w"], "nodes": [2, 3]}, "end": {"restrain": ["u", "v", "w"], "nodes": [2, 3]}},
        // Enough modes to reach the towers' pair (Table 5 modes 9-10) and the antisymmetric
        // torsion (the text's 1.3419 Hz) past the towers' higher modes.
        "modes": 30,
        "towers": [tower("west", 160.0), tower("east", 590.0), pier("west pier", 80.0), pier("east pier", 670.0)],
        "stay_layouts": [
            layout(0, "end", 8.7, main_mass), layout(0, "start", 6.4, side_mass),
            layout(1, "start", 8.7, main_mass), layout(1, "end", 6.4, side_mass)
        ],
        "air_density": 1.225,
        // Damping ratio 0.02 (N2019 6.2.3), Rayleigh at the first symmetric heave and torsion (chosen).
        "damping_ratio": 0.02,
        "derivatives": {"theodorsen": "jones"},
        // Followed (and projected on): the first symmetric heave, lateral and torsion modes (3, 4,
        // 5; chosen). The default takes heave and torsion modes only, but lateral 1 carries 0.12
        // of its kinetic energy in the deck's twist and its branch is the one that flutters first
        // with flat-plate forces (near 285 m/s: docs/kap-shui-mun.md); without it, 380 m/s.
        "analysis": {"method": "multi_mode", "damping": "rayleigh", "modes": [3, 4, 5]},
        "wind_speed": {"from": 5.0, "to": 95.0, "step": 5.0}
    })
}

/// Hodges and Pierce's typical section (b = 1 m, rho = 1.225 kg/m3, f_alpha = 1 Hz, exact
/// Theodorsen) with heave frequency `heave_hz` [Hz] and its `description`.
fn hodges_pierce_section(heave_hz: f64, description: &str) -> Value {
    let (rho, b) = (1.225, 1.0);
    let m = 20.0 * std::f64::consts::PI * rho * b * b;
    json!({
        "description": description,
        "section": { "width": 2.0 * b, "mass": m, "mass_moment": 0.24 * m * b * b,
                     "heave_frequency_hz": heave_hz, "torsion_frequency_hz": 1.0,
                     "heave_damping_ratio": 0.0, "torsion_damping_ratio": 0.0,
                     "elastic_axis": -0.2, "mass_offset": 0.1 },
        "air_density": rho,
        "derivatives": { "theodorsen": "exact" },
        "wind_speed": { "from": 0.5, "to": 25.0, "step": 0.25 },
        "buffeting": teaching_buffeting([2.0, 4.0, 6.0, 8.0], 0.05, None)
    })
}

/// A function that writes a preset's model.
type Writer = fn() -> Value;

/// Every example: its name and the function that writes its model, in the order the page lists
/// them (the one list of names: [`NAMES`] and [`example`] read it).
const EXAMPLES: &[(&str, Writer)] = &[
    ("seed-plate", || seed_plate("multi_mode")),
    ("seed-plate-full", || seed_plate("full_mode")),
    // Hodges & Pierce, Introduction to Structural Dynamics and Aeroelasticity (2002), Sec. 5.6:
    // a = -1/5, x_alpha = e - a = 1/10, mu = m/(pi rho b^2) = 20, r^2 = 6/25,
    // sigma = omega_h/omega_alpha = 2/5; here b = 1 m, rho = 1.225, f_alpha = 1 Hz.
    ("hodges-pierce", || {
        hodges_pierce_section(
            0.4,
            "Hodges and Pierce's typical section: flutter at U/(b omega_alpha) near 2.18 with omega/omega_alpha near 0.65.",
        )
    }),
    // The classroom companion of hodges-pierce: the same section with the heave frequency
    // raised to 0.8 of the torsion frequency, so that the two modes couple at a lower speed.
    ("close-frequencies", || {
        hodges_pierce_section(
            0.8,
            "Hodges and Pierce's section with heave brought close to torsion (f_h/f_alpha = 0.8 instead of 0.4). Closer frequencies couple more easily, so flutter comes at a lower wind speed: compare with hodges-pierce.",
        )
    }),
    ("stiff-deck", || json!({
        "description": "A short, narrow deck: torsion near 1.2 Hz keeps flutter far above 150 m/s, so nothing flutters in range.",
        "deck": { "span": 100.0, "width": 20.0, "thickness": 1.0,
                  "young_modulus": 3.5e10, "poisson_ratio": 1.0 / 6.0, "density": 2500.0 },
        "mesh": { "strips": 2, "sections": 10 },
        "supports": { "start": "simply_supported", "end": "simply_supported" },
        "modes": 10,
        "air_density": 1.225,
        "damping_ratio": 0.005,
        "derivatives": { "theodorsen": "jones" },
        "analysis": { "method": "multi_mode" },
        "wind_speed": { "from": 1.0, "to": 150.0, "step": 1.0 }
    })),
    // Notes Sec. 8: heave 1 and torsion 1 of the paper's plate as a section model.
    ("plate-section", || json!({
        "description": "The paper's plate reduced to its first heave and torsion modes as a typical section.",
        "section": { "width": 40.0, "mass": 1.0e5, "mass_moment": 1.0e5 * 40.0 * 40.0 / 12.0,
                     "heave_frequency_hz": 0.0189, "torsion_frequency_hz": 0.2050 },
        "air_density": 1.225,
        "derivatives": { "theodorsen": "jones" },
        "wind_speed": { "from": 1.0, "to": 150.0, "step": 1.0 }
    })),
    ("great-belt-modal", great_belt_modal),
    ("great-belt-section", great_belt_section),
    // A single-cell steel box 30 m x 3 m (flanges 20 mm, webs 16 mm) with surfacing and
    // barriers as line masses, closely spaced cross-frames (continuous diaphragms), one 600 m
    // span: the verification box of tests/deck_box_flutter.rs on a longer span.
    ("box-girder", || json!({
        "description": "A single-cell steel box girder 30 m x 3 m (flanges 20 mm, webs 16 mm; dimensions chosen, not a real bridge) with line masses for surfacing and barriers, continuous diaphragms, one simply supported 600 m span; flat-plate derivatives on the top node at mid-width.",
        "deck": { "span": 600.0,
                  "cross_section": {
                      "nodes": [[0.0, 0.0], [15.0, 0.0], [30.0, 0.0], [30.0, -3.0], [0.0, -3.0]],
                      "plates": [steel_plate(0, 1, 0.020, 2), steel_plate(1, 2, 0.020, 2), steel_plate(2, 3, 0.016, 1),
                                 steel_plate(3, 4, 0.020, 4), steel_plate(4, 0, 0.016, 1)],
                      "line_masses": [{ "node": 0, "mass": 6000.0 }, { "node": 2, "mass": 6000.0 }, { "node": 1, "mass": 4000.0 }] },
                  "materials": steel(),
                  "diaphragms": "continuous" },
        "mesh": { "sections": 16 },
        "supports": { "start": "simply_supported", "end": "simply_supported" },
        "modes": 12,
        "air_density": 1.225,
        "damping_ratio": 0.005,
        "derivatives": { "theodorsen": "jones" },
        "analysis": { "method": "multi_mode" },
        "wind_speed": { "from": 2.0, "to": 200.0, "step": 2.0 }
    })),
    // The paper's plate (Sec. 6.1) continuous over two 150 m spans: the first bending mode is
    // each span's simply supported one, the second each span clamped at the joint.
    ("two-span-plate", || json!({
        "description": "The paper's 40 m x 1 m plate continuous over two 150 m spans, simply supported at the ends and at the joint: its first heave mode is antisymmetric (each span simply supported), the second symmetric (each span clamped at the joint). Spans this short keep torsion stiff: nothing flutters up to 150 m/s.",
        "deck": { "spans": [150.0, 150.0], "width": 40.0, "thickness": 1.0,
                  "young_modulus": 3.5e10, "poisson_ratio": 1.0 / 6.0, "density": 2500.0 },
        "mesh": { "strips": 2, "sections": [10, 10] },
        "supports": { "start": "simply_supported", "end": "simply_supported", "interior": "simply_supported" },
        "modes": 10,
        "air_density": 1.225,
        "damping_ratio": 0.0,
        "derivatives": { "theodorsen": "jones" },
        "analysis": { "method": "multi_mode" },
        "wind_speed": { "from": 1.0, "to": 150.0, "step": 1.0 }
    })),
    // Great Belt East Bridge deck. Published: width 31 m (the bridge's infobox,
    // en.wikipedia.org/wiki/Great_Belt_Bridge); mass 22 740 kg/m and mass moment
    // 2.47e6 kg m2/m of the flutter benchmark data set (secondary: public benchmark codes
    // quoting "Great Belt East", /tmp/research/presets.md Sec. 1.2). Chosen: depth 4.4 m (the
    // commonly quoted value, not checked in a primary source), the fairing outline, plate
    // thicknesses, line masses at the deck edges and middle that bring the steel's 5 687 kg/m and
    // 4.58e5 kg m2/m to the published mass and mass moment, continuous diaphragms (bulkheads
    // every few metres), and a single 600 m simply supported span: the real 1624 m main span
    // hangs from cables this model does not have.
    ("great-belt-box", || json!({
        "description": "A streamlined steel box with the Great Belt East Bridge deck's published width (31 m, Wikipedia's infobox) and the mass 22 740 kg/m and mass moment 2.47e6 kg m2/m of the Great Belt flutter benchmark data set (secondary sources). Chosen, not published: depth 4.4 m (the commonly quoted value, unchecked), the fairing outline, plate thicknesses (10-14 mm), line masses at the deck edges and middle that bring the steel to the published mass and mass moment, continuous diaphragms, and a single 600 m simply supported span (the real 1624 m main span hangs from cables, not modelled here).",
        "deck": { "span": 600.0,
                  "cross_section": {
                      "nodes": [[0.0, -1.5], [4.5, 0.0], [15.5, 0.0], [26.5, 0.0], [31.0, -1.5], [24.0, -4.4], [7.0, -4.4]],
                      "plates": [steel_plate(1, 2, 0.014, 2), steel_plate(2, 3, 0.014, 2), steel_plate(3, 4, 0.010, 1),
                                 steel_plate(4, 5, 0.010, 2), steel_plate(5, 6, 0.010, 3), steel_plate(6, 0, 0.010, 2),
                                 steel_plate(0, 1, 0.010, 1)],
                      "line_masses": [{ "node": 1, "mass": 8260.0 }, { "node": 3, "mass": 8260.0 }, { "node": 2, "mass": 533.0 }] },
                  "materials": steel(),
                  "diaphragms": "continuous" },
        "mesh": { "sections": 16 },
        "supports": { "start": "simply_supported", "end": "simply_supported" },
        "modes": 10,
        "air_density": 1.225,
        "damping_ratio": 0.003,
        "derivatives": { "theodorsen": "jones" },
        "analysis": { "method": "multi_mode" },
        "wind_speed": { "from": 5.0, "to": 200.0, "step": 5.0 }
    })),
    ("kap-shui-mun", kap_shui_mun),
];

/// The model JSON of example `name` (its `name` field set to it), or `None` for an unknown name.
pub fn example(name: &str) -> Option<Value> {
    let (name, write) = EXAMPLES.iter().find(|(n, _)| *n == name)?;
    let mut model = write();
    model["name"] = json!(name);
    Some(model)
}
