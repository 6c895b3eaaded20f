//! Banded storage and factorisations: symmetric band with Cholesky ([`symmetric`]) for the
//! structure, general complex band with pivoted LU ([`complex`]) for full-mode flutter.

pub mod complex;
pub mod symmetric;

pub use complex::{ComplexBand, ComplexBandLu, ComplexPair, LuFailure};
pub use symmetric::{BandCholesky, SymmetricBand};

#[cfg(test)]
mod tests {
    use nalgebra::{Complex, DMatrix, DVector};

    use super::*;

    /// Round-off of a well-conditioned solve of order 20.
    const TOL: f64 = 1e-12;

    fn sample(n: usize, kd: usize) -> SymmetricBand {
        let mut a = SymmetricBand::zeros(n, kd);
        for i in 0..n {
            a.add(i, i, 4.0 + i as f64 * 0.1).unwrap();
            for j in i.saturating_sub(kd)..i {
                a.add(i, j, 1.0 / (1.0 + (i - j) as f64 + 0.3 * j as f64)).unwrap();
            }
        }
        a
    }

    #[test]
    fn solve_and_multiply_match_dense() {
        let a = sample(20, 3);
        let dense = a.to_dense();
        let b = DVector::from_fn(20, |i, _| (i as f64).sin() + 1.0);
        assert!((a.mul_vector(&b) - &dense * &b).norm() < TOL * b.norm());
        let x = a.cholesky().unwrap().solve(&b);
        assert!((&dense * &x - &b).norm() < TOL * b.norm());
        let twice = a.add_scaled(1.0, &a);
        assert!((twice.to_dense() - &dense * 2.0).norm() < TOL);
    }

    #[test]
    fn complex_band_lu_matches_dense_with_pivoting() {
        // Zero diagonal: only a pivoting LU can factor it.
        let (n, kl, ku) = (17, 3, 2);
        let mut a = ComplexBand::zeros(n, kl, ku);
        for i in 0..n {
            for j in i.saturating_sub(kl)..=(i + ku).min(n - 1) {
                let v = if i == j { Complex::new(0.0, 0.1 * i as f64) } else { Complex::new(1.0 + (i * 7 + j * 3) as f64 % 5.0, (i as f64 - j as f64) * 0.3) };
                a.add(i, j, v).unwrap();
            }
        }
        let s = sample(n, 2);
        a.add_symmetric(&[(Complex::new(0.5, -0.25), &s)]).unwrap();
        let dense = DMatrix::from_fn(n, n, |i, j| a.get(i, j));
        let b = DVector::from_fn(n, |i, _| Complex::new((i as f64).cos(), 1.0));
        assert!((a.mul_vector(&b) - &dense * &b).norm() < TOL * b.norm() * 10.0);
        let lu = a.clone().lu().unwrap();
        let x = lu.solve(&b).unwrap();
        assert!((&dense * &x - &b).norm() < 1e-11 * b.norm(), "{}", (&dense * &x - &b).norm());
        let xa = lu.solve_adjoint(&b).unwrap();
        assert!((dense.adjoint() * &xa - &b).norm() < 1e-11 * b.norm());
        let sc = s.mul_complex(&b);
        let sd = s.to_dense().map(|v| Complex::new(v, 0.0)) * &b;
        assert!((&sc - &sd).norm() < TOL * b.norm());
        let twice = s.add_scaled(1.0, &s);
        let (p, q) = s.mul_complex_pair(&twice, &b).unwrap();
        assert!((p - &sd).norm() < TOL * b.norm() && (q - &sd * Complex::new(2.0, 0.0)).norm() < TOL * b.norm());
        assert_eq!(ComplexBand::zeros(4, 1, 1).lu().err(), Some(LuFailure::Singular { column: 0 }));
        let mut broken = ComplexBand::zeros(4, 1, 1);
        for i in 0..4 {
            broken.add(i, i, Complex::new(1.0, 0.0)).unwrap();
        }
        // A NaN below a finite pivot is no zero pivot: the matrix is broken, not singular.
        broken.add(2, 1, Complex::new(f64::NAN, 0.0)).unwrap();
        assert_eq!(broken.lu().err(), Some(LuFailure::NonFinite { column: 1 }));
    }

    #[test]
    fn outside_band_and_indefinite_are_errors() {
        let mut a = SymmetricBand::zeros(5, 1);
        assert!(a.add(4, 0, 1.0).is_err());
        a.add(0, 0, -1.0).unwrap();
        assert!(a.cholesky().is_err());
    }
}
