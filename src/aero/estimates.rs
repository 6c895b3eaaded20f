//! Closed-form flutter estimates (Selberg, Rocard, van der Put) from the first heave and torsion
//! frequencies and the deck's mass and mass moment of inertia per unit length.
//!
//! Symbols (SI): deck width `B` [m] and half-width `b = B/2`; mass per unit length `m` [kg/m];
//! mass moment of inertia per unit length about the shear centre `I` [kg m^2/m]; radius of
//! gyration `r = sqrt(I/m)` [m]; heave and torsion frequencies `f_h`, `f_t` [Hz],
//! `omega = 2 pi f`; air density `rho` [kg/m^3]. All three formulas approximate the coupled
//! (two-degree-of-freedom) flutter of a thin flat plate (Theodorsen's forces) whose mass centre
//! is on its shear centre, without structural damping, so they need `f_h < f_t`; what each one
//! assumes and how far it was checked is in [`SELBERG`], [`ROCARD`], [`VAN_DER_PUT`], and the
//! run result carries it beside each number.
//!
//! **Selberg** (A. Selberg, *Oscillation and aerodynamic stability of suspension bridges*, Acta
//! Polytechnica Scandinavica, Civil Engineering and Building Construction Series 13, Oslo, 1961):
//!
//! ```text
//! U_f = 0.44 B omega_t sqrt( (1 - (f_h/f_t)^2) sqrt(nu) / mu ),   nu = 8 r^2 / B^2,   mu = pi rho B^2 / (2 m)
//! ```
//!
//! which, with the constants collected, is the often quoted
//! `U_f = 3.71 f_t B sqrt( m r / (rho B^3) (1 - (f_h/f_t)^2) )` (`0.44 * 2 pi * sqrt(2 sqrt(8)/pi)
//! = 3.7098`). The same two forms are coded, with these definitions of `nu` and `mu`, as
//! `Selberg2` and `Selberg1` in E. Cheynet's `VcrFlutter.m` (github.com/ECheynet/FlutterBridge_FD),
//! the latter with the constant rounded to 3.72 (+0.28 %). Checked against that code (a secondary
//! source); Selberg's paper itself was not available.
//!
//! **Rocard** (Y. Rocard, *Instabilité des ponts suspendus dans le vent - expériences sur modèle
//! réduit*, National Physical Laboratory, Teddington, Paper 10, 1963), with the same `nu` and `mu`:
//!
//! ```text
//! U_f = 0.443 B omega_t sqrt( (1 - (f_h/f_t)^2) / mu * 2 nu / (1 + nu) )
//! ```
//!
//! in the form `VcrFlutter.m` codes it (`Rocard`): on the IABSE TG3.1 two-degree-of-freedom
//! section (B = 31 m, 22 740 kg/m, 2.47e6 kg m^2/m, 0.100 and 0.278 Hz, 1.22 kg/m^3; exact
//! flat-plate flutter 77.45 m/s) it gives 76.65 m/s, Selberg 76.17 (76.39 with the rounded
//! 3.72). Checked against that code only; Rocard's paper was not available.
//!
//! **van der Put** (T. A. C. M. van der Put, *Rigidity of structures against aerodynamic forces*,
//! IABSE Publications 36-I, 1976, 189-196), with `epsilon = f_t/f_h` and `mu_v = m/(pi rho b^2)`:
//!
//! ```text
//! U_f = omega_h b [1 + (epsilon - 1/2) sqrt(0.72 mu_v r / b)]
//! ```
//!
//! in the form it is usually quoted in the bridge literature. **Unverified**: neither the paper
//! nor a public code of this formula was found (searched: the 2019 paper's text, which quotes a
//! value from its reference 18 without the formula, and public code and pages), so the constant
//! 0.72 is not confirmed, and the run result says so. What could be checked: the Chinese
//! specification JTG/T 3360-01-2018 (Eq. 7.5.4-2, "ideal flat plate" flutter speed, as coded in a
//! public calculator, github: `calla`, `JTG/T 3360-01-2018` module) uses
//! `U = 2.5 sqrt(mu_v r/b) f_t B` with the same `mu_v = m/(pi rho b^2)`, `r = sqrt(I/m)`: the
//! large-`epsilon` limit of the formula above is `pi sqrt(0.72) sqrt(mu_v r/b) f_t B =
//! 2.67 sqrt(mu_v r/b) f_t B`, so the `sqrt(mu_v r / b)` dependence and the size of the constant
//! agree, to 7 %.
//!
//! For the paper's plate (`m = 1.0e5 kg/m`, `I = 1.3333e7 kg m^2/m`, `B = 40 m`,
//! `f_h = 0.0189 Hz`, `f_t = 0.2050 Hz`, `rho = 1.225 kg/m^3`): Selberg gives 116.2 m/s, Rocard
//! 115.9 m/s and van der Put 130.1 m/s. The paper's Table 2 quotes 121.9 m/s for "van der Put"
//! (taken from its reference 18, whose inputs are not given); the formula above with the paper's
//! inputs does not reproduce it (+6.7 %). For comparison, the two-degree-of-freedom flat-plate
//! flutter with exact Theodorsen forces is about 112.8 m/s (notes Sec. 8).

use serde::Serialize;

use crate::error::{Error, FieldError, Result};

/// Deck (or typical section) properties the estimates need, per unit length, SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SectionProperties {
    /// Deck width B [m].
    pub width: f64,
    /// Mass per unit length m [kg/m].
    pub mass: f64,
    /// Mass moment of inertia per unit length about the shear centre I [kg m^2/m].
    pub mass_moment: f64,
    /// First (symmetric) heave frequency f_h [Hz].
    pub heave_frequency_hz: f64,
    /// First (symmetric) torsion frequency f_t [Hz].
    pub torsion_frequency_hz: f64,
    /// Air density rho [kg/m^3].
    pub air_density: f64,
}

impl SectionProperties {
    /// Every input that is not a finite positive number, and `f_h >= f_t`; field names are the
    /// struct's.
    pub fn validate(&self) -> Vec<FieldError> {
        let mut errors = Vec::new();
        for (name, v) in [
            ("width", self.width),
            ("mass", self.mass),
            ("mass_moment", self.mass_moment),
            ("heave_frequency_hz", self.heave_frequency_hz),
            ("torsion_frequency_hz", self.torsion_frequency_hz),
            ("air_density", self.air_density),
        ] {
            if !(v.is_finite() && v > 0.0) {
                errors.push(FieldError::new(name, v, "must be a finite positive number"));
            }
        }
        if errors.is_empty() && self.heave_frequency_hz >= self.torsion_frequency_hz {
            errors.push(FieldError::new(
                "heave_frequency_hz",
                self.heave_frequency_hz,
                format!(
                    "must be below the torsion frequency ({} Hz): the closed-form estimates describe coupled flutter with f_h < f_t",
                    self.torsion_frequency_hz
                ),
            ));
        }
        errors
    }

    fn checked(&self) -> Result<()> {
        let errors = self.validate();
        if errors.is_empty() {
            Ok(())
        } else {
            Err(Error::Invalid(errors))
        }
    }

    /// Radius of gyration r = sqrt(I/m) [m].
    fn radius_of_gyration(&self) -> f64 {
        (self.mass_moment / self.mass).sqrt()
    }
}

/// What Selberg's and Rocard's formulas share (module docs), from checked properties.
struct Coupling {
    /// Deck width B [m]
    width: f64,
    /// Torsion frequency omega_t = 2 pi f_t [rad/s]
    omega_t: f64,
    /// Frequency separation 1 - (f_h/f_t)^2 [-]
    separation: f64,
    /// nu = 8 r^2 / B^2 [-]
    nu: f64,
    /// mu = pi rho B^2 / (2 m) [-]
    mu: f64,
}

impl Coupling {
    /// The shared quantities of `p`; `Error::Invalid` for non-positive or non-finite inputs or
    /// `f_h >= f_t`.
    fn of(p: &SectionProperties) -> Result<Coupling> {
        use std::f64::consts::PI;
        p.checked()?;
        let width = p.width;
        let r = p.radius_of_gyration();
        let gamma = p.heave_frequency_hz / p.torsion_frequency_hz;
        Ok(Coupling {
            width,
            omega_t: 2.0 * PI * p.torsion_frequency_hz,
            separation: 1.0 - gamma * gamma,
            nu: 8.0 * r * r / (width * width),
            mu: PI * p.air_density * width * width / (2.0 * p.mass),
        })
    }
}

/// Selberg's flutter speed U_f [m/s] (module docs); `Error::Invalid` for non-positive or
/// non-finite inputs or `f_h >= f_t`. Never NaN.
pub fn selberg(p: &SectionProperties) -> Result<f64> {
    let Coupling { width, omega_t, separation, nu, mu } = Coupling::of(p)?;
    Ok(0.44 * width * omega_t * (separation * nu.sqrt() / mu).sqrt())
}

/// Rocard's flutter speed U_f [m/s] (module docs); `Error::Invalid` for non-positive or
/// non-finite inputs or `f_h >= f_t`. Never NaN.
pub fn rocard(p: &SectionProperties) -> Result<f64> {
    let Coupling { width, omega_t, separation, nu, mu } = Coupling::of(p)?;
    Ok(0.443 * width * omega_t * (separation / mu * 2.0 * nu / (1.0 + nu)).sqrt())
}

/// van der Put's flutter speed U_f [m/s] (module docs); `Error::Invalid` for non-positive or
/// non-finite inputs or `f_h >= f_t`. Never NaN.
pub fn van_der_put(p: &SectionProperties) -> Result<f64> {
    use std::f64::consts::PI;
    p.checked()?;
    let b = 0.5 * p.width;
    let r = p.radius_of_gyration();
    let mu = p.mass / (PI * p.air_density * b * b);
    let epsilon = p.torsion_frequency_hz / p.heave_frequency_hz;
    let omega_h = 2.0 * PI * p.heave_frequency_hz;
    Ok(omega_h * b * (1.0 + (epsilon - 0.5) * (0.72 * mu * r / b).sqrt()))
}

/// What a closed-form estimate assumes and how far its formula was checked against its source.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Basis {
    /// The formula's assumptions (the system it describes).
    pub assumes: &'static str,
    /// The formula's source.
    pub source: &'static str,
    /// Whether the formula as coded was checked against its source, and against what.
    pub verified: bool,
    /// What the check was, or why there was none.
    pub check: &'static str,
}

/// The assumptions the three formulas share.
const FLAT_PLATE_2DOF: &str = "thin flat plate (Theodorsen's forces), coupled flutter of the first heave and torsion modes only, mass centre on the shear centre, no structural damping, f_h < f_t";

/// Selberg's formula (module docs).
pub const SELBERG: Basis = Basis {
    assumes: FLAT_PLATE_2DOF,
    source: "A. Selberg, Oscillation and aerodynamic stability of suspension bridges, Acta Polytechnica Scandinavica Ci 13, 1961",
    verified: true,
    check: "against a secondary source: E. Cheynet's VcrFlutter.m (github.com/ECheynet/FlutterBridge_FD), its 'Selberg2' form; the paper itself was not available",
};

/// Rocard's formula (module docs).
pub const ROCARD: Basis = Basis {
    assumes: FLAT_PLATE_2DOF,
    source: "Y. Rocard, Instabilite des ponts suspendus dans le vent, NPL Paper 10, Teddington, 1963",
    verified: true,
    check: "against a secondary source: E. Cheynet's VcrFlutter.m (github.com/ECheynet/FlutterBridge_FD), its 'Rocard' form (76.65 m/s on the IABSE TG3.1 section); the paper itself was not available",
};

/// van der Put's formula (module docs).
pub const VAN_DER_PUT: Basis = Basis {
    assumes: FLAT_PLATE_2DOF,
    source: "T. A. C. M. van der Put, Rigidity of structures against aerodynamic forces, IABSE Publications 36-I, 1976",
    verified: false,
    check: "unverified: the constant 0.72 is the form quoted in the bridge literature, not confirmed from the paper; with the 2019 paper's inputs it gives 6.7 % above the paper's quoted 121.9 m/s",
};
