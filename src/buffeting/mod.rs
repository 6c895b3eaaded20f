//! Buffeting: the response of a deck to turbulent wind below its flutter speed, in the frequency
//! domain, on the same coordinates as multi-mode flutter (a section's own degrees of freedom, a
//! modal model's modes, a deck's chosen natural modes).
//!
//! With generalised coordinates `eta`, mode shapes `phi(s)` on `(p, h, alpha)` along the span
//! and the buffeting load `q(s, t) = 1/2 rho U B chi B0 (u, w)^T` ([`load`]), the cross-spectral
//! matrix of the generalised forces is
//!
//! ```text
//! S_Q(f) = (1/2 rho U B chi(f))^2 sum_{n = u, w} S_n(f) G_n^T W(C_n f / U) G_n,   G_n = phi B0[:, n]
//! ```
//!
//! (u and w uncorrelated, Davenport's coherence `exp(-C_n f |s1 - s2| / U)` integrated exactly
//! for shapes linear between nodes, [`coherence`]; a section has unit length), the transfer
//! function with the model's own self-excited forces at each frequency (`K = B omega / U`)
//!
//! ```text
//! H(omega) = [K_s - K_ae(U, K) - omega^2 M + i omega (C_s - C_ae(U, K))]^-1
//! ```
//!
//! (the matrices of the flutter sweep, [`crate::flutter::Aeroelastic::matrices`]), the response
//! `S_eta = H S_Q H^H` and at a position `x` `S_d(f) = phi_d(x)^T S_eta phi_d(x)` for `d` =
//! lateral, vertical, torsion, all one-sided per Hz (Strømmen, *Theory of Bridge Aerodynamics*,
//! 2nd ed. 2010, Ch. 6-7; Jain, Jones & Scanlan, J. Wind Eng. Ind. Aerodyn. 60 (1996) 69-80).
//! `sigma^2 = int S df` and `m2 = int f^2 S df` by the trapezoid rule on a linear frequency grid,
//! the peak by Davenport's factor ([`peak`]). At or above the flutter speed U_F, or the static
//! divergence speed U_D (where `K_s - K_ae` is no longer positive definite though `H(omega)` is
//! finite), there is no stationary response: no RMS (`null`), with a note naming the lower.
//! The grid's default lowest frequency leaves at most [`LOST_SHARE`] of each turbulence
//! component's variance below it.

pub mod coherence;
pub mod load;
pub mod peak;
pub mod response;
pub mod spectrum;

use serde::{Deserialize, Serialize};

pub use crate::aero::StaticCoefficients;
use crate::error::FieldError;
use crate::fields::{self, num};

pub use response::{buffeting, BuffetingResult, Geometry, Motion, Point, PointSpectrum, Span, Spectra};

/// Largest `buffeting.frequency_hz.count` accepted: 20 000 frequencies (the IABSE suspension
/// bridge step resolves its resonant peaks with 3000; the cost grows linearly with the count).
pub const MAX_FREQUENCIES: usize = 20_000;
/// Largest number of `buffeting.wind_speeds`.
pub const MAX_BUFFETING_SPEEDS: usize = 200;
/// Largest number of `buffeting.positions`.
pub const MAX_POSITIONS: usize = 200;

/// Turbulence spectrum.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Spectrum {
    /// von Karman's ([`spectrum`]).
    #[default]
    VonKarman,
    /// Kaimal's ([`spectrum`]).
    Kaimal,
}

impl fields::Choice for Spectrum {
    const ALL: &'static [Spectrum] = &[Spectrum::VonKarman, Spectrum::Kaimal];
}

/// A value for each turbulence component.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Components {
    /// Along-wind component u.
    pub u: f64,
    /// Vertical component w (up).
    pub w: f64,
}

/// The turbulent wind field.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Turbulence {
    /// Spectrum: von Karman (default) or Kaimal.
    #[serde(default)]
    pub spectrum: Spectrum,
    /// Turbulence intensities I_u, I_w [-] (sigma = I U); 0 leaves that component out.
    pub intensity: Components,
    /// Integral length scales L_u, L_w [m].
    pub length_scale: Components,
    /// Davenport's decay constants C_u, C_w [-] of the coherence `exp(-C f |s1 - s2| / U)`
    /// along the span; absent: fully coherent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coherence_decay: Option<Components>,
}

/// Aerodynamic admittance kind.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AdmittanceKind {
    /// chi = 1.
    #[default]
    None,
    /// chi = 2 (lambda - 1 + e^-lambda) / lambda^2, lambda = c f B / U.
    Exponential,
}

impl fields::Choice for AdmittanceKind {
    const ALL: &'static [AdmittanceKind] = &[AdmittanceKind::None, AdmittanceKind::Exponential];
}

/// Aerodynamic admittance on the load amplitude.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Admittance {
    /// `none` (default) or `exponential`.
    #[serde(default)]
    pub kind: AdmittanceKind,
    /// Decay c [-] of the exponential admittance (required with it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub decay: Option<f64>,
}

impl Admittance {
    /// The exponential decay, `None` for chi = 1.
    pub fn decay(&self) -> Option<f64> {
        match self.kind {
            AdmittanceKind::None => None,
            AdmittanceKind::Exponential => self.decay,
        }
    }
}

/// Linear frequency grid of the spectra f [Hz]; absent ends are chosen from the modes
/// ([`FrequencyRange::resolve`]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrequencyRange {
    /// Lowest frequency f_0 [Hz] (above 0); absent: [`FROM_BELOW_LOWEST`] times the lowest mode's
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub from: Option<f64>,
    /// Highest frequency f_1 [Hz]; absent: [`TO_ABOVE_HIGHEST`] times the highest mode's
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub to: Option<f64>,
    /// Number of frequencies [-]
    #[serde(default = "default_count")]
    pub count: usize,
}

/// The default lowest frequency as a fraction of the lowest mode's: 1/100, where the
/// response is quasi-static; lowered further to [`LOST_SHARE`]'s bound from the spectra
/// ([`Buffeting::quasi_static_floor`]).
pub const FROM_BELOW_LOWEST: f64 = 0.01;
/// The share of each turbulence component's variance the default grid may leave below its
/// lowest frequency f_0, at the lowest wind speed: 1 %. Both spectra are flat at f -> 0,
/// `S(0) = A sigma^2 L / U` (von Karman `A = 4`; Kaimal `A_u` 6.8, `A_w` 9.4), so the share
/// below f_0 is `A L f_0 / U` to first order (less: S falls with f), and f_0 is at most
/// `LOST_SHARE U_min / (A L)` over the components with turbulence.
pub const LOST_SHARE: f64 = 0.01;
/// The default highest frequency as a multiple of the highest mode's: 2, past the resonant peak
/// (beyond it the response falls as `f^-4` times the load spectrum's `f^-5/3`).
pub const TO_ABOVE_HIGHEST: f64 = 2.0;

fn default_count() -> usize {
    fields::default_of("buffeting.frequency_hz.count") as usize
}
fn default_duration() -> f64 {
    fields::default_of("buffeting.duration_s")
}

impl Default for FrequencyRange {
    fn default() -> Self {
        FrequencyRange { from: None, to: None, count: default_count() }
    }
}

impl FrequencyRange {
    /// `(from, to)` [Hz]: as given, else from the modes' frequencies `modes` [Hz] and the
    /// spectra's floor `floor` [Hz] ([`FROM_BELOW_LOWEST`] of the lowest mode or `floor`, the
    /// lower; [`TO_ABOVE_HIGHEST`]).
    pub fn resolve(&self, modes: &[f64], floor: f64) -> (f64, f64) {
        let (lo, hi) = modes.iter().fold((f64::INFINITY, 0.0_f64), |(a, b), &x| (a.min(x), b.max(x)));
        (self.from.unwrap_or((FROM_BELOW_LOWEST * lo).min(floor)), self.to.unwrap_or(TO_ABOVE_HIGHEST * hi))
    }

    /// The frequencies f_k [Hz], equally spaced from `from` to `to` (resolved against `modes`, `floor`).
    pub fn grid(&self, modes: &[f64], floor: f64) -> Vec<f64> {
        let (from, to) = self.resolve(modes, floor);
        let n = self.count.max(2);
        (0..n).map(|k| from + (to - from) * k as f64 / (n - 1) as f64).collect()
    }
}

/// The `buffeting` block of a model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Buffeting {
    /// Mean wind speeds U [m/s] at which the response is computed.
    pub wind_speeds: Vec<f64>,
    /// The turbulent wind field.
    pub turbulence: Turbulence,
    /// Static coefficients at the mean angle (the fields and convention of `derivatives.quasi_steady`).
    pub static_coefficients: StaticCoefficients,
    /// Aerodynamic admittance (default none: chi = 1).
    #[serde(default)]
    pub admittance: Admittance,
    /// The frequency grid (default: from the modes, 2000 frequencies).
    #[serde(default)]
    pub frequency_hz: FrequencyRange,
    /// Positions along the span y [m] (the model's own coordinates) where the response is
    /// given; absent: mid-span. A section has one point.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub positions: Vec<f64>,
    /// Wind speed U [m/s] of the response spectra in the result; absent: the highest below flutter and divergence.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spectra_wind_speed: Option<f64>,
    /// Duration T [s] of the expected peak.
    #[serde(default = "default_duration")]
    pub duration_s: f64,
}

impl Buffeting {
    /// Every problem of the block that needs no other part of the model, with its path, and its
    /// warnings: each number by its field rule, at least one component with turbulence, the
    /// frequency grid, the sizes, the spectra's wind speed among the wind speeds.
    pub fn check(&self) -> (Vec<FieldError>, Vec<String>) {
        const P: &str = "buffeting";
        let mut e: Vec<FieldError> = Vec::new();
        let mut warnings = Vec::new();
        if self.wind_speeds.is_empty() {
            e.push(FieldError::new("buffeting.wind_speeds", "[]", "must list at least one wind speed [m/s]"));
        }
        if self.wind_speeds.len() > MAX_BUFFETING_SPEEDS {
            e.push(FieldError::new("buffeting.wind_speeds", format!("{} speeds", self.wind_speeds.len()), format!("at most {MAX_BUFFETING_SPEEDS}")));
        }
        for (i, &u) in self.wind_speeds.iter().enumerate() {
            e.extend(fields::check_at("buffeting.wind_speeds", format!("{P}.wind_speeds[{i}]"), u));
        }
        let t = &self.turbulence;
        for (name, c) in [("intensity", Some(t.intensity)), ("length_scale", Some(t.length_scale)), ("coherence_decay", t.coherence_decay)] {
            if let Some(c) = c {
                for (k, v) in [("u", c.u), ("w", c.w)] {
                    e.extend(fields::check(&format!("{P}.turbulence.{name}.{k}"), v));
                }
            }
        }
        if t.intensity.u == 0.0 && t.intensity.w == 0.0 {
            e.push(FieldError::new("buffeting.turbulence.intensity", "u = 0, w = 0", "at least one component needs turbulence (an intensity above 0)"));
        }
        for (k, v) in [("u", t.intensity.u), ("w", t.intensity.w)] {
            if v > 0.5 {
                warnings.push(format!("buffeting.turbulence.intensity.{k} = {}: above 0.5, beyond any terrain's (EN 1991-1-4 gives at most about 0.35); is it in % ?", num(v)));
            }
        }
        let c = &self.static_coefficients;
        for (name, v) in c.named() {
            e.extend(fields::check(&format!("{P}.static_coefficients.{name}"), v));
        }
        match (self.admittance.kind, self.admittance.decay) {
            (AdmittanceKind::Exponential, None) => {
                e.push(FieldError::new("buffeting.admittance.decay", "missing", "is required with kind = exponential"))
            }
            (AdmittanceKind::Exponential, Some(d)) => e.extend(fields::check("buffeting.admittance.decay", d)),
            (AdmittanceKind::None, Some(d)) => {
                warnings.push(format!("buffeting.admittance.decay = {} is not used: admittance.kind is none (chi = 1)", num(d)))
            }
            (AdmittanceKind::None, None) => {}
        }
        let f = &self.frequency_hz;
        e.extend(f.from.and_then(|x| fields::check("buffeting.frequency_hz.from", x)));
        e.extend(f.to.and_then(|x| fields::check("buffeting.frequency_hz.to", x)));
        if let (Some(from), Some(to)) = (f.from, f.to) {
            if to.is_finite() && from.is_finite() && to <= from {
                e.push(FieldError::new("buffeting.frequency_hz.to", num(to), format!("must be above frequency_hz.from ({})", num(from))));
            }
        }
        if f.count < 2 {
            e.push(FieldError::new("buffeting.frequency_hz.count", f.count, "must be at least 2 (the trapezoid rule needs two frequencies)"));
        }
        if f.count > MAX_FREQUENCIES {
            e.push(FieldError::new("buffeting.frequency_hz.count", f.count, format!("at most {MAX_FREQUENCIES} frequencies")));
        }
        if self.positions.len() > MAX_POSITIONS {
            e.push(FieldError::new("buffeting.positions", format!("{} positions", self.positions.len()), format!("at most {MAX_POSITIONS}")));
        }
        for (i, &y) in self.positions.iter().enumerate() {
            e.extend(fields::check_at("buffeting.positions", format!("{P}.positions[{i}]"), y));
        }
        if let Some(u) = self.spectra_wind_speed {
            if !self.wind_speeds.contains(&u) {
                e.push(FieldError::new("buffeting.spectra_wind_speed", num(u), "must be one of buffeting.wind_speeds"));
            }
        }
        e.extend(fields::check("buffeting.duration_s", self.duration_s));
        (e, warnings)
    }

    /// The spectra's bound on the default lowest frequency f_0 [Hz]: `LOST_SHARE U_min / (A L)`
    /// over the components with turbulence ([`LOST_SHARE`]; infinite without any).
    pub fn quasi_static_floor(&self) -> f64 {
        let t = &self.turbulence;
        let a = |c: spectrum::Component| match t.spectrum {
            Spectrum::VonKarman => 4.0,
            Spectrum::Kaimal => if c == spectrum::Component::U { spectrum::KAIMAL_U } else { spectrum::KAIMAL_W },
        };
        let u_min = self.wind_speeds.iter().copied().fold(f64::INFINITY, f64::min);
        [(spectrum::Component::U, t.intensity.u, t.length_scale.u), (spectrum::Component::W, t.intensity.w, t.length_scale.w)]
            .into_iter()
            .filter(|&(_, i, l)| i > 0.0 && l > 0.0)
            .map(|(c, _, l)| LOST_SHARE * u_min / (a(c) * l))
            .fold(f64::INFINITY, f64::min)
    }

    /// The checks against the modes' frequencies `modes` [Hz] (those the response is computed
    /// on): a given `to` must reach 1.2 times the highest and a given `from` at most half the
    /// lowest, else a mode's resonant response is missed; the step at most half the lowest.
    pub fn check_modes(&self, modes: &[f64]) -> Vec<FieldError> {
        let f = &self.frequency_hz;
        let mut e = Vec::new();
        let (lo, hi) = modes.iter().fold((f64::INFINITY, 0.0_f64), |(a, b), &x| (a.min(x), b.max(x)));
        if let Some(to) = f.to.filter(|to| hi > 0.0 && *to < 1.2 * hi) {
            e.push(FieldError::new(
                "buffeting.frequency_hz.to",
                num(to),
                format!("misses the modes: must reach 1.2 times the highest mode frequency ({hi:.4} Hz), so that its resonant peak is inside the grid"),
            ));
        }
        if let Some(from) = f.from.filter(|from| lo.is_finite() && *from > 0.5 * lo) {
            e.push(FieldError::new(
                "buffeting.frequency_hz.from",
                num(from),
                format!("misses the modes: must be at most half the lowest mode frequency ({lo:.4} Hz)"),
            ));
        }
        let (from, to) = f.resolve(modes, self.quasi_static_floor());
        let df = (to - from) / (f.count.max(2) - 1) as f64;
        if e.is_empty() && lo.is_finite() && df > 0.5 * lo {
            e.push(FieldError::new(
                "buffeting.frequency_hz.count",
                f.count,
                format!("gives a step of {df:.4} Hz, above half the lowest mode frequency ({lo:.4} Hz): the grid cannot resolve the modes"),
            ));
        }
        e
    }
}
