//! "Show the working": the intermediate numbers of one run, for a teaching panel.
//!
//! [`working`] takes a model and the [`RunResult`] of [`analysis::run`] on it, rebuilds the
//! structure exactly as the run did ([`analysis::deck_setup`], the same deterministic code, so the
//! same modes bit for bit) and evaluates the aerodynamic matrices at exactly the critical wind
//! speed `U_f` and reduced frequency `K_f = B omega_f / U_f` of the result. It reports:
//!
//! - the mesh, the number of unknowns and the reference axis of the section motion;
//! - the natural modes used (number, name, frequency) with two generalised masses:
//!   `psi^T M psi` of the mass-normalised mode the analysis uses (1 up to rounding: psi is in
//!   m/sqrt(kg), so the product is a pure number), and the physical generalised mass `M* = 1/s^2` [kg] of
//!   the same shape scaled to a largest vertical displacement of 1 m, where `s` is the largest
//!   `|w|` of the mass-normalised mode over every nodal line at [`analysis::SHAPE_SAMPLES`] span
//!   points (a section: the largest of `|h|` and `b |alpha|`, b = B/2). For the first heave mode
//!   of a simply supported uniform deck `M* = m L / 2`, for the first torsion mode `m L / 6`;
//! - at the flutter point: `K_f` and Theodorsen's `k = K_f/2` (and `C(k)` for flat-plate
//!   derivatives), all 18 derivatives H1..H6, A1..A6, P1..P6 (and, for a section, the same moved
//!   to the elastic axis, as the sweep uses them), the per-unit-span matrices on the section
//!   motion `(p, h, alpha)` and the modal aerodynamic stiffness and damping `Psi^T K_aer Psi`,
//!   `Psi^T C_aer Psi` (n_m x n_m; the self-excited forces are `K_aer d + C_aer d'`, so the
//!   system matrices are `K_s - K_aer`, `C_s - C_aer`). A full-mode run works on all unknowns; its
//!   matrices are shown projected on the same natural modes for display, and the notes say so.
//!   A section shows its 2 x 2 matrices on `(h, alpha)`;
//! - the eigenvalue `lambda = mu + i omega` of the critical branch at `U_f` as the sweep converged
//!   it, its logarithmic decrement, and the wind speeds the root finder tried.

use nalgebra::{DMatrix, DVector, Matrix3};
use serde::Serialize;

use crate::aero;
use crate::analysis::{self, ComplexValue, RunResult};
use crate::error::Error;
use crate::model::{AeroLoad, Derivatives, Method, Model};
use crate::structure::section_load::{self, SectionLoad};
use crate::Result;

/// A named number.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct NamedValue {
    /// Name, e.g. `H1`.
    pub name: String,
    /// Value.
    pub value: f64,
}

/// A natural mode used by the analysis.
#[derive(Clone, Debug, Serialize)]
pub struct WorkingMode {
    /// Mode number (1 = lowest).
    pub number: usize,
    /// Name, e.g. `symmetric heave 1`.
    pub shape: String,
    /// Natural frequency f [Hz].
    pub frequency_hz: f64,
    /// Angular frequency omega [rad/s].
    pub angular_frequency: f64,
    /// Generalised mass `psi^T M psi` [-] of the mass-normalised mode the analysis uses (1 up to rounding).
    pub generalised_mass: f64,
    /// Largest vertical displacement s of the mass-normalised mode [m / sqrt(kg)].
    pub largest_displacement: f64,
    /// Physical generalised mass M* = 1/s^2 of the mode scaled to a largest vertical displacement of 1 m [kg].
    pub unit_displacement_mass: f64,
}

/// Mesh of a deck run.
#[derive(Clone, Debug, Serialize)]
pub struct MeshWorking {
    /// Strips across the width.
    pub strips: usize,
    /// Spline sections along the span.
    pub sections: usize,
    /// Free unknowns after the supports.
    pub unknowns: usize,
    /// The nodal line given as `loaded_line` (the reference axis), if any.
    pub loaded_line: Option<usize>,
    /// Reference axis x_r [m] from the leading edge: the heave h of the section motion is taken
    /// there (mid-width unless `loaded_line` is given).
    pub reference_axis_x: f64,
    /// Spline discretisation of the section load along the span.
    pub aero_load: AeroLoad,
}

/// The numbers at the flutter point.
#[derive(Clone, Debug, Serialize)]
pub struct FlutterWorking {
    /// Critical wind speed U_f [m/s] (the result's).
    pub critical_wind_speed: f64,
    /// Critical frequency f_f [Hz] (the result's).
    pub critical_frequency_hz: f64,
    /// Mode number of the branch that flutters.
    pub critical_branch: Option<usize>,
    /// Reduced frequency K_f = B omega_f / U_f on the full width [-] (the result's).
    pub reduced_frequency: f64,
    /// Theodorsen's half-chord reduced frequency k = K_f / 2 [-].
    pub theodorsen_k: f64,
    /// Theodorsen's function C(k) = F + i G, for flat-plate derivatives.
    pub theodorsen_c: Option<ComplexValue>,
    /// The 18 derivatives H1..H6, A1..A6, P1..P6 at K_f about mid-width (this tool's convention).
    pub derivatives: Vec<NamedValue>,
    /// For a section: the derivatives moved to the elastic axis, as the sweep uses them.
    pub derivatives_at_axis: Option<Vec<NamedValue>>,
    /// Deck: per-unit-span K_aer on the section motion (p, h, alpha) [N/m^2 per unit motion].
    pub line_stiffness: Option<Vec<Vec<f64>>>,
    /// Deck: per-unit-span C_aer on (p, h, alpha).
    pub line_damping: Option<Vec<Vec<f64>>>,
    /// Aerodynamic stiffness on the coordinates (`Psi^T K_aer Psi`, or on (h, alpha) for a section).
    pub aero_stiffness: Vec<Vec<f64>>,
    /// Aerodynamic damping on the coordinates (`Psi^T C_aer Psi`, or on (h, alpha)).
    pub aero_damping: Vec<Vec<f64>>,
    /// Structural mass on the coordinates (identity for mass-normalised modes).
    pub structural_mass: Vec<Vec<f64>>,
    /// Structural stiffness on the coordinates (diag omega_i^2 for modes).
    pub structural_stiffness: Vec<Vec<f64>>,
    /// Structural damping on the coordinates (multi-mode diag 2 zeta omega_i; a section's own);
    /// `null` for full-mode, whose Rayleigh damping acts on all unknowns.
    pub structural_damping: Option<Vec<Vec<f64>>>,
    /// Eigenvalue lambda = mu + i omega [1/s] of the critical branch at U_f, as the sweep converged it.
    pub eigenvalue: Option<ComplexValue>,
    /// Logarithmic decrement delta = -2 pi mu / omega [-] at U_f (zero to the refinement tolerance).
    pub log_decrement: Option<f64>,
    /// Wind speeds tried by the root finder refining U_f [m/s], in order.
    pub refinement: Vec<f64>,
}

/// The working of one run.
#[derive(Clone, Debug, Serialize)]
pub struct Working {
    /// `deck`, `section` or `modal`.
    pub model_kind: String,
    /// Multi-mode or full-mode (deck only).
    pub method: Option<Method>,
    /// Names of the coordinates the matrices act on, e.g. `mode 1 (symmetric heave 1)` or `h [m]`.
    pub coordinates: Vec<String>,
    /// Mesh (deck only).
    pub mesh: Option<MeshWorking>,
    /// Unknowns of the analysis (the result's).
    pub unknowns: usize,
    /// Natural modes used.
    pub modes: Vec<WorkingMode>,
    /// The numbers at the flutter point; `null` when there is no flutter (see `no_flutter_reason`).
    pub flutter: Option<FlutterWorking>,
    /// Why there is no flutter point.
    pub no_flutter_reason: Option<String>,
    /// Notes on reading the numbers.
    pub notes: Vec<String>,
}

fn rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows()).map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect()).collect()
}

fn rows3(m: &Matrix3<f64>) -> Vec<Vec<f64>> {
    (0..3).map(|i| (0..3).map(|j| m[(i, j)]).collect()).collect()
}

fn named(d: &aero::FlutterDerivatives) -> Vec<NamedValue> {
    let all = d.h.iter().chain(d.a.iter()).chain(d.p.iter());
    aero::DERIVATIVE_NAMES.iter().zip(all).map(|(n, v)| NamedValue { name: n.to_string(), value: *v }).collect()
}

/// What is common to deck and section at the flutter point.
fn flutter_common(model: &Model, r: &RunResult) -> Result<Option<(f64, f64, f64, FlutterWorking)>> {
    let f = &r.flutter;
    let (Some(u), Some(fr), Some(k)) = (f.critical_wind_speed, f.critical_frequency_hz, f.critical_reduced_frequency) else {
        return Ok(None);
    };
    let step = || format!("the working at the flutter point U = {u} m/s");
    let theodorsen_c = match &model.derivatives {
        Derivatives::Theodorsen(kind) => {
            let (re, im) = aero::theodorsen(*kind, 0.5 * k).map_err(|e| e.at(step()))?;
            Some(ComplexValue { re, im })
        }
        Derivatives::Table(_) | Derivatives::QuasiSteady(_) => None,
    };
    let d = aero::Source::new(&model.derivatives)?.at(k).map_err(|e| e.at(step()))?.0;
    let log_decrement = f.critical_eigenvalue.map(|l| -2.0 * std::f64::consts::PI * l.re / l.im);
    Ok(Some((
        u,
        fr,
        k,
        FlutterWorking {
            critical_wind_speed: u,
            critical_frequency_hz: fr,
            critical_branch: f.critical_branch,
            reduced_frequency: k,
            theodorsen_k: 0.5 * k,
            theodorsen_c,
            derivatives: named(&d),
            derivatives_at_axis: None,
            line_stiffness: None,
            line_damping: None,
            aero_stiffness: Vec::new(),
            aero_damping: Vec::new(),
            structural_mass: Vec::new(),
            structural_stiffness: Vec::new(),
            structural_damping: None,
            eigenvalue: f.critical_eigenvalue,
            log_decrement,
            refinement: f.refinement.clone(),
        },
    )))
}

/// The working of run `result` of `model` (the result must come from `analysis::run(model, ..)`;
/// a result with another number of unknowns is refused, field `result`).
pub fn working(model: &Model, result: &RunResult) -> Result<Working> {
    let reason = crate::analysis::study::no_flutter_reason(model, result);
    match &model.section {
        Some(section) => section_working(model, section, result, reason),
        None => match &model.modal {
            Some(m) => modal_working(model, m, result, reason),
            None => deck_working(model, result, reason),
        },
    }
}

/// The working of a modal model: its chosen modes and their matrices at the flutter point, on
/// the modes scaled to unit generalised mass.
fn modal_working(model: &Model, m: &crate::model::ModalModel, result: &RunResult, reason: Option<String>) -> Result<Working> {
    let modes = analysis::modes(model)?.modes;
    let used: Vec<usize> = model.analysis.modes.clone().unwrap_or_else(|| (1..=m.modes.len()).collect());
    if used.len() != result.unknowns {
        return Err(Error::field("result", result.unknowns, format!("unknowns differ from the model's ({}): the result is of another model", used.len())));
    }
    let wmodes = used
        .iter()
        .map(|&k| {
            let mode = &m.modes[k - 1];
            let largest = mode.vertical.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
            working_mode(&modes[k - 1], 1.0, largest / mode.generalized_mass.sqrt())
        })
        .collect();
    let flutter = flutter_common(model, result)?.map(|(u, _, k, mut w)| -> Result<FlutterWorking> {
        let reference = aero::Reference { width: m.width, offset: m.elastic_axis, mid_width: None, height: 0.0 };
        w.derivatives_at_axis = Some(named(&analysis::Forces::new(model, reference)?.derivatives(m.width, u, k)?));
        let (_, [ks, cs, ka, ca]) = analysis::modal_model_matrices(model, m, u, k)?;
        w.aero_stiffness = rows(&ka);
        w.aero_damping = rows(&ca);
        w.structural_mass = rows(&DMatrix::identity(ks.nrows(), ks.nrows()));
        w.structural_stiffness = rows(&ks);
        w.structural_damping = Some(rows(&cs));
        Ok(w)
    });
    let flutter = flutter.transpose()?;
    Ok(Working {
        model_kind: "modal".into(),
        method: Some(Method::MultiMode),
        coordinates: used.iter().map(|&k| format!("mode {} ({})", k, modes[k - 1].shape)).collect(),
        mesh: None,
        unknowns: result.unknowns,
        modes: wmodes,
        flutter,
        no_flutter_reason: reason,
        notes: vec![
            "modes are scaled to unit generalised mass, psi = phi / sqrt(M); unit-displacement mass: the mode scaled to a largest |h| of 1 m".into(),
            "aerodynamic matrices are the integrals along the deck of psi^T K_aer psi and psi^T C_aer psi (the model's integration rule)".into(),
        ],
    })
}

/// A mode used by the analysis with its generalised mass `psi^T M psi` and the largest
/// displacement `s` of its mass-normalised shape.
fn working_mode(m: &crate::structure::modal::Mode, generalised_mass: f64, largest_displacement: f64) -> WorkingMode {
    let s = largest_displacement;
    WorkingMode {
        number: m.number,
        shape: m.shape.clone(),
        frequency_hz: m.frequency_hz,
        angular_frequency: m.angular_frequency,
        generalised_mass,
        largest_displacement: s,
        unit_displacement_mass: if s > 0.0 { 1.0 / (s * s) } else { 0.0 },
    }
}

/// The working of a section: its two modes and its 2 x 2 matrices on `(h, alpha)`.
fn section_working(model: &Model, section: &crate::model::Section, result: &RunResult, reason: Option<String>) -> Result<Working> {
    let st = analysis::section_matrices(section);
    let modes = analysis::modes(model)?.modes;
    let b = section.width / 2.0;
    let wmodes = modes
        .iter()
        .map(|m| {
            let v = &m.vector;
            let gm = (v.transpose() * &st.mass * v)[(0, 0)];
            working_mode(m, gm, v[0].abs().max(b * v[1].abs()))
        })
        .collect();
    let flutter = flutter_common(model, result)?.map(|(u, _, k, mut w)| -> Result<FlutterWorking> {
        let forces = analysis::Forces::new(model, analysis::section::section_reference(section))?;
        w.derivatives_at_axis = Some(named(&forces.derivatives(section.width, u, k)?));
        let (ka, ca) = analysis::section_aero_matrices(model, section, u, k)?;
        w.aero_stiffness = rows(&ka);
        w.aero_damping = rows(&ca);
        w.structural_mass = rows(&st.mass);
        w.structural_stiffness = rows(&st.stiffness);
        w.structural_damping = Some(rows(&st.damping));
        Ok(w)
    });
    let flutter = flutter.transpose()?;
    Ok(Working {
        model_kind: "section".into(),
        method: None,
        coordinates: ["h [m], heave of the elastic axis, up", "alpha [rad], pitch nose-up", "p [m], sway, downwind"][..st.mass.nrows()]
            .iter()
            .map(|c| c.to_string())
            .collect(),
        mesh: None,
        unknowns: result.unknowns,
        modes: wmodes,
        flutter,
        no_flutter_reason: reason,
        notes: vec![
            "a section's matrices act on (h, alpha) at the elastic axis, not on modal amplitudes".into(),
            "unit-displacement mass: the mode scaled so the larger of |h| and b |alpha| is 1 m".into(),
        ],
    })
}

/// The working of a deck: its mesh, the modes used and the matrices projected on them.
fn deck_working(model: &Model, result: &RunResult, reason: Option<String>) -> Result<Working> {
    working_on(model, result, &analysis::deck_setup(model)?, reason)
}

/// The working of deck run `result` of `model` on its structure `setup` as the run built it (the
/// page keeps it from [`analysis::analyse`], so opening the panel builds nothing again).
pub fn working_deck(model: &Model, result: &RunResult, setup: &analysis::DeckSetup) -> Result<Working> {
    working_on(model, result, setup, crate::analysis::study::no_flutter_reason(model, result))
}

fn working_on(model: &Model, result: &RunResult, setup: &analysis::DeckSetup, reason: Option<String>) -> Result<Working> {
    if setup.deck.unknowns() != result.unknowns {
        return Err(Error::field(
            "result",
            result.unknowns,
            format!("unknowns differ from the model's ({}): the result is of another model", setup.deck.unknowns()),
        ));
    }
    let deck = &setup.deck;
    let used: Vec<&crate::structure::modal::Mode> = setup.chosen.iter().map(|&n| &setup.modes[n - 1]).collect();
    let wmodes: Vec<WorkingMode> = used
        .iter()
        .map(|m| {
            let v = &m.vector;
            // The whole bridge's mass when there are towers (its modes span its unknowns).
            let gm = match &setup.bridge {
                Some(b) => v.dot(&b.mass.mul_vector(v)),
                None => v.dot(&deck.mass_band.mul_vector(v)),
            };
            working_mode(m, gm, largest_vertical(deck, v))
        })
        .collect();
    let method = model.analysis.method;
    let flutter = flutter_common(model, result)?.map(|(u, _, k, w)| deck_flutter(model, setup, &used, u, k, w)).transpose()?;
    let mut notes = vec![
        "modes are mass normalised (psi^T M psi = 1); unit-displacement mass: the mode scaled to a largest |w| of 1 m over the nodal lines".into(),
        "self-excited forces are K_aer d + C_aer d'; the system matrices are K_s - K_aer and C_s - C_aer".into(),
        "line matrices act on the section motion (p, h, alpha): the least-squares rigid-body motion of the cross-section, h at the reference axis".into(),
    ];
    if method == Method::FullMode {
        notes.push(format!(
            "full-mode works on all {} unknowns; the matrices shown are projected on the natural modes {:?} for display",
            result.unknowns,
            setup.chosen
        ));
    }
    Ok(Working {
        model_kind: "deck".into(),
        method: Some(method),
        coordinates: used.iter().map(|m| format!("mode {} ({})", m.number, m.shape)).collect(),
        mesh: Some(MeshWorking {
            strips: model.mesh.strips,
            sections: model.mesh.sections,
            unknowns: deck.unknowns(),
            loaded_line: model.loaded_line,
            reference_axis_x: setup.kinematics.axis,
            aero_load: model.aero_load,
        }),
        unknowns: result.unknowns,
        modes: wmodes,
        flutter,
        no_flutter_reason: reason,
        notes,
    })
}

/// Largest `|w|` of the reduced vector `v` over every nodal line at [`analysis::SHAPE_SAMPLES`]
/// points along the span.
fn largest_vertical(deck: &crate::structure::assembly::DeckModel, v: &DVector<f64>) -> f64 {
    let mut s: f64 = 0.0;
    for line in 0..deck.nodal_lines.len() {
        for i in 0..analysis::SHAPE_SAMPLES {
            let y = deck.length() * i as f64 / (analysis::SHAPE_SAMPLES - 1) as f64;
            let w = deck.displacement(v, line, y)[2];
            if w.is_finite() {
                s = s.max(w.abs());
            }
        }
    }
    s
}

/// The deck's matrices at the flutter point (`U_f = u`, `K_f = k`): the loaded line's, and the
/// aerodynamic and structural ones on the modes `used`.
fn deck_flutter(
    model: &Model,
    setup: &analysis::DeckSetup,
    used: &[&crate::structure::modal::Mode],
    u: f64,
    k: f64,
    mut w: FlutterWorking,
) -> Result<FlutterWorking> {
    let deck = &setup.deck;
    let psi = DMatrix::from_columns(&used.iter().map(|m| m.vector.clone()).collect::<Vec<_>>());
    let width = deck.width();
    let (ka, ca) = analysis::Forces::new(model, analysis::deck_reference(&setup.kinematics, width))?.matrices(width, u, k)?;
    let parts = SectionLoad::new(deck, &setup.kinematics, model.aero_load).project(&psi);
    let projected = |a: &Matrix3<f64>| section_load::projected(&parts, a);
    w.line_stiffness = Some(rows3(&ka));
    w.line_damping = Some(rows3(&ca));
    w.aero_stiffness = rows(&projected(&ka));
    w.aero_damping = rows(&projected(&ca));
    let n = used.len();
    w.structural_mass = rows(&DMatrix::identity(n, n));
    w.structural_stiffness =
        rows(&DMatrix::from_diagonal(&DVector::from_iterator(n, used.iter().map(|m| m.angular_frequency.powi(2)))));
    w.structural_damping = match model.analysis.method {
        Method::MultiMode => {
            Some(rows(&DMatrix::from_diagonal(&DVector::from_vec(analysis::modal_damping(model, &setup.modes, used)?))))
        }
        Method::FullMode => None,
    };
    Ok(w)
}
