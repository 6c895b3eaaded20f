//! Theodorsen's circulation function C(k) = F + i G at the half-chord reduced frequency
//! `k = K/2 = b omega / U` (notes Sec. 5): exact from Hankel functions, or R. T. Jones' approximation
//! (the paper's Eq. 54-55).

use super::bessel;
use super::{AeroError, TheodorsenKind};

/// Above this half-chord reduced frequency `C(k)` is taken from Hankel's factors `P`, `Q`, below it
/// from libm's Bessel functions. At 20 both are good to rounding (measured: `1e-16` absolute);
/// below 17 Hankel's sums lose accuracy (`1e-12` at 12), far above 20 the Bessel form loses `G`.
const HANKEL_FROM: f64 = 20.0;

/// Below this half-chord reduced frequency Theodorsen's function is returned as exactly `C = 1`:
/// the neglected part is of order `k ln k`, under `1e-297`, and `Y1(k) ~ -2/(pi k)` would overflow.
const K_TINY: f64 = 1e-300;

/// Theodorsen's function C(k) = F + i G at half-chord reduced frequency k = K/2; returns (F, G).
///
/// `Exact`: `C(k) = H1(2)(k) / (H1(2)(k) + i H0(2)(k))` with `H_n(2) = J_n - i Y_n`, i.e.
///
/// ```text
/// F = (J1 (J1 + Y0) + Y1 (Y1 - J0)) / D,   G = -(J1 J0 + Y1 Y0) / D,   D = (J1 + Y0)^2 + (Y1 - J0)^2
/// ```
///
/// evaluated as one complex division (Smith's method, no overflow as `Y1 -> -inf` at small `k`)
/// with libm's Bessel functions ([`bessel`]) for `k <= HANKEL_FROM` (20). Above, Hankel's
/// asymptotic form `H_n(2)(k) = sqrt(2/(pi k)) (P_n - i Q_n) exp(-i (k - n pi/2 - pi/4))` makes
/// the phase factors cancel exactly: `C = (P1 - i Q1) / (P1 + P0 - i (Q1 + Q0))`, which tends to
/// `1/2 - i/(8k)` and keeps `G` to full relative accuracy (from the Bessel functions it would keep
/// only `8k * 1e-16`, see [`bessel`]). Measured against `mpmath`'s Hankel functions (40 digits) on
/// `12 <= k <= 1e12`: absolute error below `2e-16` in `F` and `G` both sides of the switch, and
/// `G` to `1e-14` relative below it, `4e-16` above.
///
/// `Jones`: R. T. Jones' approximation (notes Eq. 54-55), written as
/// `F = 1 - 0.165 k^2/(k^2 + 0.0455^2) - 0.335 k^2/(k^2 + 0.3^2)`,
/// `G = -(0.165 * 0.0455 k/(k^2 + 0.0455^2) + 0.335 * 0.3 k/(k^2 + 0.3^2))`
/// (the same expressions, free of `0/0` at `k = 0` and of `inf/inf` at large `k`).
///
/// Special arguments (never `NaN`): `k = 0` gives `C = 1` (steady flow); `k = +-inf` gives
/// `C = 1/2`; negative `k` gives the complex conjugate `C(-k) = conj C(k)` (the indicial response
/// is real, so its transform has this symmetry; `F` even, `G` odd). `k = NaN` has no value: an
/// error carrying it ([`AeroError::Theodorsen`]), as is a `k` where the Bessel functions do not
/// exist (none for finite `k > 0`).
pub fn theodorsen(kind: TheodorsenKind, k: f64) -> Result<(f64, f64), AeroError> {
    if k.is_nan() {
        return Err(AeroError::Theodorsen(k));
    }
    if k == 0.0 {
        return Ok((1.0, 0.0));
    }
    if k < 0.0 {
        let (f, g) = theodorsen(kind, -k)?;
        return Ok((f, -g));
    }
    if k.is_infinite() {
        return Ok((0.5, 0.0));
    }
    match kind {
        TheodorsenKind::Jones => {
            let (f1, g1) = jones_term(0.0455, k);
            let (f2, g2) = jones_term(0.3, k);
            Ok((1.0 - 0.165 * f1 - 0.335 * f2, -(0.165 * g1 + 0.335 * g2)))
        }
        TheodorsenKind::Exact => {
            if k < K_TINY {
                return Ok((1.0, 0.0));
            }
            if k <= HANKEL_FROM {
                // k > 0 and finite here, so the Bessel functions exist.
                let bessel = (bessel::bessel_j0(k), bessel::bessel_j1(k), bessel::bessel_y0(k), bessel::bessel_y1(k));
                let (Some(j0), Some(j1), Some(y0), Some(y1)) = bessel else { return Err(AeroError::Theodorsen(k)) };
                Ok(complex_div((j1, -y1), (j1 + y0, j0 - y1)))
            } else {
                let (p0, q0) = bessel::hankel_pq(0.0, k);
                let (p1, q1) = bessel::hankel_pq(1.0, k);
                Ok(complex_div((p1, -q1), (p1 + p0, -(q1 + q0))))
            }
        }
    }
}

/// `(k^2/(k^2 + b^2), b k/(k^2 + b^2))` for `k > 0`, without overflow.
fn jones_term(b: f64, k: f64) -> (f64, f64) {
    if k >= b {
        let t = b / k;
        let d = 1.0 + t * t;
        (1.0 / d, t / d)
    } else {
        let s = k / b;
        let d = 1.0 + s * s;
        (s * s / d, s / d)
    }
}

/// `(a + i b) / (c + i d)` by Smith's method (no overflow of `c^2 + d^2`); denominator nonzero.
fn complex_div((a, b): (f64, f64), (c, d): (f64, f64)) -> (f64, f64) {
    if c.abs() >= d.abs() {
        let r = d / c;
        let den = c + d * r;
        ((a + b * r) / den, (b - a * r) / den)
    } else {
        let r = c / d;
        let den = c * r + d;
        ((a * r + b) / den, (b * r - a) / den)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A few operations on O(1) numbers: rounding only.
    const ROUNDING: f64 = 1e-14;

    #[test]
    fn smith_division_matches_the_textbook_quotient_and_survives_huge_parts() {
        // (1 + 2i)/(3 - 4i) = (1 + 2i)(3 + 4i)/25 = (-5 + 10i)/25.
        let (re, im) = complex_div((1.0, 2.0), (3.0, -4.0));
        assert!((re + 0.2).abs() < ROUNDING && (im - 0.4).abs() < ROUNDING);
        // c^2 + d^2 would overflow here; the quotient (1e300 i)/(1e300 i) = 1 does not.
        assert_eq!(complex_div((0.0, 1e300), (0.0, 1e300)), (1.0, 0.0));
    }

    #[test]
    fn jones_terms_at_the_extremes() {
        // k^2/(k^2 + b^2) and b k/(k^2 + b^2): limits 0 and 0 at k -> 0, 1 and 0 at k -> inf,
        // and 1/2, 1/2 at k = b.
        assert_eq!(jones_term(0.3, 1e-300), (0.0, 1e-300 / 0.3));
        assert_eq!(jones_term(0.3, f64::MAX).0, 1.0);
        let (f, g) = jones_term(0.3, 0.3);
        assert!((f - 0.5).abs() < ROUNDING && (g - 0.5).abs() < ROUNDING);
    }
}
