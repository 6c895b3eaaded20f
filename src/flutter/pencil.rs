//! The quadratic pencil `P(lambda) = lambda^2 M + lambda C + K` and its factorisations, dense or
//! banded: all matrix work of the branch iteration goes through [`Pencil`] and [`Factor`].

use nalgebra::{Complex, DMatrix, DVector};

use super::Matrices;

/// The quadratic eigenproblem matrix of one wind speed and reduced frequency (module docs).
pub trait Pencil {
    /// `(M x, C x, K x)`.
    fn products(&self, x: &DVector<Complex<f64>>) -> [DVector<Complex<f64>>; 3];
    /// Factorisation of `P(lambda)`, or why there is none.
    fn factor(&self, lambda: Complex<f64>) -> Result<Box<dyn Factor>, Unfactored>;
}

/// Why `P(lambda)` has no factorisation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unfactored {
    /// Singular to working precision: `lambda` is (to rounding) an eigenvalue.
    Singular,
    /// The matrix held a NaN or an infinity: the evaluation is broken, not an eigenvalue.
    NonFinite,
    /// A factorisation without interchanges (a bridge's profile LU) met a pivot that is zero to
    /// working precision in `row`, or one small enough that the elimination's growth passed
    /// `linalg::profile::GROWTH_LIMIT`: `P(lambda)` or only its leading block of that order is
    /// (near) singular, which it cannot tell apart, so this is no eigenvalue.
    ZeroPivot {
        /// The pivot row (0-based).
        row: usize,
    },
}

/// A factorisation of `P(sigma)`.
pub trait Factor {
    /// `x` with `P(sigma) x = b`; `None` if it is not finite.
    fn solve(&self, b: &DVector<Complex<f64>>) -> Option<DVector<Complex<f64>>>;
    /// `x` with `P(sigma)^H x = b`; `None` if not finite or not provided (then the factorisation
    /// is not kept: residual inverse iteration needs it).
    fn solve_adjoint(&self, _b: &DVector<Complex<f64>>) -> Option<DVector<Complex<f64>>> {
        None
    }
}

/// [`Pencil`] of dense matrices: complex LU of the `n x n` matrix `P(lambda)`.
pub struct DensePencil(pub Matrices);

/// `A x` for a real matrix and a complex vector.
fn real_times_complex(a: &DMatrix<f64>, x: &DVector<Complex<f64>>) -> DVector<Complex<f64>> {
    let re = a * x.map(|c| c.re);
    let im = a * x.map(|c| c.im);
    re.zip_map(&im, Complex::new)
}

impl Pencil for DensePencil {
    fn products(&self, x: &DVector<Complex<f64>>) -> [DVector<Complex<f64>>; 3] {
        let m = &self.0;
        [real_times_complex(&m.mass, x), real_times_complex(&m.damping, x), real_times_complex(&m.stiffness, x)]
    }
    fn factor(&self, lambda: Complex<f64>) -> Result<Box<dyn Factor>, Unfactored> {
        let p = quadratic(&self.0, lambda);
        if !p.iter().all(|c| c.re.is_finite() && c.im.is_finite()) {
            return Err(Unfactored::NonFinite);
        }
        let lu = p.lu();
        if lu.is_invertible() { Ok(Box::new(DenseFactor(lu))) } else { Err(Unfactored::Singular) }
    }
}

struct DenseFactor(nalgebra::linalg::LU<Complex<f64>, nalgebra::Dyn, nalgebra::Dyn>);

fn finite(y: DVector<Complex<f64>>) -> Option<DVector<Complex<f64>>> {
    y.iter().all(|c| c.re.is_finite() && c.im.is_finite()).then_some(y)
}

impl Factor for DenseFactor {
    fn solve(&self, b: &DVector<Complex<f64>>) -> Option<DVector<Complex<f64>>> {
        self.0.solve(b).and_then(finite)
    }
}

impl Factor for crate::linalg::profile::ComplexProfileLu {
    fn solve(&self, b: &DVector<Complex<f64>>) -> Option<DVector<Complex<f64>>> {
        crate::linalg::profile::ComplexProfileLu::solve(self, b)
    }
    fn solve_adjoint(&self, b: &DVector<Complex<f64>>) -> Option<DVector<Complex<f64>>> {
        crate::linalg::profile::ComplexProfileLu::solve_adjoint(self, b)
    }
}

impl Factor for crate::linalg::banded::ComplexBandLu {
    fn solve(&self, b: &DVector<Complex<f64>>) -> Option<DVector<Complex<f64>>> {
        crate::linalg::banded::ComplexBandLu::solve(self, b)
    }
    fn solve_adjoint(&self, b: &DVector<Complex<f64>>) -> Option<DVector<Complex<f64>>> {
        crate::linalg::banded::ComplexBandLu::solve_adjoint(self, b)
    }
}

pub(super) fn quadratic(m: &Matrices, lambda: Complex<f64>) -> DMatrix<Complex<f64>> {
    let n = m.mass.nrows();
    let l2 = lambda * lambda;
    DMatrix::from_fn(n, n, |i, j| {
        l2 * m.mass[(i, j)] + lambda * m.damping[(i, j)] + Complex::new(m.stiffness[(i, j)], 0.0)
    })
}
