//! Free vibration: the generalised symmetric eigenproblem `K x = omega^2 M x` (paper Sec. 4.5).
//!
//! Two solvers give the lowest modes, mass normalised (`x^T M x = 1`):
//!
//! - [`Solver::Dense`]: `M = L L^T`, the standard problem `L^-1 K L^-T y = omega^2 y`
//!   (symmetric QR), `x = L^-T y`. For small models and as a cross-check.
//! - [`Solver::ShiftInvert`]: block Lanczos on `(K + tau M)^-1 M` ([`crate::linalg::lanczos`])
//!   with the banded Cholesky factor of `K + tau M` ([`crate::linalg::banded`]); cost `~ n kd^2`,
//!   no dense eigen-solve of all unknowns.
//!
//! Rigid-body motions the supports allow ([`DeckModel::rigid_body_modes`]) are reported first as
//! 0 Hz modes of kind [`ModeKind::Rigid`]; the iterative solver deflates them exactly.
//!
//! Classification samples `(u, v, w)` on a grid symmetric in `x` about mid-width and in `y` about
//! mid-span: the share of `sum w_s^2` (w symmetric across the width) makes heave, of `sum w_a^2`
//! (antisymmetric: the section rotates) torsion, `sum u^2` lateral and `sum v^2` longitudinal
//! motion, the largest share the kind (the consistent mass weights u, v and w alike). The mirror
//! image about mid-span, `(u, -v, w)(L - y)`, decides symmetric or antisymmetric.

use std::collections::HashMap;

use nalgebra::{DMatrix, DVector};
use serde::Serialize;

use super::assembly::DeckModel;
use crate::linalg::banded::{BandCholesky, SymmetricBand};
use crate::linalg::eigen::dense_generalised;
use crate::linalg::lanczos;
use crate::{Error, Result};

/// Models with at most this many unknowns are solved densely by [`natural_modes`].
pub const DENSE_LIMIT: usize = 400;
/// `|correlation with the mid-span mirror image|` above which a mode is called (anti)symmetric.
const SYMMETRY: f64 = 0.9;

/// Kind of a mode shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ModeKind {
    /// Vertical bending, w dominant with the section not rotating.
    Heave,
    /// Rotation of the section about the span axis.
    Torsion,
    /// Lateral (u) bending.
    Lateral,
    /// Longitudinal (v) motion.
    Longitudinal,
    /// Distortion of a cross-section: its plates bend across it, the section does not keep its
    /// shape (a box without diaphragms).
    Distortion,
    /// A rigid-body mode (0 Hz).
    Rigid,
    /// A mode of a bridge whose kinetic energy lies mostly in its towers.
    Tower,
}

/// One natural mode.
#[derive(Clone, Debug, Serialize)]
pub struct Mode {
    /// Number from 1, lowest first.
    pub number: usize,
    /// Natural frequency f [Hz]
    pub frequency_hz: f64,
    /// Angular frequency omega [rad/s]
    pub angular_frequency: f64,
    /// Name as in the paper's Table 1, e.g. `symmetric heave 1`, `torsion 2`, `rigid`.
    pub shape: String,
    /// Heave, torsion, lateral, longitudinal or rigid.
    pub kind: ModeKind,
    /// Symmetric (`Some(true)`) or antisymmetric (`Some(false)`) about mid-span; `None` if neither.
    pub symmetric: Option<bool>,
    /// Mass-normalised reduced vector (x^T M x = 1).
    #[serde(skip)]
    pub vector: DVector<f64>,
}

/// Eigen-solver of [`natural_modes_with`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Solver {
    /// Dense Cholesky of M and symmetric QR of all unknowns.
    Dense,
    /// Banded shift-invert block Lanczos for the lowest modes only.
    ShiftInvert,
}

/// The lowest `count` natural modes of the deck, mass normalised, lowest first.
pub fn natural_modes(model: &DeckModel, count: usize) -> Result<Vec<Mode>> {
    let solver = if model.unknowns() <= DENSE_LIMIT { Solver::Dense } else { Solver::ShiftInvert };
    natural_modes_with(model, count, solver)
}

/// As [`natural_modes`] with the solver chosen.
pub fn natural_modes_with(model: &DeckModel, count: usize, solver: Solver) -> Result<Vec<Mode>> {
    let n = model.unknowns();
    let count = count.min(n);
    if count == 0 {
        return Ok(Vec::new());
    }
    let rigid = mass_orthonormal(model, model.rigid_body_modes()?)?;
    let rigid_count = rigid.len().min(count);
    let pairs = match solver {
        Solver::Dense => dense(model, count)?,
        Solver::ShiftInvert => {
            let mut pairs: Vec<(f64, DVector<f64>)> = rigid.iter().take(count).map(|r| (0.0, r.clone())).collect();
            pairs.extend(shift_invert(model, &rigid, count - rigid_count)?);
            pairs
        }
    };
    let mut counters: HashMap<(ModeKind, Option<bool>), usize> = HashMap::new();
    let modes = pairs
        .into_iter()
        .enumerate()
        .map(|(i, (lambda, vector))| {
            let omega = if i < rigid_count { 0.0 } else { lambda.max(0.0).sqrt() };
            let (kind, symmetric) = if i < rigid_count { (ModeKind::Rigid, None) } else { classify(model, &vector)? };
            let shape = if kind == ModeKind::Rigid {
                "rigid".to_string()
            } else {
                let key = (kind, if kind == ModeKind::Torsion { None } else { symmetric });
                let order = counters.entry(key).or_insert(0);
                *order += 1;
                let prefix = match key.1 {
                    Some(true) => "symmetric ",
                    Some(false) => "antisymmetric ",
                    None => "",
                };
                format!("{prefix}{} {order}", kind_word(kind))
            };
            Ok(Mode {
                number: i + 1,
                frequency_hz: omega / (2.0 * std::f64::consts::PI),
                angular_frequency: omega,
                shape,
                kind,
                symmetric,
                vector,
            })
        })
        .collect::<Result<Vec<Mode>>>()?;
    Ok(modes)
}

/// The kind in words, as mode names use it (`heave`, `torsion`, ...).
pub fn kind_word(kind: ModeKind) -> &'static str {
    match kind {
        ModeKind::Heave => "heave",
        ModeKind::Torsion => "torsion",
        ModeKind::Lateral => "lateral",
        ModeKind::Longitudinal => "longitudinal",
        ModeKind::Distortion => "distortion",
        ModeKind::Rigid => "rigid",
        ModeKind::Tower => "tower",
    }
}

/// A mode shape along the deck at mid-width (a cross-section: at its reference node), for plotting.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ModeShape {
    /// Positions along the span y [m]
    pub y: Vec<f64>,
    /// Vertical displacement w (up) [m]
    pub w: Vec<f64>,
    /// Lateral displacement u (downwind, +x) [m]
    pub u: Vec<f64>,
    /// Section rotation alpha = -theta, nose-up with the wind towards +x [rad]
    pub rotation: Vec<f64>,
}

/// Sample the reduced vector `vector` at `samples` equally spaced points (at least 2) from 0 to L
/// on the middle of the width, `x = B/2` (a cross-section: along its reference node).
pub fn mode_shape(model: &DeckModel, vector: &DVector<f64>, samples: usize) -> ModeShape {
    let samples = samples.max(2);
    let length = model.length();
    let reference = model.layout.reference_node();
    let mut shape = ModeShape { y: Vec::new(), w: Vec::new(), u: Vec::new(), rotation: Vec::new() };
    for k in 0..samples {
        let y = length * k as f64 / (samples - 1) as f64;
        let [u, _, w, theta] = if model.layout.flat {
            model.displacement_at(vector, model.mid_width(), y)
        } else {
            model.displacement(vector, reference, y)
        };
        shape.y.push(y);
        shape.w.push(w);
        shape.u.push(u);
        shape.rotation.push(-theta);
    }
    shape
}

/// Kind and mid-span symmetry of an elastic mode of the deck, from its reduced vector (module
/// documentation); an error when a cross-section's rigid fit cannot be formed
/// ([`classify_section`]).
pub fn classify(model: &DeckModel, vector: &DVector<f64>) -> Result<(ModeKind, Option<bool>)> {
    if !model.layout.flat {
        return classify_section(model, vector);
    }
    const ACROSS: usize = 9;
    let along = (4 * model.basis.sections() + 1).max(41);
    let (length, width) = (model.length(), model.deck.width);
    let grid: Vec<Vec<[f64; 4]>> = (0..along)
        .map(|k| {
            let y = length * k as f64 / (along - 1) as f64;
            (0..ACROSS).map(|i| model.displacement_at(vector, width * i as f64 / (ACROSS - 1) as f64, y)).collect()
        })
        .collect();
    let (mut heave, mut torsion, mut lateral, mut longitudinal, mut mirror) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (k, row) in grid.iter().enumerate() {
        let reflected = &grid[along - 1 - k];
        for (i, d) in row.iter().enumerate() {
            let across = row[ACROSS - 1 - i];
            heave += (0.5 * (d[2] + across[2])).powi(2);
            torsion += (0.5 * (d[2] - across[2])).powi(2);
            lateral += d[0] * d[0];
            longitudinal += d[1] * d[1];
            let r = reflected[i];
            mirror += d[0] * r[0] - d[1] * r[1] + d[2] * r[2];
        }
    }
    let total = heave + torsion + lateral + longitudinal;
    Ok(verdict(
        &[(heave, ModeKind::Heave), (torsion, ModeKind::Torsion), (lateral, ModeKind::Lateral), (longitudinal, ModeKind::Longitudinal)],
        mirror,
        total,
    ))
}

/// The verdict of a classification: the kind with the largest share of the motion (the first
/// on a tie), and the symmetry by the correlation `mirror / total` of the motion with its mirror
/// image about mid-length (symmetric above [`SYMMETRY`], antisymmetric below `-SYMMETRY`, else
/// neither).
fn verdict(shares: &[(f64, ModeKind)], mirror: f64, total: f64) -> (ModeKind, Option<bool>) {
    let kind = shares.iter().fold(shares[0], |best, &s| if s.0 > best.0 { s } else { best }).1;
    let correlation = if total > 0.0 { mirror / total } else { 0.0 };
    let symmetric = if correlation > SYMMETRY {
        Some(true)
    } else if correlation < -SYMMETRY {
        Some(false)
    } else {
        None
    };
    (kind, symmetric)
}

/// Kind and symmetry of an elastic mode of a cross-section: at each of a row of points along the
/// deck, the in-plane motion of the nodal lines (weighted by their share of the section's wall
/// length) is fitted by the rigid motion of the section about its shear centre,
/// `(u, w) = (u_0 - (z - z_s) theta_0, w_0 + (x - x_s) theta_0)`; `w_0^2` counts as heave, `u_0^2`
/// as lateral, `theta_0^2 r^2` as torsion, what the fit leaves as distortion and `v^2` as
/// longitudinal motion, each summed over the wall length. Symmetry about the middle of the deck
/// as for the flat plate.
fn classify_section(model: &DeckModel, vector: &DVector<f64>) -> Result<(ModeKind, Option<bool>)> {
    let layout = &model.layout;
    let lines = layout.lines.len();
    let mut weight = vec![0.0; lines];
    for s in &layout.strips {
        weight[s.from] += 0.5 * s.width;
        weight[s.to] += 0.5 * s.width;
    }
    let centre = model.properties()?.shear_centre;
    let along = (4 * model.basis.sections() + 1).max(41);
    let length = model.length();
    let grid: Vec<Vec<[f64; 4]>> = (0..along)
        .map(|k| {
            let y = length * k as f64 / (along - 1) as f64;
            (0..lines).map(|l| model.displacement(vector, l, y)).collect()
        })
        .collect();
    // Normal equations of the rigid fit (the same at every point).
    let mut normal = nalgebra::Matrix3::<f64>::zeros();
    for (l, p) in layout.lines.iter().enumerate() {
        let (dx, dz) = (p[0] - centre[0], p[1] - centre[1]);
        // Rows of (u, w) in (u_0, w_0, theta_0): (1, 0, -dz) and (0, 1, dx).
        let ru = nalgebra::Vector3::new(1.0, 0.0, -dz);
        let rw = nalgebra::Vector3::new(0.0, 1.0, dx);
        normal += (ru * ru.transpose() + rw * rw.transpose()) * weight[l];
    }
    // Singular only when every nodal line is at the shear centre (one point): not a section the
    // geometry's checks accept, an error all the same.
    let inverse = normal.try_inverse().filter(|m| m.iter().all(|v| v.is_finite())).ok_or_else(|| {
        Error::numerical(
            "mode classification",
            format!("the rigid fit of the cross-section is singular: its {lines} nodal lines do not fix a rotation about the shear centre"),
        )
    })?;
    let (mut heave, mut torsion, mut lateral, mut longitudinal, mut distortion, mut mirror) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    let total_weight: f64 = weight.iter().sum();
    let polar: f64 = layout
        .lines
        .iter()
        .zip(&weight)
        .map(|(p, w)| w * ((p[0] - centre[0]).powi(2) + (p[1] - centre[1]).powi(2)))
        .sum();
    for (k, row) in grid.iter().enumerate() {
        let reflected = &grid[along - 1 - k];
        let mut rhs = nalgebra::Vector3::<f64>::zeros();
        for (l, d) in row.iter().enumerate() {
            let p = layout.lines[l];
            let (dx, dz) = (p[0] - centre[0], p[1] - centre[1]);
            rhs += (nalgebra::Vector3::new(1.0, 0.0, -dz) * d[0] + nalgebra::Vector3::new(0.0, 1.0, dx) * d[2]) * weight[l];
        }
        let fit = inverse * rhs;
        heave += fit[1] * fit[1] * total_weight;
        lateral += fit[0] * fit[0] * total_weight;
        torsion += fit[2] * fit[2] * polar;
        for (l, d) in row.iter().enumerate() {
            let p = layout.lines[l];
            let (dx, dz) = (p[0] - centre[0], p[1] - centre[1]);
            let (ru, rw) = (d[0] - (fit[0] - dz * fit[2]), d[2] - (fit[1] + dx * fit[2]));
            distortion += weight[l] * (ru * ru + rw * rw);
            longitudinal += weight[l] * d[1] * d[1];
            let r = reflected[l];
            mirror += weight[l] * (d[0] * r[0] - d[1] * r[1] + d[2] * r[2]);
        }
    }
    let total: f64 = (0..along).map(|k| grid[k].iter().zip(&weight).map(|(d, w)| w * (d[0] * d[0] + d[1] * d[1] + d[2] * d[2])).sum::<f64>()).sum();
    let shares = [
        (heave, ModeKind::Heave),
        (torsion, ModeKind::Torsion),
        (lateral, ModeKind::Lateral),
        (longitudinal, ModeKind::Longitudinal),
        (distortion, ModeKind::Distortion),
    ];
    Ok(verdict(&shares, mirror, total))
}

/// The columns of `modes` made M-orthonormal on the deck's mass ([`mass_orthonormal_by`]).
pub fn mass_orthonormal(model: &DeckModel, modes: DMatrix<f64>) -> Result<Vec<DVector<f64>>> {
    mass_orthonormal_by(&|x| model.mass_band.mul_vector(x), modes)
}

/// The columns of `modes` made M-orthonormal (`R L^-T` with `R^T M R = L L^T`), M given by its
/// product `mass`; an error when they are linearly dependent.
pub fn mass_orthonormal_by(mass: &dyn Fn(&DVector<f64>) -> DVector<f64>, modes: DMatrix<f64>) -> Result<Vec<DVector<f64>>> {
    if modes.ncols() == 0 {
        return Ok(Vec::new());
    }
    let mr = DMatrix::from_columns(&modes.column_iter().map(|c| mass(&c.into_owned())).collect::<Vec<_>>());
    let gram = modes.transpose() * mr;
    let chol =
        gram.cholesky().ok_or_else(|| Error::numerical("modal analysis", "rigid-body modes are linearly dependent"))?;
    let orth = chol
        .l()
        .solve_lower_triangular(&modes.transpose())
        .ok_or_else(|| Error::numerical("modal analysis", "rigid-body modes are linearly dependent"))?
        .transpose();
    Ok(orth.column_iter().map(|c| c.into_owned()).collect())
}

/// Lowest `count` eigenpairs `(omega^2, x)` of the deck by the dense method.
fn dense(model: &DeckModel, count: usize) -> Result<Vec<(f64, DVector<f64>)>> {
    dense_generalised(&model.stiffness_dense(), &model.mass_dense(), count, "modal analysis")
}


/// The deck's banded `M` and the Cholesky factor of `K + tau M`, for [`lanczos::lowest`].
struct BandedPencil<'a> {
    mass: &'a SymmetricBand,
    factor: BandCholesky,
    tau: f64,
}

impl lanczos::ShiftInvert for BandedPencil<'_> {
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

/// Lowest `count` elastic eigenpairs by shift-invert block Lanczos ([`lanczos::lowest`]),
/// M-orthogonal to `rigid` (M-orthonormal columns).
fn shift_invert(model: &DeckModel, rigid: &[DVector<f64>], count: usize) -> Result<lanczos::Pairs> {
    let (m, k) = (&model.mass_band, &model.stiffness_band);
    let n = model.unknowns();
    if count.min(n - rigid.len()) == 0 {
        return Ok(Vec::new());
    }
    let tau = lanczos::shift((0..n).map(|i| (k.get(i, i), m.get(i, i))), "modal analysis")?;
    let pencil = BandedPencil { mass: m, factor: k.add_scaled(tau, m).cholesky()?, tau };
    lanczos::lowest(&pencil, rigid, count, "modal analysis (Lanczos)")
}
