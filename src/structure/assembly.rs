//! Global matrices of the deck: strips assembled through shared nodal lines (paper Sec. 4.3),
//! each rotated into the section's axes ([`crate::structure::section::rotation`]), non-structural
//! line masses added, supports and diaphragms applied (see [`crate::structure::supports`]);
//! displacements of a solution.
//!
//! Spline coefficients are numbered knot by knot ([`coefficient_index`]: spline, then nodal line,
//! then `u, v, w, theta`), so a strip section couples unknowns at most `~16 lines` apart and
//! the matrices are banded (CUFSM's `assemble` step). The strip matrices ([`crate::structure::strip`]) are scattered straight into the
//! reduced matrices `M = T^T M_c T`, `K = T^T K_c T` through the rows of `T` (`c = T q`).


use nalgebra::{DMatrix, DVector};

use super::deck::{Deck, Diaphragms, Mesh, NamedDiaphragms, Supports};
use super::section::{geometry, properties, rotation, Layout, SectionProperties, Strip};
use super::segments::{self, Zone};
use super::spans::{self, Spans};
use super::supports::{self, coefficient_index, coefficient_parts, Holding, Lines, Transform};
use crate::error::FieldError;
use crate::linalg::banded::SymmetricBand;
use crate::linalg::profile::combine;
use crate::structure::splines::{SplineBasis, GAUSS_POINTS};
use crate::structure::strip::{self, Elasticity, DOFS, LOCAL, THETA, U, V, W};
use crate::{Error, Result};

/// Hard ceiling on the number of spline coefficients: the dense reduced matrices of the contract
/// cost `8 n^2` bytes each (6000 unknowns: 290 MB; 20000: 3.2 GB). The everyday guard is lower,
/// [`crate::model::validate::Limits::max_unknowns`] (6000), and the command line may lift that one up to
/// this ceiling (`--max-unknowns`).
pub const MAX_UNKNOWNS: usize = 20_000;

/// Relative size below which an eigenvalue of the Gram matrix `A^T A` of the constraints on the six
/// rigid motions counts as zero (a motion the supports allow). The eigen-solve resolves them only
/// to about machine epsilon times the largest, so the bound sits well above that; allowed
/// motions were missed at 1e-18 (free at one end, simply supported at the other: rotation about
/// the supported end line came out as a "heave" mode at 0 Hz). The smallest genuine eigenvalue
/// is of order (B/L)^2 / 4 >= 2.5e-9 within the validated aspect ratios.
const RIGID_NULL: f64 = 1e-12;

/// The assembled deck with supports and diaphragms applied: `free` unknowns `q`, spline
/// coefficients `c = T q`.
#[derive(Clone, Debug)]
pub struct DeckModel {
    /// The deck as given.
    pub deck: Deck,
    /// Knot positions along the deck y_k [m], `sections + 1` values from 0 to its length.
    pub knots: Vec<f64>,
    /// Knot index of each joint between spans (where the interior supports sit).
    pub joints: Vec<usize>,
    /// Position x of each nodal line across the deck [m] (a flat plate's `strips + 1` values
    /// from 0 to B; a cross-section's lines in [`Layout`] order).
    pub nodal_lines: Vec<f64>,
    /// Nodal lines and strips of the section (the deck's own, outside every segment).
    pub layout: Layout,
    /// The section inside each segment of `deck.segments` (the same nodal lines and strips, with
    /// the segment's properties).
    pub segment_layouts: Vec<Layout>,
    /// Where each segment applies along the deck.
    pub zones: Vec<Zone>,
    /// The longitudinal B-spline basis on `knots`.
    pub basis: SplineBasis,
    /// Supports and diaphragms as `c = T q` (spline coefficients from free unknowns).
    pub transform: Transform,
    /// `mass` in banded storage (knot-by-knot numbering) [kg].
    pub mass_band: SymmetricBand,
    /// `stiffness` in banded storage [N/m].
    pub stiffness_band: SymmetricBand,
}

/// What the deck is divided into: knots along it and nodal lines and strips across.
#[derive(Clone, Debug, PartialEq)]
pub struct Discretisation {
    /// Knots and joints.
    pub spans: Spans,
    /// Nodal lines and strips.
    pub layout: Layout,
    /// The section inside each segment.
    pub segment_layouts: Vec<Layout>,
}

impl DeckModel {
    /// Assemble strips and line masses, and apply the supports and diaphragms.
    pub fn build(deck: &Deck, mesh: &Mesh, supports: &Supports) -> Result<DeckModel> {
        let Discretisation { spans, layout, segment_layouts } = validate(deck, mesh)?;
        let knots = spans.knots.clone();
        let basis = SplineBasis::new(knots.clone());
        let lines = layout.lines.len();
        let places = supports::places(&basis, supports, &spans.joints);
        let holding = match &deck.diaphragms {
            None | Some(Diaphragms::Named(NamedDiaphragms::Supports)) => Holding::At(supports::support_diaphragms(&basis, &places)),
            Some(Diaphragms::Named(NamedDiaphragms::None)) => Holding::None,
            Some(Diaphragms::Named(NamedDiaphragms::Continuous)) => Holding::Continuous,
            Some(Diaphragms::At(list)) => Holding::At(list.clone()),
        };
        let reference = layout.reference_node();
        let axial_point = if layout.flat {
            supports::mid_width(&layout.lines.iter().map(|p| p[0]).collect::<Vec<_>>())
        } else {
            let strips: Vec<_> = layout.strips.iter().map(|s| (s.from, s.to, s.width * s.elasticity.membrane[(1, 1)])).collect();
            supports::axial_centroid(&strips)
        };
        let line_set = Lines { positions: &layout.lines, nodes: layout.nodes, reference, axial_point };
        let mut rows = supports::constraints(&basis, &line_set, &places, &holding);
        rows.extend(supports::slope_ties(&basis, lines));
        let transform = Transform::new(&basis, lines, rows);
        // The segment (index into segment_layouts) of each section, None outside every segment.
        let section_segment: Vec<Option<usize>> =
            knots.windows(2).map(|w| segments::segment_of(&spans.zones, w[0], w[1])).collect();
        let layout_of = |section: usize| section_segment[section].map_or(&layout, |k| &segment_layouts[k]);
        let n = transform.free();
        let sections = basis.sections();
        // Rows of T of local unknown p of a strip section, through the strip's rotation.
        let local_rows = |section: usize, strip: &Strip, p: usize| -> Vec<(usize, f64)> {
            let (a, side, dof) = strip::local_parts(p);
            let line = if side == 0 { strip.from } else { strip.to };
            let mut row = Vec::new();
            for (global, r) in rotation::local_in_section(strip.direction, dof) {
                row.extend(transform.row(coefficient_index(section + a, line, global, lines)).iter().map(|&(j, t)| (j, t * r)));
            }
            row
        };
        let mut kd = 0;
        for section in 0..sections {
            for strip in &layout.strips {
                let touched = (0..LOCAL).flat_map(|p| local_rows(section, strip, p).into_iter().map(|e| e.0));
                let (lo, hi) = touched.fold((usize::MAX, 0), |(lo, hi), j| (lo.min(j), hi.max(j)));
                kd = kd.max(hi.saturating_sub(lo));
            }
        }
        for lm in std::iter::once(&layout).chain(&segment_layouts).flat_map(|l| &l.line_masses) {
            for s in 0..basis.count() {
                let touched = (s.saturating_sub(3)..(s + 4).min(basis.count()))
                    .flat_map(|k| (0..DOFS).flat_map(move |d| [(s, d), (k, d)]))
                    .flat_map(|(k, d)| transform.row(coefficient_index(k, lm.node, d, lines)).iter().map(|e| e.0));
                let (lo, hi) = touched.fold((usize::MAX, 0), |(lo, hi), j| (lo.min(j), hi.max(j)));
                kd = kd.max(hi.saturating_sub(lo));
            }
        }
        let mut mass_band = SymmetricBand::zeros(n, kd);
        let mut stiffness_band = SymmetricBand::zeros(n, kd);
        let points = basis.gauss_points();
        for here in points.chunks(GAUSS_POINTS) {
            let section = here[0].0;
            let here: Vec<_> = here.iter().map(|p| (p.2, p.3)).collect();
            for strip in &layout_of(section).strips {
                let (k, m) = strip::section_matrices(strip.width, &strip.elasticity, strip.mass_per_area(), &here);
                let rows: Vec<Vec<(usize, f64)>> = (0..LOCAL).map(|p| local_rows(section, strip, p)).collect();
                for p in 0..LOCAL {
                    for q in 0..LOCAL {
                        for &(a, ta) in &rows[p] {
                            for &(b, tb) in &rows[q] {
                                if a >= b {
                                    stiffness_band.add(a, b, ta * k[p][q] * tb)?;
                                    mass_band.add(a, b, ta * m[p][q] * tb)?;
                                }
                            }
                        }
                    }
                }
            }
        }
        // Line masses: m on u, v and w, J on theta, along the line: int phi_r phi_s dy (x) diag,
        // over the sections of each segment with its line masses (and the rest with the deck's).
        for (group, here) in std::iter::once((None, &layout)).chain(segment_layouts.iter().enumerate().map(|(k, l)| (Some(k), l))) {
            if here.line_masses.is_empty() {
                continue;
            }
            let gram = basis.gram_where(|section| section_segment[section] == group);
            for lm in &here.line_masses {
                for r in 0..basis.count() {
                    for s in r.saturating_sub(3)..(r + 4).min(basis.count()) {
                        let g = gram.get(r, s);
                        for (dof, value) in [(U, lm.mass), (V, lm.mass), (W, lm.mass), (THETA, lm.mass_moment)] {
                            if value == 0.0 || g == 0.0 {
                                continue;
                            }
                            for &(a, ta) in transform.row(coefficient_index(r, lm.node, dof, lines)) {
                                for &(b, tb) in transform.row(coefficient_index(s, lm.node, dof, lines)) {
                                    if a >= b {
                                        mass_band.add(a, b, ta * g * value * tb)?;
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
        Ok(DeckModel {
            deck: deck.clone(),
            knots,
            joints: spans.joints,
            nodal_lines: layout.lines.iter().map(|p| p[0]).collect(),
            layout,
            segment_layouts,
            zones: spans.zones,
            basis,
            transform,
            mass_band,
            stiffness_band,
        })
    }

    /// Number of free unknowns n.
    pub fn unknowns(&self) -> usize {
        self.transform.free()
    }

    /// Reduced (free x free) consistent mass matrix M [kg], dense (built on each call: for small
    /// models and cross-checks; the analysis works on the bands).
    pub fn mass_dense(&self) -> DMatrix<f64> {
        self.mass_band.to_dense()
    }

    /// Reduced (free x free) stiffness matrix K [N/m], dense: as [`DeckModel::mass_dense`].
    pub fn stiffness_dense(&self) -> DMatrix<f64> {
        self.stiffness_band.to_dense()
    }

    /// Length of the deck, the sum of its spans L [m]
    pub fn length(&self) -> f64 {
        self.knots[self.knots.len() - 1]
    }

    /// Width B for the flutter derivatives [m]: `deck.aero_width`, else the extent of the section
    /// in x (a flat plate's width).
    pub fn width(&self) -> f64 {
        let (lo, hi) = self.layout.extent();
        let extent = if self.layout.flat { self.deck.width } else { hi - lo };
        self.deck.aero_width.unwrap_or(extent)
    }

    /// Mid-width: the middle of the section's extent in x [m]
    pub fn mid_width(&self) -> f64 {
        if self.layout.flat {
            return self.deck.width / 2.0;
        }
        let (lo, hi) = self.layout.extent();
        0.5 * (lo + hi)
    }

    /// The section's properties from its strips (an error when they cannot be computed:
    /// [`properties::properties`]).
    pub fn properties(&self) -> Result<SectionProperties> {
        properties::properties(&self.layout)
    }

    /// Free unknowns and weights that give displacement component `dof` ([`U`], [`V`], [`W`],
    /// [`THETA`], in the section's axes) of nodal line `line` (section node `n` is line `n`) at
    /// position `y` [m]: the component is `sum weight q_index`. For coupling other members (towers,
    /// stays) to the deck; empty for a missing line.
    pub fn displacement_weights(&self, line: usize, dof: usize, y: f64) -> Vec<(usize, f64)> {
        let lines = self.nodal_lines.len();
        if line >= lines || dof >= DOFS {
            return Vec::new();
        }
        let s = self.basis.evaluate(y);
        combine((0..4).map(|a| (s.derivatives[0][a], self.transform.row(coefficient_index(s.first + a, line, dof, lines)))))
    }

    /// Physical displacements `[u, v, w, theta]` of nodal line `line` at span position `y` [m] for
    /// the reduced vector `q` (`unknowns()` entries; `NaN` for a missing line or a short `q`):
    /// the splines times the expanded coefficients, in that order (the sums of
    /// [`DeckModel::displacement_weights`] taken the other way round, which the recorded results keep).
    pub fn displacement(&self, q: &DVector<f64>, line: usize, y: f64) -> [f64; 4] {
        let lines = self.nodal_lines.len();
        if line >= lines {
            return [f64::NAN; 4];
        }
        let s = self.basis.evaluate(y);
        let mut out = [0.0; 4];
        for (dof, value) in out.iter_mut().enumerate() {
            *value = (0..4)
                .map(|a| {
                    s.derivatives[0][a]
                        * self.transform.coefficient(q, coefficient_index(s.first + a, line, dof, lines))
                })
                .sum();
        }
        out
    }

    /// Physical displacements `[u, v, w, theta]` at any point `(x, y)` of the deck [m], interpolated
    /// across the strip containing `x` with its shape functions (x and y clamped to the deck).
    pub fn displacement_at(&self, q: &DVector<f64>, x: f64, y: f64) -> [f64; 4] {
        let lines = &self.nodal_lines;
        let x = x.clamp(0.0, lines[lines.len() - 1]);
        let strip = lines[1..lines.len() - 1].partition_point(|&l| l <= x);
        let width = lines[strip + 1] - lines[strip];
        let shapes = strip::transverse(width, (x - lines[strip]) / width);
        let (i, j) = (self.displacement(q, strip, y), self.displacement(q, strip + 1, y));
        let hermite = [i[W], i[THETA], j[W], j[THETA]];
        let dot = |n: &[f64; 4]| n.iter().zip(&hermite).map(|(a, b)| a * b).sum::<f64>();
        [
            shapes.linear[0] * i[U] + shapes.linear[1] * j[U],
            shapes.linear[0] * i[V] + shapes.linear[1] * j[V],
            dot(&shapes.hermite),
            dot(&shapes.hermite_dx),
        ]
    }

    /// Rigid-body motions the supports and diaphragms allow, as reduced vectors (columns, n x d,
    /// d <= 6): the combinations of the six motions of the deck (translations along x, y, z;
    /// rotations about z, x, y) that satisfy every constraint. Every linear field of y is a spline
    /// with the Greville abscissae as coefficients, so each motion is exact.
    pub fn rigid_body_modes(&self) -> Result<DMatrix<f64>> {
        let lines = self.nodal_lines.len();
        let length = self.length();
        let (lo, hi) = self.layout.extent();
        let (zlo, zhi) = self.layout.lines.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| (a.min(p[1]), b.max(p[1])));
        let scale = length.max(hi - lo).max(zhi - zlo);
        let (xc, zc) = (0.5 * (lo + hi), 0.5 * (zlo + zhi));
        // Coefficient of motion `r` at coefficient `i` (spline, nodal line, family).
        let motion = |r: usize, i: usize| -> f64 {
            let (s, l, dof) = coefficient_parts(i, lines);
            let y = (self.basis.greville(s) - 0.5 * length) / scale;
            let x = (self.layout.lines[l][0] - xc) / scale;
            let z = (self.layout.lines[l][1] - zc) / scale;
            match (r, dof) {
                (0, U) | (1, V) | (2, W) => 1.0,
                (3, U) => -y,
                (3, V) => x,
                (4, W) => y,
                (4, V) => -z,
                (5, W) => x,
                (5, U) => -z,
                (5, THETA) => 1.0 / scale,
                _ => 0.0,
            }
        };
        let constraints = self.transform.constraints();
        let mut a = DMatrix::zeros(constraints.len(), 6);
        for (k, c) in constraints.iter().enumerate() {
            let norm = c.row.iter().fold(0.0f64, |m, e| m.max(e.1.abs()));
            for r in 0..6 {
                a[(k, r)] = c.row.iter().map(|&(i, w)| w * motion(r, i)).sum::<f64>() / norm;
            }
        }
        let gram = crate::linalg::eigen::symmetric_eigen(a.transpose() * &a, "rigid-body modes")?;
        let largest = gram.eigenvalues.iter().fold(1.0f64, |m, v| m.max(v.abs()));
        let null: Vec<usize> = (0..6).filter(|&r| gram.eigenvalues[r] <= RIGID_NULL * largest).collect();
        let mut modes = DMatrix::zeros(self.unknowns(), null.len());
        for (col, &r) in null.iter().enumerate() {
            let combination = gram.eigenvectors.column(r);
            for j in 0..self.unknowns() {
                let i = self.transform.free_coefficient(j);
                modes[(j, col)] = (0..6).map(|m| combination[m] * motion(m, i)).sum();
            }
        }
        Ok(modes)
    }
}

/// Check the structural inputs (every problem at once); on success the knots along the deck and
/// the nodal lines and strips across it.
pub fn validate(deck: &Deck, mesh: &Mesh) -> Result<Discretisation> {
    let mut errors = Vec::new();
    let lines_count;
    let mut layout = None;
    if deck.beam.is_some() && deck.cross_section.is_none() {
        return Err(Error::Invalid(vec![FieldError::new(
            "deck.beam",
            "{...}",
            "its section is not built: a deck given by its beam properties comes from model::validate::parse (or section::beam::build_deck), which builds it",
        )]));
    }
    match &deck.cross_section {
        None => {
            for (field, value) in [
                ("deck.width", deck.width),
                ("deck.thickness", deck.thickness),
                ("deck.young_modulus", deck.young_modulus),
                ("deck.density", deck.density),
                ("deck.poisson_ratio", deck.poisson_ratio),
                ("mesh.strips", mesh.strips as f64),
            ] {
                if let Some(rule) = crate::fields::rule(field, value) {
                    errors.push(FieldError::new(field, value, rule));
                }
            }
            // A flat plate's materials are its towers' and stays'.
            errors.extend(geometry::check_materials("deck.materials", &deck.materials));
            lines_count = mesh.strips.saturating_add(1);
            // Positions are checked against their count, so only when that count is sound.
            if (1..=MAX_UNKNOWNS).contains(&mesh.strips) {
                let x = spans::positions("mesh.nodal_lines", mesh.nodal_lines.as_deref(), mesh.strips, deck.width, &mut errors);
                if errors.is_empty() {
                    let elasticity = Elasticity::isotropic(deck.young_modulus, deck.poisson_ratio, deck.thickness);
                    layout = Some(Layout::plate(&x, elasticity, deck.thickness, deck.density));
                }
            }
        }
        Some(section) => {
            let e = geometry::check(section, &deck.materials);
            if e.is_empty() {
                layout = Some(Layout::section(section, &deck.materials)?);
            }
            errors.extend(e);
            lines_count = layout.as_ref().map_or(section.nodes.len(), |l| l.lines.len());
            if mesh.nodal_lines.is_some() {
                errors.push(FieldError::new("mesh.nodal_lines", "[...]", "belongs to a flat plate deck; a cross-section's plates give their strips"));
            }
        }
    }
    if let Some(w) = deck.aero_width {
        if let Some(rule) = crate::fields::rule("deck.aero_width", w) {
            errors.push(FieldError::new("deck.aero_width", w, rule));
        }
    }
    if let Some(rule) = crate::fields::rule("mesh.sections", mesh.sections as f64) {
        errors.push(FieldError::new("mesh.sections", mesh.sections, rule));
    }
    let coefficients = (mesh.sections.saturating_add(3)).saturating_mul(lines_count).saturating_mul(DOFS);
    if mesh.sections > 0 && coefficients > MAX_UNKNOWNS {
        errors.push(FieldError::new(
            "mesh.sections",
            mesh.sections,
            format!("with {lines_count} nodal lines gives {coefficients} unknowns, more than {MAX_UNKNOWNS}"),
        ));
    }
    segments::check_properties(&deck.segments, deck.cross_section.as_ref(), &deck.materials, deck.width, &mut errors);
    let mut found = None;
    if (1..=MAX_UNKNOWNS).contains(&mesh.sections) {
        found = spans::spans(deck, mesh, &mut errors);
    } else {
        spans::span_lengths(deck, &mut errors);
    }
    if let Some(Diaphragms::At(list)) = &deck.diaphragms {
        let length = deck.length();
        for (k, &y) in list.iter().enumerate() {
            if !(y.is_finite() && (0.0..=length).contains(&y)) {
                errors.push(FieldError::new(format!("deck.diaphragms[{k}]"), y, format!("must lie on the deck, 0 to {length} m")));
            }
        }
    }
    match (errors.is_empty(), found, layout) {
        (true, Some(spans), Some(layout)) => {
            let segment_layouts = deck.segments.iter().map(|s| segment_layout(&segments::deck_in(deck, s), &layout)).collect::<Result<_>>()?;
            Ok(Discretisation { spans, layout, segment_layouts })
        }
        _ => Err(Error::Invalid(errors)),
    }
}

/// The section of a deck as one segment has it (checked by [`segments::check_properties`]): the
/// flat plate's strips on the nodal lines of `base`, or the cross-section's.
fn segment_layout(deck: &Deck, base: &Layout) -> Result<Layout> {
    match &deck.cross_section {
        None => {
            let x: Vec<f64> = base.lines.iter().map(|p| p[0]).collect();
            let elasticity = Elasticity::isotropic(deck.young_modulus, deck.poisson_ratio, deck.thickness);
            Ok(Layout::plate(&x, elasticity, deck.thickness, deck.density))
        }
        Some(section) => Layout::section(section, &deck.materials),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::structure::deck::{NamedSupport, Support};

    fn plate() -> Deck {
        Deck { span: 30.0, width: 4.0, thickness: 0.2, young_modulus: 3.0e10, poisson_ratio: 0.2, density: 2400.0, ..Deck::default() }
    }

    #[test]
    fn total_mass_and_band() {
        let mesh = Mesh { strips: 3, sections: 7, nodal_lines: Some(vec![0.0, 1.0, 3.0, 4.0]), knots: None, per_span: None };
        let free = Supports::ends(Support::Named(NamedSupport::Free), Support::Named(NamedSupport::Free));
        let model = DeckModel::build(&plate(), &mesh, &free).unwrap();
        // w = 1 everywhere: all w coefficients 1 (nothing is restrained).
        let q =
            DVector::from_fn(
                model.unknowns(),
                |j, _| if model.transform.free_coefficient(j) % DOFS == W { 1.0 } else { 0.0 },
            );
        let total = (q.transpose() * model.mass_dense() * &q)[0];
        let exact = 2400.0 * 0.2 * 4.0 * 30.0;
        assert!((total - exact).abs() < 1e-10 * exact);
        assert!(model.mass_band.half_bandwidth() < model.unknowns());
        assert!((model.displacement(&q, 2, 11.0)[W] - 1.0).abs() < 1e-12);
        assert!((model.displacement_at(&q, 2.5, 29.0)[W] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn bad_sizes_are_reported_with_their_fields() {
        let mut deck = plate();
        deck.span = -1.0;
        deck.poisson_ratio = 0.5;
        let mesh = Mesh { strips: 0, sections: 4, nodal_lines: None, knots: Some(vec![0.0, 1.0]), per_span: None };
        let Err(Error::Invalid(list)) = validate(&deck, &mesh) else { panic!("accepted") };
        let fields: Vec<&str> = list.iter().map(|e| e.field.as_str()).collect();
        for f in ["deck.span", "deck.poisson_ratio", "mesh.strips", "mesh.knots"] {
            assert!(fields.contains(&f), "{fields:?}");
        }
    }
}
