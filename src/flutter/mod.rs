//! Flutter sweep: branches of the aeroelastic eigenproblem followed over wind speed, the critical
//! flutter speed where a branch's logarithmic decrement crosses zero, and static divergence.
//!
//! Equation of motion (paper Eq. 41-47, notes Sec. 7), in any set of coordinates `d` (physical
//! unknowns for full-mode, modal amplitudes for multi-mode, heave and pitch for a section):
//!
//! ```text
//! M d'' + (C_s - C_aer(U, K)) d' + (K_s - K_aer(U, K)) d = 0,     K = B omega / U
//! ```
//!
//! Solutions `d = z exp(lambda t)`, `lambda = mu + i omega`, satisfy the quadratic eigenproblem
//! `P(lambda) z = (lambda^2 M + lambda C + K) z = 0`, equivalent to the paper's state-space form
//! `x' = [[-M^-1 C, -M^-1 K], [I, 0]] x`. Each branch is tracked from its current estimate by
//! Ruhe's nonlinear inverse iteration (Ruhe, SIAM J. Numer. Anal. 10 (1973) 674-689):
//!
//! ```text
//! P(lambda_j) y = P'(lambda_j) z_j,   lambda_j+1 = lambda_j - (z_j^H z_j) / (z_j^H y),   z_j+1 = y / |y|
//! ```
//!
//! with `P' = 2 lambda M + C`; the aerodynamic matrices are re-evaluated at `K = B Im(lambda) / U`
//! on every step, so the frequency iteration of the paper (omega -> K -> matrices -> eigenvalue ->
//! omega) and the eigen-iteration converge together. No full eigen-solve is done at any step.
//!
//! A system whose factorisations are costly (full-mode: a banded complex LU of `P`, see
//! [`Aeroelastic::reuse_factors`]) keeps one factorisation of `P(sigma)` per branch across steps
//! and wind speeds and takes residual inverse iteration steps with it (Neumaier, SIAM J. Numer.
//! Anal. 22 (1985) 914-923), with the normalising functional `e^H P(sigma)^-1 = w^H`,
//! `w = P(sigma)^-H e`, `e` the eigenvector estimate when `P(sigma)` was factored:
//!
//! ```text
//! delta:      w^H P(lambda_j + delta; K_j + (B/U) Im delta) z_j = 0      (P linearised in K)
//! lambda_j+1 = lambda_j + delta
//! z_j+1 = z_j - P(sigma)^-1 P(lambda_j+1; K_j+1) z_j,   normalised
//! ```
//!
//! Its fixed points are exactly the eigenpairs (with `e^H z != 0`); a one-sided functional
//! `z^H P(lambda) z = 0` would not do, since `z^H P(sigma) z = 0` has spurious fixed points.
//! The scalar equation couples in `K = B Im(lambda) / U` (Newton on its real and imaginary parts,
//! with `dP/dK` from [`Aeroelastic::frequency_sensitivity`]), which removes the linear
//! convergence of the frequency fixed point; what remains converges linearly at a rate of order
//! `|lambda - sigma|` over the distance to the next eigenvalue. When the vector correction
//! contracts by less than [`SLOW_CONTRACTION`], or the branch has moved further than [`RESHIFT`]
//! from `sigma`, `P` is refactored at the current `lambda` and that step is Ruhe's. Such a system
//! also starts each wind speed from the quadratically extrapolated eigenvalue and eigenvector.
//! Systems with cheap factorisations (modal, section) refactor every step: pure Ruhe iteration,
//! as above, unchanged. All matrix work goes through [`Pencil`], so the modal and section systems
//! use dense matrices and the full-mode system banded ones.
//!
//! A point is accepted as converged only when its relative residual
//! `|P(lambda) z| / (|lambda|^2 |M z| + |lambda| |C z| + |K z|)` is at most
//! [`RESIDUAL_TOLERANCE`]; a non-finite matrix, solve or update is a failure of that point
//! ([`PointFailure`]), never an eigenvalue.
//!
//! Logarithmic decrement `delta = -2 pi mu / omega`, damping ratio `zeta = -mu / |lambda|`.
//! Flutter: the lowest `U` with `delta = 0` on some branch, refined by the Illinois variant of
//! regula falsi between the two converged points of the branch that bracket the sign change
//! (across wind speeds without a converged point, if need be); where the refinement fails, the
//! crossing interpolated linearly between them, marked as such ([`CriticalSource`]). A branch
//! found already unstable with no stable point of its own just before it (at the first wind
//! speed, or after a stretch without a frequency) bounds U_F from above there
//! ([`CriticalSource::UpperBound`]), so that the lowest speed at which any branch is unstable
//! is never passed over.

pub mod critical;
pub mod divergence;
pub mod pencil;
pub mod point;
pub mod sweep;

pub use divergence::divergence_speed;
pub use pencil::{DensePencil, Factor, Pencil, Unfactored};
pub use point::{
    mac, residual, solve_point, solve_point_with, BranchStart, Point, PointFailure, Shift, LOST_FREQUENCY, RESIDUAL_TOLERANCE,
};
pub use sweep::{sweep, sweep_adaptive, wind_speeds, ADAPTIVE_MAX_STEP, ADAPTIVE_TOLERANCE, Branch, Critical, CriticalSource, Sweep};

use nalgebra::{Complex, DMatrix, DVector};

/// Relative change of the eigenvalue `|lambda_j+1 - lambda_j| / |lambda_j+1|` at which a branch's
/// iteration has converged. Ruhe's iteration converges quadratically, so reaching 1e-10 costs
/// one or two steps more than 1e-6 and leaves the frequency exact to far beyond the 4 digits
/// printed.
pub const EIGEN_TOLERANCE: f64 = 1e-10;
/// Iteration limit of one branch at one wind speed; a well-started branch converges in 3 to 8.
pub const MAX_ITERATIONS: usize = 100;
/// Near a double root (two branches about to meet on the real axis) an eigenvalue is only
/// determined to about sqrt(machine epsilon) and Ruhe's iteration converges linearly; after
/// [`SLOW_AFTER`] iterations a relative change below this counts as converged.
pub const NEAR_DEFECTIVE_TOLERANCE: f64 = 1e-7;
/// Iterations after which [`NEAR_DEFECTIVE_TOLERANCE`] applies.
pub const SLOW_AFTER: usize = 30;
/// Wind-speed tolerance of the critical flutter speed [m/s] (the issue asks for 0.01 m/s).
pub const SPEED_TOLERANCE: f64 = 1e-4;
/// Modal assurance criterion below which a step is taken to have jumped to another branch
/// and is retried with halved wind-speed steps: 0.8 is a customary MAC threshold for "the same mode".
pub const CONTINUITY_MAC: f64 = 0.8;
/// How often a wind-speed step is halved before a branch's continuity is reported as uncertain.
pub const MAX_HALVINGS: usize = 8;

/// The second-order aeroelastic system at one wind speed and reduced frequency.
pub struct Matrices {
    /// Mass M.
    pub mass: DMatrix<f64>,
    /// Total damping C = C_s - C_aer.
    pub damping: DMatrix<f64>,
    /// Total stiffness K = K_s - K_aer.
    pub stiffness: DMatrix<f64>,
}

/// Ratio of successive vector corrections (the linear convergence rate) above which a step with a
/// kept factorisation is followed by a refactor of `P` at the current eigenvalue. A refactor
/// costs 3 (2x10 plate) to 15 (8x80) kept-factor steps, and a fresh shift converges at a rate of
/// ~1e-3, so a rate worse than this is worth a refactor; tuned on the 2x10 and 8x80 plates
/// (`stripflutter bench`), flat between 0.2 and 0.5.
pub const SLOW_CONTRACTION: f64 = 0.3;
/// Relative distance `|lambda - sigma| / |lambda|` beyond which a kept factorisation of `P(sigma)`
/// is replaced before the step: the residual iteration converges towards the eigenvalue nearest
/// `sigma`, so the shift must follow the branch (well inside the gap to the next root: the
/// plate's heave 1 and antisymmetric heave 1 differ by a factor of 4).
pub const RESHIFT: f64 = 0.1;
/// Estimated remaining relative eigenvalue error (last change times `q / (1 - q)` for the
/// observed contraction `q`; the change itself after a fresh factorisation) at which a step of a
/// system that keeps factorisations has converged. Ruhe's
/// path stops at a change of [`EIGEN_TOLERANCE`] while its frequency fixed point still contracts
/// at ~0.1 to 0.3 per step, i.e. with an error of a few 1e-11 to 1e-10; this is of that order.
/// Measured against the all-dense Ruhe path on the 2x10 plate: median difference 6e-11, worst
/// 4e-7 (the near-defective end of the heave branch, where both stop at
/// [`NEAR_DEFECTIVE_TOLERANCE`]).
pub const KEPT_TOLERANCE: f64 = 3e-10;
/// Relative step in K of the forward difference of [`Aeroelastic::frequency_sensitivity`]: the
/// derivative only sets the convergence rate, not the converged point, so its O(h) error is harmless.
pub const FREQUENCY_STEP: f64 = 1e-6;
/// Size of the last correction `P(sigma)^-1 P(lambda) z` of a unit `z` at which a step with a kept
/// factorisation has converged (with the eigenvalue change below [`EIGEN_TOLERANCE`]): the vector
/// error is of this order, the eigenvalue error of its square (two-sided functional).
pub const VECTOR_TOLERANCE: f64 = 1e-8;

/// Anything whose self-excited motion can be swept: a section, a deck in modal or physical
/// coordinates.
pub trait Aeroelastic {
    /// Number of coordinates n.
    fn dim(&self) -> usize;
    /// Width B [m] used in the reduced frequency K = B omega / U.
    fn width(&self) -> f64;
    /// Dense matrices at wind speed `U` [m/s] and reduced frequency `K` [-]; an error when the
    /// aerodynamic forces cannot be evaluated there (it names `U` and the value).
    fn matrices(&self, wind_speed: f64, reduced_frequency: f64) -> crate::Result<Matrices>;
    /// `P(lambda) = lambda^2 M + lambda C + K` at wind speed `U` and reduced frequency `K`, as the
    /// iteration uses it (products and factorisations). Default: dense, from [`Aeroelastic::matrices`].
    fn pencil(&self, wind_speed: f64, reduced_frequency: f64) -> crate::Result<Box<dyn Pencil + '_>> {
        Ok(Box::new(DensePencil(self.matrices(wind_speed, reduced_frequency)?)))
    }
    /// `(dC/dK x, dK/dK x)` at wind speed `U` and reduced frequency `K`, given `products` =
    /// `(M x, C x, K x)` there: how the aerodynamic terms move with the frequency, so that steps
    /// with a kept factorisation solve for the eigenvalue with `K = B Im(lambda) / U` coupled in.
    /// Default: a forward difference of [`Aeroelastic::pencil`]'s products, step [`FREQUENCY_STEP`].
    fn frequency_sensitivity(
        &self,
        wind_speed: f64,
        reduced_frequency: f64,
        x: &DVector<Complex<f64>>,
        products: &[DVector<Complex<f64>>; 3],
    ) -> crate::Result<[DVector<Complex<f64>>; 2]> {
        let h = FREQUENCY_STEP * reduced_frequency.abs().max(FREQUENCY_STEP);
        let [_, c, k] = self.pencil(wind_speed, reduced_frequency + h)?.products(x);
        let scale = Complex::new(1.0 / h, 0.0);
        Ok([(c - &products[1]) * scale, (k - &products[2]) * scale])
    }
    /// `M x`, for the mass-weighted MAC ([`mac`]). Default: `M` of [`Aeroelastic::matrices`] at
    /// `U = 1` m/s, `K = 1` (the mass matrix depends on neither); the engine's systems override
    /// it with their own `M`, without evaluating the aerodynamic forces.
    fn mass_product(&self, x: &DVector<Complex<f64>>) -> crate::Result<DVector<Complex<f64>>> {
        let [mx, _, _] = DensePencil(self.matrices(1.0, 1.0)?).products(x);
        Ok(mx)
    }
    /// Whether to keep factorisations of `P` across steps (residual inverse iteration) rather than
    /// refactor on every step (Ruhe). Worth it when a factorisation costs much more than a solve.
    fn reuse_factors(&self) -> bool {
        false
    }
    /// A warning about the aerodynamic data at reduced frequency `K` (e.g. outside a table).
    fn aero_warning(&self, _reduced_frequency: f64) -> Option<String> {
        None
    }
}
