//! Multi-mode flutter of a deck (paper Eq. 48-52): `d = Psi eta` on `n_m` mass-normalised natural
//! modes, so `M = I`, `K_s = diag(omega_i^2)`, `C_s = diag(2 zeta omega_i)` and the aerodynamic
//! matrices are `Psi^T K_aer Psi`, `Psi^T C_aer Psi` with `K_aer`, `C_aer` the section load
//! ([`crate::structure::section_load`]). Where the width changes along the deck (a modal model's
//! `modal.segments`), the integrals are split by width, `sum_g Psi^T (S_g (x) A(K_g)) Psi` with
//! each stretch's derivatives at its own `K_g = B_g omega / U` ([`WidthGroup`]).

use nalgebra::DMatrix;

use super::*;
use crate::structure::section_load::projected;

/// Deck in modal coordinates (multi-mode).
pub(super) struct ModalSystem<'a> {
    /// The self-excited forces about the reference axis.
    pub(super) forces: Forces<'a>,
    /// Reference width B [m] of the sweep's reduced frequency `K = B omega / U`.
    pub(super) width: f64,
    pub(super) omega: Vec<f64>,
    pub(super) damping: Vec<f64>,
    /// The aerodynamic integrals, one set per deck width along the span (one for a strip deck).
    pub(super) groups: Vec<WidthGroup>,
}

/// The aerodynamic integrals of the stretches of a deck that share one width `B_g`: computed once
/// per system, then combined with the derivatives at the group's own reduced frequency
/// `K_g = B_g omega / U = K B_g / B` on every evaluation ([`ModalSystem::matrices`]).
pub(super) struct WidthGroup {
    /// Deck width B_g [m] of these stretches.
    pub(super) width: f64,
    /// `Psi^T L_ij Psi` for a unit section load coupling motion j to force i, on (p, h, alpha)
    /// ([`SectionLoad::project`]), over these stretches.
    pub(super) basis: [[DMatrix<f64>; 3]; 3],
}

impl WidthGroup {
    /// The group's reduced frequency `K_g = K B_g / B` for the reference `K = B omega / U`.
    fn reduced_frequency(&self, reference_width: f64, k: f64) -> f64 {
        k * (self.width / reference_width)
    }
}

impl<'a> ModalSystem<'a> {
    /// The modal system of a deck of width `width` [m] on its mass-normalised modes `used` (the
    /// columns of `psi`) with their structural damping
    /// `damping` (diagonal, [`super::modal_damping`]), and the section load `load` projected on
    /// them, with the forces `forces`.
    pub(super) fn new(forces: Forces<'a>, width: f64, used: &[&Mode], damping: Vec<f64>, psi: &DMatrix<f64>, load: &SectionLoad) -> Self {
        ModalSystem {
            forces,
            width,
            omega: used.iter().map(|m| m.angular_frequency).collect(),
            damping,
            groups: vec![WidthGroup { width, basis: load.project(psi) }],
        }
    }

    /// Static divergence in the space of the chosen modes: `K_aer(U, K -> 0) = U^2 K_1`, the lowest
    /// `U` with `det(diag(omega_i^2) - U^2 K_1) = 0`.
    pub(super) fn divergence_speed(&self) -> Result<Option<f64>> {
        Ok(flutter::divergence_speed(&self.structural_stiffness(), &self.static_stiffness()?))
    }

    /// `K_aer(U, K -> 0) / U^2` in the modal coordinates: the static aerodynamic stiffness per
    /// unit `U^2`, whose divergence speed [`flutter::divergence_speed`] finds.
    pub(super) fn static_stiffness(&self) -> Result<DMatrix<f64>> {
        let n = self.dim();
        let mut k1 = DMatrix::zeros(n, n);
        for g in &self.groups {
            let k = g.reduced_frequency(self.width, STATIC_REDUCED_FREQUENCY);
            let (ka, _) = self.forces.matrices(g.width, 1.0, k)?;
            k1 += projected(&g.basis, &ka);
        }
        Ok(k1)
    }

    /// The structural stiffness `diag(omega_i^2)`.
    pub(super) fn structural_stiffness(&self) -> DMatrix<f64> {
        DMatrix::from_diagonal(&DVector::from_iterator(self.dim(), self.omega.iter().map(|w| w * w)))
    }
}

/// Branch starts of the multi-mode sweep: each chosen mode is a unit modal coordinate.
pub(super) fn modal_starts(used: &[&Mode]) -> Vec<BranchStart> {
    (0..used.len())
        .map(|i| {
            let mut e = DVector::zeros(used.len());
            e[i] = 1.0;
            branch_start(used[i], e)
        })
        .collect()
}

impl Aeroelastic for ModalSystem<'_> {
    fn dim(&self) -> usize {
        self.omega.len()
    }
    fn width(&self) -> f64 {
        self.width
    }
    fn matrices(&self, wind_speed: f64, k: f64) -> Result<Matrices> {
        let n = self.dim();
        let mut stiffness = self.structural_stiffness();
        let mut damping = DMatrix::from_diagonal(&DVector::from_vec(self.damping.clone()));
        for g in &self.groups {
            let local = g.reduced_frequency(self.width, k);
            let (ka, ca) = self.forces.matrices(g.width, wind_speed, local)?;
            stiffness -= projected(&g.basis, &ka);
            damping -= projected(&g.basis, &ca);
        }
        Ok(Matrices { mass: DMatrix::identity(n, n), damping, stiffness })
    }
    /// `M = I` on mass-normalised modes (no aerodynamic forces evaluated).
    fn mass_product(&self, x: &DVector<Complex<f64>>) -> Result<DVector<Complex<f64>>> {
        Ok(x.clone())
    }
}
