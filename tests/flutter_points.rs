//! One branch at one wind speed (issue 21): no eigenvalue is invented. A non-finite pencil is a
//! failure of the point, never a converged eigenvalue; an estimate that is exactly an eigenvalue
//! (`P(lambda)` singular) still gets its own eigenvector; and the MAC that keeps a branch on its
//! root is weighted by the mass, so it does not depend on the units of the coordinates.

use nalgebra::{Complex, DMatrix, DVector};
use stripflutter::flutter::{self, Aeroelastic, Matrices, PointFailure};

/// `M lambda^2 + C lambda + K` with constant matrices (no wind or frequency dependence).
struct Fixed(Matrices);

impl Aeroelastic for Fixed {
    fn dim(&self) -> usize {
        self.0.mass.nrows()
    }
    fn width(&self) -> f64 {
        1.0
    }
    fn matrices(&self, _u: f64, _k: f64) -> stripflutter::Result<Matrices> {
        Ok(Matrices { mass: self.0.mass.clone(), damping: self.0.damping.clone(), stiffness: self.0.stiffness.clone() })
    }
}

fn diagonal(m: [f64; 2], c: [f64; 2], k: [f64; 2]) -> Fixed {
    let d = |v: [f64; 2]| DMatrix::from_diagonal(&DVector::from_row_slice(&v));
    Fixed(Matrices { mass: d(m), damping: d(c), stiffness: d(k) })
}

fn unit(v: [f64; 2]) -> DVector<Complex<f64>> {
    let z = DVector::from_fn(2, |i, _| Complex::new(v[i], 0.0));
    let n = z.norm();
    z / Complex::new(n, 0.0)
}

/// Undamped `M = I`, `K = diag(1, 4)`: roots `i` and `2i`. Started exactly at `lambda = i` (so
/// `P(i) = diag(0, 3)` is singular) with the vector (1, 1), the point is `i` with the vector
/// (1, 0), residual at rounding. The old code returned the start vector (1, 1) as the eigenvector
/// of `i`: a relative residual `|P z| / (|lambda|^2 |M z| + |lambda| |C z| + |K z|)` of
/// `(3/sqrt 2) / (1 + sqrt(17/2))` = 0.54.
#[test]
fn an_exact_eigenvalue_still_gets_its_own_vector() {
    let s = diagonal([1.0, 1.0], [0.0, 0.0], [1.0, 4.0]);
    let p = flutter::solve_point(&s, 10.0, Complex::new(0.0, 1.0), &unit([1.0, 1.0])).unwrap();
    eprintln!("{p:?}");
    // Eigenvalue to the iteration's 1e-10, the vector's heave part to its square.
    assert!((p.eigenvalue - Complex::new(0.0, 1.0)).norm() < 1e-10, "{}", p.eigenvalue);
    assert!(p.vector[1].norm() < 1e-10, "{}", p.vector);
    assert!(flutter::residual(&s, 10.0, p.eigenvalue, &p.vector).unwrap() < 1e-10);
}

/// A NaN in the stiffness: the point fails as non-finite (the old code returned the estimate as
/// a converged eigenvalue, since the failed solve counted as "P singular").
#[test]
fn a_non_finite_pencil_fails_the_point() {
    let s = diagonal([1.0, 1.0], [0.1, 0.1], [1.0, f64::NAN]);
    let r = flutter::solve_point(&s, 10.0, Complex::new(-0.05, 1.0), &unit([1.0, 0.0]));
    assert!(matches!(r, Err(PointFailure::NonFinite(_))), "{r:?}");
}

/// The MAC of two vectors is the same in any units of the coordinates: with heave in metres and
/// pitch in radians, or pitch in milliradians (`x' = D x`, `M' = D^-1 M D^-1`, D = diag(1, 1000)).
/// The plain `|a^H b|^2 / (|a|^2 |b|^2)` gives 0.9996 in the one and 0.9608 in the other.
#[test]
fn the_mac_does_not_depend_on_units() {
    let (m, inertia) = (1.0e5, 1.3333e7);
    let (a, b) = (unit([1.0, 0.01]), unit([1.0, -0.01]));
    let si = diagonal([m, inertia], [0.0, 0.0], [1.0, 1.0]);
    let milli = diagonal([m, inertia / 1e6], [0.0, 0.0], [1.0, 1.0]);
    let scale = |v: &DVector<Complex<f64>>| DVector::from_fn(2, |i, _| v[i] * if i == 1 { 1000.0 } else { 1.0 });
    let (one, other) = (flutter::mac(&si, &a, &b).unwrap(), flutter::mac(&milli, &scale(&a), &scale(&b)).unwrap());
    // (m - I/1e4)^2 / (m + I/1e4)^2 by hand.
    let closed = ((m - inertia * 1e-4) / (m + inertia * 1e-4)).powi(2);
    eprintln!("MAC {one} (SI) and {other} (mrad), closed form {closed}");
    assert!((one / closed - 1.0).abs() < 1e-12 && (other / closed - 1.0).abs() < 1e-12);
}

/// A mass matrix with no positive mass norm (zero, or NaN) gives no MAC: an error naming the
/// norms, not a correlation of 0 (the old code's stand-in, which read as "another mode").
#[test]
fn the_mac_refuses_a_mass_norm_that_is_not_positive() {
    let (a, b) = (unit([1.0, 0.0]), unit([1.0, 0.5]));
    for m in [[0.0, 0.0], [f64::NAN, 1.0], [-1.0, -1.0]] {
        let r = flutter::mac(&diagonal(m, [0.0, 0.0], [1.0, 1.0]), &a, &b);
        assert!(r.as_ref().is_err_and(|e| e.to_string().contains("mass norms")), "{m:?}: {r:?}");
    }
}
