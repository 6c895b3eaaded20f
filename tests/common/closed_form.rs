//! Closed-form beam and plate frequencies that bound or approximate the strip solution: test
//! oracles, written here in the tests (the library has no use for them), each with its source.
//! Included by the tests that need it (`#[path = "common/closed_form.rs"] mod closed_form;`).
//!
//! - Bending of a uniform Euler-Bernoulli beam of rigidity `EI` and mass `m` per length, simply
//!   supported: `f_n = (n pi / L)^2 sqrt(EI / m) / (2 pi)`; clamped-clamped:
//!   `(beta_n L)^2 / (2 pi L^2) sqrt(EI/m)` with `cos(beta L) cosh(beta L) = 1` (`beta_1 L =
//!   4.730041`, `beta_2 L = 7.853205`, `beta_3 L = 10.995608`): R. D. Blevins, *Formulas for
//!   Natural Frequency and Mode Shape* (Van Nostrand Reinhold, 1979), Table 8-1; S. Timoshenko,
//!   D. H. Young, W. Weaver, *Vibration Problems in Engineering*, 4th ed. (Wiley, 1974), Sec. 5.3.
//! - A deck of width `B` and thickness `t` bends as a beam (`EI = E B t^3/12`, narrow deck) or in
//!   cylindrical bending (`D B`, `D = E t^3/(12 (1 - nu^2))`, wide deck); a Kirchhoff plate lies
//!   between the two (S. Timoshenko, S. Woinowsky-Krieger, *Theory of Plates and Shells*, 2nd ed.,
//!   McGraw-Hill 1959, Ch. 1, cylindrical bending).
//! - Torsion with warping of a thin-walled beam (V. Z. Vlasov, *Thin-Walled Elastic Beams*, 2nd
//!   ed., Israel Program for Scientific Translations, 1961; Timoshenko, Young, Weaver, Ch. 5),
//!   simply supported (fork ends, free to warp):
//!   `f_n = (n / 2L) sqrt((G J + E Gamma (n pi / L)^2) / I_m)`, with, for a flat plate,
//!   `J = B t^3/3`, `Gamma = B^3 t^3/144`, `I_m = rho t B^3/12`, `G = E / (2 (1 + nu))`.
//! - A simply supported beam of uniform pieces (a deck whose properties change along it): the
//!   state `z = (w, w', EI w'', EI w''')` is continuous at every change and runs through a piece
//!   of length `l` by the transfer matrix of the uniform beam (`beta^4 = m omega^2 / EI`, Krylov's
//!   functions `S, T, U, V = (cosh +- cos)/2, (sinh +- sin)/2`, E. C. Pestel, F. A. Leckie,
//!   *Matrix Methods in Elastomechanics*, McGraw-Hill, 1963); with `w = EI w'' = 0` at both ends,
//!   the frequencies are the roots of the 2 x 2 determinant of the whole transfer matrix's rows
//!   (w, EI w'') and columns (w', EI w'''), found by a scan and bisection.
#![allow(dead_code)]

use std::f64::consts::PI;

use stripflutter::structure::deck::Deck;

/// Section properties of a flat deck per unit span.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DeckProperties {
    /// Beam bending rigidity E B t^3/12 [N m^2]
    pub beam_rigidity: f64,
    /// Cylindrical bending rigidity D B [N m^2]
    pub plate_rigidity: f64,
    /// Saint-Venant torsion rigidity G J, J = B t^3/3 [N m^2]
    pub torsion_rigidity: f64,
    /// Warping rigidity E Gamma, Gamma = B^3 t^3/144 [N m^4]
    pub warping_rigidity: f64,
    /// Lateral (in-plane) bending rigidity E t B^3/12 [N m^2]
    pub lateral_rigidity: f64,
    /// Mass per unit span m = rho t B [kg/m]
    pub mass: f64,
    /// Polar mass moment per unit span I_m = rho t B^3/12 [kg m]
    pub mass_moment: f64,
}

impl DeckProperties {
    /// Properties of `deck`.
    pub fn of(deck: &Deck) -> DeckProperties {
        let (e, nu, b, t, rho) = (deck.young_modulus, deck.poisson_ratio, deck.width, deck.thickness, deck.density);
        let shear = e / (2.0 * (1.0 + nu));
        DeckProperties {
            beam_rigidity: e * b * t.powi(3) / 12.0,
            plate_rigidity: e * t.powi(3) / (12.0 * (1.0 - nu * nu)) * b,
            torsion_rigidity: shear * b * t.powi(3) / 3.0,
            warping_rigidity: e * b.powi(3) * t.powi(3) / 144.0,
            lateral_rigidity: e * t * b.powi(3) / 12.0,
            mass: rho * t * b,
            mass_moment: rho * t * b.powi(3) / 12.0,
        }
    }
}

/// Mode `n` (from 1) of a simply supported beam [Hz].
pub fn simply_supported_beam_hz(n: usize, span: f64, rigidity: f64, mass: f64) -> f64 {
    let k = n as f64 * PI / span;
    k * k * (rigidity / mass).sqrt() / (2.0 * PI)
}

/// Root `beta_n L` of `cos x cosh x = 1` (n from 1: 4.7300, 7.8532, ...), by Newton's method on
/// `cos x - 1/cosh x` from `(n + 1/2) pi`.
pub fn clamped_beam_root(n: usize) -> f64 {
    let mut x = (n as f64 + 0.5) * PI;
    for _ in 0..50 {
        let g = x.cos() - 1.0 / x.cosh();
        let dg = -x.sin() + x.tanh() / x.cosh();
        let step = g / dg;
        x -= step;
        if step.abs() < 1e-15 * x {
            break;
        }
    }
    x
}

/// Mode `n` (from 1) of a clamped-clamped beam [Hz].
pub fn clamped_beam_hz(n: usize, span: f64, rigidity: f64, mass: f64) -> f64 {
    let bl = clamped_beam_root(n);
    bl * bl / (2.0 * PI * span * span) * (rigidity / mass).sqrt()
}

/// Mode `n` (from 1) of simply supported torsion with warping [Hz].
pub fn torsion_hz(n: usize, span: f64, torsion_rigidity: f64, warping_rigidity: f64, mass_moment: f64) -> f64 {
    let k = n as f64 * PI / span;
    k / (2.0 * PI) * ((torsion_rigidity + warping_rigidity * k * k) / mass_moment).sqrt()
}

/// One uniform piece of a stepped beam: length l [m], rigidity EI [N m^2], mass m [kg/m].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BeamPiece {
    /// Length l [m]
    pub length: f64,
    /// Bending rigidity EI [N m^2]
    pub rigidity: f64,
    /// Mass per unit length m [kg/m]
    pub mass: f64,
}

/// Transfer matrix of a uniform piece at circular frequency `omega` [rad/s] on
/// `z = (w, w', EI w'', EI w''')`.
fn transfer(piece: &BeamPiece, omega: f64) -> [[f64; 4]; 4] {
    let beta = (piece.mass * omega * omega / piece.rigidity).sqrt().sqrt();
    let x = beta * piece.length;
    let (s, t, u, v) = (0.5 * (x.cosh() + x.cos()), 0.5 * (x.sinh() + x.sin()), 0.5 * (x.cosh() - x.cos()), 0.5 * (x.sinh() - x.sin()));
    let (ei, b) = (piece.rigidity, beta);
    [
        [s, t / b, u / (ei * b * b), v / (ei * b * b * b)],
        [b * v, s, t / (ei * b), u / (ei * b * b)],
        [ei * b * b * u, ei * b * v, s, t / b],
        [ei * b * b * b * t, ei * b * b * u, b * v, s],
    ]
}

/// The frequency determinant of a simply supported stepped beam at `omega` [rad/s] (pieces from
/// the start), scaled by its largest term (the sign is what the bisection needs).
fn stepped_determinant(pieces: &[BeamPiece], omega: f64) -> f64 {
    let mut p = [[0.0; 4]; 4];
    for (i, row) in p.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    for piece in pieces {
        let t = transfer(piece, omega);
        let mut next = [[0.0; 4]; 4];
        for i in 0..4 {
            for j in 0..4 {
                next[i][j] = (0..4).map(|k| t[i][k] * p[k][j]).sum();
            }
        }
        p = next;
    }
    let (a, b) = (p[0][1] * p[2][3], p[0][3] * p[2][1]);
    (a - b) / a.abs().max(b.abs()).max(f64::MIN_POSITIVE)
}

/// The first `count` bending frequencies [Hz] of a simply supported beam made of `pieces`, by a
/// scan in `sqrt(omega)` (steps of 1/200 of the smallest spacing of roots any piece alone could
/// have, offset so that no sample falls on a root of a uniform beam) and bisection to rounding.
pub fn stepped_beam_hz(pieces: &[BeamPiece], count: usize) -> Vec<f64> {
    let length: f64 = pieces.iter().map(|p| p.length).sum();
    let slowest = pieces.iter().map(|p| (p.rigidity / p.mass).sqrt()).fold(f64::INFINITY, f64::min);
    // sqrt(omega_n) = sqrt(n pi / L)^2 ...: roots of a uniform beam are (n pi / L) (EI/m)^(1/4) apart.
    let step = PI / length * slowest.sqrt() / 200.0;
    let mut out = Vec::with_capacity(count);
    // Off the grid of a uniform beam's roots (multiples of 200 steps), so no root sits on a sample.
    let mut r = 0.618_034 * step;
    let mut before = stepped_determinant(pieces, r * r);
    while out.len() < count && r < 1e6 * step {
        let next = r + step;
        let here = stepped_determinant(pieces, next * next);
        if here == 0.0 || before.signum() != here.signum() {
            let (mut lo, mut hi) = (r, next);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                if stepped_determinant(pieces, mid * mid).signum() == before.signum() {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            let root = 0.5 * (lo + hi);
            out.push(root * root / (2.0 * PI));
        }
        before = here;
        r = next;
    }
    out
}
