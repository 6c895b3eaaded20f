//! Quasi-steady flutter derivatives from the static coefficients of a section: what an engineer
//! has before a wind tunnel test.
//!
//! Static forces per unit span at the mean wind `U` and angle `alpha_0` (drag downwind, lift up,
//! moment nose-up; drag on the depth `D`, lift and moment on the width `B`):
//! `D = q D C_D`, `L = q B C_L`, `M = q B^2 C_M`, `q = 1/2 rho U^2`. The quasi-steady theory
//! (Strømmen, *Theory of Bridge Aerodynamics*, 2nd ed. 2010, Sec. 5.2; Scanlan's quasi-steady form
//! in Simiu & Scanlan, *Wind Effects on Structures*, 3rd ed. 1996, Sec. 5.6) keeps these laws for
//! the flow relative to the moving section. With sway `p` (downwind), heave `h` (up) and pitch
//! `alpha` (nose-up) the relative wind has speed `V = U - p'` along the wind and `-h'` vertically,
//! so it meets the section at `alpha_e = alpha + beta`, `beta = -h'/U`, and `V^2 = U^2 - 2 U p'`
//! to first order. Drag acts along the relative wind and lift across it; projected on the fixed
//! axes and linearised in the motion, the self-excited parts are
//!
//! ```text
//! D = q B [ -2 (D/B) C_D p'/U + (D/B) C_D' alpha + (C_L - (D/B) C_D') h'/U ]
//! L = q B [ -(C_L' + (D/B) C_D) h'/U + C_L' alpha - 2 C_L p'/U ]
//! M = q B^2 [ -C_M' h'/U + C_M' alpha - 2 C_M p'/U ]
//! ```
//!
//! (`'` on a coefficient: slope `d/d alpha` [1/rad]; the drag's `-2 C_D p'/U` is the
//! `V^2 = U^2 - 2 U p'` of the dynamic pressure, the `C_L h'/U` in the drag and the `C_D h'/U` in
//! the lift the tilt of the relative wind by `beta`). Matching Scanlan's form (module docs of
//! [`crate::aero`]) with `K = B omega / U`:
//!
//! ```text
//! H1 = -(C_L' + (D/B) C_D)/K    H3 = C_L'/K^2    H5 = -2 C_L/K      (H2 = H4 = H6 = 0)
//! A1 = -C_M'/K                  A3 = C_M'/K^2    A5 = -2 C_M/K      (A2 = A4 = A6 = 0)
//! P1 = -2 (D/B) C_D/K           P3 = (D/B) C_D'/K^2                 (P2 = P4 = P6 = 0)
//! P5 = (C_L - (D/B) C_D')/K
//! ```
//!
//! The along-wind damping per unit length is `-q B K P1 / U = rho U D C_D`, the classical
//! quasi-steady drag damping. Rotation-rate terms (`H2`, `A2`, `P2`) need an assumed aerodynamic
//! centre and are left at zero, as in Strømmen's form. Flat-plate check: `C_L' = 2 pi`,
//! `C_M' = pi/2` about mid-width (lift at the quarter chord) and `C_D = 0` give `K H1 = -2 pi`,
//! `K^2 H3 = 2 pi`, `K A1 = -pi/2`, `K^2 A3 = pi/2`: Theodorsen's limits as `K -> 0`
//! (`tests/aero_quasi_steady.rs`).

use serde::{Deserialize, Serialize};

use super::{AeroError, FlutterDerivatives};

/// JSON path of the quasi-steady source inside the model, used in field errors.
pub const QUASI_STEADY_PATH: &str = "derivatives.quasi_steady";

/// Smallest reduced frequency `K = B omega / U` used by [`quasi_steady`]: smaller (and zero)
/// values are raised to it, so `1/K^2` stays finite; the products `K P1`, `K^2 H3`, ... that
/// enter the forces do not depend on `K` at all.
pub const QUASI_STEADY_K_MIN: f64 = 1e-100;

/// Static coefficients of a section at its mean angle of attack, and its depth.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StaticCoefficients {
    /// Depth over width D/B [-] (the drag coefficient is on the depth D)
    pub depth_ratio: f64,
    /// Drag coefficient on the depth C_D [-]
    pub drag: f64,
    /// Drag slope dC_D/d alpha [1/rad]
    #[serde(default = "default_drag_slope")]
    pub drag_slope: f64,
    /// Lift coefficient on the width C_L [-]
    #[serde(default = "default_lift")]
    pub lift: f64,
    /// Lift slope dC_L/d alpha [1/rad]
    pub lift_slope: f64,
    /// Moment coefficient on the width squared, nose-up about the deck's axis, C_M [-]
    #[serde(default = "default_moment")]
    pub moment: f64,
    /// Moment slope dC_M/d alpha [1/rad]
    pub moment_slope: f64,
}

impl StaticCoefficients {
    /// Each coefficient with its field name (as in the model's JSON), for the checks that read
    /// them all.
    pub fn named(&self) -> [(&'static str, f64); 7] {
        [
            ("depth_ratio", self.depth_ratio),
            ("drag", self.drag),
            ("drag_slope", self.drag_slope),
            ("lift", self.lift),
            ("lift_slope", self.lift_slope),
            ("moment", self.moment),
            ("moment_slope", self.moment_slope),
        ]
    }
}

// Defaults of absent coefficients, from the one table of them (crate::fields::FIELDS).
fn default_drag_slope() -> f64 {
    crate::fields::default_of("derivatives.quasi_steady.drag_slope")
}
fn default_lift() -> f64 {
    crate::fields::default_of("derivatives.quasi_steady.lift")
}
fn default_moment() -> f64 {
    crate::fields::default_of("derivatives.quasi_steady.moment")
}

/// Quasi-steady derivatives at `K = B omega / U` (module docs). `K` below
/// [`QUASI_STEADY_K_MIN`] (zero included) is raised to it; negative `K` is taken as `|K|`;
/// `K = NaN` is an error carrying it ([`AeroError::ReducedFrequency`]).
pub fn quasi_steady(c: &StaticCoefficients, reduced_frequency: f64) -> Result<FlutterDerivatives, AeroError> {
    let mut d = FlutterDerivatives::default();
    if reduced_frequency.is_nan() {
        return Err(AeroError::ReducedFrequency(reduced_frequency));
    }
    let k = reduced_frequency.abs().max(QUASI_STEADY_K_MIN);
    let (ki, ki2) = (1.0 / k, 1.0 / (k * k));
    let r = c.depth_ratio;
    d.h[0] = -(c.lift_slope + r * c.drag) * ki;
    d.h[2] = c.lift_slope * ki2;
    d.h[4] = -2.0 * c.lift * ki;
    d.a[0] = -c.moment_slope * ki;
    d.a[2] = c.moment_slope * ki2;
    d.a[4] = -2.0 * c.moment * ki;
    d.p[0] = -2.0 * r * c.drag * ki;
    d.p[2] = r * c.drag_slope * ki2;
    d.p[4] = (c.lift - r * c.drag_slope) * ki;
    Ok(d)
}
