//! The whole analysis of a model, as the page and the command line call it: modes, then the
//! flutter sweep (multi-mode, full-mode or section model), estimates and warnings.
//!
//! Multi-mode (paper Eq. 48-52): `d = Psi eta` on `n_m` mass-normalised natural modes, so
//! `M = I`, `K_s = diag(omega_i^2)`, `C_s = diag(2 zeta omega_i)` and the aerodynamic matrices are
//! `Psi^T K_aer Psi`, `Psi^T C_aer Psi`, the forces driven by and acting on the rigid-body motion of
//! the cross-section ([`crate::structure::kinematics`]). Full-mode: all unknowns, Rayleigh damping
//! `C_s = a M + b K` with `a = 2 zeta w1 w2/(w1 + w2)`, `b = 2 zeta/(w1 + w2)` at the lowest heave
//! and torsion modes (Eq. 21-22). Section model: heave `h` (up) and pitch `alpha` (nose-up) at the
//! elastic axis, Theodorsen's forces moved from mid-width to that axis.

pub mod bridge;
pub mod buffeting;
pub mod full_mode;
pub mod modal_model;
pub mod multi_mode;
pub mod section;
pub mod section_view;
pub mod study;
#[cfg(not(target_arch = "wasm32"))]
pub mod study_threads;
pub mod wireframe;
pub mod working;

pub use full_mode::full_mode_matrices;
#[cfg(not(target_arch = "wasm32"))]
pub use study_threads::study_threads;
use full_mode::*;
use modal_model::*;
pub use modal_model::{export_modal, modal_model_matrices};
use multi_mode::*;
use section::*;

use nalgebra::{Complex, DMatrix, DVector, Matrix3};
use serde::Serialize;
use serde_json::Value;

use crate::aero;
use crate::structure::assembly::DeckModel;
use crate::error::{Error, FieldError};
use crate::flutter::{self, Aeroelastic, BranchStart, Matrices};
use crate::model::{Derivatives, Method, Model, Section};
use crate::structure::kinematics::{SectionKinematics, HEAVE, PITCH};
use crate::structure::modal::{self, Mode, ModeKind};
use crate::structure::section_load::SectionLoad;
use crate::model::validate::{self, Limits};
use crate::Result;

/// Reduced frequency standing for the static limit K -> 0 in the divergence matrix `K_aer(U, K)/U^2`:
/// the flat-plate terms K^2 H3, K^2 A3 reach their limits 2 pi, pi/2 to O(K), i.e. to 1e-6 here.
const STATIC_REDUCED_FREQUENCY: f64 = 1e-6;

/// Samples along the span for mode-shape plots.
pub const SHAPE_SAMPLES: usize = 61;

/// A mode shape sampled along the span at mid-width, with its mode number.
#[derive(Clone, Debug, Serialize)]
pub struct NumberedShape {
    /// Mode number.
    pub number: usize,
    /// The samples.
    #[serde(flatten)]
    pub shape: modal::ModeShape,
}

/// Natural modes of a model.
#[derive(Clone, Debug, Serialize)]
pub struct ModesResult {
    /// Natural modes, lowest first.
    pub modes: Vec<Mode>,
    /// Number of free unknowns of the structural model.
    pub unknowns: usize,
    /// Shapes sampled along the span, one per mode.
    pub shapes: Vec<NumberedShape>,
    /// Properties of a cross-section deck from its strips (absent for a flat plate or a section model).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub section_properties: Option<crate::structure::section::SectionProperties>,
    /// A bridge's leg shapes (towers and piers), one entry per mode; absent without towers.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub legs: Vec<bridge::NumberedLegShapes>,
}

/// One branch of the sweep, ready to print; `null` where a point has no converged value.
#[derive(Clone, Debug, Serialize)]
pub struct BranchResult {
    /// Mode number the branch starts from.
    pub mode: usize,
    /// Name of that mode.
    pub shape: String,
    /// Wind speeds U [m/s].
    pub wind_speed: Vec<f64>,
    /// Frequency f [Hz].
    pub frequency_hz: Vec<Option<f64>>,
    /// Logarithmic decrement delta = -2 pi mu / omega [-].
    pub log_decrement: Vec<Option<f64>>,
    /// Damping ratio zeta = -mu / |lambda| [-].
    pub damping_ratio: Vec<Option<f64>>,
}

/// The complex flutter mode along the span: amplitude and phase of the section's heave (at the
/// reference axis) and pitch, the rigid-body motion the self-excited forces see.
#[derive(Clone, Debug, Serialize)]
pub struct FlutterMode {
    /// Span positions y [m] (a section model has one point, y = 0).
    pub y: Vec<f64>,
    /// Heave amplitude |h| [m], scaled so the larger of max|h|/(B/2) and max|alpha| is 1.
    pub heave_amplitude: Vec<f64>,
    /// Heave phase [rad], relative to the rotation where the rotation is largest; `null` where
    /// the amplitude is zero (at a support) and the phase is undefined.
    pub heave_phase: Vec<Option<f64>>,
    /// Rotation amplitude |alpha| [rad], same scaling.
    pub rotation_amplitude: Vec<f64>,
    /// Rotation phase [rad]; `null` where the amplitude is zero.
    pub rotation_phase: Vec<Option<f64>>,
    /// A bridge's legs in this mode, complex, in the same scaling and phase; absent without towers.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub legs: Vec<bridge::FlutterLeg>,
}

/// Flutter part of a run.
#[derive(Clone, Debug, Serialize)]
pub struct FlutterResult {
    /// Critical flutter wind speed U_f [m/s], `null` when no branch flutters in range.
    pub critical_wind_speed: Option<f64>,
    /// Critical flutter frequency f_f [Hz].
    pub critical_frequency_hz: Option<f64>,
    /// Mode number of the branch that flutters.
    pub critical_branch: Option<usize>,
    /// Reduced frequency at flutter K_f = B omega_f / U_f [-].
    pub critical_reduced_frequency: Option<f64>,
    /// Static divergence wind speed U_d [m/s] within the range, or `null`: multi-mode in the space
    /// of the chosen modes, full-mode on all unknowns (rigid-body motions left out).
    pub divergence_wind_speed: Option<f64>,
    /// Wind speeds the root finder tried while refining U_f [m/s].
    pub refinement: Vec<f64>,
    /// Every branch over the sweep.
    pub branches: Vec<BranchResult>,
    /// The complex flutter mode, when there is flutter.
    pub flutter_mode: Option<FlutterMode>,
    /// Whether the sweep was cancelled before the last wind speed.
    pub cancelled: bool,
    /// The eigenvalue lambda = mu + i omega [1/s] of the critical branch at U_f, as the sweep
    /// converged it (mu is zero to the refinement tolerance), as interpolated when
    /// `critical_source` is `interpolated`, or at the bound (mu positive) when `upper_bound`.
    pub critical_eigenvalue: Option<ComplexValue>,
    /// How U_f was found: `refined` (regula falsi to 1e-4 m/s, the point converged at U_f),
    /// `interpolated` (approximate: a refinement solve, or the solve at U_f, failed, so f_f and
    /// the eigenvalue, and U_f unless refined, are interpolated linearly between the branch's
    /// converged points around the crossing; a warning says where and why) or `upper_bound`
    /// (U_f is at most `critical_wind_speed`: the branch was found already unstable there with no
    /// stable point of its own just before, at the first wind speed or after a stretch without a
    /// frequency; f_f and the eigenvalue are its point's there; a warning says which).
    pub critical_source: Option<flutter::CriticalSource>,
}

/// A complex number for JSON: `re + i im`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ComplexValue {
    /// Real part.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
}

/// Closed-form estimates [m/s] (`null` where a formula does not apply, e.g. f_h >= f_t), each
/// with what it assumes and whether it was checked against its source.
#[derive(Clone, Debug, Serialize)]
pub struct EstimatesResult {
    /// Selberg's formula U_f [m/s].
    pub selberg: Option<f64>,
    /// Rocard's formula U_f [m/s].
    pub rocard: Option<f64>,
    /// van der Put's formula U_f [m/s] (unverified: see `basis.van_der_put`).
    pub van_der_put: Option<f64>,
    /// What each formula assumes, its source and how far it was checked.
    pub basis: EstimateBases,
    /// Why an estimate is `null`, for each one that is (absent when all three are numbers).
    #[serde(skip_serializing_if = "EstimateReasons::is_empty")]
    pub reasons: EstimateReasons,
}

/// Why each closed-form estimate that is `null` could not be computed (e.g. `f_h >= f_t`, no
/// torsion mode among the modes computed); an estimate that is a number has no reason.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct EstimateReasons {
    /// Why Selberg's is `null`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub selberg: Option<String>,
    /// Why Rocard's is `null`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rocard: Option<String>,
    /// Why van der Put's is `null`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub van_der_put: Option<String>,
}

impl EstimateReasons {
    /// No estimate is `null`.
    pub fn is_empty(&self) -> bool {
        *self == EstimateReasons::default()
    }
}

/// The [`crate::aero::estimates::Basis`] of each estimate.
#[derive(Clone, Debug, Serialize)]
pub struct EstimateBases {
    /// Selberg's.
    pub selberg: crate::aero::estimates::Basis,
    /// Rocard's.
    pub rocard: crate::aero::estimates::Basis,
    /// van der Put's.
    pub van_der_put: crate::aero::estimates::Basis,
}

impl EstimatesResult {
    /// No estimate, for `reason` (e.g. no first heave or torsion mode to take them from).
    pub fn none(reason: &str) -> EstimatesResult {
        let reason = || Some(format!("not computed: {reason}"));
        EstimatesResult {
            selberg: None,
            rocard: None,
            van_der_put: None,
            basis: EstimateBases::of_formulas(),
            reasons: EstimateReasons { selberg: reason(), rocard: reason(), van_der_put: reason() },
        }
    }
}

impl EstimateBases {
    fn of_formulas() -> EstimateBases {
        use crate::aero::estimates::{ROCARD, SELBERG, VAN_DER_PUT};
        EstimateBases { selberg: SELBERG, rocard: ROCARD, van_der_put: VAN_DER_PUT }
    }
}

/// The whole result of `run`.
#[derive(Clone, Debug, Serialize)]
pub struct RunResult {
    /// Natural modes, lowest first.
    pub modes: Vec<Mode>,
    /// Number of unknowns of the analysis (structural unknowns, 2 or 3 for a section, the modes used for a modal model).
    pub unknowns: usize,
    /// Flutter sweep and critical point.
    pub flutter: FlutterResult,
    /// Closed-form estimates.
    pub estimates: EstimatesResult,
    /// Warnings that did not stop the run: what can make a result wrong.
    pub warnings: Vec<String>,
    /// Notes on normal behaviour, which cannot make the result wrong (a damped branch turning
    /// overdamped, a table extrapolated only away from the critical point); absent when none.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub notes: Vec<String>,
    /// Properties of a cross-section deck from its strips (absent for a flat plate or a section model).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub section_properties: Option<crate::structure::section::SectionProperties>,
    /// The sections built from beam properties (`deck.beam`, the segments' beams) beside the
    /// properties asked for, with what they could not match (empty for other decks).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub built_beams: Vec<crate::structure::section::beam::BuiltBeam>,
    /// The buffeting response (issue 23), when the model has a `buffeting` block.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub buffeting: Option<crate::buffeting::BuffetingResult>,
}

/// Parse and validate a model from JSON with the default [`Limits`].
pub fn parse(value: &Value) -> Result<(Model, Vec<String>)> {
    validate::parse(value, &Limits::default())
}

/// The built structural model and its modes (of the whole bridge when there are towers).
struct Structure {
    deck: DeckModel,
    modes: Vec<Mode>,
    bridge: Option<crate::structure::bridge::BridgeModel>,
}

/// Unknowns of the structural model: the deck's, or the whole bridge's.
fn unknowns(deck: &DeckModel, whole: Option<&crate::structure::bridge::BridgeModel>) -> usize {
    whole.map_or(deck.unknowns(), |b| b.unknowns())
}

fn structure(model: &Model, count: usize) -> Result<Structure> {
    let deck = model
        .deck
        .as_ref()
        .ok_or_else(|| Error::field("deck", "missing", "the finite strip analysis needs a deck"))?;
    if crate::model::bridge::is_bridge(model) {
        let (deck, whole, modes) = bridge::structure(model, deck, count)?;
        return Ok(Structure { deck, modes, bridge: Some(whole) });
    }
    let deck = DeckModel::build(deck, &model.mesh, &model.supports)?;
    let count = count.min(deck.unknowns());
    let modes = modal::natural_modes(&deck, count)?;
    Ok(Structure { deck, modes, bridge: None })
}

/// The section kinematics of a deck run: the least-squares rigid motion of the cross-section, its
/// heave measured at the reference axis, mid-width unless `loaded_line` names a nodal line (the
/// derivatives, given about mid-width, are then moved to it; the result is the same).
///
/// A cross-section's reference axis passes through the node `loaded_line` names, default the
/// top-surface node nearest mid-width ([`crate::structure::section::Layout::reference_node`]); its
/// fit runs over the plates' contour ([`SectionKinematics::folded`]). A `loaded_line` that names
/// no nodal line is an error (the validation refuses it first).
pub fn section_kinematics(model: &Model, deck: &DeckModel) -> Result<SectionKinematics> {
    if !deck.layout.flat {
        return Ok(SectionKinematics::folded(&deck.layout, deck.layout.lines[loaded_node(model, &deck.layout)?]));
    }
    let axis = match model.loaded_line {
        None => 0.5 * deck.deck.width,
        Some(l) => *deck.nodal_lines.get(l).ok_or_else(|| no_line(l, deck.nodal_lines.len()))?,
    };
    Ok(SectionKinematics::flat(&deck.nodal_lines, axis))
}

/// The section node of a cross-section's reference axis: `loaded_line`, or the default
/// [`crate::structure::section::Layout::reference_node`]; an error when `loaded_line` names no
/// node of `layout`.
pub fn loaded_node(model: &Model, layout: &crate::structure::section::Layout) -> Result<usize> {
    match model.loaded_line {
        None => Ok(layout.reference_node()),
        Some(l) if l < layout.nodes => Ok(l),
        Some(l) => Err(no_line(l, layout.nodes)),
    }
}

/// `loaded_line = l` beyond the `lines` nodal lines (or section nodes) there are.
fn no_line(l: usize, lines: usize) -> Error {
    Error::field("loaded_line", l, format!("must name a nodal line: 0 to {}", lines.saturating_sub(1)))
}

/// Natural modes of the model (deck or section).
pub fn modes(model: &Model) -> Result<ModesResult> {
    validate::check(model, &Limits::ceiling())?;
    if let Some(section) = &model.section {
        let modes = section_modes(section)?;
        return Ok(ModesResult { modes, unknowns: section_dim(section), shapes: Vec::new(), section_properties: None, legs: Vec::new() });
    }
    if let Some(m) = &model.modal {
        return Ok(ModesResult { modes: modal_modes(m), unknowns: m.modes.len(), shapes: modal_shapes(m), section_properties: None, legs: Vec::new() });
    }
    let s = structure(model, model.modes)?;
    let shapes = s
        .modes
        .iter()
        .map(|m| NumberedShape { number: m.number, shape: modal::mode_shape(&s.deck, &m.vector, SHAPE_SAMPLES) })
        .collect();
    let section_properties = (!s.deck.layout.flat).then(|| s.deck.properties()).transpose()?;
    let legs = s.bridge.as_ref().map(|b| bridge::leg_shapes(b, &s.modes)).unwrap_or_default();
    Ok(ModesResult { unknowns: unknowns(&s.deck, s.bridge.as_ref()), modes: s.modes, shapes, section_properties, legs })
}

/// The self-excited forces of a run, made ready once: the model's derivatives as an
/// [`aero::Source`] (a measured table checked here, never again per evaluation), the air density
/// and the model's reference axis. Every evaluation that cannot be done is an error naming the
/// wind speed and the value (warnings about a table's range are gathered once per run by
/// [`table_coverage`], not per evaluation).
#[derive(Clone, Debug)]
pub struct Forces<'a> {
    source: aero::Source<'a>,
    air_density: f64,
    reference: aero::Reference,
}

impl<'a> Forces<'a> {
    /// The forces of `model` about the axis `reference`; an invalid table, or a table's `axis`
    /// off the section ([`aero::Reference::check_axis`]), is [`Error::Invalid`] with its problems.
    pub fn new(model: &'a Model, reference: aero::Reference) -> Result<Forces<'a>> {
        let source = aero::Source::new(&model.derivatives)?;
        let problems = source.axis().map(|axis| reference.check_axis(axis)).unwrap_or_default();
        if !problems.is_empty() {
            return Err(Error::Invalid(problems));
        }
        Ok(Forces { source, air_density: model.air_density, reference })
    }

    /// The derivatives at reduced frequency `K` about the model's axis, for width `B` [m]
    /// ([`aero::Source::about`]); `wind_speed` [m/s] only names the point in an error.
    pub fn derivatives(&self, width: f64, wind_speed: f64, k: f64) -> Result<aero::FlutterDerivatives> {
        self.source.about(&self.reference, width, k).map_err(|e| e.at(format!("aerodynamic forces at U = {wind_speed} m/s")))
    }

    /// `(K_aer, C_aer)` per unit span on the section motion `(p, h, alpha)` at wind speed `U`
    /// [m/s] and reduced frequency `K` for width `B` [m]: [`Forces::derivatives`], then the
    /// notes' matrices ([`aero::line_matrices`]). Exactly as every sweep uses them.
    pub fn matrices(&self, width: f64, wind_speed: f64, k: f64) -> Result<(Matrix3<f64>, Matrix3<f64>)> {
        let d = self.derivatives(width, wind_speed, k)?;
        Ok(aero::line_matrices(&d, self.air_density, wind_speed, width, k))
    }
}

/// The reference axis of a deck: its section kinematics' axis, `a` half-widths behind the
/// centroid of the width (mid-width) at the axis' height ([`SectionKinematics`]).
pub fn deck_reference(kinematics: &SectionKinematics, width: f64) -> aero::Reference {
    aero::Reference { width, offset: kinematics.axis_offset(width), mid_width: Some(kinematics.centroid), height: kinematics.height }
}

/// `x` to 5 significant digits, without trailing zeros (`20`, `62.832`, `100000`).
fn short(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let decimals = (4 - x.abs().log10().floor() as i32).clamp(0, 12) as usize;
    let s = format!("{x:.decimals$}");
    if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s }
}

/// Where the sweep stands against a measured table, when some branch left it: whether the
/// critical point itself lies inside the table, and which branches were extrapolated, at which
/// end and over which wind speeds. `None` without a table or when every point lies inside it.
fn table_coverage(model: &Model, sweep: &flutter::Sweep, width: f64) -> Option<Coverage> {
    table_coverage_over(model, sweep, width, width)
}

/// As [`table_coverage`] for a deck whose width runs from `narrowest` to `widest` [m] along the
/// span: at each point the table is read from `U/(f B_widest)` to `U/(f B_narrowest)`.
fn table_coverage_over(model: &Model, sweep: &flutter::Sweep, narrowest: f64, widest: f64) -> Option<Coverage> {
    let Derivatives::Table(table) = &model.derivatives else { return None };
    let (lo, hi) = (*table.reduced_velocity.first()?, *table.reduced_velocity.last()?);
    let reduced = |u: f64, p: &flutter::Point, width: f64| u / (p.frequency_hz() * width);
    let mut left = Vec::new();
    // The lowest wind speed [m/s] at which some branch reads extrapolated rows.
    let mut lowest = f64::INFINITY;
    for b in &sweep.branches {
        let mut below: Vec<f64> = Vec::new();
        let mut above: Vec<f64> = Vec::new();
        for (p, &u) in b.points.iter().zip(&sweep.wind_speeds) {
            let Some(p) = p else { continue };
            if reduced(u, p, widest) < lo {
                below.push(u);
            } else if reduced(u, p, narrowest) > hi {
                above.push(u);
            }
        }
        let span = |us: &[f64]| match (us.first(), us.last()) {
            (Some(a), Some(z)) if a == z => format!("at U = {a} m/s"),
            (Some(a), Some(z)) => format!("at U = {a} to {z} m/s"),
            _ => String::new(),
        };
        lowest = below.iter().chain(&above).fold(lowest, |a, &u| a.min(u));
        if !below.is_empty() {
            left.push(format!("mode {} ({}) below it {}", b.mode, b.shape, span(&below)));
        }
        if !above.is_empty() {
            left.push(format!("mode {} ({}) above it {}", b.mode, b.shape, span(&above)));
        }
    }
    if left.is_empty() {
        return None;
    }
    let mut inside = false;
    let critical = match &sweep.critical {
        None => "there is no critical point in range".to_string(),
        Some(c) => {
            let (least, most) = (reduced(c.wind_speed, &c.point, widest), reduced(c.wind_speed, &c.point, narrowest));
            let ur = if least == most { format!("{least:.3}") } else { format!("{least:.3} to {most:.3} over the deck's widths") };
            if lo <= least && most <= hi {
                inside = true;
                format!("the critical point (U/(f B) = {ur}) lies inside it")
            } else {
                let side = if least < lo { "below" } else { "above" };
                format!("the critical point (U/(f B) = {ur}) lies {side} it, so U_f rests on extrapolated derivatives")
            }
        }
    };
    let how = match table.extrapolation {
        aero::Extrapolation::Reduced => "the end rows' reduced coefficients held",
        aero::Extrapolation::Hold => "the end rows held",
    };
    // U_F is the lowest crossing of all branches: a branch on extrapolated rows below it is a
    // verdict "stable there" that rests on them.
    let below_critical = sweep.critical.as_ref().filter(|c| lowest < c.wind_speed);
    let rests = match below_critical {
        Some(c) => format!("; stability below U_F = {:.3} m/s rests on extrapolated rows from U = {lowest} m/s", c.wind_speed),
        None => String::new(),
    };
    let text = format!(
        "derivatives.table covers U/(f B) = {} to {}: {critical}; extrapolated ({how}) for {}{rests}",
        short(lo),
        short(hi),
        left.join(", ")
    );
    Some(Coverage { text, routine: inside && below_critical.is_none() })
}

/// What [`table_coverage`] says, and whether it is routine: the critical point lies inside the
/// table and every extrapolated point lies above U_F, so U_F, f_F and the stability below U_F
/// rest on measured rows only. Otherwise (U_F on extrapolated rows, a branch on extrapolated rows
/// below U_F, or no critical point in range: verdicts that rest on them) it is a warning.
struct Coverage {
    text: String,
    routine: bool,
}

impl Coverage {
    /// Put the message among the run's `notes` when routine, else among its `warnings`.
    fn file(self, warnings: &mut Vec<String>, notes: &mut Vec<String>) {
        if self.routine { notes.push(self.text) } else { warnings.push(self.text) }
    }
}

/// Static divergence with a measured table: the static limit `K -> 0` lies beyond the table's top
/// row, so it is the top row's reduced stiffness coefficients held (`K^2 A3`, `K^2 H3`, `K^2 P3`,
/// [`aero::table`]). The plain hold of the end rows gives `K^2 A3 -> 0` there, and a table
/// without A3, H3 and P3 has no static stiffness at all: neither can give a divergence speed.
/// Returns the divergence speed to report and what the run should say about it (an invalid table
/// is an error, as it is for the sweep).
fn table_divergence(model: &Model, divergence: Option<f64>) -> Result<(Option<f64>, Option<String>)> {
    let Derivatives::Table(table) = &model.derivatives else { return Ok((divergence, None)) };
    let Some(&top) = table.reduced_velocity.last() else { return Ok((None, None)) };
    if table.extrapolation == aero::Extrapolation::Hold {
        return Ok((
            None,
            Some(format!(
                "no divergence speed: with derivatives.table.extrapolation = hold the static stiffness K^2 A3 \
                 vanishes beyond the top row (U/(f B) = {}); \"reduced\" extrapolates that row's K^2 A3 to the static limit",
                short(top)
            )),
        ));
    }
    if !["A3", "H3", "P3"].iter().any(|c| table.columns.contains_key(*c)) {
        return Ok((None, Some("no divergence speed: derivatives.table has no A3, H3 or P3 column, so no static aerodynamic stiffness".into())));
    }
    let k = 2.0 * std::f64::consts::PI / top;
    let slope = k * k * table.checked()?.at(top)?.0.a[2];
    let note = divergence.map(|u| {
        format!(
            "divergence speed {u:.3} m/s from the static moment slope K^2 A3 = {slope:.4} of derivatives.table's top row \
             (U/(f B) = {}), held to the static limit (a thin flat plate's is pi/2 = 1.5708)",
            short(top)
        )
    });
    Ok((divergence, note))
}

/// The mode numbers to follow: the given ones, or every heave and torsion mode up to the cut-off
/// (default: the first torsion frequency), at least the first of each.
fn chosen_modes(model: &Model, modes: &[Mode]) -> Result<Vec<usize>> {
    if let Some(list) = &model.analysis.modes {
        let mut errors = Vec::new();
        for (i, &m) in list.iter().enumerate() {
            if m == 0 || m > modes.len() {
                errors.push(FieldError::new(
                    format!("analysis.modes[{i}]"),
                    m,
                    format!("no such mode: the model has modes 1 to {} (raise \"modes\" to compute more)", modes.len()),
                ));
            } else if modes[m - 1].kind == ModeKind::Rigid {
                errors.push(FieldError::new(format!("analysis.modes[{i}]"), m, "is a rigid-body mode (0 Hz) and has no branch to follow"));
            }
        }
        if !errors.is_empty() {
            return Err(Error::Invalid(errors));
        }
        return Ok(list.clone());
    }
    let first = |kind| modes.iter().find(|m| m.kind == kind);
    let (Some(h), Some(t)) = (first(ModeKind::Heave), first(ModeKind::Torsion)) else {
        return Err(Error::field(
            "analysis.modes",
            "default",
            "the computed modes hold no heave or no torsion mode; raise \"modes\" or list the modes to use",
        ));
    };
    let cutoff = model.analysis.cutoff_hz.unwrap_or(t.frequency_hz) * (1.0 + 1e-9);
    let mut list: Vec<usize> = modes
        .iter()
        .filter(|m| matches!(m.kind, ModeKind::Heave | ModeKind::Torsion) && m.frequency_hz <= cutoff)
        .map(|m| m.number)
        .collect();
    for must in [h.number, t.number] {
        if !list.contains(&must) {
            list.push(must);
        }
    }
    crate::linalg::sort::sort(&mut list);
    Ok(list)
}

/// Warnings about a listed `analysis.modes` (valid numbers): a mode number above `modes` (it is
/// computed, and the modal table then lists more modes than asked), and a list without a
/// torsion mode or without a heave mode, with which no coupled heave-torsion flutter can be
/// found (a single-mode instability still can, e.g. torsional flutter of a measured A2 > 0).
fn chosen_mode_warnings(model: &Model, modes: &[Mode]) -> Vec<String> {
    let Some(list) = &model.analysis.modes else { return Vec::new() };
    let mut out = Vec::new();
    for (i, &m) in list.iter().enumerate() {
        if m > model.modes {
            out.push(format!(
                "analysis.modes[{i}] = {m} is above modes = {}: {} modes were computed to follow it (the modal table lists them all)",
                model.modes,
                modes.len()
            ));
        }
    }
    let has = |kind| list.iter().any(|&m| modes.get(m.wrapping_sub(1)).is_some_and(|md| md.kind == kind));
    let names = || list.iter().filter_map(|&m| modes.get(m.wrapping_sub(1))).map(|md| format!("{} ({})", md.number, md.shape)).collect::<Vec<_>>().join(", ");
    for (kind, word) in [(ModeKind::Torsion, "torsion"), (ModeKind::Heave, "heave")] {
        if !has(kind) {
            out.push(format!(
                "analysis.modes holds no {word} mode ({}): without one no coupled heave-torsion flutter can be found, \
                 only an instability of the modes listed alone",
                names()
            ));
        }
    }
    out
}

/// Fraction of a mode's deck motion that is twist above which the default choice, which follows
/// heave and torsion modes only, warns that it leaves the mode out: a lateral mode whose section
/// twists by `(B/2) alpha` of a twentieth of its motion takes the self-excited moment and lift
/// (Kap Shui Mun's lateral 1 twists by 0.23 of its motion and its branch flutters first: 285
/// against 380 m/s without it, docs/kap-shui-mun.md); a flat plate's lateral modes twist by
/// round-off. Chosen.
const UNFOLLOWED_TWIST: f64 = 0.05;

/// Warnings about the default choice of modes (no `analysis.modes`): a mode below the highest
/// followed one that the choice leaves out although its section twists, `int ((B/2) alpha)^2 dy`
/// over `int (u^2 + w^2 + ((B/2) alpha)^2) dy` above [`UNFOLLOWED_TWIST`] at the middle of the
/// width (the sampled shape of [`modal::mode_shape`]).
fn unfollowed_twist_warnings(model: &Model, deck: &DeckModel, modes: &[Mode], chosen: &[usize]) -> Vec<String> {
    if model.analysis.modes.is_some() {
        return Vec::new();
    }
    let Some(top) = chosen.iter().filter_map(|&c| modes.get(c - 1)).map(|m| m.frequency_hz).reduce(f64::max) else { return Vec::new() };
    let half = 0.5 * deck.width();
    modes
        .iter()
        .filter(|m| !chosen.contains(&m.number) && m.kind != ModeKind::Rigid && m.frequency_hz < top)
        .filter_map(|m| {
            let shape = modal::mode_shape(deck, &m.vector, SHAPE_SAMPLES);
            let twist: f64 = shape.rotation.iter().map(|a| (half * a).powi(2)).sum();
            let all: f64 = twist + shape.u.iter().chain(&shape.w).map(|x| x * x).sum::<f64>();
            let share = twist / all;
            (all > 0.0 && share > UNFOLLOWED_TWIST).then(|| {
                format!(
                    "mode {} ({}, {} Hz) is not followed (the default follows heave and torsion modes up to {} Hz) although its section \
                     twists by {:.0} % of its motion: its branch takes the self-excited forces and may be the one that flutters; \
                     list it in analysis.modes to follow it",
                    m.number,
                    m.shape,
                    short(m.frequency_hz),
                    short(top),
                    100.0 * share
                )
            })
        })
        .collect()
}

fn branch_results(sweep: &flutter::Sweep) -> Vec<BranchResult> {
    sweep
        .branches
        .iter()
        .map(|b| BranchResult {
            mode: b.mode,
            shape: b.shape.clone(),
            wind_speed: sweep.wind_speeds.clone(),
            frequency_hz: b.points.iter().map(|p| p.as_ref().map(|p| p.frequency_hz())).collect(),
            log_decrement: b.points.iter().map(|p| p.as_ref().map(|p| p.log_decrement())).collect(),
            damping_ratio: b.points.iter().map(|p| p.as_ref().map(|p| p.damping_ratio())).collect(),
        })
        .collect()
}

/// Flutter mode from complex samples of (w, alpha) along the span.
fn flutter_mode(y: Vec<f64>, w: Vec<Complex<f64>>, alpha: Vec<Complex<f64>>, half_width: f64) -> FlutterMode {
    let (scale, rot) = flutter_normalisation(&w, &alpha, half_width);
    // Below 1e-9 of the largest amplitude a phase is round-off, not physics.
    let floor = 1e-9 * scale.max(f64::MIN_POSITIVE);
    let phase = |c: Complex<f64>, unit: f64| (c.norm() / unit > floor).then(|| (c * rot).arg());
    FlutterMode {
        y,
        heave_amplitude: w.iter().map(|c| c.norm() / scale).collect(),
        heave_phase: w.iter().map(|c| phase(*c, half_width)).collect(),
        rotation_amplitude: alpha.iter().map(|c| c.norm() / scale).collect(),
        rotation_phase: alpha.iter().map(|c| phase(*c, 1.0)).collect(),
        legs: Vec::new(),
    }
}

/// How [`flutter_mode`] normalises a complex mode: its amplitudes are divided by `scale` (the
/// larger of max|h|/(B/2) and max|alpha|) and its phases turned by the unit `rot` (the rotation's
/// phase zero where the rotation is largest).
fn flutter_normalisation(w: &[Complex<f64>], alpha: &[Complex<f64>], half_width: f64) -> (f64, Complex<f64>) {
    let wmax = w.iter().map(|c| c.norm()).fold(0.0, f64::max) / half_width;
    let amax = alpha.iter().map(|c| c.norm()).fold(0.0, f64::max);
    let scale = wmax.max(amax);
    let scale = if scale > 0.0 { scale } else { 1.0 };
    let reference = alpha
        .iter()
        .copied()
        .max_by(|a, b| a.norm().total_cmp(&b.norm()))
        .filter(|c| c.norm() > 0.0)
        .unwrap_or(Complex::new(1.0, 0.0));
    (scale, reference.conj() / reference.norm())
}

fn first_of(modes: &[Mode], kind: ModeKind) -> Option<&Mode> {
    modes.iter().find(|m| m.kind == kind && m.symmetric != Some(false))
}

/// A run with what the page shows beside it, from one structure build: the natural modes with
/// their shapes, the run result, and (decks) the structure, kept for [`Analysis::working`].
pub struct Analysis {
    /// Natural modes of the run (as many as it computed) with their shapes for the plots.
    pub modes: ModesResult,
    /// The run result, exactly as [`run`] gives it.
    pub run: RunResult,
    /// The deck's structure as the run built it (`None` for a section).
    setup: Option<DeckSetup>,
    /// A deck's cross-section and its in-plane motion in each mode, for the page's drawings.
    pub section: Option<section_view::SectionView>,
}

impl Analysis {
    /// The intermediate numbers of this run ([`working::working`]), from the kept structure.
    pub fn working(&self, model: &Model) -> Result<working::Working> {
        match &self.setup {
            Some(setup) => working::working_deck(model, &self.run, setup),
            None => working::working(model, &self.run),
        }
    }
}

/// Run the whole analysis. `progress(fraction)` is called after each wind speed; returning
/// `false` cancels (the result then says `cancelled`).
pub fn run(model: &Model, progress: &mut dyn FnMut(f64) -> bool) -> Result<RunResult> {
    run_with(model, progress).map(|(r, _)| r)
}

/// [`run`] with the mode shapes and the kept structure: the structure is assembled and solved
/// once for all three (the page's run).
pub fn analyse(model: &Model, progress: &mut dyn FnMut(f64) -> bool) -> Result<Analysis> {
    let (run, setup) = run_with(model, progress)?;
    let shapes = match &setup {
        Some(s) => run
            .modes
            .iter()
            .map(|m| NumberedShape { number: m.number, shape: modal::mode_shape(&s.deck, &m.vector, SHAPE_SAMPLES) })
            .collect(),
        None => model.modal.as_ref().map(modal_shapes).unwrap_or_default(),
    };
    let legs = setup.as_ref().and_then(|s| s.bridge.as_ref()).map(|b| bridge::leg_shapes(b, &run.modes)).unwrap_or_default();
    let modes =
        ModesResult { modes: run.modes.clone(), unknowns: run.unknowns, shapes, section_properties: run.section_properties.clone(), legs };
    let section = setup.as_ref().map(|s| section_view::section_view(&s.deck, &run.modes, s.flutter_vector.as_ref()));
    Ok(Analysis { modes, run, setup, section })
}

/// The run and, for a deck, its structure.
fn run_with(model: &Model, progress: &mut dyn FnMut(f64) -> bool) -> Result<(RunResult, Option<DeckSetup>)> {
    validate::check(model, &Limits::ceiling())?;
    let speeds = flutter::wind_speeds(model.wind_speed.from, model.wind_speed.to, model.wind_speed.step);
    let (mut run, setup) = match (&model.section, &model.modal) {
        (Some(section), _) => (run_section(model, section, &speeds, progress)?, None),
        (None, Some(modal)) => (run_modal(model, modal, &speeds, progress)?, None),
        (None, None) => {
            let (r, setup) = run_deck(model, &speeds, progress)?;
            (r, Some(setup))
        }
    };
    if !run.flutter.cancelled {
        buffeting::run_buffeting(model, &mut run, setup.as_ref())?;
    }
    Ok((run, setup))
}

/// Structural damping of the followed modes `used` in modal coordinates (mass-normalised modes,
/// so the damping matrix is diagonal): `2 zeta omega_i` (modal, the default), or with
/// `analysis.damping = "rayleigh"` `a + b omega_i^2` for Rayleigh's `C_s = a M + b K` fitted to
/// the ratio zeta at the first symmetric heave and torsion of `modes` (Eq. 21-22, as full-mode,
/// with its fallback anchors); when those anchors coincide (every followed mode at one
/// frequency), the modal `2 zeta omega_i`, the ratio zeta at each mode (the run warns).
pub fn modal_damping(model: &Model, modes: &[Mode], used: &[&Mode]) -> Result<Vec<f64>> {
    let modal = || used.iter().map(|m| 2.0 * model.damping_ratio * m.angular_frequency).collect();
    match model.analysis.damping {
        Some(crate::model::Damping::Rayleigh) if !rayleigh_anchors_coincide(modes, used) => {
            let (a, b) = run_rayleigh(model.damping_ratio, modes, used)?;
            Ok(used.iter().map(|m| a + b * m.angular_frequency.powi(2)).collect())
        }
        _ => Ok(modal()),
    }
}

/// The sweep over `speeds` as `analysis.steps` asks: every grid speed, or adaptive steps
/// ([`flutter::sweep_adaptive`]).
fn sweep_of(
    model: &Model,
    system: &dyn flutter::Aeroelastic,
    starts: &[BranchStart],
    speeds: &[f64],
    progress: &mut dyn FnMut(f64) -> bool,
) -> flutter::Sweep {
    match model.analysis.steps.unwrap_or_default() {
        crate::model::Steps::Grid => flutter::sweep(system, starts, speeds, progress),
        crate::model::Steps::Adaptive => flutter::sweep_adaptive(system, starts, speeds, progress),
    }
}

/// Where the branch of natural mode `mode` starts, with the starting vector `vector` in the
/// system's coordinates.
fn branch_start(mode: &Mode, vector: DVector<f64>) -> BranchStart {
    BranchStart { mode: mode.number, shape: mode.shape.clone(), angular_frequency: mode.angular_frequency, vector }
}

/// A deck run: modes, the sweep of the chosen method, divergence (multi-mode: in the chosen modes;
/// full-mode: on all unknowns), the flutter mode and the estimates.
fn run_deck(model: &Model, speeds: &[f64], progress: &mut dyn FnMut(f64) -> bool) -> Result<(RunResult, DeckSetup)> {
    let setup = deck_setup(model)?;
    let DeckSetup { deck, modes, chosen, kinematics, warnings: chosen_warnings, bridge, .. } = &setup;
    let width = deck.width();
    let used: Vec<&Mode> = chosen.iter().map(|&n| &modes[n - 1]).collect();
    let psi = DMatrix::from_columns(&used.iter().map(|m| m.vector.clone()).collect::<Vec<_>>());
    let load = SectionLoad::new(deck, kinematics, model.aero_load);
    let forces = Forces::new(model, deck_reference(kinematics, width))?;
    let modal = ModalSystem::new(forces.clone(), width, &used, modal_damping(model, modes, &used)?, &psi, &load);
    let mut fallback = None;
    let divergence = match model.analysis.method {
        Method::MultiMode => modal.divergence_speed()?,
        Method::FullMode => match full_divergence_speed(&forces, deck, bridge.as_ref(), &load, modes) {
            Ok(u) => u,
            Err(e) => {
                fallback = Some(format!(
                    "the divergence speed is computed in the space of the chosen modes: the stiffness on all unknowns \
                     could not be factored ({e})"
                ));
                modal.divergence_speed()?
            }
        },
    };
    let (divergence, divergence_note) = table_divergence(model, divergence.filter(|u| *u <= model.wind_speed.to))?;
    let sweep = match model.analysis.method {
        Method::MultiMode => sweep_of(model, &modal, &modal_starts(&used), speeds, progress),
        Method::FullMode => {
            let rayleigh = run_rayleigh(model.damping_ratio, modes, &used)?;
            let full = FullSystem::new(forces, deck, &load, rayleigh);
            let full = match bridge {
                Some(whole) => full.with_bridge(whole),
                None => full,
            };
            let starts: Vec<BranchStart> = used.iter().map(|m| branch_start(m, m.vector.clone())).collect();
            sweep_of(model, &full, &starts, speeds, progress)
        }
    };
    let mut warnings = chosen_warnings.clone();
    if !deck.layout.flat && crate::structure::section::properties::walls_on_one_line(&deck.layout) {
        warnings.push(
            "deck.cross_section: all walls lie on one line, where thin-walled theory leaves the shear centre undetermined \
             along it: section_properties.shear_centre is the centre of the plates' own bending stiffness b t^3 \
             (mid-width for one thickness), on the line"
                .to_string(),
        );
    }
    if model.analysis.method == Method::FullMode || model.analysis.damping == Some(crate::model::Damping::Rayleigh) {
        warnings.extend(rayleigh_warning(model.damping_ratio, modes, &used, model.analysis.method == Method::MultiMode));
    }
    warnings.extend(fallback);
    warnings.extend(sweep.warnings.iter().cloned());
    let mut notes = sweep.notes.clone();
    if let Some(c) = table_coverage(model, &sweep, width) {
        c.file(&mut warnings, &mut notes);
    }
    warnings.extend(divergence_note);
    let flutter_mode = sweep.critical.as_ref().map(|c| {
        let physical: DVector<Complex<f64>> = match model.analysis.method {
            Method::MultiMode => psi.map(|v| Complex::new(v, 0.0)) * &c.point.vector,
            Method::FullMode => c.point.vector.clone(),
        };
        let (mut mode, factor) = deck_flutter_mode(deck, &load, &physical);
        let scaled = physical * factor;
        if let Some(b) = bridge {
            mode.legs = bridge::flutter_legs(b, &scaled);
        }
        (mode, scaled)
    });
    let (flutter_mode, flutter_vector) = flutter_mode.unzip();
    let estimates = deck_estimates(model, deck, modes)?;
    let result = RunResult {
        unknowns: unknowns(deck, bridge.as_ref()),
        flutter: flutter_result(&sweep, divergence, flutter_mode, width),
        modes: modes.clone(),
        estimates,
        warnings,
        notes,
        section_properties: (!deck.layout.flat).then(|| deck.properties()).transpose()?,
        built_beams: deck.deck.built_beams.clone(),
        buffeting: None,
    };
    Ok((result, DeckSetup { flutter_vector, ..setup }))
}

/// The flutter mode of a deck from its complex eigenvector on all unknowns: the section's heave
/// and pitch at [`SHAPE_SAMPLES`] points along the span, and the factor that normalises
/// `physical` as the flutter mode is normalised.
fn deck_flutter_mode(deck: &DeckModel, load: &SectionLoad, physical: &DVector<Complex<f64>>) -> (FlutterMode, Complex<f64>) {
    let (mut y, mut w, mut alpha) = (vec![], vec![], vec![]);
    for i in 0..SHAPE_SAMPLES {
        let yy = deck.length() * i as f64 / (SHAPE_SAMPLES - 1) as f64;
        let g = load.motion_at(physical, yy);
        y.push(yy);
        w.push(g[HEAVE]);
        alpha.push(g[PITCH]);
    }
    let (scale, rot) = flutter_normalisation(&w, &alpha, deck.width() / 2.0);
    (flutter_mode(y, w, alpha, deck.width() / 2.0), rot / scale)
}

/// Selberg, Rocard and van der Put from the first symmetric heave and torsion modes and the deck's mass
/// and polar inertia per unit length: a flat plate's m = rho t B and I = rho t B^3 / 12 (about
/// mid-width), a cross-section's from its strips and line masses (about its mass centre).
fn deck_estimates(model: &Model, built: &DeckModel, modes: &[Mode]) -> Result<EstimatesResult> {
    let Some(deck) = &model.deck else { return Ok(EstimatesResult::none("the model has no deck")) };
    let (Some(h), Some(t)) = (first_of(modes, ModeKind::Heave), first_of(modes, ModeKind::Torsion)) else {
        let (h, t) = (first_of(modes, ModeKind::Heave).is_some(), first_of(modes, ModeKind::Torsion).is_some());
        return Ok(EstimatesResult::none(&missing_modes(h, t, modes.len())));
    };
    let (mass, mass_moment) = if deck.cross_section.is_none() {
        let mass = deck.density * deck.thickness * deck.width;
        (mass, mass * deck.width * deck.width / 12.0)
    } else {
        let p = built.properties()?;
        (p.mass, p.mass_moment)
    };
    Ok(estimates(&crate::aero::estimates::SectionProperties {
        width: built.width(),
        mass,
        mass_moment,
        heave_frequency_hz: h.frequency_hz,
        torsion_frequency_hz: t.frequency_hz,
        air_density: model.air_density,
    }))
}

/// The three estimates; `null` where a formula does not apply (e.g. f_h >= f_t), with the
/// formula's problems as its reason.
fn estimates(p: &crate::aero::estimates::SectionProperties) -> EstimatesResult {
    use crate::aero::estimates::{rocard, selberg, van_der_put};
    let split = |r: Result<f64>| match r {
        Ok(u) => (Some(u), None),
        Err(e) => (None, Some(format!("not computed: {}", e.to_string().replace('\n', "; ")))),
    };
    let ((s, sr), (r, rr), (v, vr)) = (split(selberg(p)), split(rocard(p)), split(van_der_put(p)));
    EstimatesResult {
        selberg: s,
        rocard: r,
        van_der_put: v,
        basis: EstimateBases::of_formulas(),
        reasons: EstimateReasons { selberg: sr, rocard: rr, van_der_put: vr },
    }
}

/// Why there are no estimates when the first heave mode `heave` or torsion mode `torsion` is not
/// among the `count` modes computed.
fn missing_modes(heave: bool, torsion: bool, count: usize) -> String {
    let missing = match (heave, torsion) {
        (false, false) => "no heave and no torsion mode",
        (false, true) => "no heave mode",
        _ => "no torsion mode",
    };
    format!("{missing} among the {count} modes computed: the estimates need the first heave and torsion frequencies")
}

fn flutter_result(sweep: &flutter::Sweep, divergence: Option<f64>, mode: Option<FlutterMode>, width: f64) -> FlutterResult {
    let c = sweep.critical.as_ref();
    FlutterResult {
        critical_wind_speed: c.map(|c| c.wind_speed),
        critical_frequency_hz: c.map(|c| c.point.frequency_hz()),
        critical_branch: c.map(|c| sweep.branches[c.branch].mode),
        critical_reduced_frequency: c.map(|c| width * c.point.eigenvalue.im / c.wind_speed),
        divergence_wind_speed: divergence,
        refinement: c.map(|c| c.refinement.clone()).unwrap_or_default(),
        branches: branch_results(sweep),
        flutter_mode: mode,
        cancelled: sweep.cancelled,
        critical_eigenvalue: c.map(|c| ComplexValue { re: c.point.eigenvalue.re, im: c.point.eigenvalue.im }),
        critical_source: c.map(|c| c.source),
    }
}

// ---------------------------------------------------------------------------------------------
// Run internals exposed for `crate::analysis::working` (the "show the working" panel). Additive: each item
// calls the same private functions `run` does, so the numbers are the sweep's own.
// ---------------------------------------------------------------------------------------------

/// The structural side of a deck run, built exactly as [`run`] builds it.
pub struct DeckSetup {
    /// The assembled finite strip model (supports applied).
    pub deck: DeckModel,
    /// Natural modes computed (as many as `run` computes), lowest first.
    pub modes: Vec<Mode>,
    /// Mode numbers whose branches are followed (and, multi-mode, the projection basis).
    pub chosen: Vec<usize>,
    /// The rigid-body motion of the cross-section that drives the self-excited forces.
    pub kinematics: SectionKinematics,
    /// Warnings about the chosen modes (a listed mode above `modes`, no torsion or no heave).
    pub warnings: Vec<String>,
    /// The whole bridge around the deck, when the model has towers (the modes are its modes).
    pub bridge: Option<crate::structure::bridge::BridgeModel>,
    /// The flutter mode on all unknowns, normalised as [`FlutterResult::flutter_mode`] (after a
    /// run that found flutter; `None` before).
    pub flutter_vector: Option<DVector<Complex<f64>>>,
}

/// Build the deck, its modes, the chosen modes and the section kinematics as [`run`] does; an
/// error for a section model.
pub fn deck_setup(model: &Model) -> Result<DeckSetup> {
    let needed = model.analysis.modes.as_ref().and_then(|l| l.iter().max().copied()).unwrap_or(0).max(model.modes);
    let s = structure(model, needed)?;
    let chosen = chosen_modes(model, &s.modes)?;
    let mut warnings = chosen_mode_warnings(model, &s.modes);
    warnings.extend(unfollowed_twist_warnings(model, &s.deck, &s.modes, &chosen));
    let kinematics = section_kinematics(model, &s.deck)?;
    Ok(DeckSetup { deck: s.deck, modes: s.modes, chosen, kinematics, warnings, bridge: s.bridge, flutter_vector: None })
}


/// `(K_aer, C_aer)` of a section on `(h, alpha)` at its elastic axis, exactly as its sweep uses
/// them.
pub fn section_aero_matrices(model: &Model, section: &Section, wind_speed: f64, reduced_frequency: f64) -> Result<(DMatrix<f64>, DMatrix<f64>)> {
    SectionSystem::new(model, section)?.aero(wind_speed, reduced_frequency)
}

/// Structural mass, damping and stiffness of a section on `(h, alpha)`, as its sweep uses them.
pub fn section_matrices(section: &Section) -> Matrices {
    section_structure(section)
}

#[cfg(test)]
mod tests {
    use super::short;

    #[test]
    fn short_numbers_keep_five_digits() {
        assert_eq!(short(20.0), "20");
        assert_eq!(short(std::f64::consts::PI * 20.0), "62.832");
        assert_eq!(short(100000.0), "100000");
        assert_eq!(short(0.012345678), "0.012346");
        assert_eq!(short(3.5e7), "35000000");
    }
}
