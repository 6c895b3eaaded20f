//! One-dimensional column strip (the paper's CS1, Sec. 4.2.1, Eq. 16-18): a vertical member whose
//! three translations are cubic B-spline series along its height `z`,
//! `u = sum u_m phi_m(z)` (across the deck, x), `v = sum v_m phi_m(z)` (along the span, y),
//! `w = sum w_m phi_m(z)` (vertical, axial), with no rotational unknowns (the C2 splines carry
//! the curvature). As the paper states, only axial strain and bending in the two vertical planes
//! are kept, shear and torsion left out, so (Eq. 19-20 integrated over the length)
//!
//! ```text
//! U = 1/2 int [ E A (w')^2 + E I_across (u'')^2 + E I_along (v'')^2 ] dz
//! T = 1/2 int rho A (u'^2 + v'^2 + w'^2) dz      (' on T: time derivative)
//! ```
//!
//! `I_along` is the second moment for sway along the bridge (bending in the plane of the span,
//! displacement v), `I_across` for sway across it (displacement u). `A`, `I_along` and
//! `I_across` are constant on each of the column's segments ([`ColumnSegment`]: an H-tower's
//! lower legs below the deck, its upper legs above); the caller puts a double knot at each change,
//! because the bending moment is continuous there and the curvature `M / E I` jumps, which a
//! single knot's C2 splines cannot follow. The base is fixed:
//! `u = u' = v = v' = w = 0` at `z = base`, eliminated exactly as the deck's end conditions
//! ([`crate::structure::supports::eliminate`]). The splines and Gauss points are those of the
//! deck ([`crate::structure::splines`]); 4 points per section integrate these products exactly.

use nalgebra::{DMatrix, DVector};

use crate::linalg::profile::{combine, lowest_modes, ProfileBuilder, SymmetricProfile};
use crate::structure::splines::{SplineBasis, GAUSS_POINTS};
use crate::structure::supports::eliminate;
use crate::Result;

/// Translations per spline of a column: u (x), v (y), w (z).
pub const FAMILIES: usize = 3;
/// Index of u (across the deck, x) among a column's families.
pub const U: usize = 0;
/// Index of v (along the span, y).
pub const V: usize = 1;
/// Index of w (vertical, along the column's axis z).
pub const W: usize = 2;
/// Local unknowns of one column section: 4 splines x 3 translations, at `a * FAMILIES + family`.
pub const LOCAL: usize = 4 * FAMILIES;

/// A vertical member, fixed at its base (SI units).
#[derive(Clone, Debug, PartialEq)]
pub struct Column {
    /// Knots z_0 = base <= z_1 <= ... <= z_r = top [m], in the deck's axes (z up); a segment's
    /// top is a double knot.
    pub knots: Vec<f64>,
    /// Segments from the base up, each with its own section; above the last (or with none) the
    /// section below (`area`, `inertia_along`, `inertia_across`).
    pub segments: Vec<ColumnSegment>,
    /// Cross-section area A [m^2]
    pub area: f64,
    /// Second moment for sway along the bridge (displacement v) I_along [m^4]
    pub inertia_along: f64,
    /// Second moment for sway across the bridge (displacement u) I_across [m^4]
    pub inertia_across: f64,
    /// Young's modulus E [Pa]
    pub young_modulus: f64,
    /// Mass density rho [kg/m^3]
    pub density: f64,
}

/// A part of a column from the previous segment's top (the base for the first) up to `to`, with
/// its own section.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColumnSegment {
    /// Top of the segment z [m]
    pub to: f64,
    /// Cross-section area A [m^2]
    pub area: f64,
    /// Second moment for sway along the bridge I_along [m^4]
    pub inertia_along: f64,
    /// Second moment for sway across the bridge I_across [m^4]
    pub inertia_across: f64,
}

impl Column {
    /// The section `(A [m^2], I_along [m^4], I_across [m^4])` at height `z` [m]: that of the
    /// first segment whose top is above `z`, else the column's own.
    pub fn section_at(&self, z: f64) -> (f64, f64, f64) {
        self.segments
            .iter()
            .find(|s| z < s.to)
            .map_or((self.area, self.inertia_along, self.inertia_across), |s| (s.area, s.inertia_along, s.inertia_across))
    }
}

/// A column's splines, its base clamp and its section matrices.
#[derive(Clone, Debug)]
pub struct ColumnModel {
    /// The member.
    pub column: Column,
    /// Splines along the height.
    pub basis: SplineBasis,
    /// Row `s * FAMILIES + family` of `c = T q`: the coefficient in the free unknowns `q`.
    rows: Vec<Vec<(usize, f64)>>,
    /// Free unknowns (coefficients left after the base clamp).
    free: usize,
}

impl ColumnModel {
    /// The column's splines on its knots, with the base clamped.
    pub fn new(column: &Column) -> ColumnModel {
        let basis = SplineBasis::new(column.knots.clone());
        let splines = basis.count();
        let base = basis.evaluate_in(0, column.knots[0]);
        // Value (order 0) and slope (order 1) of a family at the base, over its splines.
        let clamp = |order: usize| -> Vec<(usize, f64)> {
            (0..4).map(|a| (base.first + a, base.derivatives[order][a])).filter(|&(_, w)| w != 0.0).collect()
        };
        let constraints: [Vec<Vec<(usize, f64)>>; FAMILIES] = [vec![clamp(0), clamp(1)], vec![clamp(0), clamp(1)], vec![clamp(0)]];
        let patterns: Vec<_> = constraints.iter().map(|rows| eliminate(rows, splines)).collect();
        let mut reduced = vec![usize::MAX; splines * FAMILIES];
        let mut free = 0;
        for (i, slot) in reduced.iter_mut().enumerate() {
            if patterns[i % FAMILIES][i / FAMILIES].is_none() {
                *slot = free;
                free += 1;
            }
        }
        let rows = (0..splines * FAMILIES)
            .map(|i| {
                let family = i % FAMILIES;
                match &patterns[family][i / FAMILIES] {
                    None => vec![(reduced[i], 1.0)],
                    Some(expr) => expr.iter().map(|&(s, w)| (reduced[s * FAMILIES + family], w)).collect(),
                }
            })
            .collect();
        ColumnModel { column: column.clone(), basis, rows, free }
    }

    /// Free unknowns.
    pub fn unknowns(&self) -> usize {
        self.free
    }

    /// Height of the base z_0 [m].
    pub fn base(&self) -> f64 {
        self.column.knots[0]
    }

    /// Height of the top z_r [m].
    pub fn top(&self) -> f64 {
        self.column.knots[self.column.knots.len() - 1]
    }

    /// Coefficient `family` of spline `s` in the free unknowns, `(free index, weight)`.
    pub fn coefficient_row(&self, s: usize, family: usize) -> &[(usize, f64)] {
        &self.rows[s * FAMILIES + family]
    }

    /// Derivative `order` (0 value, 1 slope d/dz) of translation `family` at height `z` (clamped
    /// to the column) as `(free index, weight)` over the free unknowns, repeated indices merged.
    pub fn point_row(&self, family: usize, z: f64, order: usize) -> Vec<(usize, f64)> {
        let s = self.basis.evaluate(z);
        combine((0..4).map(|a| (s.derivatives[order][a], self.coefficient_row(s.first + a, family))))
    }

    /// Stiffness [N/m] and consistent mass [kg] of section `section` on its local unknowns
    /// `a * FAMILIES + family` (splines `section + a`, `a = 0..4`).
    pub fn section_matrices(&self, section: usize) -> (DMatrix<f64>, DMatrix<f64>) {
        let c = &self.column;
        let knots = self.basis.knots();
        let (area, inertia_along, inertia_across) = c.section_at(0.5 * (knots[section] + knots[section + 1]));
        let (axial, across, along) = (c.young_modulus * area, c.young_modulus * inertia_across, c.young_modulus * inertia_along);
        let line_mass = c.density * area;
        let mut k = DMatrix::zeros(LOCAL, LOCAL);
        let mut m = DMatrix::zeros(LOCAL, LOCAL);
        if knots[section] == knots[section + 1] {
            // A double knot's section of zero length holds no Gauss points.
            return (k, m);
        }
        let rule = crate::structure::quadrature::GaussRule::new(GAUSS_POINTS);
        for (z, weight) in rule.on(knots[section], knots[section + 1]) {
            let [phi, dphi, ddphi] = self.basis.evaluate_in(section, z).derivatives;
            for a in 0..4 {
                for b in 0..4 {
                    let (p, q) = (a * FAMILIES, b * FAMILIES);
                    k[(p + U, q + U)] += weight * across * ddphi[a] * ddphi[b];
                    k[(p + V, q + V)] += weight * along * ddphi[a] * ddphi[b];
                    k[(p + W, q + W)] += weight * axial * dphi[a] * dphi[b];
                    let mass = weight * line_mass * phi[a] * phi[b];
                    for f in 0..FAMILIES {
                        m[(p + f, q + f)] += mass;
                    }
                }
            }
        }
        (k, m)
    }

    /// Rows of the local unknowns of section `section` in the free unknowns, for
    /// [`ProfileBuilder::add_congruent`].
    pub fn section_rows(&self, section: usize) -> Vec<&[(usize, f64)]> {
        (0..LOCAL).map(|p| self.coefficient_row(section + p / FAMILIES, p % FAMILIES)).collect()
    }

    /// The column alone: its stiffness and mass on the free unknowns.
    pub fn matrices(&self) -> Result<(SymmetricProfile, SymmetricProfile)> {
        let (mut k, mut m) = (ProfileBuilder::new(self.free), ProfileBuilder::new(self.free));
        for section in 0..self.basis.sections() {
            let (ks, ms) = self.section_matrices(section);
            let rows = self.section_rows(section);
            k.add_congruent(&ks, &rows);
            m.add_congruent(&ms, &rows);
        }
        ProfileBuilder::build_pair((k, None), (m, None))
    }

    /// The column's lowest `count` natural modes alone, `(omega^2 [rad^2/s^2], x)` with
    /// `x^T M x = 1`, lowest first.
    pub fn natural_modes(&self, count: usize) -> Result<Vec<(f64, DVector<f64>)>> {
        let (k, m) = self.matrices()?;
        lowest_modes(&k, &m, count, "column modes")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Round-off of a few spline evaluations with O(1) terms.
    const TOL: f64 = 1e-12;

    fn tower(sections: usize) -> ColumnModel {
        let knots = (0..=sections).map(|k| -20.0 + 150.0 * k as f64 / sections as f64).collect();
        ColumnModel::new(&Column {
            segments: vec![],
            knots,
            area: 20.0,
            inertia_along: 100.0,
            inertia_across: 300.0,
            young_modulus: 3.5e10,
            density: 2500.0,
        })
    }

    #[test]
    fn base_is_clamped_and_top_is_free() {
        let c = tower(6);
        // 9 splines x 3 families, minus 2 + 2 + 1 base constraints.
        assert_eq!(c.unknowns(), 9 * 3 - 5);
        let q = DVector::from_fn(c.unknowns(), |i, _| 1.0 + (i as f64).sin());
        let at = |family, z, order| c.point_row(family, z, order).iter().map(|&(j, w)| w * q[j]).sum::<f64>();
        for family in [U, V, W] {
            assert!(at(family, -20.0, 0).abs() < TOL, "family {family} moves at the base");
            assert!(at(family, 130.0, 0).abs() > 0.1, "family {family} held at the top");
        }
        assert!(at(U, -20.0, 1).abs() < TOL && at(V, -20.0, 1).abs() < TOL);
        assert!(at(W, -20.0, 1).abs() > 1e-3, "the axial strain is free at the base");
    }

    #[test]
    fn mass_is_rho_a_h_in_each_direction() {
        let c = tower(5);
        let (_, m) = c.matrices().unwrap();
        // A rigid translation is not allowed by the clamp; check the unrestrained sections instead:
        // the local mass of each section carries rho A h for a uniform unit translation.
        let h = 150.0 / 5.0;
        let (_, ms) = c.section_matrices(2);
        for f in [U, V, W] {
            let total: f64 = (0..4).flat_map(|a| (0..4).map(move |b| (a, b))).map(|(a, b)| ms[(a * 3 + f, b * 3 + f)]).sum();
            assert!((total - 2500.0 * 20.0 * h).abs() < TOL * total);
        }
        assert!(m.get(0, 0) > 0.0);
    }
}
