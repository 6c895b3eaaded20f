//! Self-excited forces: Theodorsen's function, flat-plate flutter derivatives, measured tables.
//!
//! Scanlan's forces per unit span (notes Sec. 5, paper Eq. 23-25), lift up, drag downwind, moment
//! nose-up, with `K = B omega / U`:
//!
//! ```text
//! L = 1/2 rho U^2 B   [K H1 h'/U + K H2 B a'/U + K^2 H3 a + K^2 H4 h/B + K H5 p'/U + K^2 H6 p/B]
//! D = 1/2 rho U^2 B   [K P1 p'/U + K P2 B a'/U + K^2 P3 a + K^2 P4 p/B + K P5 h'/U + K^2 P6 h/B]
//! M = 1/2 rho U^2 B^2 [K A1 h'/U + K A2 B a'/U + K^2 A3 a + K^2 A4 h/B + K A5 p'/U + K^2 A6 p/B]
//! ```
//!
//! Sources of the derivatives ([`Source`]):
//!
//! * Theodorsen's thin flat plate ([`flat_plate`]), with the exact circulation function
//!   `C(k) = H1(2)(k) / (H1(2)(k) + i H0(2)(k))`, `k = K/2`, or R. T. Jones' approximation
//!   ([`theodorsen`]); Bessel functions from [`bessel`].
//! * Measured tables against reduced velocity `U/(f B) = 2 pi / K` ([`DerivativeTable`]), in this
//!   tool's convention or the common heave-down one, interpolated monotonically (or linearly, in
//!   the derivatives or in the reduced coefficients) and extrapolated by holding the reduced
//!   coefficients `X / v^n` of the end rows ([`table`]).
//! * Quasi-steady derivatives from the static coefficients `C_D`, `C_L`, `C_M`, their slopes and
//!   the depth ratio `D/B` ([`quasi_steady`]).
//!
//! A [`Source`] is the model's source made ready to evaluate (a table checked once); every
//! evaluation that cannot be done (a reduced frequency that is not a number, an axis offset that
//! is not finite) is an [`AeroError`] naming the value, never a substitute. [`shift_axis`] moves
//! derivatives from the axis they are given about (mid-width, or a table's `axis`) to the model's
//! axis, horizontally and vertically; [`line_matrices`] turns them into stiffness and damping per
//! unit length.

pub mod bessel;
pub mod curves;
pub mod estimates;
pub mod flat_plate;
pub mod quasi_steady;
pub mod table;
pub mod theodorsen;

pub use curves::{derivative_curves, DerivativeCurves};
pub use flat_plate::{flat_plate, tabulate_flat_plate};
pub use quasi_steady::{quasi_steady, StaticCoefficients, QUASI_STEADY_PATH};
pub use table::{DerivativeTable, Extrapolation, Interpolation, Table, TableConvention, DERIVATIVE_NAMES, TABLE_PATH};
pub use theodorsen::theodorsen;

use nalgebra::Matrix3;
use serde::{Deserialize, Serialize};

use crate::error::{Error, FieldError, Result};
use crate::fields::{num, Choice};

/// Flutter derivatives at one reduced frequency, in this tool's convention (h up, p downwind,
/// alpha nose-up, full width B). Index 0 holds H1 (A1, P1), index 5 holds H6 (A6, P6).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FlutterDerivatives {
    /// H1..H6 [-]
    pub h: [f64; 6],
    /// A1..A6 [-]
    pub a: [f64; 6],
    /// P1..P6 [-]
    pub p: [f64; 6],
}

/// Theodorsen's circulation function: exact (Hankel functions) or R. T. Jones' approximation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TheodorsenKind {
    /// C(k) = H1(2)(k) / (H1(2)(k) + i H0(2)(k))
    Exact,
    /// R. T. Jones' two-term approximation (the paper's Eq. 54-55).
    Jones,
}

impl Choice for TheodorsenKind {
    /// Jones' first: the default.
    const ALL: &'static [TheodorsenKind] = &[TheodorsenKind::Jones, TheodorsenKind::Exact];
}

/// Source of the flutter derivatives.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Derivatives {
    /// Thin flat plate from Theodorsen's function.
    Theodorsen(TheodorsenKind),
    /// Measured derivatives against reduced velocity.
    Table(DerivativeTable),
    /// Quasi-steady derivatives from static coefficients.
    QuasiSteady(StaticCoefficients),
}

impl Default for Derivatives {
    fn default() -> Self {
        Derivatives::Theodorsen(TheodorsenKind::Jones)
    }
}

/// Why derivatives could not be evaluated: each case carries the value that could not be used.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AeroError {
    /// The reduced frequency `K = B omega / U` [-] is not a number.
    ReducedFrequency(f64),
    /// The reduced velocity `U/(f B)` [-] at which a table was read is not a number.
    ReducedVelocity(f64),
    /// Theodorsen's function has no value at this half-chord reduced frequency `k = K/2` [-]
    /// (not a number, or its Bessel functions do not exist there).
    Theodorsen(f64),
    /// The offset `[e_x / B, e_z / B]` [-] from the derivatives' axis to the model's is not
    /// finite, or the derivatives moved by it are not.
    AxisOffset([f64; 2]),
}

impl std::fmt::Display for AeroError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            AeroError::ReducedFrequency(k) => {
                write!(f, "the reduced frequency K = B omega / U is {k}: no flutter derivatives there")
            }
            AeroError::ReducedVelocity(v) => {
                write!(f, "the reduced velocity U/(f B) is {v}: derivatives.table cannot be read there")
            }
            AeroError::Theodorsen(k) => {
                write!(f, "Theodorsen's function C(k) has no value at k = K/2 = {k}")
            }
            AeroError::AxisOffset([x, z]) => write!(
                f,
                "the derivatives cannot be moved from their axis to the model's axis by the offset \
                 e_x/B = {x}, e_z/B = {z}: the offset or the moved derivatives are not finite"
            ),
        }
    }
}

impl AeroError {
    /// The failure as an [`Error`] of the step that evaluated the derivatives, e.g.
    /// `aerodynamic forces at U = 40 m/s`.
    pub fn at(self, step: impl Into<String>) -> Error {
        Error::numerical(step, self.to_string())
    }
}

impl From<AeroError> for Error {
    fn from(e: AeroError) -> Error {
        e.at("aerodynamic derivatives")
    }
}

/// Derivatives about another axis: `offset = [e_x / B, e_z / B]`, with `e = (x_r - x_t, z_r - z_t)`
/// from the axis `(x_t, z_t)` the derivatives are given about (a table's `axis`, mid-width for the
/// other sources) to the model's axis `(x_r, z_r)`, in the section's coordinates (`x` downwind
/// across the section, `z` up), `B` the width.
///
/// Rigid section, notes Sec. 1: `h` up, `alpha` nose-up (the leading edge rises), `p` downwind.
/// A nose-up rotation about the model's axis moves a point `(x, z)` by
/// `alpha (z - z_r, -(x - x_r))`, so the motion of the derivatives' axis is
///
/// ```text
/// p_t = p - e_z alpha,    h_t = h + e_x alpha,    alpha_t = alpha,    i.e.  q_t = T q,
/// T = [[1, 0, -e_z], [0, 1, e_x], [0, 0, 1]]   on (p, h, alpha)
/// ```
///
/// and, by virtual work (`D dp_t + L dh_t + M_t dalpha = (T^T (D, L, M_t)) . dq`), the forces
/// about the model's axis are `D`, `L` and `M = M_t + e_x L - e_z D`: the moment gains the lift
/// times the horizontal offset (lift ahead of the axis pitches nose-up) and loses the drag times
/// the vertical one (drag below the axis pitches nose-down). The line matrices of
/// [`line_matrices`] therefore become `K' = T^T K T`, `C' = T^T C T`; written out in the
/// derivatives, with `s_x = e_x / B`, `s_z = e_z / B` (stiffness first; the damping derivatives
/// follow the same rule with `H1 H2 H5 A1 A2 A5 P1 P2 P5` in place of `H4 H3 H6 A4 A3 A6 P4 P3 P6`):
///
/// ```text
/// H3' = H3 + s_x H4 - s_z H6                 P3' = P3 + s_x P6 - s_z P4
/// A4' = A4 + s_x H4 - s_z P6                 A6' = A6 + s_x H6 - s_z P4
/// A3' = A3 + s_x (H3 + A4) - s_z (A6 + P3) + s_x^2 H4 + s_z^2 P4 - s_x s_z (H6 + P6)
/// H2' = H2 + s_x H1 - s_z H5                 P2' = P2 + s_x P5 - s_z P1
/// A1' = A1 + s_x H1 - s_z P5                 A5' = A5 + s_x H5 - s_z P1
/// A2' = A2 + s_x (H2 + A1) - s_z (A5 + P2) + s_x^2 H1 + s_z^2 P1 - s_x s_z (H5 + P5)
/// (H1, H4, H5, H6, P1, P4, P5, P6 unchanged)
/// ```
///
/// Translations compose (`T(e) T(f) = T(e + f)`), so this is the horizontal shift followed by the
/// vertical one, each in closed form; a zero component leaves the derivatives bit for bit as they
/// are. The horizontal shift with `s_x = a/2` is Theodorsen's pitch axis `a` half-widths behind
/// mid-width (checked against Scanlan's general-axis flat plate in `tests/aero_flat_plate.rs`; the
/// whole map against `T^T K T` in `tests/aero_axis.rs`). A non-finite offset, or derivatives
/// that overflow when moved by it, is an error.
pub fn shift_axis(d: &FlutterDerivatives, offset: [f64; 2]) -> std::result::Result<FlutterDerivatives, AeroError> {
    let [sx, sz] = offset;
    if !sx.is_finite() || !sz.is_finite() {
        return Err(AeroError::AxisOffset(offset));
    }
    let mut out = *d;
    if sx != 0.0 {
        let (h, am, p) = (&d.h, &d.a, &d.p);
        let s = sx;
        out.h[1] = h[1] + s * h[0];
        out.h[2] = h[2] + s * h[3];
        out.a[0] = am[0] + s * h[0];
        out.a[3] = am[3] + s * h[3];
        out.a[4] = am[4] + s * h[4];
        out.a[5] = am[5] + s * h[5];
        out.a[1] = am[1] + s * (h[1] + am[0]) + s * s * h[0];
        out.a[2] = am[2] + s * (h[2] + am[3]) + s * s * h[3];
        out.p[1] = p[1] + s * p[4];
        out.p[2] = p[2] + s * p[5];
    }
    if sz != 0.0 {
        let d = out;
        let (h, am, p) = (&d.h, &d.a, &d.p);
        let s = sz;
        out.h[1] = h[1] - s * h[4];
        out.h[2] = h[2] - s * h[5];
        out.a[0] = am[0] - s * p[4];
        out.a[3] = am[3] - s * p[5];
        out.a[4] = am[4] - s * p[0];
        out.a[5] = am[5] - s * p[3];
        out.a[1] = am[1] - s * (am[4] + p[1]) + s * s * p[0];
        out.a[2] = am[2] - s * (am[5] + p[2]) + s * s * p[3];
        out.p[1] = p[1] - s * p[0];
        out.p[2] = p[2] - s * p[3];
    }
    if out.h.iter().chain(&out.a).chain(&out.p).all(|x| x.is_finite()) {
        Ok(out)
    } else {
        Err(AeroError::AxisOffset(offset))
    }
}

/// The model's reference axis, where the analysis measures heave and takes moments: `offset`
/// half-widths behind mid-width (Theodorsen's `a`), mid-width at `mid_width` and the axis at
/// height `height` in the section's coordinates, on a section of width `width`. Derivatives given
/// about mid-width at the height of this axis (every source but a table with an `axis`) are moved
/// to it by `[a/2, 0]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reference {
    /// Width B [m] of the section (the width `K = B omega / U` is taken with), against which a
    /// table's `axis` is checked ([`Reference::check_axis`]).
    pub width: f64,
    /// Axis behind mid-width a [half-widths]
    pub offset: f64,
    /// Mid-width x_c [m] in the section's coordinates (`None`: `B/2`, for section and modal
    /// models, whose `x` runs from the leading edge over the width B being evaluated).
    pub mid_width: Option<f64>,
    /// Height of the axis z_r [m] in the section's coordinates (0 for flat decks, sections and
    /// modal models).
    pub height: f64,
}

impl Reference {
    /// The offset `[s_x, s_z]` of [`shift_axis`] from derivatives given about `axis` (`[x_t, z_t]`
    /// [m], `None`: mid-width at this axis' height) to this axis, for width `B` [m]:
    /// `s_x = a/2 - (x_t - x_c)/B`, `s_z = -(z_t - z_r)/B` (`x_r - x_c = a B/2`). Without a
    /// table axis, `[a/2, 0]` exactly.
    pub fn offset_from(&self, axis: Option<[f64; 2]>, width: f64) -> [f64; 2] {
        let across = 0.5 * self.offset;
        let Some([xt, zt]) = axis else { return [across, 0.0] };
        let mid = self.mid_width.unwrap_or(0.5 * width);
        [across - (xt - mid) / width, -(zt - self.height) / width]
    }

    /// The problems of a table's `axis` `[x_t, z_t]` [m] (finite, by the field table) for this
    /// reference: each coordinate must lie within one width `B` of the section, `|x_t - x_c| <= B`
    /// and `|z_t - z_r| <= B` (`x_c` mid-width, `z_r` this axis' height). A moment is measured on
    /// the model, so an axis farther away is a unit slip (millimetres for metres), and farther
    /// still its offset overflows the derivatives moved by it ([`shift_axis`]).
    pub fn check_axis(&self, axis: [f64; 2]) -> Vec<FieldError> {
        let b = self.width;
        let mid = self.mid_width.unwrap_or(0.5 * b);
        let (x, z) = (num(mid), num(self.height));
        let width = num(b);
        [(axis[0], mid, format!("must lie within one width (B = {width} m) of mid-width x = {x} m: on the section (check units: m)")),
         (axis[1], self.height, format!("must lie within one width (B = {width} m) of the height of the model's axis z = {z} m: on the section (check units: m)"))]
        .into_iter()
        .enumerate()
        .filter(|(_, (v, centre, _))| (v - centre).abs() > b) // finite: the table is checked first
        .map(|(i, (v, _, rule))| FieldError::new(format!("{TABLE_PATH}.axis[{i}]"), num(v), rule))
        .collect()
    }
}

/// Aerodynamic stiffness and damping per unit length on `(p, h, alpha)` (notes Sec. 6): forces
/// `(D, L, M) = K_aer (p, h, alpha) + C_aer (p', h', alpha')`. A deck's `(p, h, alpha)` are the
/// rigid-body motion of its cross-section ([`crate::structure::kinematics`]).
///
/// `K_aer = 1/2 rho U^2 K^2 [[P4, P6, B P3], [H6, H4, B H3], [B A6, B A4, B^2 A3]]`,
/// `C_aer = 1/2 rho U B K [[P1, P5, B P2], [H5, H1, B H2], [B A5, B A1, B^2 A2]]`.
#[rustfmt::skip]
pub fn line_matrices(
    d: &FlutterDerivatives,
    air_density: f64,
    wind_speed: f64,
    width: f64,
    reduced_frequency: f64,
) -> (Matrix3<f64>, Matrix3<f64>) {
    let q = 0.5 * air_density * wind_speed * wind_speed * reduced_frequency * reduced_frequency;
    let c = 0.5 * air_density * wind_speed * width * reduced_frequency;
    let b = width;
    let (h, a, p) = (&d.h, &d.a, &d.p);
    let k = Matrix3::new(
        p[3], p[5], b * p[2], //
        h[5], h[3], b * h[2], //
        b * a[5], b * a[3], b * b * a[2],
    ) * q;
    let cm = Matrix3::new(
        p[0], p[4], b * p[1], //
        h[4], h[0], b * h[1], //
        b * a[4], b * a[0], b * b * a[1],
    ) * c;
    (k, cm)
}

/// A source of derivatives ready to be evaluated: a measured table checked once, when the
/// source is built ([`Source::new`], [`table::Table`]), never again per evaluation.
#[derive(Clone, Debug, PartialEq)]
pub enum Source<'a> {
    /// Thin flat plate from Theodorsen's function.
    Theodorsen(TheodorsenKind),
    /// A checked measured table.
    Table(table::Table<'a>),
    /// Quasi-steady derivatives from static coefficients.
    QuasiSteady(&'a StaticCoefficients),
}

impl<'a> Source<'a> {
    /// The model's source, a table checked by [`DerivativeTable::validate`]: its problems are
    /// [`Error::Invalid`], with their paths.
    pub fn new(src: &'a Derivatives) -> Result<Source<'a>> {
        Ok(match src {
            Derivatives::Theodorsen(kind) => Source::Theodorsen(*kind),
            Derivatives::Table(t) => Source::Table(t.checked()?),
            Derivatives::QuasiSteady(c) => Source::QuasiSteady(c),
        })
    }

    /// Where the source's moment is taken, `[x, z]` [m] in the section's coordinates: a table's
    /// `axis`; `None` (mid-width, at the model's axis height) for a table without one and for the
    /// other sources.
    pub fn axis(&self) -> Option<[f64; 2]> {
        match self {
            Source::Table(t) => t.axis(),
            Source::Theodorsen(_) | Source::QuasiSteady(_) => None,
        }
    }

    /// Flutter derivatives in this tool's convention at `K = B omega / U`, about the source's own
    /// axis, with a warning (not printed) when a table had to be extrapolated.
    ///
    /// Theodorsen: [`flat_plate`], quasi-steady: [`quasi_steady`] (never a warning). Table: read
    /// at `U/(f B) = 2 pi / |K|` ([`table::Table::at`]); `K = 0` means `U/(f B) = inf`, i.e. the
    /// last row held, with a warning. A `K` that is not a number is an error.
    pub fn at(&self, reduced_frequency: f64) -> std::result::Result<(FlutterDerivatives, Option<String>), AeroError> {
        if reduced_frequency.is_nan() {
            return Err(AeroError::ReducedFrequency(reduced_frequency));
        }
        match self {
            Source::Theodorsen(kind) => Ok((flat_plate(*kind, reduced_frequency)?, None)),
            Source::QuasiSteady(c) => Ok((quasi_steady(c, reduced_frequency)?, None)),
            Source::Table(table) => {
                let ur = if reduced_frequency == 0.0 {
                    f64::INFINITY
                } else {
                    2.0 * std::f64::consts::PI / reduced_frequency.abs()
                };
                table.at(ur)
            }
        }
    }

    /// The derivatives at `K` about the model's axis `reference` for width `B` [m]: [`Source::at`]
    /// moved by [`shift_axis`] with [`Reference::offset_from`] the source's [`Source::axis`].
    pub fn about(&self, reference: &Reference, width: f64, reduced_frequency: f64) -> std::result::Result<FlutterDerivatives, AeroError> {
        let (d, _) = self.at(reduced_frequency)?;
        shift_axis(&d, reference.offset_from(self.axis(), width))
    }
}
