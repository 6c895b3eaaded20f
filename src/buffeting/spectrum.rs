//! One-sided turbulence spectra per Hz, `S(f)` with `int_0^inf S df = sigma^2`, `sigma = I U`.
//!
//! von Karman (as written in issue 23, the form of the IABSE TG3.1 benchmark; Simiu & Scanlan,
//! *Wind Effects on Structures*, 3rd ed. 1996, Sec. 2.3.5), with `f_n = f L_n / U`:
//!
//! ```text
//! f S_u / sigma_u^2 = 4 f_u / (1 + 70.8 f_u^2)^(5/6)
//! f S_w / sigma_w^2 = 4 f_w (1 + 755.2 f_w^2) / (1 + 283.2 f_w^2)^(11/6)
//! ```
//!
//! Kaimal, in the form of EN 1991-1-4 Annex B.1 (Eq. B.2, `A = 6.8` for u) and of Strømmen,
//! *Theory of Bridge Aerodynamics*, 2nd ed. 2010, Eq. 3.25 (`A_u = 6.8`, `A_w = 9.4`), which is
//! also the "generic Kaimal" of the open wawi package (knutankv/wawi, `Au = 6.8, Aw = 9.4`):
//!
//! ```text
//! f S_n / sigma_n^2 = A_n f_n / (1 + 1.5 A_n f_n)^(5/3)
//! ```
//!
//! Both integrate to one over `f` in `(0, inf)` (von Karman's to 1 - 4e-5, the rounding of its
//! published constants), tested in `tests/buffeting_closed_forms.rs`.

use super::Spectrum;

/// Kaimal's constant of the along-wind spectrum A_u [-] (EN 1991-1-4 Eq. B.2: `6.8 f_L / (1 + 10.2 f_L)^(5/3)`).
pub const KAIMAL_U: f64 = 6.8;
/// Kaimal's constant of the vertical spectrum A_w [-] (Strømmen 2010, Eq. 3.25).
pub const KAIMAL_W: f64 = 9.4;

/// Which turbulence component.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Component {
    /// Along-wind u.
    U,
    /// Vertical w (up).
    W,
}

/// One-sided spectrum `S_n(f)` [m^2/s^2/Hz] of component `n` with standard deviation `sigma`
/// [m/s] and length scale `length` [m] at mean wind `U` [m/s] and frequency `f` > 0 [Hz].
pub fn spectrum(kind: Spectrum, component: Component, sigma: f64, length: f64, wind_speed: f64, f: f64) -> f64 {
    let x = f * length / wind_speed;
    let reduced = match (kind, component) {
        (Spectrum::VonKarman, Component::U) => 4.0 * x / (1.0 + 70.8 * x * x).powf(5.0 / 6.0),
        (Spectrum::VonKarman, Component::W) => 4.0 * x * (1.0 + 755.2 * x * x) / (1.0 + 283.2 * x * x).powf(11.0 / 6.0),
        (Spectrum::Kaimal, c) => {
            let a = if c == Component::U { KAIMAL_U } else { KAIMAL_W };
            a * x / (1.0 + 1.5 * a * x).powf(5.0 / 3.0)
        }
    };
    reduced * sigma * sigma / f
}
