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
/// step both run over contiguous slices. Real and imaginary parts are stored apart (`re`, `im`,
/// the same layout): the elimination `row -= l * pivot_row` and the solves then run as plain
/// real loops that vectorise without shuffles (the same operations in the same order as on
/// interleaved complex numbers, so the same rounding).
#[derive(Clone, Debug)]
pub struct ComplexBand {
    n: usize,
    kl: usize,
    ku: usize,
    re: Vec<f64>,
    im: Vec<f64>,
}

impl ComplexBand {
    /// Zero matrix of order `n` with `kl` sub- and `ku` superdiagonals.
    pub fn zeros(n: usize, kl: usize, ku: usize) -> ComplexBand {
        let last = n.saturating_sub(1);
        let (kl, ku) = (kl.min(last), ku.min(last));
        let size = n * (2 * kl + ku + 1);
        ComplexBand { n, kl, ku, re: vec![0.0; size], im: vec![0.0; size] }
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

    fn at(&self, s: usize) -> Complex<f64> {
        Complex::new(self.re[s], self.im[s])
    }

    /// Entry `A[i][j]` (zero outside the band).
    pub fn get(&self, i: usize, j: usize) -> Complex<f64> {
        self.slot(i, j).map_or(Complex::new(0.0, 0.0), |s| self.at(s))
    }

    /// `A[i][j] += value`. Entries outside the band are an error.
    pub fn add(&mut self, i: usize, j: usize, value: Complex<f64>) -> Result<()> {
        let (n, kl, ku) = (self.n, self.kl, self.ku);
        let s = self.slot(i, j).ok_or_else(|| {
            Error::numerical("banded assembly", format!("entry ({i}, {j}) outside the band ({kl}, {ku}) of order {n}"))
        })?;
        self.re[s] += value.re;
        self.im[s] += value.im;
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
                    let at = i * w + j + self.kl - i;
                    self.re[at] += v.re;
                    self.im[at] += v.im;
                    if j < i {
                        let mirror = j * w + i + self.kl - j;
                        self.re[mirror] += v.re;
                        self.im[mirror] += v.im;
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
            (lo..=hi).map(|j| self.at(i * self.width() + j + self.kl - i) * x[j]).sum()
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
    pub fn lu(self) -> std::result::Result<ComplexBandLu, LuFailure> {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the processor has AVX2, checked just above.
            return unsafe { lu_avx2(self) };
        }
        lu_kernel(self)
    }
}

/// [`ComplexBand::lu`] compiled for AVX2 (256-bit vectors: twice the width of the baseline's
/// SSE2), chosen at run time. The same operations in the same order (Rust never fuses a multiply
/// and an add), so the same rounding as the baseline build.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn lu_avx2(a: ComplexBand) -> std::result::Result<ComplexBandLu, LuFailure> {
    lu_kernel(a)
}

/// The body of [`ComplexBand::lu`].
#[inline(always)]
fn lu_kernel(mut a: ComplexBand) -> std::result::Result<ComplexBandLu, LuFailure> {
        let (n, kl, ku, w) = (a.n, a.kl, a.ku, a.width());
        let mut pivots = vec![0; n];
        let (mut lower_re, mut lower_im) = (vec![0.0; n * kl], vec![0.0; n * kl]);
        let mut extent: Vec<usize> = (0..n).map(|i| (i + ku).min(n.saturating_sub(1))).collect();
        let norm1 = |a: &ComplexBand, s: usize| a.re[s].abs() + a.im[s].abs();
        for j in 0..n {
            let last = (j + kl).min(n - 1);
            let mut p = j;
            let mut best = norm1(&a, j * w + kl);
            // A NaN candidate never compares greater, so it could hide behind a finite pivot or
            // pass for a zero one: every candidate's finiteness is checked.
            let mut finite = best.is_finite();
            for i in j + 1..=last {
                let v = norm1(&a, i * w + j + kl - i);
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
                    a.re.swap(j * w + c + kl - j, p * w + c + kl - p);
                    a.im.swap(j * w + c + kl - j, p * w + c + kl - p);
                }
                extent.swap(j, p);
            }
            let right = extent[j];
            let len = right - j;
            let (head_re, tail_re) = a.re.split_at_mut((j + 1) * w);
            let (head_im, tail_im) = a.im.split_at_mut((j + 1) * w);
            let pivot_re = &head_re[j * w + kl + 1..j * w + kl + 1 + len];
            let pivot_im = &head_im[j * w + kl + 1..j * w + kl + 1 + len];
            let inverse = Complex::new(1.0, 0.0) / Complex::new(head_re[j * w + kl], head_im[j * w + kl]);
            for i in j + 1..=last {
                let start = j + kl - i;
                let row_re = &mut tail_re[(i - j - 1) * w + start..(i - j - 1) * w + start + 1 + len];
                let row_im = &mut tail_im[(i - j - 1) * w + start..(i - j - 1) * w + start + 1 + len];
                let l = Complex::new(row_re[0], row_im[0]) * inverse;
                lower_re[j * kl + (i - j - 1)] = l.re;
                lower_im[j * kl + (i - j - 1)] = l.im;
                row_re[0] = 0.0;
                row_im[0] = 0.0;
                if l != Complex::new(0.0, 0.0) {
                    // row -= l * pivot_row, written out on the parts.
                    for (((r, q), &ur), &ui) in row_re[1..].iter_mut().zip(&mut row_im[1..]).zip(pivot_re).zip(pivot_im) {
                        *r -= l.re * ur - l.im * ui;
                        *q -= l.re * ui + l.im * ur;
                    }
                    extent[i] = extent[i].max(right);
                }
            }
        }
        Ok(ComplexBandLu { factor: a, lower_re, lower_im, pivots, extent })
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

/// LU factors of a [`ComplexBand`]: `U` in the band's storage, the multipliers of `L` by column
/// (real and imaginary parts apart), and the row interchanges.
#[derive(Clone, Debug)]
pub struct ComplexBandLu {
    factor: ComplexBand,
    lower_re: Vec<f64>,
    lower_im: Vec<f64>,
    pivots: Vec<usize>,
    /// Last column of each row of `U` that may be non-zero.
    extent: Vec<usize>,
}

/// `sum_k a_k x_k` over split complex slices (`conjugate`: `sum conj(a_k) x_k`): the four real
/// products `re re`, `im im`, `re im`, `im re` summed apart, each in four independent lanes, so
/// that the sum vectorises and does not wait on one chain of additions (it differs from a plain
/// left-to-right complex sum only by rounding).
#[inline(always)]
fn split_dot(ar: &[f64], ai: &[f64], xr: &[f64], xi: &[f64], conjugate: bool) -> Complex<f64> {
    let n = ar.len().min(ai.len()).min(xr.len()).min(xi.len());
    let (ar, ai, xr, xi) = (&ar[..n], &ai[..n], &xr[..n], &xi[..n]);
    let (mut rr, mut ii, mut ri, mut ir) = ([0.0f64; 4], [0.0f64; 4], [0.0f64; 4], [0.0f64; 4]);
    let whole = n - n % 4;
    for c in (0..whole).step_by(4) {
        for k in 0..4 {
            rr[k] += ar[c + k] * xr[c + k];
            ii[k] += ai[c + k] * xi[c + k];
            ri[k] += ar[c + k] * xi[c + k];
            ir[k] += ai[c + k] * xr[c + k];
        }
    }
    for c in whole..n {
        rr[0] += ar[c] * xr[c];
        ii[0] += ai[c] * xi[c];
        ri[0] += ar[c] * xi[c];
        ir[0] += ai[c] * xr[c];
    }
    let total = |v: [f64; 4]| (v[0] + v[1]) + (v[2] + v[3]);
    let (rr, ii, ri, ir) = (total(rr), total(ii), total(ri), total(ir));
    if conjugate {
        Complex::new(rr + ii, ri - ir)
    } else {
        Complex::new(rr - ii, ri + ir)
    }
}

/// The parts of a complex vector apart, and back.
fn split(b: &DVector<Complex<f64>>) -> (Vec<f64>, Vec<f64>) {
    (b.iter().map(|c| c.re).collect(), b.iter().map(|c| c.im).collect())
}

fn joined(re: &[f64], im: &[f64]) -> Option<DVector<Complex<f64>>> {
    re.iter().zip(im).all(|(r, i)| r.is_finite() && i.is_finite()).then(|| DVector::from_fn(re.len(), |k, _| Complex::new(re[k], im[k])))
}

impl ComplexBandLu {
    /// Order n.
    pub fn order(&self) -> usize {
        self.factor.n
    }

    /// Solve `A x = b`; `None` if `b` has the wrong length or the result is not finite.
    pub fn solve(&self, b: &DVector<Complex<f64>>) -> Option<DVector<Complex<f64>>> {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the processor has AVX2, checked just above.
            return unsafe { self.solve_avx2(b) };
        }
        self.solve_kernel(b)
    }

    /// [`ComplexBandLu::solve`] compiled for AVX2, as [`lu_avx2`].
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn solve_avx2(&self, b: &DVector<Complex<f64>>) -> Option<DVector<Complex<f64>>> {
        self.solve_kernel(b)
    }

    /// The body of [`ComplexBandLu::solve`].
    #[inline(always)]
    fn solve_kernel(&self, b: &DVector<Complex<f64>>) -> Option<DVector<Complex<f64>>> {
        let a = &self.factor;
        let (n, kl, w) = (a.n, a.kl, a.width());
        if b.len() != n {
            return None;
        }
        let (mut vr, mut vi) = split(b);
        for j in 0..n {
            let p = self.pivots[j];
            if p != j {
                vr.swap(j, p);
                vi.swap(j, p);
            }
            let (xr, xi) = (vr[j], vi[j]);
            let count = kl.min(n - 1 - j);
            let (lr, li) = (&self.lower_re[j * kl..j * kl + count], &self.lower_im[j * kl..j * kl + count]);
            for (((tr, ti), &l_re), &l_im) in vr[j + 1..j + 1 + count].iter_mut().zip(&mut vi[j + 1..j + 1 + count]).zip(lr).zip(li) {
                *tr -= l_re * xr - l_im * xi;
                *ti -= l_re * xi + l_im * xr;
            }
        }
        for i in (0..n).rev() {
            let right = self.extent[i];
            let (row_re, row_im) = (&a.re[i * w + kl..i * w + kl + (right - i) + 1], &a.im[i * w + kl..i * w + kl + (right - i) + 1]);
            let sum = split_dot(&row_re[1..], &row_im[1..], &vr[i + 1..=right], &vi[i + 1..=right], false);
            let s = Complex::new(vr[i], vi[i]) - sum;
            let x = s / Complex::new(row_re[0], row_im[0]);
            vr[i] = x.re;
            vi[i] = x.im;
        }
        joined(&vr, &vi)
    }

    /// Solve `A^H x = b` (`U^H`, then the transposed eliminations and interchanges in reverse);
    /// `None` if `b` has the wrong length or the result is not finite.
    pub fn solve_adjoint(&self, b: &DVector<Complex<f64>>) -> Option<DVector<Complex<f64>>> {
        let a = &self.factor;
        let (n, kl, w) = (a.n, a.kl, a.width());
        if b.len() != n {
            return None;
        }
        let (mut vr, mut vi) = split(b);
        for i in 0..n {
            let right = self.extent[i];
            let (row_re, row_im) = (&a.re[i * w + kl..i * w + kl + (right - i) + 1], &a.im[i * w + kl..i * w + kl + (right - i) + 1]);
            let x = Complex::new(vr[i], vi[i]) / Complex::new(row_re[0], -row_im[0]);
            vr[i] = x.re;
            vi[i] = x.im;
            // x[c] -= conj(u) x[i].
            for (((tr, ti), &ur), &ui) in vr[i + 1..=right].iter_mut().zip(&mut vi[i + 1..=right]).zip(&row_re[1..]).zip(&row_im[1..]) {
                *tr -= ur * x.re + ui * x.im;
                *ti -= ur * x.im - ui * x.re;
            }
        }
        for j in (0..n).rev() {
            let count = kl.min(n - 1 - j);
            let sum = split_dot(
                &self.lower_re[j * kl..j * kl + count],
                &self.lower_im[j * kl..j * kl + count],
                &vr[j + 1..j + 1 + count],
                &vi[j + 1..j + 1 + count],
                true,
            );
            vr[j] -= sum.re;
            vi[j] -= sum.im;
            let p = self.pivots[j];
            if p != j {
                vr.swap(j, p);
                vi.swap(j, p);
            }
        }
        joined(&vr, &vi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The AVX2 build of the LU and the solve (chosen at run time on x86_64) does the same
    /// operations in the same order as the baseline one, so its factors and solutions are the
    /// same to the bit: a run does not depend on the processor it runs on.
    #[test]
    fn the_avx2_kernels_round_as_the_baseline_ones() {
        let (n, kl, ku) = (41, 6, 5);
        let mut a = ComplexBand::zeros(n, kl, ku);
        for i in 0..n {
            for j in i.saturating_sub(kl)..=(i + ku).min(n - 1) {
                let v = Complex::new(((i * 13 + j * 7) % 11) as f64 - 5.0 + if i == j { 0.5 } else { 0.0 }, ((i * 5 + j * 3) % 7) as f64 * 0.3 - 1.0);
                a.add(i, j, v).unwrap();
            }
        }
        let b = DVector::from_fn(n, |i, _| Complex::new((i as f64 * 0.7).sin(), (i as f64 * 0.3).cos()));
        let base = lu_kernel(a.clone()).unwrap();
        let chosen = a.lu().unwrap();
        assert_eq!(base.pivots, chosen.pivots);
        assert!(base.factor.re.iter().zip(&chosen.factor.re).all(|(x, y)| x.to_bits() == y.to_bits()));
        assert!(base.factor.im.iter().zip(&chosen.factor.im).all(|(x, y)| x.to_bits() == y.to_bits()));
        let (x0, x1) = (base.solve_kernel(&b).unwrap(), chosen.solve(&b).unwrap());
        assert!(x0.iter().zip(x1.iter()).all(|(p, q)| p.re.to_bits() == q.re.to_bits() && p.im.to_bits() == q.im.to_bits()));
        // The pivoting was exercised: some row was interchanged.
        assert!(base.pivots.iter().enumerate().any(|(j, &p)| p != j));
    }
}
