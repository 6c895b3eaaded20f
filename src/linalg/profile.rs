//! Symmetric profile (envelope, "skyline") matrices and their Cholesky factor `A = L L^T`
//! (George & Liu, *Computer Solution of Large Sparse Positive Definite Systems*, 1981, Ch. 4).
//!
//! Row `i` stores the columns `first_i ..= i` of the lower triangle, `first_i` the first non-zero
//! column of that row. The Cholesky factor has the same profile (no fill outside the envelope),
//! and an entry `L_ij` costs an inner product over the columns `max(first_i, first_j) .. j`, so
//! a banded block with a few long rows (a deck whose stays tie tower unknowns, numbered last, to
//! deck unknowns anywhere along the span: a band plus a border) costs `~ n kd^2` for the band
//! and `~ n kd` per long row, not the `n^3/3` of a dense factorisation. This is the banded
//! matrix of [`crate::linalg::banded::SymmetricBand`] with a row-dependent bandwidth.

use nalgebra::{Complex, DMatrix, DVector};

use crate::linalg::banded::SymmetricBand;
use crate::linalg::lanczos;
use crate::{Error, Result};

/// Symmetric `n x n` matrix stored by rows of its lower triangle within its envelope.
#[derive(Clone, Debug, PartialEq)]
pub struct SymmetricProfile {
    /// First stored column of each row (`first[i] <= i`).
    first: Vec<usize>,
    /// Row `i` occupies `data[start[i] .. start[i + 1]]`, columns `first[i] ..= i`.
    start: Vec<usize>,
    data: Vec<f64>,
}

impl SymmetricProfile {
    /// Zero matrix with the envelope that holds every `(i, j)` of `entries` (either order).
    pub fn with_entries(n: usize, entries: impl IntoIterator<Item = (usize, usize)>) -> SymmetricProfile {
        let mut first: Vec<usize> = (0..n).collect();
        for (i, j) in entries {
            let (i, j) = if i >= j { (i, j) } else { (j, i) };
            if i < n {
                first[i] = first[i].min(j);
            }
        }
        let mut start = Vec::with_capacity(n + 1);
        let mut total = 0;
        for (i, &f) in first.iter().enumerate() {
            start.push(total);
            total += i - f + 1;
        }
        start.push(total);
        SymmetricProfile { first, start, data: vec![0.0; total] }
    }

    /// Order n.
    pub fn order(&self) -> usize {
        self.first.len()
    }

    /// Stored entries (the envelope of the lower triangle, diagonal included).
    pub fn stored(&self) -> usize {
        self.data.len()
    }

    /// Largest distance `i - first_i` of any row (the bandwidth of the widest row).
    pub fn widest_row(&self) -> usize {
        self.first.iter().enumerate().map(|(i, &f)| i - f).max().unwrap_or(0)
    }

    fn slot(&self, i: usize, j: usize) -> Option<usize> {
        let (i, j) = if i >= j { (i, j) } else { (j, i) };
        (i < self.order() && j >= self.first[i]).then(|| self.start[i] + j - self.first[i])
    }

    /// Entry `A[i][j]` (zero outside the envelope).
    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.slot(i, j).map_or(0.0, |s| self.data[s])
    }

    /// `A[i][j] += value` (and so `A[j][i]`). Entries outside the envelope are an error.
    pub fn add(&mut self, i: usize, j: usize, value: f64) -> Result<()> {
        let s = self.slot(i, j).ok_or_else(|| {
            Error::numerical("profile assembly", format!("entry ({i}, {j}) outside the envelope of order {}", self.order()))
        })?;
        self.data[s] += value;
        Ok(())
    }

    /// Stored slice of row `i`: columns `first_i ..= i`.
    fn row(&self, i: usize) -> &[f64] {
        &self.data[self.start[i]..self.start[i + 1]]
    }

    /// `A x`.
    pub fn mul_vector(&self, x: &DVector<f64>) -> DVector<f64> {
        let n = self.order();
        let mut y = DVector::zeros(n);
        let (xs, ys) = (x.as_slice(), y.as_mut_slice());
        for i in 0..n {
            let f = self.first[i];
            let row = self.row(i);
            let xi = xs[i];
            let mut acc = 0.0;
            for ((&a, &xj), yj) in row[..i - f].iter().zip(&xs[f..i]).zip(&mut ys[f..i]) {
                acc += a * xj;
                *yj += a * xi;
            }
            ys[i] += acc + row[i - f] * xi;
        }
        y
    }

    /// `|x|^T |A| |x|` (absolute values entry by entry): the size of the terms that cancel in
    /// `x^T A x`, so the scale of its round-off.
    pub fn abs_energy(&self, x: &DVector<f64>) -> f64 {
        let xs = x.as_slice();
        (0..self.order())
            .map(|i| {
                let f = self.first[i];
                let row = self.row(i);
                let off: f64 = row[..i - f].iter().zip(&xs[f..i]).map(|(a, xj)| (a * xj).abs()).sum();
                xs[i].abs() * (2.0 * off + (row[i - f] * xs[i]).abs())
            })
            .sum()
    }

    /// `self + factor * other` for two matrices of the same envelope (`None` otherwise).
    pub fn add_scaled(&self, factor: f64, other: &SymmetricProfile) -> Option<SymmetricProfile> {
        (self.first == other.first).then(|| {
            let mut sum = self.clone();
            sum.data.iter_mut().zip(&other.data).for_each(|(a, b)| *a += factor * b);
            sum
        })
    }

    /// Cholesky factor `A = L L^T`; `Err` if `A` is not (numerically) positive definite.
    pub fn cholesky(&self) -> Result<ProfileCholesky> {
        let n = self.order();
        let mut l = self.clone();
        for i in 0..n {
            let fi = l.first[i];
            let si = l.start[i];
            for j in fi..=i {
                let fj = l.first[j];
                let sj = l.start[j];
                let lo = fi.max(fj);
                // Row i and row j over columns lo..j: contiguous in storage.
                let (ri, rj) = (&l.data[si + lo - fi..si + j - fi], &l.data[sj + lo - fj..sj + j - fj]);
                let s = l.data[si + j - fi] - ri.iter().zip(rj).map(|(a, b)| a * b).sum::<f64>();
                if j < i {
                    l.data[si + j - fi] = s / l.data[sj + j - fj];
                } else {
                    let scale = self.get(i, i).abs();
                    if s <= f64::EPSILON * scale || !s.is_finite() {
                        return Err(Error::numerical(
                            "profile Cholesky",
                            format!("matrix not positive definite at row {i} (pivot {s:e})"),
                        ));
                    }
                    l.data[si + i - fi] = s.sqrt();
                }
            }
        }
        Ok(ProfileCholesky { factor: l })
    }
}

/// Lower Cholesky factor `L` of a [`SymmetricProfile`], same envelope.
#[derive(Clone, Debug, PartialEq)]
pub struct ProfileCholesky {
    factor: SymmetricProfile,
}

impl ProfileCholesky {
    /// Solve `A x = b` (`L y = b`, then `L^T x = y`).
    pub fn solve(&self, b: &DVector<f64>) -> DVector<f64> {
        let l = &self.factor;
        let n = l.order();
        let mut x = b.clone();
        let xs = x.as_mut_slice();
        for i in 0..n {
            let f = l.first[i];
            let row = l.row(i);
            let s = xs[i] - row[..i - f].iter().zip(&xs[f..i]).map(|(a, b)| a * b).sum::<f64>();
            xs[i] = s / row[i - f];
        }
        for i in (0..n).rev() {
            let f = l.first[i];
            let row = l.row(i);
            xs[i] /= row[i - f];
            let xi = xs[i];
            for (xk, &a) in xs[f..i].iter_mut().zip(&row[..i - f]) {
                *xk -= a * xi;
            }
        }
        x
    }
}

/// A sparse row `sum_k c_k r_k` of sparse rows `r_k` (`(index, weight)`), each index once, exact
/// zeros dropped: how a displacement at a point becomes a row over the unknowns (splines times
/// the rows of the end-condition transform).
pub fn combine<'a>(terms: impl IntoIterator<Item = (f64, &'a [(usize, f64)])>) -> Vec<(usize, f64)> {
    let mut row: Vec<(usize, f64)> = Vec::new();
    for (c, r) in terms {
        for &(j, w) in r {
            match row.iter_mut().find(|e| e.0 == j) {
                Some(e) => e.1 += c * w,
                None => row.push((j, c * w)),
            }
        }
    }
    row.retain(|e| e.1 != 0.0);
    row
}

/// Entries of a symmetric matrix gathered before its envelope is known: `A += R^T k R` for local
/// matrices `k` and sparse maps `R` from global to local unknowns, then [`ProfileBuilder::build`].
#[derive(Clone, Debug, Default)]
pub struct ProfileBuilder {
    n: usize,
    /// `(i, j, value)` with `i >= j`.
    entries: Vec<(usize, usize, f64)>,
}

impl ProfileBuilder {
    /// Nothing yet, order `n`.
    pub fn new(n: usize) -> ProfileBuilder {
        ProfileBuilder { n, entries: Vec::new() }
    }

    /// `A[i][j] += value` (and so `A[j][i]`).
    pub fn add(&mut self, i: usize, j: usize, value: f64) {
        let (i, j) = if i >= j { (i, j) } else { (j, i) };
        self.entries.push((i, j, value));
    }

    /// `A += R^T k R` for a symmetric local matrix `k` (p x p): local unknown `p` is
    /// `sum_(j, w) in rows[p]` `w x_j` of the global unknowns `x`.
    pub fn add_congruent(&mut self, k: &DMatrix<f64>, rows: &[&[(usize, f64)]]) {
        for (p, row_p) in rows.iter().enumerate() {
            for (q, row_q) in rows.iter().enumerate() {
                let kpq = k[(p, q)];
                if kpq == 0.0 {
                    continue;
                }
                for &(a, ta) in row_p.iter() {
                    for &(b, tb) in row_q.iter() {
                        if a >= b {
                            self.entries.push((a, b, ta * kpq * tb));
                        }
                    }
                }
            }
        }
    }

    /// The matrix: the envelope of the entries (and of `band`, a banded block added on the first
    /// unknowns when given), every entry summed in.
    pub fn build_with(self, band: Option<&SymmetricBand>) -> Result<SymmetricProfile> {
        let mut a = SymmetricProfile::with_entries(self.n.max(band.map_or(0, |b| b.order())), self.pattern(band));
        self.add_into(&mut a, band)?;
        Ok(a)
    }

    /// The matrix of the entries alone.
    pub fn build(self) -> Result<SymmetricProfile> {
        self.build_with(None)
    }

    /// Two matrices on one envelope, the union of both (a stiffness and a mass, so that
    /// `K + tau M` is formed entry by entry), each with its banded block.
    pub fn build_pair(
        (a, band_a): (ProfileBuilder, Option<&SymmetricBand>),
        (b, band_b): (ProfileBuilder, Option<&SymmetricBand>),
    ) -> Result<(SymmetricProfile, SymmetricProfile)> {
        let n = [a.n, b.n, band_a.map_or(0, |x| x.order()), band_b.map_or(0, |x| x.order())].into_iter().max().unwrap_or(0);
        let zero = SymmetricProfile::with_entries(n, a.pattern(band_a).chain(b.pattern(band_b)));
        let (mut ma, mut mb) = (zero.clone(), zero);
        a.add_into(&mut ma, band_a)?;
        b.add_into(&mut mb, band_b)?;
        Ok((ma, mb))
    }

    /// The first column of every row the entries and `band` touch.
    fn pattern<'a>(&'a self, band: Option<&'a SymmetricBand>) -> impl Iterator<Item = (usize, usize)> + 'a {
        let (rows, kd) = band.map_or((0, 0), |b| (b.order(), b.half_bandwidth()));
        self.entries.iter().map(|e| (e.0, e.1)).chain((0..rows).map(move |i| (i, i.saturating_sub(kd))))
    }

    fn add_into(self, a: &mut SymmetricProfile, band: Option<&SymmetricBand>) -> Result<()> {
        if let Some(b) = band {
            let kd = b.half_bandwidth();
            for i in 0..b.order() {
                for j in i.saturating_sub(kd)..=i {
                    a.add(i, j, b.get(i, j))?;
                }
            }
        }
        for (i, j, v) in self.entries {
            a.add(i, j, v)?;
        }
        Ok(())
    }
}

/// A profile-stored pencil `(K, M)` with the factor of `K + tau M`, for [`lanczos::lowest`].
pub struct ProfilePencil<'a> {
    mass: &'a SymmetricProfile,
    factor: ProfileCholesky,
    tau: f64,
}

impl<'a> ProfilePencil<'a> {
    /// Factor `K + tau M` with the Lanczos kernel's shift.
    pub fn new(stiffness: &SymmetricProfile, mass: &'a SymmetricProfile, step: &str) -> Result<ProfilePencil<'a>> {
        let n = stiffness.order();
        let tau = lanczos::shift((0..n).map(|i| (stiffness.get(i, i), mass.get(i, i))), step)?;
        let shifted = stiffness.add_scaled(tau, mass).ok_or_else(|| {
            Error::numerical(step, "stiffness and mass matrices have different envelopes")
        })?;
        Ok(ProfilePencil { mass, factor: shifted.cholesky()?, tau })
    }
}

impl lanczos::ShiftInvert for ProfilePencil<'_> {
    fn order(&self) -> usize {
        self.mass.order()
    }
    fn mass(&self, x: &DVector<f64>) -> DVector<f64> {
        self.mass.mul_vector(x)
    }
    fn solve(&self, x: &DVector<f64>) -> DVector<f64> {
        self.factor.solve(x)
    }
    fn tau(&self) -> f64 {
        self.tau
    }
}

/// Lowest `count` eigenpairs `(omega^2, x)` of profile-stored `K x = omega^2 M x`, `x^T M x = 1`.
pub fn lowest_modes(
    stiffness: &SymmetricProfile,
    mass: &SymmetricProfile,
    count: usize,
    step: &str,
) -> Result<Vec<(f64, DVector<f64>)>> {
    let pencil = ProfilePencil::new(stiffness, mass, step)?;
    lanczos::lowest(&pencil, &[], count, step)
}

/// A general complex matrix on a symmetric envelope ([`SymmetricProfile`]'s `first`), for the
/// full-mode pencil `P(lambda) = lambda^2 M + lambda C + K - (lambda C_aer + K_aer)` of a whole
/// bridge: `M`, `C_s`, `K_s` are the bridge's symmetric profiles and the self-excited load adds
/// non-symmetric terms on the deck unknowns within its reach, so the pattern stays symmetric while
/// the values are not. Row `i` of the strict lower triangle (`lower`, columns `first_i .. i`) and
/// column `i` of the upper one with the diagonal (`upper`, rows `first_i ..= i`) share one slice
/// layout.
///
/// [`ComplexProfile::lu`] is the profile (skyline) LU `A = L U` without interchanges (Crout-Doolittle
/// by rows and columns, George & Liu 1981, Sec. 4.2; Bathe's COLSOL for unsymmetric skylines): `L`
/// unit lower with the row profile, `U` with the column profile, no fill outside the envelope, so
/// memory is twice the complex envelope and the cost `~ n kd^2` on the band plus `~ n kd` per
/// border row, as the real Cholesky. Without interchanges a pivot can be small where a leading
/// block of `P(sigma)` is near singular; the factor then serves the branch iteration less well
/// (each step is still checked by its true residual, [`crate::flutter::RESIDUAL_TOLERANCE`]), and a
/// pivot at or below [`PIVOT_FLOOR`] of its row's scale, or not finite, is an error value
/// ([`ProfileLuFailure`]), never a division.
#[derive(Clone, Debug)]
pub struct ComplexProfile {
    first: Vec<usize>,
    start: Vec<usize>,
    lower: Vec<Complex<f64>>,
    upper: Vec<Complex<f64>>,
}

/// A pivot of [`ComplexProfile::lu`] at most this times the largest entry of its row and column
/// of the matrix (sizes as the largest of `|re|`, `|im|`) counts as zero: round-off of the elimination is of order machine epsilon times
/// that scale, so such a pivot carries no digit.
pub const PIVOT_FLOOR: f64 = 1e-14;

/// Largest element growth `max |u_ij| / max |a_ij|` (Wilkinson's growth factor, sizes as the
/// largest of `|re|`, `|im|`) that [`ComplexProfile::lu`] accepts: the factors' backward error is
/// of order `n eps` times the growth (Wilkinson; Golub & Van Loan, Sec. 3.3), so at 1e8 it is
/// still some 1e-8 of the matrix per unknown, below the iteration's residual test
/// ([`crate::flutter::RESIDUAL_TOLERANCE`]); beyond it a small pivot (a leading block near
/// singular at the shift) leaves factors that would need interchanges.
pub const GROWTH_LIMIT: f64 = 1e8;

/// Why a [`ComplexProfile`] has no LU factors without interchanges.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ProfileLuFailure {
    /// The pivot of `row` is zero to working precision (`size` against the row's `scale`, both
    /// the largest of `|re|`, `|im|`): the
    /// matrix, or its leading block of that order, is singular; without interchanges the two
    /// cannot be told apart.
    ZeroPivot {
        /// The pivot row (0-based).
        row: usize,
        /// `|u_ii|`.
        size: f64,
        /// The largest `|a_ij|`, `|a_ji|` of that row and column.
        scale: f64,
    },
    /// Row `row`'s elimination grew an entry of `U` to `growth` times the matrix's largest
    /// entry, beyond [`GROWTH_LIMIT`]: a small, not zero, pivot above it; the factors would need
    /// interchanges.
    Growth {
        /// The row (0-based) at which the growth passed the limit.
        row: usize,
        /// `max |u_ij| / max |a_ij|` so far.
        growth: f64,
    },
    /// The pivot of `row` is not finite: the matrix held a NaN or an infinity.
    NonFinite {
        /// The pivot row (0-based).
        row: usize,
    },
}

impl std::fmt::Display for ProfileLuFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ProfileLuFailure::ZeroPivot { row, size, scale } => {
                write!(f, "pivot {size:e} of row {row} is zero to working precision (row scale {scale:e})")
            }
            ProfileLuFailure::Growth { row, growth } => {
                write!(f, "element growth {growth:e} at row {row} (limit {GROWTH_LIMIT:e}): a small pivot above it, the factors need interchanges")
            }
            ProfileLuFailure::NonFinite { row } => write!(f, "non-finite pivot in row {row}"),
        }
    }
}

impl From<ProfileLuFailure> for Error {
    fn from(failure: ProfileLuFailure) -> Error {
        Error::numerical("profile LU", failure.to_string())
    }
}

impl ComplexProfile {
    /// Zero matrix on the envelope `first` (`first[i] <= i`).
    pub fn zeros(first: Vec<usize>) -> ComplexProfile {
        let mut start = Vec::with_capacity(first.len() + 1);
        let mut total = 0;
        for (i, &f) in first.iter().enumerate() {
            start.push(total);
            total += i - f + 1;
        }
        start.push(total);
        let zero = Complex::new(0.0, 0.0);
        ComplexProfile { first, start, lower: vec![zero; total], upper: vec![zero; total] }
    }

    /// The envelope of `a` widened so that row `i` reaches column `reach_first[i]` (for the rows
    /// given): the union of a structure's envelope and a load's pattern.
    pub fn envelope(a: &SymmetricProfile, wider: impl IntoIterator<Item = (usize, usize)>) -> Vec<usize> {
        let mut first = a.first.clone();
        for (i, j) in wider {
            let (i, j) = if i >= j { (i, j) } else { (j, i) };
            if i < first.len() {
                first[i] = first[i].min(j);
            }
        }
        first
    }

    /// Order n.
    pub fn order(&self) -> usize {
        self.first.len()
    }

    /// Stored complex entries (both triangles, diagonal once).
    pub fn stored(&self) -> usize {
        2 * self.lower.len() - self.order()
    }

    /// Slot of `(i, j)` and whether it is in the lower triangle (`i > j`), `None` outside.
    fn slot(&self, i: usize, j: usize) -> Option<(usize, bool)> {
        let (r, c) = if i >= j { (i, j) } else { (j, i) };
        (r < self.order() && c >= self.first[r]).then(|| (self.start[r] + c - self.first[r], i > j))
    }

    /// Entry `A[i][j]` (zero outside the envelope).
    pub fn get(&self, i: usize, j: usize) -> Complex<f64> {
        self.slot(i, j).map_or(Complex::new(0.0, 0.0), |(s, low)| if low { self.lower[s] } else { self.upper[s] })
    }

    /// `A[i][j] += value` (only that entry). Entries outside the envelope are an error.
    pub fn add(&mut self, i: usize, j: usize, value: Complex<f64>) -> Result<()> {
        let (s, low) = self.slot(i, j).ok_or_else(|| {
            Error::numerical("profile assembly", format!("entry ({i}, {j}) outside the envelope of order {}", self.order()))
        })?;
        if low {
            self.lower[s] += value;
        } else {
            self.upper[s] += value;
        }
        Ok(())
    }

    /// `A += sum c S` for symmetric profiles `S` whose envelope lies within this one (the
    /// quadratic `(lambda^2 + a lambda) M + (b lambda + 1) K`).
    pub fn add_symmetric(&mut self, terms: &[(Complex<f64>, &SymmetricProfile)]) -> Result<()> {
        for &(c, s) in terms {
            if s.order() != self.order() || s.first.iter().zip(&self.first).any(|(a, b)| a < b) {
                return Err(Error::numerical("profile assembly", "a symmetric profile outside the complex envelope"));
            }
            for i in 0..self.order() {
                let offset = self.start[i] + s.first[i] - self.first[i];
                let row = s.row(i);
                for (k, &a) in row.iter().enumerate() {
                    let v = c * a;
                    self.upper[offset + k] += v;
                    if k + 1 < row.len() {
                        self.lower[offset + k] += v;
                    }
                }
            }
        }
        Ok(())
    }

    /// `A x`.
    pub fn mul_vector(&self, x: &DVector<Complex<f64>>) -> DVector<Complex<f64>> {
        let n = self.order();
        let mut y = DVector::from_element(n, Complex::new(0.0, 0.0));
        for i in 0..n {
            let (f, s) = (self.first[i], self.start[i]);
            let (low, up) = (&self.lower[s..s + i - f], &self.upper[s..s + i - f + 1]);
            let mut acc = up[i - f] * x[i];
            for (k, (&l, &u)) in low.iter().zip(&up[..i - f]).enumerate() {
                acc += l * x[f + k];
                y[f + k] += u * x[i];
            }
            y[i] += acc;
        }
        y
    }

    /// LU factors without interchanges (type docs), or why there are none.
    pub fn lu(mut self) -> std::result::Result<ComplexProfileLu, ProfileLuFailure> {
        let n = self.order();
        let dot = complex_dot;
        let size = |c: &Complex<f64>| c.re.abs().max(c.im.abs());
        let largest = self.lower.iter().chain(&self.upper).fold(0.0f64, |m, c| m.max(size(c)));
        let mut grown = 0.0f64;
        for i in 0..n {
            let (fi, si) = (self.first[i], self.start[i]);
            // The largest |re| or |im| (within a factor sqrt 2 of the modulus, without a hypot).
            let scale = self.lower[si..si + i - fi].iter().chain(&self.upper[si..si + i - fi + 1]).fold(0.0f64, |m, c| m.max(size(c)));
            for j in fi..i {
                let (fj, sj) = (self.first[j], self.start[j]);
                let lo = fi.max(fj);
                // U[j][i] = A[j][i] - sum_k L[j][k] U[k][i], k in lo..j.
                let u = dot(&self.lower[sj + lo - fj..sj + j - fj], &self.upper[si + lo - fi..si + j - fi]);
                self.upper[si + j - fi] -= u;
                grown = grown.max(size(&self.upper[si + j - fi]));
                // L[i][j] = (A[i][j] - sum_k L[i][k] U[k][j]) / U[j][j].
                let l = dot(&self.lower[si + lo - fi..si + j - fi], &self.upper[sj + lo - fj..sj + j - fj]);
                self.lower[si + j - fi] = (self.lower[si + j - fi] - l) / self.upper[sj + j - fj];
            }
            let d = dot(&self.lower[si..si + i - fi], &self.upper[si..si + i - fi]);
            let pivot = self.upper[si + i - fi] - d;
            if !(pivot.re.is_finite() && pivot.im.is_finite()) {
                return Err(ProfileLuFailure::NonFinite { row: i });
            }
            if !(size(&pivot) > PIVOT_FLOOR * scale) {
                return Err(ProfileLuFailure::ZeroPivot { row: i, size: size(&pivot), scale });
            }
            self.upper[si + i - fi] = pivot;
            grown = grown.max(size(&pivot));
            if !(grown <= GROWTH_LIMIT * largest) {
                return Err(ProfileLuFailure::Growth { row: i, growth: grown / largest });
            }
        }
        Ok(ComplexProfileLu { factor: self })
    }
}

/// `sum_k a_k b_k` of two complex slices, with the real products summed in four independent
/// accumulators (two interleaved halves of each of `re re`, `im im`, `re im`, `im re`), so that
/// the long rows of a bridge's border do not wait on one chain of additions. The order of the sum
/// differs from a plain fold only by rounding.
fn complex_dot(a: &[Complex<f64>], b: &[Complex<f64>]) -> Complex<f64> {
    let mut acc = [0.0f64; 8];
    let (pairs_a, rest_a) = a.split_at(a.len() - a.len() % 2);
    let (pairs_b, rest_b) = b[..a.len()].split_at(pairs_a.len());
    for (x, y) in pairs_a.chunks_exact(2).zip(pairs_b.chunks_exact(2)) {
        acc[0] += x[0].re * y[0].re;
        acc[1] += x[0].im * y[0].im;
        acc[2] += x[0].re * y[0].im;
        acc[3] += x[0].im * y[0].re;
        acc[4] += x[1].re * y[1].re;
        acc[5] += x[1].im * y[1].im;
        acc[6] += x[1].re * y[1].im;
        acc[7] += x[1].im * y[1].re;
    }
    for (x, y) in rest_a.iter().zip(rest_b) {
        acc[0] += x.re * y.re;
        acc[1] += x.im * y.im;
        acc[2] += x.re * y.im;
        acc[3] += x.im * y.re;
    }
    Complex::new((acc[0] + acc[4]) - (acc[1] + acc[5]), (acc[2] + acc[6]) + (acc[3] + acc[7]))
}

/// The factors `L` (unit lower, by rows) and `U` (by columns) of [`ComplexProfile::lu`].
#[derive(Clone, Debug)]
pub struct ComplexProfileLu {
    factor: ComplexProfile,
}

impl ComplexProfileLu {
    /// Solve `A x = b` (`L y = b`, then `U x = y`); `None` on a wrong length or a non-finite result.
    pub fn solve(&self, b: &DVector<Complex<f64>>) -> Option<DVector<Complex<f64>>> {
        let a = &self.factor;
        let n = a.order();
        if b.len() != n {
            return None;
        }
        let mut x = b.clone();
        let v = x.as_mut_slice();
        for i in 0..n {
            let (f, s) = (a.first[i], a.start[i]);
            let sum = a.lower[s..s + i - f].iter().zip(&v[f..i]).fold(Complex::new(0.0, 0.0), |acc, (&l, &y)| acc + l * y);
            v[i] -= sum;
        }
        for i in (0..n).rev() {
            let (f, s) = (a.first[i], a.start[i]);
            let col = &a.upper[s..s + i - f + 1];
            v[i] /= col[i - f];
            let xi = v[i];
            for (t, &u) in v[f..i].iter_mut().zip(&col[..i - f]) {
                *t -= u * xi;
            }
        }
        x.iter().all(|c| c.re.is_finite() && c.im.is_finite()).then_some(x)
    }

    /// Solve `A^H x = b` (`U^H y = b`, then `L^H x = y`); `None` on a wrong length or a
    /// non-finite result.
    pub fn solve_adjoint(&self, b: &DVector<Complex<f64>>) -> Option<DVector<Complex<f64>>> {
        let a = &self.factor;
        let n = a.order();
        if b.len() != n {
            return None;
        }
        let mut x = b.clone();
        let v = x.as_mut_slice();
        for i in 0..n {
            let (f, s) = (a.first[i], a.start[i]);
            let col = &a.upper[s..s + i - f + 1];
            let sum = col[..i - f].iter().zip(&v[f..i]).fold(Complex::new(0.0, 0.0), |acc, (&u, &y)| acc + u.conj() * y);
            v[i] = (v[i] - sum) / col[i - f].conj();
        }
        for i in (0..n).rev() {
            let (f, s) = (a.first[i], a.start[i]);
            let xi = v[i];
            for (t, &l) in v[f..i].iter_mut().zip(&a.lower[s..s + i - f]) {
                *t -= l.conj() * xi;
            }
        }
        x.iter().all(|c| c.re.is_finite() && c.im.is_finite()).then_some(x)
    }
}

impl SymmetricProfile {
    /// `(A x, B x)` for a complex `x` and a matrix `B` of the same envelope, in one pass over both
    /// (`None` for another envelope): the mass and stiffness products of a full-mode step.
    pub fn mul_complex_pair(&self, other: &SymmetricProfile, x: &DVector<Complex<f64>>) -> Option<(DVector<Complex<f64>>, DVector<Complex<f64>>)> {
        if self.first != other.first {
            return None;
        }
        let n = self.order();
        let zero = Complex::new(0.0, 0.0);
        let (mut ya, mut yb) = (DVector::from_element(n, zero), DVector::from_element(n, zero));
        let (xs, ysa, ysb) = (x.as_slice(), ya.as_mut_slice(), yb.as_mut_slice());
        for i in 0..n {
            let f = self.first[i];
            let (ra, rb) = (self.row(i), other.row(i));
            let xi = xs[i];
            let (mut acc_a, mut acc_b) = (zero, zero);
            for k in 0..i - f {
                let (a, b, xj) = (ra[k], rb[k], xs[f + k]);
                acc_a += xj * a;
                acc_b += xj * b;
                ysa[f + k] += xi * a;
                ysb[f + k] += xi * b;
            }
            ysa[i] += acc_a + xi * ra[i - f];
            ysb[i] += acc_b + xi * rb[i - f];
        }
        Some((ya, yb))
    }

    /// `A x` for a complex `x` (real and imaginary parts apart).
    pub fn mul_complex(&self, x: &DVector<Complex<f64>>) -> DVector<Complex<f64>> {
        let (re, im) = (self.mul_vector(&x.map(|c| c.re)), self.mul_vector(&x.map(|c| c.im)));
        re.zip_map(&im, Complex::new)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Round-off of a well-conditioned solve of order 30.
    const TOL: f64 = 1e-12;

    /// A band of half-width 2 plus two border rows coupled to every unknown: the pattern of a
    /// deck with tower unknowns numbered last.
    fn bordered(n: usize) -> (SymmetricProfile, DMatrix<f64>) {
        let mut dense = DMatrix::zeros(n, n);
        for i in 0..n {
            dense[(i, i)] = 6.0 + 0.1 * i as f64;
            for j in i.saturating_sub(2)..i {
                dense[(i, j)] = 1.0 / (1.0 + (i - j) as f64 + 0.2 * j as f64);
            }
            if i >= n - 2 {
                for j in 0..i {
                    dense[(i, j)] = 0.3 / (1.0 + j as f64);
                }
            }
        }
        let pattern: Vec<(usize, usize)> =
            (0..n).flat_map(|i| (0..=i).map(move |j| (i, j))).filter(|&(i, j)| dense[(i, j)] != 0.0).collect();
        let mut a = SymmetricProfile::with_entries(n, pattern.iter().copied());
        for &(i, j) in &pattern {
            a.add(i, j, dense[(i, j)]).unwrap();
        }
        let full = DMatrix::from_fn(n, n, |i, j| if i >= j { dense[(i, j)] } else { dense[(j, i)] });
        (a, full)
    }

    #[test]
    fn band_plus_border_solve_and_multiply_match_dense() {
        let (a, dense) = bordered(30);
        // Band rows hold 3 entries, the two border rows all of theirs: 27 * 3 + ... (first rows shorter).
        assert_eq!(a.widest_row(), 29);
        assert!(a.stored() < 30 * 31 / 2 / 2);
        let b = DVector::from_fn(30, |i, _| (i as f64).cos() + 2.0);
        assert!((a.mul_vector(&b) - &dense * &b).norm() < TOL * b.norm());
        let x = a.cholesky().unwrap().solve(&b);
        assert!((&dense * &x - &b).norm() < TOL * b.norm());
        let twice = a.add_scaled(1.0, &a).unwrap();
        assert!((twice.mul_vector(&b) - &dense * &b * 2.0).norm() < TOL * b.norm());
    }

    #[test]
    fn outside_envelope_and_indefinite_are_errors() {
        let mut a = SymmetricProfile::with_entries(4, [(1, 0), (3, 2)]);
        assert!(a.add(3, 0, 1.0).is_err());
        assert!(a.add(0, 1, 1.0).is_ok());
        a.add(0, 0, -1.0).unwrap();
        assert!(a.cholesky().is_err());
        let other = SymmetricProfile::with_entries(4, [(3, 0)]);
        assert!(a.add_scaled(1.0, &other).is_none());
    }

    /// A complex non-symmetric matrix on the bordered pattern of [`bordered`]: its LU solves
    /// `A x = b` and `A^H x = b` as the dense LU does, to round-off, and its product matches.
    #[test]
    fn complex_profile_lu_solves_like_dense() {
        let n = 30;
        let (pattern, _) = bordered(n);
        let mut a = ComplexProfile::zeros(pattern.first.clone());
        let mut dense = DMatrix::from_element(n, n, Complex::new(0.0, 0.0));
        for i in 0..n {
            for j in pattern.first[i]..=i {
                let v = pattern.get(i, j);
                if v == 0.0 {
                    continue;
                }
                // Unsymmetric values on the symmetric pattern: a^T != a, a^H != a.
                let (lij, uji) = (Complex::new(v, 0.3 * v), Complex::new(0.7 * v, -0.2 * v));
                a.add(i, j, lij).unwrap();
                dense[(i, j)] += lij;
                if i != j {
                    a.add(j, i, uji).unwrap();
                    dense[(j, i)] += uji;
                }
            }
        }
        let b = DVector::from_fn(n, |i, _| Complex::new((i as f64).cos() + 2.0, (i as f64 * 0.7).sin()));
        assert!((a.mul_vector(&b) - &dense * &b).norm() < TOL * b.norm() * dense.norm());
        let lu = a.clone().lu().unwrap();
        let x = lu.solve(&b).unwrap();
        assert!((&dense * &x - &b).norm() < TOL * b.norm());
        let y = lu.solve_adjoint(&b).unwrap();
        assert!((dense.adjoint() * &y - &b).norm() < TOL * b.norm());
        // The one-pass pair of real products on a complex vector, as two separate products.
        let twice = pattern.add_scaled(1.0, &pattern).unwrap();
        let (pa, pb) = pattern.mul_complex_pair(&twice, &b).unwrap();
        assert!((&pa - pattern.mul_complex(&b)).norm() < TOL * pa.norm() && (&pb - &pa * Complex::new(2.0, 0.0)).norm() < TOL * pb.norm());
        assert!(pattern.mul_complex_pair(&SymmetricProfile::with_entries(n, []), &b).is_none());
        // Memory: twice the real envelope (less the diagonal), far below n^2.
        assert_eq!(a.stored(), 2 * pattern.stored() - n);
    }

    /// A zero pivot (a matrix that needs an interchange, [[0, 1], [1, 0]]) and a NaN are error
    /// values naming the row, never a division.
    #[test]
    fn complex_profile_zero_and_nonfinite_pivots_are_errors() {
        let mut a = ComplexProfile::zeros(vec![0, 0]);
        a.add(0, 1, Complex::new(1.0, 0.0)).unwrap();
        a.add(1, 0, Complex::new(1.0, 0.0)).unwrap();
        assert!(matches!(a.lu(), Err(ProfileLuFailure::ZeroPivot { row: 0, .. })));
        let mut b = ComplexProfile::zeros(vec![0, 0]);
        b.add(0, 0, Complex::new(1.0, 0.0)).unwrap();
        b.add(1, 1, Complex::new(f64::NAN, 0.0)).unwrap();
        assert!(matches!(b.lu(), Err(ProfileLuFailure::NonFinite { row: 1 })));
        assert!(ComplexProfile::zeros(vec![0, 1]).add(1, 0, Complex::new(1.0, 0.0)).is_err());
    }

    /// A leading pivot 1e-10 (not zero to working precision, above PIVOT_FLOOR) that needs an
    /// interchange: `[[1e-10, 1, 0], [1, 1, 1], [0, 1, 1]]` eliminated in order gives
    /// `u_11 = 1 - 1e10`, a growth of 1e10 beyond GROWTH_LIMIT, reported as such (before the
    /// check the factors were accepted); the same matrix with a leading 1 factors.
    #[test]
    fn complex_profile_growth_is_an_error() {
        let build = |lead: f64| {
            let mut a = ComplexProfile::zeros(vec![0, 0, 1]);
            a.add(0, 0, Complex::new(lead, 0.0)).unwrap();
            for (i, j) in [(0, 1), (1, 0), (1, 1), (1, 2), (2, 1), (2, 2)] {
                a.add(i, j, Complex::new(1.0, 0.0)).unwrap();
            }
            a
        };
        let message = build(1e-10).lu().err().map(|e| e.to_string()).unwrap_or_default();
        assert!(message.contains("element growth"), "{message:?}");
        assert!(build(2.0).lu().is_ok());
    }
}
