//! One branch at one wind speed: Ruhe's nonlinear inverse iteration on `P(lambda) z = 0` with
//! `K = B Im(lambda) / U` re-evaluated every step, with kept factorisations and residual inverse
//! iteration (Neumaier) where refactoring is dear (module docs of [`super`]).

use nalgebra::{Complex, DVector};

use super::pencil::{Factor, Pencil, Unfactored};
use super::*;

/// A kept factorisation of `P(sigma)`.
struct Kept {
    sigma: Complex<f64>,
    factor: Box<dyn Factor>,
    /// `w = P(sigma)^-H e` for the normalising vector `e` (the eigenvector estimate when
    /// factored), so that `w^H P(lambda) z = e^H P(sigma)^-1 P(lambda) z`.
    left: DVector<Complex<f64>>,
}

/// A kept factorisation of `P(sigma)` and the work counters of the branch that uses it.
#[derive(Default)]
pub struct Shift {
    factor: Option<Kept>,
    /// Factorisations of `P` done.
    pub factorisations: usize,
    /// Iteration steps done (each one solve with a factorisation).
    pub steps: usize,
}

/// Where a branch starts: an estimate of its eigenvalue and eigenvector at the first wind speed.
#[derive(Clone, Debug)]
pub struct BranchStart {
    /// Label of the branch (mode number it starts from).
    pub mode: usize,
    /// Name of the starting mode.
    pub shape: String,
    /// Natural angular frequency omega_0 [rad/s].
    pub angular_frequency: f64,
    /// Starting vector in the system's coordinates.
    pub vector: DVector<f64>,
}

/// A converged point of a branch.
#[derive(Clone, Debug)]
pub struct Point {
    /// Eigenvalue lambda = mu + i omega [1/s].
    pub eigenvalue: Complex<f64>,
    /// Eigenvector z, unit Euclidean norm.
    pub vector: DVector<Complex<f64>>,
    /// Iterations used.
    pub iterations: usize,
}

impl Point {
    /// Frequency f = omega / 2 pi [Hz].
    pub fn frequency_hz(&self) -> f64 {
        self.eigenvalue.im / (2.0 * std::f64::consts::PI)
    }
    /// Logarithmic decrement delta = -2 pi mu / omega [-].
    pub fn log_decrement(&self) -> f64 {
        -2.0 * std::f64::consts::PI * self.eigenvalue.re / self.eigenvalue.im
    }
    /// Damping ratio zeta = -mu / |lambda| [-].
    pub fn damping_ratio(&self) -> f64 {
        -self.eigenvalue.re / self.eigenvalue.norm()
    }
}

/// Why one point of a branch has no value.
#[derive(Clone, Debug, PartialEq)]
pub enum PointFailure {
    /// The iteration did not converge within [`MAX_ITERATIONS`].
    NotConverged,
    /// The frequency went to zero or negative: the branch became non-oscillatory. Holds the
    /// eigenvalue estimate lambda [1/s] at which it did (its real part says in which half-plane
    /// the roots met the real axis).
    LostFrequency(Complex<f64>),
    /// A matrix or vector became non-finite; names which.
    NonFinite(&'static str),
    /// The iteration settled on an eigenvalue estimate whose relative residual
    /// `|P(lambda) z| / (|lambda|^2 |M z| + |lambda| |C z| + |K z|)` (the value held) is above
    /// [`RESIDUAL_TOLERANCE`]: not an eigenpair.
    Residual(f64),
    /// The aerodynamic forces could not be evaluated (the error names the wind speed and value).
    Aerodynamics(crate::Error),
    /// `P(lambda)` of a bridge could not be factored without interchanges: the pivot of this row
    /// vanished ([`crate::flutter::Unfactored::ZeroPivot`]).
    ZeroPivot(usize),
}

/// Where a branch stands during a sweep.
#[derive(Clone)]
pub(super) enum State {
    /// Not yet solved: start from the natural mode.
    Fresh,
    /// Last converged point, and the eigenvalue one step before it for extrapolation.
    Tracking { wind_speed: f64, point: Point, previous: Vec<(f64, Point)> },
    /// The branch has lost its root (it turned non-oscillatory, or its iteration found a root not
    /// continuous with it): its last own point, at `wind_speed` (the natural mode, at NaN, when it
    /// never had one). At each later wind speed it is sought again from that point, and it
    /// resumes where the root found has a mass-weighted MAC of at least [`CONTINUITY_MAC`] with it.
    Lost { wind_speed: f64, point: Point },
}

/// Frequency below which, relative to |lambda|, a root counts as real (non-oscillatory):
/// the decrement -2 pi mu / omega would be meaningless, so the branch is lost there.
pub const LOST_FREQUENCY: f64 = 1e-6;

/// Relative residual `|P(lambda) z| / (|lambda|^2 |M z| + |lambda| |C z| + |K z|)` (unit `z`)
/// above which a converged iteration is refused: a normwise backward error (Tisseur, Linear
/// Algebra Appl. 309 (2000) 339-361) with `|M z|` for `|M| |z|` etc., so never smaller than
/// Tisseur's. Converged points have residuals of the eigenvalue's and vector's last corrections:
/// [`VECTOR_TOLERANCE`] (1e-8) for the vector and [`NEAR_DEFECTIVE_TOLERANCE`] (1e-7) for the
/// eigenvalue at worst; measured over every preset's sweep at most 5.2e-8 (close-frequencies,
/// near a double root at 15.98 m/s), most below 1e-10. A point that is no eigenpair has a
/// residual of order 1 (the old code's invented point in tests/flutter_points.rs: 0.54). 1e-6
/// lies between, 20 times the largest measured.
pub const RESIDUAL_TOLERANCE: f64 = 1e-6;

/// Relative move of `lambda` when `P(lambda)` is singular to working precision (`lambda` is an
/// eigenvalue to rounding, but `z` need not be its vector): the next step factors `P` there,
/// nearly singular, and one inverse iteration gives the eigenvector. Far above rounding (1e-16)
/// so that the factorisation exists, far below [`EIGEN_TOLERANCE`] so that the eigenvalue is kept.
const SINGULAR_NUDGE: f64 = 1e-13;

impl PointFailure {
    /// The failure in words.
    pub fn reason(&self) -> String {
        match self {
            PointFailure::NotConverged => format!("frequency iteration did not converge in {MAX_ITERATIONS} steps"),
            PointFailure::LostFrequency(_) => "the frequency went to zero".into(),
            PointFailure::NonFinite(what) => format!("non-finite numbers in {what}"),
            PointFailure::Residual(r) => {
                format!("the iteration settled with relative residual {r:.1e} (above {RESIDUAL_TOLERANCE:.0e}): no eigenpair")
            }
            PointFailure::Aerodynamics(e) => e.to_string(),
            PointFailure::ZeroPivot(row) => format!(
                "P(lambda) could not be factored without interchanges (the profile LU's pivot of row {row} is zero to \
                 working precision)"
            ),
        }
    }
}

/// Solve one branch at one wind speed from an estimate (eigenvalue, vector).
pub fn solve_point(
    system: &dyn Aeroelastic,
    wind_speed: f64,
    estimate: Complex<f64>,
    start: &DVector<Complex<f64>>,
) -> Result<Point, PointFailure> {
    solve_point_with(system, wind_speed, estimate, start, &mut Shift::default())
}

/// As [`solve_point`], keeping and reusing the factorisation in `shift` when the system asks for it
/// ([`Aeroelastic::reuse_factors`], module docs).
pub fn solve_point_with(
    system: &dyn Aeroelastic,
    wind_speed: f64,
    estimate: Complex<f64>,
    start: &DVector<Complex<f64>>,
    shift: &mut Shift,
) -> Result<Point, PointFailure> {
    let reuse = system.reuse_factors();
    let mut lambda = estimate;
    let mut z = normalised(start).ok_or(PointFailure::NonFinite("the starting vector"))?;
    let mut refactor = !reuse;
    let mut last_correction = f64::INFINITY;
    for iteration in 1..=MAX_ITERATIONS {
        if lost_frequency(lambda) {
            return Err(PointFailure::LostFrequency(lambda));
        }
        shift.steps += 1;
        let k = system.width() * lambda.im / wind_speed;
        let pencil = system.pencil(wind_speed, k).map_err(PointFailure::Aerodynamics)?;
        let products = pencil.products(&z);
        if !products.iter().all(finite) {
            return Err(PointFailure::NonFinite("the matrices M, C, K at this wind speed and frequency"));
        }
        let far = shift.factor.as_ref().is_none_or(|kept| (lambda - kept.sigma).norm() > RESHIFT * lambda.norm());
        let step = if refactor || far {
            ruhe_step(pencil.as_ref(), lambda, &z, &products, reuse, shift)?
        } else {
            match kept_step(system, wind_speed, k, lambda, &z, products, shift)? {
                Some(step) => step,
                None => {
                    // No factorisation kept, or a step that was not finite: redo it with a fresh one.
                    refactor = true;
                    continue;
                }
            }
        };
        let Step::Moved { lambda: next, vector, correction } = step else {
            // P(lambda) singular to working precision: lambda is an eigenvalue to rounding but z
            // need not be its vector; factor beside it (a fresh Ruhe step) to find the vector.
            lambda *= 1.0 + SINGULAR_NUDGE;
            refactor = true;
            continue;
        };
        let change = (next - lambda).norm() / next.norm();
        // The pencil is real: the conjugate of an eigenpair (lambda, z) is (conj lambda, conj z).
        (lambda, z) = if next.im < 0.0 { (next.conj(), vector.map(|c| c.conj())) } else { (next, vector) };
        if !change.is_finite() {
            return Err(PointFailure::NonFinite("the eigenvalue update"));
        }
        if converged(change, correction, last_correction, reuse, iteration) {
            if lost_frequency(lambda) {
                return Err(PointFailure::LostFrequency(lambda));
            }
            let r = residual(system, wind_speed, lambda, &z).map_err(PointFailure::Aerodynamics)?;
            if !r.is_finite() {
                return Err(PointFailure::NonFinite("the residual P(lambda) z"));
            }
            if r > RESIDUAL_TOLERANCE {
                return Err(PointFailure::Residual(r));
            }
            return Ok(Point { eigenvalue: lambda, vector: z, iterations: iteration });
        }
        refactor = !reuse || (correction.is_finite() && correction > SLOW_CONTRACTION * last_correction);
        last_correction = correction;
    }
    Err(PointFailure::NotConverged)
}

/// The relative residual of [`RESIDUAL_TOLERANCE`] of the unit `z` and `lambda` at wind speed `U`,
/// with the matrices at `K = B Im(lambda) / U`.
pub fn residual(system: &dyn Aeroelastic, wind_speed: f64, lambda: Complex<f64>, z: &DVector<Complex<f64>>) -> crate::Result<f64> {
    let k = system.width() * lambda.im / wind_speed;
    let [mz, cz, kz] = system.pencil(wind_speed, k)?.products(z);
    let r = &mz * (lambda * lambda) + &cz * lambda + &kz;
    let scale = lambda.norm_sqr() * mz.norm() + lambda.norm() * cz.norm() + kz.norm();
    Ok(r.norm() / (scale * z.norm()))
}

fn finite(v: &DVector<Complex<f64>>) -> bool {
    v.iter().all(|c| c.re.is_finite() && c.im.is_finite())
}

/// Whether `lambda` has (relatively) no frequency left: the branch is non-oscillatory.
fn lost_frequency(lambda: Complex<f64>) -> bool {
    // Not greater, NaN included: a branch whose eigenvalue is not a number has no frequency either.
    lambda.im.partial_cmp(&(LOST_FREQUENCY * lambda.norm())) != Some(std::cmp::Ordering::Greater)
}

/// The outcome of one iteration step.
enum Step {
    /// `P(lambda)` is singular to working precision: `lambda` is an eigenvalue to rounding.
    Exact,
    /// The next eigenvalue and (unit) eigenvector estimates, and the size of the vector
    /// correction (infinite after a fresh factorisation).
    Moved { lambda: Complex<f64>, vector: DVector<Complex<f64>>, correction: f64 },
}

/// Ruhe's step with `P(lambda)` itself, factored afresh (and kept in `shift` when `reuse`):
/// `P(lambda) y = P'(lambda) z`, `lambda - (z^H z) / (z^H y)`, `y / |y|`.
fn ruhe_step(
    pencil: &dyn Pencil,
    lambda: Complex<f64>,
    z: &DVector<Complex<f64>>,
    [mz, cz, _]: &[DVector<Complex<f64>>; 3],
    reuse: bool,
    shift: &mut Shift,
) -> Result<Step, PointFailure> {
    // P'(lambda) z = (2 lambda M + C) z.
    let dz = mz * (lambda * 2.0) + cz;
    shift.factorisations += 1;
    shift.factor = None;
    let factor = match pencil.factor(lambda) {
        Ok(factor) => factor,
        Err(Unfactored::Singular) => return Ok(Step::Exact),
        Err(Unfactored::NonFinite) => return Err(PointFailure::NonFinite("P(lambda)")),
        Err(Unfactored::ZeroPivot { row }) => return Err(PointFailure::ZeroPivot(row)),
    };
    let y = factor.solve(&dz).ok_or(PointFailure::NonFinite("the solve P(lambda) y = P'(lambda) z"))?;
    let zy = z.dotc(&y);
    if zy.norm() == 0.0 || !(zy.re.is_finite() && zy.im.is_finite()) {
        return Err(PointFailure::NonFinite("the eigenvalue update z^H y"));
    }
    if reuse {
        if let Some(left) = factor.solve_adjoint(z) {
            shift.factor = Some(Kept { sigma: lambda, factor, left });
        }
    }
    let vector = normalised(&y).ok_or(PointFailure::NonFinite("the new eigenvector"))?;
    Ok(Step::Moved { lambda: lambda - Complex::new(1.0, 0.0) / zy, vector, correction: f64::INFINITY })
}

/// Residual inverse iteration with the kept `P(sigma)`: `delta` solving
/// `w^H P(lambda_j + delta; K_j + s Im delta) z = 0`, `s = B / U`, with `P` linearised in `K`
/// about `K_j` (Newton on its real and imaginary parts), then
/// `z - P(sigma)^-1 P(lambda_j + delta; K_j + s Im delta) z`. `None` when no factorisation is
/// kept or the step is not finite (the factorisation is then dropped); an error when the new
/// vector cannot be normalised.
fn kept_step(
    system: &dyn Aeroelastic,
    wind_speed: f64,
    k: f64,
    lambda: Complex<f64>,
    z: &DVector<Complex<f64>>,
    products: [DVector<Complex<f64>>; 3],
    shift: &mut Shift,
) -> Result<Option<Step>, PointFailure> {
    let Some(kept) = shift.factor.as_ref() else { return Ok(None) };
    let [dcz, dkz] = system.frequency_sensitivity(wind_speed, k, z, &products).map_err(PointFailure::Aerodynamics)?;
    let [mz, cz, kz] = products;
    let w = &kept.left;
    let (a, b0, c0, bk, ck) = (w.dotc(&mz), w.dotc(&cz), w.dotc(&kz), w.dotc(&dcz), w.dotc(&dkz));
    let s = system.width() / wind_speed;
    let delta = scalar_root(lambda, s, [a, b0, c0, bk, ck]);
    let (l, dk) = (lambda + delta, Complex::new(s * delta.im, 0.0));
    let moved = &mz * (l * l) + (&cz + &dcz * dk) * l + &kz + &dkz * dk;
    let step = kept.factor.solve(&moved).filter(|_| delta.re.is_finite() && delta.im.is_finite());
    let Some(step) = step else {
        shift.factor = None;
        return Ok(None);
    };
    let correction = step.norm();
    let vector = normalised(&(z - step)).ok_or(PointFailure::NonFinite("the new eigenvector"))?;
    Ok(Some(Step::Moved { lambda: lambda + delta, vector, correction }))
}

/// Whether the iteration has converged after a step that changed the eigenvalue by `change`
/// (relative) with vector correction `correction` (infinite after a fresh factorisation).
///
/// A kept factorisation's step converges linearly: with the contraction q of its corrections,
/// the error left is ~ q / (1 - q) times the last change (a-posteriori estimate, trusted for
/// q < 1/2); it also needs the vector settled, its correction (relative to the unit vector)
/// within [`VECTOR_TOLERANCE`]. Ruhe's step (fresh factorisation): the change itself, against
/// [`EIGEN_TOLERANCE`], or [`KEPT_TOLERANCE`] for a system that keeps factorisations (all its
/// steps alike). Near a double root, [`NEAR_DEFECTIVE_TOLERANCE`] after [`SLOW_AFTER`] steps.
fn converged(change: f64, correction: f64, last_correction: f64, reuse: bool, iteration: usize) -> bool {
    let ruhe_tolerance = if reuse { KEPT_TOLERANCE } else { EIGEN_TOLERANCE };
    let (settled, remaining, tolerance) = if correction == f64::INFINITY {
        (true, change, ruhe_tolerance)
    } else {
        let q = correction / last_correction;
        let factor = if last_correction.is_finite() && q < 0.5 { q / (1.0 - q) } else { 1.0 };
        (correction * factor <= VECTOR_TOLERANCE, change * factor, KEPT_TOLERANCE)
    };
    settled && (remaining <= tolerance || (iteration > SLOW_AFTER && change <= NEAR_DEFECTIVE_TOLERANCE))
}

/// `delta` with `f(delta) = l^2 a + l (b0 + dk bk) + c0 + dk ck = 0`, `l = lambda + delta`,
/// `dk = s Im(delta)`: Newton's method on the real and imaginary parts from `delta = 0` (`f` is not
/// holomorphic in `delta` through `Im`). Returns a non-finite value if the Jacobian is singular.
fn scalar_root(lambda: Complex<f64>, s: f64, [a, b0, c0, bk, ck]: [Complex<f64>; 5]) -> Complex<f64> {
    let mut delta = Complex::new(0.0, 0.0);
    for _ in 0..SCALAR_ITERATIONS {
        let l = lambda + delta;
        let dk = s * delta.im;
        let f = l * l * a + l * (b0 + bk * dk) + c0 + ck * dk;
        let fx = l * a * 2.0 + b0 + bk * dk;
        let fy = Complex::new(0.0, 1.0) * fx + (l * bk + ck) * s;
        let det = fx.re * fy.im - fy.re * fx.im;
        let dx = (-f.re * fy.im + fy.re * f.im) / det;
        let dy = (-fx.re * f.im + fx.im * f.re) / det;
        delta += Complex::new(dx, dy);
        if !(dx.is_finite() && dy.is_finite()) || dx.hypot(dy) <= 1e-15 * l.norm() {
            break;
        }
    }
    delta
}

/// Newton iterations of [`scalar_root`] at most (it converges quadratically in 3 to 5).
const SCALAR_ITERATIONS: usize = 12;


pub(super) fn normalised(z: &DVector<Complex<f64>>) -> Option<DVector<Complex<f64>>> {
    let n = z.norm();
    (n.is_finite() && n > 0.0).then(|| z / Complex::new(n, 0.0))
}

/// `a` times the unit phase factor that best aligns it with `b` (`arg(a^H b)`).
pub(super) fn aligned(a: &DVector<Complex<f64>>, b: &DVector<Complex<f64>>) -> DVector<Complex<f64>> {
    let p = a.dotc(b);
    if p.norm() > 0.0 {
        a * (p / p.norm())
    } else {
        a.clone()
    }
}

/// Mass-weighted modal assurance criterion `|a^H M b|^2 / ((a^H M a) (b^H M b))` of two complex
/// vectors of `system`, in [0, 1] (Allemang, Sound Vib. 37 (2003) 14-23, with `M` as the
/// weighting): unlike the plain `|a^H b|^2 / (|a|^2 |b|^2)` it does not depend on the units of
/// the coordinates (metres against radians in full-mode and section systems).
pub fn mac(system: &dyn Aeroelastic, a: &DVector<Complex<f64>>, b: &DVector<Complex<f64>>) -> crate::Result<f64> {
    let (ma, mb) = (system.mass_product(a)?, system.mass_product(b)?);
    let ab = a.dotc(&mb).norm_sqr();
    let (na, nb) = (a.dotc(&ma).re, b.dotc(&mb).re);
    if !(na > 0.0 && nb > 0.0 && na.is_finite() && nb.is_finite() && ab.is_finite()) {
        return Err(crate::Error::numerical(
            "mass-weighted MAC",
            format!("the mass norms x^H M x of the two vectors are {na:e} and {nb:e} (|a^H M b|^2 = {ab:e}): not positive and finite"),
        ));
    }
    Ok((ab / (na * nb)).min(1.0))
}
