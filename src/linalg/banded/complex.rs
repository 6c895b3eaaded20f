//! [`ComplexBand`]: a general (non-symmetric) complex band matrix with its LU factorisation
//! with partial pivoting ([`ComplexBandLu`], LAPACK `zgbtrf`/`zgbtrs` in a row layout), for the
//! quadratic eigenproblem matrix `P(lambda) = lambda^2 M + lambda C + K` of full-mode flutter:
//! `P` is neither Hermitian nor diagonally dominant, so it needs pivoting, which fills `U` to
//! `kl + ku` superdiagonals (Golub & Van Loan, Sec. 4.3.5): storage `n (2 kl + ku + 1)`, cost
//! `~ n kl (kl + ku)` instead of `n^3 / 3`.

use nalgebra::{Complex, DVector};

use super::SymmetricBand;
use crate::{Error, Result};

/// Two complex vectors.
pub type ComplexPair = (DVector<Complex<f64>>, DVector<Complex<f64>>);

/// General complex `n x n` band matrix, `A[i][j] = 0` for `j < i - kl` or `j > i + ku`, with room
/// for the `kl` extra superdiagonals that pivoting fills in. Row `i` stores columns
/// `i - kl ..= i + kl + ku` (width `2 kl + ku + 1`), so a row interchange and an elimination
/// step both run over contiguous slices.
#[derive(Clone, Debug)]
pub struct ComplexBand {
    n: usize,
    kl: usize,
    ku: usize,
    data: Vec<Complex<f64>>,
}

impl ComplexBand {
    /// Zero matrix of order `n` with `kl` sub- and `ku` superdiagonals.
    pub fn zeros(n: usize, kl: usize, ku: usize) -> ComplexBand {
        let last = n.saturating_sub(1);
        let (kl, ku) = (kl.min(last), ku.min(last));
        ComplexBand { n, kl, ku, data: vec![Complex::new(0.0, 0.0); n * (2 * kl + ku + 1)] }
    }

    /// Order n.
    pub fn order(&self) -> usize {
        self.n
    }

    /// Sub- and superdiagonals `(kl, ku)`.
    pub fn bandwidths(&self) -> (usize, usize) {
        (self.kl, self.ku)
    }

    fn width(&self) -> usize {
        2 * self.kl + self.ku + 1
    }

    fn slot(&self, i: usize, j: usize) -> Option<usize> {
        (i < self.n && j < self.n && j + self.kl >= i && j <= i + self.ku)
            .then(|| i * self.width() + j + self.kl - i)
    }

    /// Entry `A[i][j]` (zero outside the band).
    pub fn get(&self, i: usize, j: usize) -> Complex<f64> {
        self.slot(i, j).map_or(Complex::new(0.0, 0.0), |s| self.data[s])
    }

    /// `A[i][j] += value`. Entries outside the band are an error.
    pub fn add(&mut self, i: usize, j: usize, value: Complex<f64>) -> Result<()> {
        let (n, kl, ku) = (self.n, self.kl, self.ku);
        let s = self.slot(i, j).ok_or_else(|| {
            Error::numerical("banded assembly", format!("entry ({i}, {j}) outside the band ({kl}, {ku}) of order {n}"))
        })?;
        self.data[s] += value;
        Ok(())
    }

    /// `A += c2 S2 + c1 S1 + S0` for symmetric real bands within this band (the quadratic
    /// `lambda^2 M + lambda C + K`; the bands may differ).
    pub fn add_symmetric(&mut self, terms: &[(Complex<f64>, &SymmetricBand)]) -> Result<()> {
        for &(c, s) in terms {
            if s.n != self.n || s.kd > self.kl.min(self.ku) {
                return Err(Error::numerical(
                    "banded assembly",
                    format!("symmetric band {} of order {} does not fit ({}, {}) of order {}", s.kd, s.n, self.kl, self.ku, self.n),
                ));
            }
            let w = self.width();
            for i in 0..self.n {
                let lo = i.saturating_sub(s.kd);
                for (j, &a) in (lo..=i).zip(s.row(i)) {
                    let v = c * a;
                    self.data[i * w + j + self.kl - i] += v;
                    if j < i {
                        self.data[j * w + i + self.kl - j] += v;
                    }
                }
            }
        }
        Ok(())
    }

    /// `A x`.
    pub fn mul_vector(&self, x: &DVector<Complex<f64>>) -> DVector<Complex<f64>> {
        DVector::from_fn(self.n, |i, _| {
            let (lo, hi) = (i.saturating_sub(self.kl), (i + self.ku).min(self.n - 1));
            (lo..=hi).map(|j| self.data[i * self.width() + j + self.kl - i] * x[j]).sum()
        })
    }

    /// LU factorisation with partial pivoting `P A = L U` (row interchanges within the band,
    /// `U` with up to `kl + ku` superdiagonals). [`LuFailure::Singular`] when a whole pivot column
    /// is zero (the matrix is singular to working precision), [`LuFailure::NonFinite`] when the
    /// largest pivot candidate is not finite (a NaN or infinity in the matrix): a caller can tell
    /// an exact eigenvalue of a pencil from a broken evaluation.
    ///
    /// The last column each row can reach is tracked (`i + ku`, widened only where a row
    /// interchange or an elimination from a wider pivot row fills it in), so where pivoting
    /// rarely swaps, elimination and solves run over about `ku` columns, not `kl + ku`.
    pub fn lu(mut self) -> std::result::Result<ComplexBandLu, LuFailure> {
        let (n, kl, ku, w) = (self.n, self.kl, self.ku, self.width());
        let mut pivots = vec![0; n];
        let mut lower = vec![Complex::new(0.0, 0.0); n * kl];
        let mut extent: Vec<usize> = (0..n).map(|i| (i + ku).min(n.saturating_sub(1))).collect();
        let norm1 = |c: Complex<f64>| c.re.abs() + c.im.abs();
        for j in 0..n {
            let last = (j + kl).min(n - 1);
            let mut p = j;
            let mut best = norm1(self.data[j * w + kl]);
            // A NaN candidate never compares greater, so it could hide behind a finite pivot or
            // pass for a zero one: every candidate's finiteness is checked.
            let mut finite = best.is_finite();
            for i in j + 1..=last {
                let v = norm1(self.data[i * w + j + kl - i]);
                finite &= v.is_finite();
                if v > best {
                    best = v;
                    p = i;
                }
            }
            if !finite {
                return Err(LuFailure::NonFinite { column: j });
            }
            if best == 0.0 {
                return Err(LuFailure::Singular { column: j });
            }
            pivots[j] = p;
            if p != j {
                for c in j..=extent[j].max(extent[p]) {
                    self.data.swap(j * w + c + kl - j, p * w + c + kl - p);
                }
                extent.swap(j, p);
            }
            let right = extent[j];
            let (head, tail) = self.data.split_at_mut((j + 1) * w);
            let pivot_row = &head[j * w + kl..j * w + kl + (right - j) + 1];
            let inverse = Complex::new(1.0, 0.0) / pivot_row[0];
            for i in j + 1..=last {
                let row = &mut tail[(i - j - 1) * w..(i - j) * w];
                let start = j + kl - i;
                let l = row[start] * inverse;
                lower[j * kl + (i - j - 1)] = l;
                row[start] = Complex::new(0.0, 0.0);
                if l != Complex::new(0.0, 0.0) {
                    for (r, &u) in row[start + 1..start + 1 + (right - j)].iter_mut().zip(&pivot_row[1..]) {
                        *r -= l * u;
                    }
                    extent[i] = extent[i].max(right);
                }
            }
        }
        Ok(ComplexBandLu { factor: self, lower, pivots, extent })
    }
}

/// Why a [`ComplexBand`] has no LU factors.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LuFailure {
    /// Every pivot candidate of `column` is zero: the matrix is singular to working precision.
    Singular {
        /// The pivot column (0-based).
        column: usize,
    },
    /// A pivot candidate of `column` is NaN or infinite: the matrix was not finite.
    NonFinite {
        /// The pivot column (0-based).
        column: usize,
    },
}

impl std::fmt::Display for LuFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LuFailure::Singular { column } => write!(f, "singular: no non-zero pivot in column {column}"),
            LuFailure::NonFinite { column } => write!(f, "non-finite entry in pivot column {column}"),
        }
    }
}

impl From<LuFailure> for Error {
    fn from(failure: LuFailure) -> Error {
        Error::numerical("banded LU", failure.to_string())
    }
}

/// LU factors of a [`ComplexBand`]: `U` in the band's storage, the multipliers of `L` by column,
/// and the row interchanges.
#[derive(Clone, Debug)]
pub struct ComplexBandLu {
    factor: ComplexBand,
    lower: Vec<Complex<f64>>,
    pivots: Vec<usize>,
    /// Last column of each row of `U` that may be non-zero.
    extent: Vec<usize>,
}

impl ComplexBandLu {
    /// Order n.
    pub fn order(&self) -> usize {
        self.factor.n
    }

    /// Solve `A x = b`; `None` if `b` has the wrong length or the result is not finite.
    pub fn solve(&self, b: &DVector<Complex<f64>>) -> Option<DVector<Complex<f64>>> {
        let a = &self.factor;
        let (n, kl, w) = (a.n, a.kl, a.width());
        if b.len() != n {
            return None;
        }
        let mut x = b.clone();
        let v = x.as_mut_slice();
        for j in 0..n {
            let p = self.pivots[j];
            if p != j {
                v.swap(j, p);
            }
            let xj = v[j];
            let count = kl.min(n - 1 - j);
            for (t, &l) in v[j + 1..j + 1 + count].iter_mut().zip(&self.lower[j * kl..j * kl + count]) {
                *t -= l * xj;
            }
        }
        for i in (0..n).rev() {
            let right = self.extent[i];
            let row = &a.data[i * w + kl..i * w + kl + (right - i) + 1];
            let s = row[1..].iter().zip(&v[i + 1..=right]).fold(v[i], |s, (&u, &xc)| s - u * xc);
            v[i] = s / row[0];
        }
        x.iter().all(|c| c.re.is_finite() && c.im.is_finite()).then_some(x)
    }

    /// Solve `A^H x = b` (`U^H`, then the transposed eliminations and interchanges in reverse);
    /// `None` if `b` has the wrong length or the result is not finite.
    pub fn solve_adjoint(&self, b: &DVector<Complex<f64>>) -> Option<DVector<Complex<f64>>> {
        let a = &self.factor;
        let (n, kl, w) = (a.n, a.kl, a.width());
        if b.len() != n {
            return None;
        }
        let mut x = b.clone();
        for i in 0..n {
            let right = self.extent[i];
            let row = &a.data[i * w + kl..i * w + kl + (right - i) + 1];
            x[i] /= row[0].conj();
            let xi = x[i];
            for (c, &u) in (i + 1..=right).zip(&row[1..]) {
                x[c] -= u.conj() * xi;
            }
        }
        for j in (0..n).rev() {
            let mut s = x[j];
            for k in 1..=kl.min(n - 1 - j) {
                s -= self.lower[j * kl + k - 1].conj() * x[j + k];
            }
            x[j] = s;
            let p = self.pivots[j];
            if p != j {
                x.swap_rows(j, p);
            }
        }
        x.iter().all(|c| c.re.is_finite() && c.im.is_finite()).then_some(x)
    }
}
