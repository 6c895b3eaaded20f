//! The JSON model shared by the page and the command line (SI units throughout).
//!
//! Field names are fixed by `docs/model-format.md`; new fields may be added, none renamed.
//! Parsing and validation (every problem reported at once, each with its JSON path) live in
//! [`validate`]; this module only holds the typed model.

pub mod bridge;
pub mod examples;
pub mod modal;
pub mod validate;

use serde::{Deserialize, Serialize};

use crate::error::FieldError;
use crate::fields::{self, num};

pub use crate::aero::{Derivatives, TheodorsenKind};
pub use crate::structure::bridge::layout::{LayoutKind, Side, StayLayout};
pub use crate::structure::bridge::{Cable, CrossBeam, Tower, Translation};
pub use modal::{Integration, ModalMode, ModalModel};
pub use crate::structure::deck::{AeroLoad, Deck, Diaphragms, End, Interior, Mesh, NamedDiaphragms, NamedSupport, Restraint, Support, Supports};
pub use crate::structure::section::{CrossSection, LineMass, Material, Plate};
pub use crate::structure::segments::{KnotsAtChanges, PlateChange, Segment};

/// A whole analysis case: a `deck` (finite strip model), a `section` (typical section) or a
/// `modal` model (natural modes given at nodes along the deck), plus air, damping, derivatives,
/// analysis settings and wind speeds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Model {
    /// Flat shell deck; absent for a section model.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub deck: Option<Deck>,
    /// Typical section (heave and pitch per unit span); absent for a deck model.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub section: Option<Section>,
    /// Natural modes given at nodes along the deck (from an FE program); absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub modal: Option<ModalModel>,
    /// Strips across the width and sections along the span.
    #[serde(default)]
    pub mesh: Mesh,
    /// End conditions at y = 0 (`start`) and y = L (`end`).
    #[serde(default)]
    pub supports: Supports,
    /// Number of natural modes reported, lowest first.
    #[serde(default = "default_modes")]
    pub modes: usize,
    /// Air density rho_air [kg/m^3].
    #[serde(default = "default_air_density")]
    pub air_density: f64,
    /// Structural damping ratio zeta [-], applied as Rayleigh damping (full-mode) or per mode (multi-mode).
    #[serde(default = "default_damping_ratio")]
    pub damping_ratio: f64,
    /// Flutter derivatives: Theodorsen's flat plate or a measured table.
    #[serde(default)]
    pub derivatives: Derivatives,
    /// Spline discretisation of the line load: `consistent` (default) or the paper's `lumped`.
    #[serde(default)]
    pub aero_load: AeroLoad,
    /// Index of a nodal line (0 = leading edge) at which the section's heave is measured; default
    /// mid-width. The derivatives are moved to it, so the results do not depend on it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub loaded_line: Option<usize>,
    /// Multi-mode or full-mode, and the modes used.
    #[serde(default)]
    pub analysis: Analysis,
    /// Wind speeds of the sweep.
    #[serde(default)]
    pub wind_speed: WindSpeed,
    /// Towers and piers standing under the deck, as column strips.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub towers: Vec<Tower>,
    /// Stays from tower legs to the deck, as cable strips.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub cables: Vec<Cable>,
    /// Generated stays (fan, semi-fan, harp), added after `cables`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub stay_layouts: Vec<StayLayout>,
    /// The buffeting response to turbulent wind (issue 23): wind field, static coefficients,
    /// frequency grid, positions; absent: flutter only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub buffeting: Option<crate::buffeting::Buffeting>,
}

// Defaults of absent fields, from the one table of them (crate::fields::FIELDS).
fn default_modes() -> usize {
    fields::default_of("modes") as usize
}
fn default_air_density() -> f64 {
    fields::default_of("air_density")
}
fn default_damping_ratio() -> f64 {
    fields::default_of("damping_ratio")
}
fn default_heave_damping_ratio() -> f64 {
    fields::default_of("section.heave_damping_ratio")
}
fn default_torsion_damping_ratio() -> f64 {
    fields::default_of("section.torsion_damping_ratio")
}
fn default_lateral_damping_ratio() -> f64 {
    fields::default_of("section.lateral_damping_ratio")
}
fn default_elastic_axis() -> f64 {
    fields::default_of("section.elastic_axis")
}
fn default_mass_offset() -> f64 {
    fields::default_of("section.mass_offset")
}
fn default_wind_from() -> f64 {
    fields::default_of("wind_speed.from")
}
fn default_wind_to() -> f64 {
    fields::default_of("wind_speed.to")
}
fn default_wind_step() -> f64 {
    fields::default_of("wind_speed.step")
}

/// Typical section (per unit span): heave and pitch, and sway when `lateral_frequency_hz` is given.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Section {
    /// Section width (chord) B = 2 b [m]
    pub width: f64,
    /// Mass per unit span m [kg/m]
    pub mass: f64,
    /// Mass moment of inertia about the elastic axis per unit span I_alpha [kg m^2/m]
    pub mass_moment: f64,
    /// Uncoupled heave natural frequency f_h [Hz]
    pub heave_frequency_hz: f64,
    /// Uncoupled torsion natural frequency f_alpha [Hz]
    pub torsion_frequency_hz: f64,
    /// Heave damping ratio zeta_h [-]
    #[serde(default = "default_heave_damping_ratio")]
    pub heave_damping_ratio: f64,
    /// Torsion damping ratio zeta_alpha [-]
    #[serde(default = "default_torsion_damping_ratio")]
    pub torsion_damping_ratio: f64,
    /// Theodorsen's a: elastic axis behind mid-width, in half-widths [-]
    #[serde(default = "default_elastic_axis")]
    pub elastic_axis: f64,
    /// x_alpha: mass centre behind the elastic axis, in half-widths [-]
    #[serde(default = "default_mass_offset")]
    pub mass_offset: f64,
    /// Uncoupled lateral (sway, downwind) natural frequency f_p [Hz]; absent: a two-degree-of-freedom
    /// section (heave and pitch), given: three degrees of freedom with the drag derivatives P1..P6
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lateral_frequency_hz: Option<f64>,
    /// Lateral damping ratio zeta_p [-] (used only with `lateral_frequency_hz`)
    #[serde(default = "default_lateral_damping_ratio")]
    pub lateral_damping_ratio: f64,
}

/// Multi-mode (projection on natural modes) or full-mode (all unknowns).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// Projection on a few natural modes (Eq. 48-52).
    #[default]
    MultiMode,
    /// All unknowns, branches tracked by shifted inverse iteration.
    FullMode,
}

impl fields::Choice for Method {
    const ALL: &'static [Method] = &[Method::MultiMode, Method::FullMode];
}

/// Structural damping of the sweep, with the ratio `damping_ratio` (paper Eq. 21-22).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Damping {
    /// The same ratio zeta in every mode: `2 zeta omega_i` on mode i (multi-mode only).
    Modal,
    /// `C_s = a M + b K` with the ratio zeta at the first symmetric heave and torsion modes.
    Rayleigh,
}

impl fields::Choice for Damping {
    const ALL: &'static [Damping] = &[Damping::Modal, Damping::Rayleigh];
}

/// Analysis settings.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Analysis {
    /// Multi-mode or full-mode.
    #[serde(default)]
    pub method: Method,
    /// Structural damping: modal (the default in multi-mode) or Rayleigh (full-mode always).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping: Option<Damping>,
    /// Natural modes (numbers from 1, as in the modal table) whose branches are followed; in multi-mode
    /// also the projection basis. Default: every heave and torsion mode below `cutoff_hz`, at least the
    /// first of each.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub modes: Option<Vec<usize>>,
    /// Cut-off frequency for the default mode choice f_cut [Hz]; default: the first torsion frequency.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cutoff_hz: Option<f64>,
    /// Which wind speeds the sweep solves: every one of the grid (the default) or an adaptive
    /// choice among them ([`Steps`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub steps: Option<Steps>,
}

/// Which of the requested wind speeds (`wind_speed.from`, `to`, `step`) the sweep solves.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Steps {
    /// Every wind speed of the grid.
    #[default]
    Grid,
    /// Grid speeds chosen by the predictor's error (`flutter::sweep_adaptive`): the step grows
    /// where the eigenvalues extrapolate well and shrinks to the grid's where they do not; the
    /// branches are reported at the speeds solved, the critical speed refined as on the grid.
    Adaptive,
}

impl fields::Choice for Steps {
    const ALL: &'static [Steps] = &[Steps::Grid, Steps::Adaptive];
}

/// Wind speeds of the sweep U [m/s]: from, to, step.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WindSpeed {
    /// First wind speed U_0 [m/s]
    #[serde(default = "default_wind_from")]
    pub from: f64,
    /// Last wind speed U_1 [m/s]
    #[serde(default = "default_wind_to")]
    pub to: f64,
    /// Step dU [m/s]
    #[serde(default = "default_wind_step")]
    pub step: f64,
}

impl WindSpeed {
    /// Every problem of the sweep, with its path (each field by its rule, `to` not below `from`,
    /// at most `max_speeds` speeds), and its plausibility warnings.
    pub fn check(&self, max_speeds: usize) -> (Vec<FieldError>, Vec<String>) {
        let ws = self;
        let mut e: Vec<FieldError> =
            [("wind_speed.from", ws.from), ("wind_speed.step", ws.step), ("wind_speed.to", ws.to)].into_iter().filter_map(|(p, v)| fields::check(p, v)).collect();
        let mut warnings = Vec::new();
        if ws.to.is_finite() && ws.to < ws.from && e.iter().all(|x| x.field != "wind_speed.to") {
            e.push(FieldError::new("wind_speed.to", num(ws.to), format!("must be at least wind_speed.from ({})", num(ws.from))));
        } else if ws.step > 0.0 && ws.step.is_finite() {
            let count = (ws.to - ws.from) / ws.step + 1.0;
            if count > max_speeds as f64 {
                e.push(FieldError::new("wind_speed.step", num(ws.step), format!("gives {} wind speeds, above the limit of {max_speeds}", count.floor())));
            }
            if ws.to > 200.0 {
                warnings.push(format!("wind_speed.to = {} m/s: above 200 m/s, beyond any design wind", num(ws.to)));
            }
        }
        (e, warnings)
    }
}

impl Default for WindSpeed {
    fn default() -> Self {
        WindSpeed { from: default_wind_from(), to: default_wind_to(), step: default_wind_step() }
    }
}

impl Section {
    /// Every problem of the section, with its path: each field by its rule ([`crate::fields`]),
    /// the mass offset against the mass moment, the frequencies within what the analysis resolves
    /// and the radius of gyration.
    pub fn check(&self) -> Vec<FieldError> {
        use crate::model::validate::{resolved_frequency, MASS_MARGIN};
        let s = self;
        let mut e: Vec<FieldError> = [
            ("section.width", s.width),
            ("section.mass", s.mass),
            ("section.mass_moment", s.mass_moment),
            ("section.heave_frequency_hz", s.heave_frequency_hz),
            ("section.torsion_frequency_hz", s.torsion_frequency_hz),
            ("section.heave_damping_ratio", s.heave_damping_ratio),
            ("section.torsion_damping_ratio", s.torsion_damping_ratio),
            ("section.elastic_axis", s.elastic_axis),
            ("section.mass_offset", s.mass_offset),
            ("section.lateral_damping_ratio", s.lateral_damping_ratio),
        ]
        .into_iter()
        .chain(s.lateral_frequency_hz.map(|f| ("section.lateral_frequency_hz", f)))
        .filter_map(|(p, v)| fields::check(p, v))
        .collect();
        let lateral = s.lateral_frequency_hz.map(|f| ("section.lateral_frequency_hz", f));
        for (p, f) in [("section.heave_frequency_hz", s.heave_frequency_hz), ("section.torsion_frequency_hz", s.torsion_frequency_hz)].into_iter().chain(lateral) {
            e.extend(resolved_frequency(p, f));
        }
        let sound = s.mass > 0.0 && s.width > 0.0 && s.mass_moment > 0.0;
        let b = s.width / 2.0;
        if sound && s.mass_offset.is_finite() {
            // I_alpha - m (x_alpha b)^2 keeps at least MASS_MARGIN of I_alpha.
            let static_part = s.mass * (s.mass_offset * b).powi(2);
            if static_part > s.mass_moment * (1.0 - MASS_MARGIN) {
                e.push(FieldError::new(
                    "section.mass_offset",
                    num(s.mass_offset),
                    format!(
                        "m (x_alpha b)^2 = {static_part:.4e} must be below mass_moment (the moment about the elastic axis \
                         includes it) by at least {MASS_MARGIN:e} of it: else the mass matrix is singular to rounding"
                    ),
                ));
            }
        }
        let r2 = s.mass_moment / (s.mass * b * b);
        if sound && !(r2.is_finite() && (1e-6..=1e6).contains(&r2)) {
            e.push(FieldError::new(
                "section.mass_moment",
                num(s.mass_moment),
                format!("r_alpha^2 = mass_moment / (mass b^2) = {r2:.3e}: must lie in 1e-6 to 1e6 (a section's is near 0.1 to 1; check the units)"),
            ));
        }
        e
    }

    /// The properties the classical estimates ([`crate::aero::estimates`]) take, with the model's
    /// air density.
    pub fn estimate_properties(&self, air_density: f64) -> crate::aero::estimates::SectionProperties {
        crate::aero::estimates::SectionProperties {
            width: self.width,
            mass: self.mass,
            mass_moment: self.mass_moment,
            heave_frequency_hz: self.heave_frequency_hz,
            torsion_frequency_hz: self.torsion_frequency_hz,
            air_density,
        }
    }
}
