//! The buffeting load per unit length on `(p, h, alpha)` from the turbulence `(u, w)`, w upward
//! (quasi-steady, Davenport 1962; Strømmen, *Theory of Bridge Aerodynamics*, 2nd ed. 2010,
//! Eq. 5.27; the matrix of issue 23 and of the IABSE TG3.1 benchmark, Diana et al. 2020):
//!
//! ```text
//! q = 1/2 rho U B chi(f) B0 (u, w)^T,
//! B0 = [[2 (D/B) C_D,  (D/B) C_D' - C_L],
//!       [2 C_L,        C_L' + (D/B) C_D],
//!       [2 B C_M,      B C_M']]
//! ```
//!
//! (drag on the depth `D = depth_ratio B`, lift and moment on `B`, slopes per radian, moment
//! nose-up about mid-width; the convention of [`crate::aero::quasi_steady`]). About an axis `a`
//! half-widths behind mid-width the moment row gains `(a B / 2)` times the lift row, as the
//! derivatives do ([`crate::aero::shift_axis`]: lift ahead of the axis pitches nose-up).
//!
//! Admittance on the load amplitude, so the load spectrum carries `chi^2`: `none` (`chi = 1`) or
//! `exponential`, `chi = 2 (lambda - 1 + e^-lambda) / lambda^2`, `lambda = c f B / U` (the form
//! of the benchmark's, and wawi's, `davenport(fred)` with `c = 7`).

use nalgebra::Matrix3x2;

use crate::aero::StaticCoefficients;

/// The matrix `B0` on `(p, h, alpha) x (u, w)` for width `B` [m], moment about `a` half-widths
/// behind mid-width.
pub fn load_matrix(c: &StaticCoefficients, width: f64, axis_offset: f64) -> Matrix3x2<f64> {
    let r = c.depth_ratio;
    let mut m = Matrix3x2::new(
        2.0 * r * c.drag, r * c.drag_slope - c.lift, //
        2.0 * c.lift, c.lift_slope + r * c.drag, //
        2.0 * width * c.moment, width * c.moment_slope,
    );
    let arm = 0.5 * axis_offset * width;
    for j in 0..2 {
        m[(2, j)] += arm * m[(1, j)];
    }
    m
}

/// The admittance chi(f) [-] at reduced frequency `f B / U`: `decay = None` for `chi = 1`.
pub fn admittance(decay: Option<f64>, reduced: f64) -> f64 {
    let Some(c) = decay else { return 1.0 };
    let l = c * reduced;
    if l < 1e-4 {
        // 2 (l - 1 + e^-l) / l^2 = 1 - l/3 + l^2/12 - ...: the closed form cancels below this.
        return 1.0 - l / 3.0 + l * l / 12.0;
    }
    2.0 * (l - 1.0 + (-l).exp()) / (l * l)
}
