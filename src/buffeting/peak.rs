//! Expected peak of a stationary Gaussian response over a duration `T` (Davenport, "Note on the
//! distribution of the largest value of a random function with application to gust loading",
//! Proc. ICE 28 (1964) 187-196):
//!
//! ```text
//! peak = g sigma,   g = c + 0.5772 / c,   c = sqrt(2 ln(nu T)),   nu = sqrt(m2 / m0) [Hz]
//! ```
//!
//! with `m_k = int f^k S(f) df` the spectral moments (one-sided, per Hz) and 0.5772 Euler's
//! constant. The formula is an asymptote for many crossings; below `nu T = e` (`c < sqrt 2`,
//! fewer than three zero up-crossings) it does not apply and the peak is left out with a reason.

/// Euler-Mascheroni constant gamma [-].
const EULER: f64 = 0.577_215_664_901_532_9;

/// Davenport's peak factor g for the zero up-crossing rate `nu` [Hz] over `duration` [s], or why
/// it does not apply.
pub fn peak_factor(nu: f64, duration: f64) -> Result<f64, String> {
    let n = nu * duration;
    if !(n.is_finite() && n > std::f64::consts::E) {
        return Err(format!("nu T = {n:.3} (nu = {nu:.4} Hz, T = {duration} s): Davenport's peak factor needs nu T above e"));
    }
    let c = (2.0 * n.ln()).sqrt();
    Ok(c + EULER / c)
}
