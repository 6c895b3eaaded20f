//! Theodorsen's thin flat plate as Scanlan flutter derivatives (notes Sec. 5, paper Eq. 53-57),
//! pitch axis at mid-width, `K = B omega / U`.

use std::collections::BTreeMap;

use super::table::{DerivativeTable, Extrapolation, Interpolation, TableConvention, DERIVATIVE_NAMES};
use super::theodorsen::theodorsen;
use super::{AeroError, FlutterDerivatives, TheodorsenKind};

/// Smallest reduced frequency `K = B omega / U` used by [`flat_plate`]: smaller (and zero) values
/// are raised to it, so that `H3 ~ 2 pi / K^2` stays finite (about `6e200`); the products
/// `K H1`, `K^2 H3`, ... that enter the forces are then still their `K -> 0` limits to many digits.
pub const FLAT_PLATE_K_MIN: f64 = 1e-100;

/// Thin flat-plate derivatives H1-H4, A1-A4 at `K = B omega / U` (notes Sec. 5); the others zero.
///
/// Pitch axis at mid-width, this tool's convention (h up, alpha nose-up, wind towards `+x`), from
/// Theodorsen's lift and moment with the added-mass terms folded in, `C(K/2) = F + i G`:
///
/// ```text
/// H1 = -2 pi F / K                 A1 = -pi F / (2K)
/// H2 = pi/(2K) (1 + F + 4G/K)      A2 = -pi/(8K) (1 - F - 4G/K)
/// H3 = 2 pi/K^2 (F - K G/4)        A3 = pi/K^2 (F/2 - K G/8 + K^2/64)
/// H4 = pi/2 (1 + 4G/K)             A4 = pi G / (2K)
/// ```
///
/// Derivation (checked in `tests/aero_flat_plate.rs`): Theodorsen's lift (up) and moment (nose-up)
/// about mid-chord for `h` up, `b = B/2`, `k = omega b / U`, are
/// `L = pi rho b^2 (-h'' + U a') + 2 pi rho U b C (-h' + U a + b a'/2)` and
/// `M = pi rho b^2 (-U b a'/2 - b^2 a''/8) + pi rho U b^2 C (-h' + U a + b a'/2)`; for harmonic
/// motion `h' = i omega h`, `omega/U = K/B`, Scanlan's form reads
/// `L = 1/2 rho U^2 K^2 [(H4 + i H1) h + B (H3 + i H2) a]` and
/// `M = 1/2 rho U^2 B K^2 [(A4 + i A1) h + B (A3 + i A2) a]`; matching real and imaginary parts
/// gives the table. Quasi-steady check: `K^2 H3 -> 2 pi` (lift slope) and `K^2 A3 -> pi/2`
/// (moment about mid-chord of the lift at the quarter chord) as `K -> 0`.
///
/// The formulas are evaluated in powers of `1/K`, so `K = +inf` gives the finite limits
/// (`H4 = pi/2`, `A3 = pi/64`, the rest `0`). `K` below [`FLAT_PLATE_K_MIN`] (zero included) is
/// raised to it; negative `K` is taken as `|K|` (the derivatives are defined for `omega > 0`).
/// `K = NaN` has no derivatives: an error carrying it ([`AeroError::ReducedFrequency`]). Never `NaN`.
pub fn flat_plate(kind: TheodorsenKind, reduced_frequency: f64) -> Result<FlutterDerivatives, AeroError> {
    use std::f64::consts::PI;
    if reduced_frequency.is_nan() {
        return Err(AeroError::ReducedFrequency(reduced_frequency));
    }
    let kk = reduced_frequency.abs().max(FLAT_PLATE_K_MIN);
    let (f, g) = theodorsen(kind, 0.5 * kk)?;
    let ki = 1.0 / kk; // 0 at K = inf
    let ki2 = ki * ki;
    let mut d = FlutterDerivatives::default();
    d.h[0] = -2.0 * PI * f * ki;
    d.h[1] = 0.5 * PI * (1.0 + f) * ki + 2.0 * PI * g * ki2;
    d.h[2] = 2.0 * PI * f * ki2 - 0.5 * PI * g * ki;
    d.h[3] = 0.5 * PI + 2.0 * PI * g * ki;
    d.a[0] = -0.5 * PI * f * ki;
    d.a[1] = -0.125 * PI * (1.0 - f) * ki + 0.5 * PI * g * ki2;
    d.a[2] = 0.5 * PI * f * ki2 - 0.125 * PI * g * ki + PI / 64.0;
    d.a[3] = 0.5 * PI * g * ki;
    Ok(d)
}

/// A `this_tool`, `monotone_cubic` table (reduced-coefficient extrapolation, no `axis`: about
/// mid-width) of the flat-plate derivatives H1-H4, A1-A4 at the given reduced velocities
/// `U/(f B)` (`K = 2 pi / (U/(f B))`), e.g. to feed tabulated derivatives back through the flutter
/// solver. The velocities must be finite, positive and increasing: else the problems of
/// [`DerivativeTable::validate`], as [`crate::Error::Invalid`].
pub fn tabulate_flat_plate(kind: TheodorsenKind, reduced_velocities: &[f64]) -> crate::Result<DerivativeTable> {
    let mut table = DerivativeTable {
        convention: TableConvention::ThisTool,
        interpolation: Interpolation::MonotoneCubic,
        extrapolation: Extrapolation::Reduced,
        reduced_velocity: reduced_velocities.to_vec(),
        columns: BTreeMap::new(),
        axis: None,
    };
    let problems = table.validate();
    if !problems.is_empty() {
        return Err(crate::Error::Invalid(problems));
    }
    let rows = reduced_velocities
        .iter()
        .map(|&ur| flat_plate(kind, 2.0 * std::f64::consts::PI / ur))
        .collect::<Result<Vec<FlutterDerivatives>, AeroError>>()?;
    for i in 0..4 {
        table.columns.insert(DERIVATIVE_NAMES[i].to_string(), rows.iter().map(|d| d.h[i]).collect());
        table.columns.insert(DERIVATIVE_NAMES[6 + i].to_string(), rows.iter().map(|d| d.a[i]).collect());
    }
    Ok(table)
}
