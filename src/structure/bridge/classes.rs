//! Natural modes of the whole bridge and their classes as the paper names them (Table 5: tower,
//! lateral bending of the deck, symmetric / antisymmetric heave, symmetric / antisymmetric
//! torsion).
//!
//! The modes are the lowest eigenpairs of `K x = omega^2 M x` on all the bridge's unknowns by the
//! shift-invert Lanczos kernel ([`crate::linalg::lanczos`]) with the profile Cholesky factor of
//! `K + tau M`; no dense matrix of the bridge is formed.
//!
//! Rigid-body modes: the legs are clamped at their bases, so a rigid motion of the bridge is a
//! rigid motion `r` of the deck its supports allow ([`DeckModel::rigid_body_modes`]) with the
//! legs' free unknowns at rest, and no bearing or stay strained: `r^T K r = 0`. Those
//! combinations (the null space of `R^T K R` on the deck's rigid motions `R`) are reported first
//! as 0 Hz modes of kind [`ModeKind::Rigid`] and deflated from the iteration, as for the deck
//! alone (a deck that floats along the bridge on bearings free in v, with no stay to hold it).
//!
//! A mode's kinetic energy `x^T M x = 1` splits into the deck's share `sum_(i deck) x_i (M x)_i`
//! and the towers' (the rest, stays included through their anchors). A mode with more than
//! [`TOWER_SHARE`] of it in the towers is a tower mode; any other is named by its deck part as the
//! deck's modes are ([`crate::structure::modal::classify`]: heave, torsion, lateral or
//! longitudinal by the largest share of the deck's motion, symmetric or antisymmetric about
//! mid-length by the correlation with the mirror image), every kind with its symmetry, since
//! the paper distinguishes symmetric from antisymmetric torsion.

use std::collections::HashMap;

use nalgebra::{DMatrix, DVector};

use super::BridgeModel;
use crate::linalg::eigen::symmetric_eigen;
use crate::linalg::lanczos;
use crate::linalg::profile::ProfilePencil;
use crate::structure::assembly::DeckModel;
use crate::structure::modal::{classify, kind_word, mass_orthonormal_by, Mode, ModeKind};
use crate::Result;

/// A combination of the deck's rigid motions is a rigid motion of the bridge when its strain
/// energy `r^T K r` is below this fraction of `|r|^T |K| |r|`, the size of the terms that cancel
/// in it (round-off leaves ~1e-16 of that; a bearing or stay that holds the motion adds its
/// stiffness without cancellation). Measured against the terms, not the largest diagonal of `K`:
/// a short section of the deck (a tower 1e-4 m from its end) makes that diagonal 1e14 times
/// larger than what a bearing adds, without making `K r` any less exact.
const RIGID_ENERGY: f64 = 1e-10;

const STEP: &str = "modal analysis of the bridge";

/// The bridge's pencil with its solves kept M-orthogonal to the rigid-body modes `r`. Exactly,
/// `OP = (K + tau M)^-1 M` maps that complement to itself; in floating point `K r` is round-off
/// of the deck's stiffness, not 0, and the solve amplifies it by `1 / tau` (`tau` is a small
/// fraction of the smallest `K_ii / M_ii`, which a leg can make very small), so without this
/// projection the Ritz residuals keep a rigid component and the iteration runs to the whole space.
struct Deflated<'a> {
    pencil: ProfilePencil<'a>,
    rigid: &'a [DVector<f64>],
    rigid_mass: Vec<DVector<f64>>,
}

impl<'a> Deflated<'a> {
    fn new(pencil: ProfilePencil<'a>, rigid: &'a [DVector<f64>]) -> Self {
        let rigid_mass = rigid.iter().map(|r| lanczos::ShiftInvert::mass(&pencil, r)).collect();
        Deflated { pencil, rigid, rigid_mass }
    }
}

impl lanczos::ShiftInvert for Deflated<'_> {
    fn order(&self) -> usize {
        self.pencil.order()
    }
    fn mass(&self, x: &DVector<f64>) -> DVector<f64> {
        self.pencil.mass(x)
    }
    fn solve(&self, x: &DVector<f64>) -> DVector<f64> {
        let mut y = self.pencil.solve(x);
        for (r, mr) in self.rigid.iter().zip(&self.rigid_mass) {
            y.axpy(-mr.dot(&y), r, 1.0);
        }
        y
    }
    fn tau(&self) -> f64 {
        self.pencil.tau()
    }
}

/// Share of a mode's kinetic energy in the towers above which it is a tower mode.
pub const TOWER_SHARE: f64 = 0.5;

impl BridgeModel {
    /// Share of the kinetic energy of the bridge vector `x` in the towers and stays,
    /// `1 - x_d^T (M x)_d / x^T M x`.
    pub fn tower_share(&self, x: &DVector<f64>) -> f64 {
        let mx = self.mass.mul_vector(x);
        let total = x.dot(&mx);
        let n = self.deck_unknowns;
        let deck: f64 = x.rows(0, n).dot(&mx.rows(0, n));
        if total > 0.0 {
            1.0 - deck / total
        } else {
            0.0
        }
    }

    /// The lowest `count` natural modes of the bridge on `deck` (the deck it was built on), mass
    /// normalised, lowest first, classed.
    pub fn natural_modes(&self, deck: &DeckModel, count: usize) -> Result<Vec<Mode>> {
        let rigid = self.rigid_body_modes(deck)?;
        let rigid_count = rigid.len().min(count);
        let mut pairs: Vec<(f64, DVector<f64>)> = rigid.iter().take(count).map(|r| (0.0, r.clone())).collect();
        let pencil = Deflated::new(ProfilePencil::new(&self.stiffness, &self.mass, STEP)?, &rigid);
        pairs.extend(lanczos::lowest(&pencil, &rigid, count - rigid_count, STEP)?);
        let mut counters: HashMap<(ModeKind, Option<bool>), usize> = HashMap::new();
        pairs
            .into_iter()
            .enumerate()
            .map(|(i, (lambda, vector))| {
                if i < rigid_count {
                    return Ok(Mode {
                        number: i + 1,
                        frequency_hz: 0.0,
                        angular_frequency: 0.0,
                        shape: kind_word(ModeKind::Rigid).to_string(),
                        kind: ModeKind::Rigid,
                        symmetric: None,
                        vector,
                    });
                }
                let (kind, symmetric) = if self.tower_share(&vector) > TOWER_SHARE {
                    (ModeKind::Tower, None)
                } else {
                    classify(deck, &self.deck_part(&vector))?
                };
                let order = counters.entry((kind, symmetric)).or_insert(0);
                *order += 1;
                let prefix = match symmetric {
                    Some(true) => "symmetric ",
                    Some(false) => "antisymmetric ",
                    None => "",
                };
                let omega = lambda.max(0.0).sqrt();
                Ok(Mode {
                    number: i + 1,
                    frequency_hz: omega / (2.0 * std::f64::consts::PI),
                    angular_frequency: omega,
                    shape: format!("{prefix}{} {order}", kind_word(kind)),
                    kind,
                    symmetric,
                    vector,
                })
            })
            .collect()
    }

    /// The rigid-body modes of the bridge on `deck`, M-orthonormal: the deck's rigid motions with
    /// the legs at rest that strain no bearing and no stay (module docs).
    pub fn rigid_body_modes(&self, deck: &DeckModel) -> Result<Vec<DVector<f64>>> {
        let motions = deck.rigid_body_modes()?;
        if motions.ncols() == 0 {
            return Ok(Vec::new());
        }
        let n = self.unknowns();
        let extended = DMatrix::from_fn(n, motions.ncols(), |i, j| if i < self.deck_unknowns { motions[(i, j)] } else { 0.0 });
        let kr = DMatrix::from_columns(&extended.column_iter().map(|c| self.stiffness.mul_vector(&c.into_owned())).collect::<Vec<_>>());
        let scale: Vec<f64> = extended.column_iter().map(|c| self.stiffness.abs_energy(&c.into_owned()).sqrt()).collect();
        let g = extended.transpose() * kr;
        let normalised = DMatrix::from_fn(g.nrows(), g.ncols(), |i, j| g[(i, j)] / (scale[i] * scale[j]).max(f64::MIN_POSITIVE));
        let energy = symmetric_eigen(normalised, STEP)?;
        let free: Vec<usize> = (0..motions.ncols()).filter(|&r| energy.eigenvalues[r].abs() <= RIGID_ENERGY).collect();
        if free.is_empty() {
            return Ok(Vec::new());
        }
        let unscaled = |r: usize| DVector::from_fn(scale.len(), |k, _| energy.eigenvectors[(k, r)] / scale[k].max(f64::MIN_POSITIVE));
        let combined = DMatrix::from_columns(&free.iter().map(|&r| &extended * unscaled(r)).collect::<Vec<_>>());
        mass_orthonormal_by(&|x| self.mass.mul_vector(x), combined)
    }
}
