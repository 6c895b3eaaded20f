//! The whole bridge in one strip model (paper Sec. 4.2, 4.3): the deck's shell strips, a column
//! strip for every leg of every tower or pier ([`crate::structure::column`]) and a cable strip for
//! every stay ([`crate::structure::cable`]), connected at their true positions.
//!
//! Connections (paper Sec. 4.2.2). The paper joins components by transition sections, very short
//! unequal sections (`Ht/H = 0.001`) that put a knot of each component at the joint. Here the
//! splines are evaluated at the joint instead, which is the limit `Ht/H -> 0` of the same idea:
//!
//! - a bearing ties translation `d` of a leg at the height `z_n` of its deck node `n` to the same
//!   translation of the deck node at the tower's position `y_t`:
//!   `sum_a phi_a(z_n) c^leg_(a,d) = sum_s phi_s(y_t) (T q)_(s,n,d)`. Each tie is eliminated
//!   exactly: the leg's free unknown with the largest weight in it becomes a combination of the
//!   deck's unknowns and the leg's others (translations not listed in `connection` stay apart:
//!   `[]` lets the deck float);
//! - a stay's anchors are the leg's splines at the anchor height and the deck's at the anchor
//!   position and node, so its axial stiffness couples exactly those displacements.
//!
//! The deck's knots should include the towers' positions (the bearing force makes the shear jump
//! there; [`crate::structure::splines::knots_through`]) and each leg has a knot where it meets
//! the deck.
//!
//! Unknowns: the deck's reduced unknowns first (their band untouched), then each leg's free
//! unknowns not eliminated by a tie. A stay couples a leg's unknowns with deck unknowns anywhere
//! along the span, so the matrices are stored in profile form
//! ([`crate::linalg::profile::SymmetricProfile`]): the deck's band plus a border of tower rows
//! (and a few long deck rows where a stay meets a leg close to a bearing). Nothing of size
//! `n x n` is formed.
//!
//! A cross-beam between consecutive legs is an Euler-Bernoulli member along `x` with axial
//! stiffness `E A` and bending `E I` in the vertical plane across the bridge (Hermite cubics on
//! the legs' vertical displacement and slope: the beam's end slope `dw/dx` is `-du/dz` of the leg,
//! the rotation of a rigid joint), so two legs and a cross-beam sway across as a portal frame.
//! The legs' torsion is left out (as in the column strip), so the beam adds no stiffness to sway
//! along the bridge; its mass is consistent in all three directions.

pub mod classes;
pub mod layout;
pub mod validate;

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::linalg::profile::{combine, ProfileBuilder, SymmetricProfile};
use crate::structure::assembly::DeckModel;
use crate::structure::cable::Stay;
use crate::structure::deck::Deck;
use crate::structure::column::{self, Column, ColumnModel, ColumnSegment};
use crate::structure::splines::{knots_through, BREAK_SNAP};
use crate::structure::strip;
use crate::Result;

/// A translation that a bearing ties between a leg and the deck.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Translation {
    /// Across the deck, x.
    U,
    /// Along the span, y.
    V,
    /// Vertical, z.
    W,
}

impl crate::fields::Choice for Translation {
    const ALL: &'static [Translation] = &[Translation::U, Translation::V, Translation::W];
}

impl Translation {
    /// The column family ([`column::U`], `V`, `W`) and the deck coefficient ([`strip::U`], ...).
    fn families(self) -> (usize, usize) {
        match self {
            Translation::U => (column::U, strip::U),
            Translation::V => (column::V, strip::V),
            Translation::W => (column::W, strip::W),
        }
    }
}

fn default_connection() -> Vec<Translation> {
    vec![Translation::U, Translation::W]
}

fn default_tower_sections() -> usize {
    crate::fields::default_of("towers.sections") as usize
}

/// A tower or a pier: one vertical leg through each of the section nodes `legs`, fixed at `base`
/// (`towers[i]` in the model).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tower {
    /// Name, for messages and drawings.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub name: String,
    /// Position along the deck y [m]
    pub at: f64,
    /// Section nodes the legs pass (flat plate: nodal lines from the windward edge).
    pub legs: Vec<usize>,
    /// Height of the base z [m] (section axes, z up), where each leg is fixed.
    pub base: f64,
    /// Height of the top z [m]
    pub top: f64,
    /// Area of one leg A [m^2]
    pub area: f64,
    /// Second moment of one leg for sway along the bridge I_along [m^4]
    pub inertia_along: f64,
    /// Second moment of one leg for sway across the bridge I_across [m^4]
    pub inertia_across: f64,
    /// Name of the material in `deck.materials`.
    pub material: String,
    /// Spline sections along each leg (a knot is added where the leg meets the deck).
    #[serde(default = "default_tower_sections")]
    pub sections: usize,
    /// Translations tied between each leg and its deck node (a bearing); `[]`: the deck floats.
    #[serde(default = "default_connection")]
    pub connection: Vec<Translation>,
    /// Cross-beams between consecutive legs.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub cross_beams: Vec<CrossBeam>,
    /// Parts of each leg from the base up with their own section (an H-tower's lower legs);
    /// above the last, the leg's own `area`, `inertia_along`, `inertia_across`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub segments: Vec<LegSegment>,
}

/// A part of every leg of a tower from the previous segment's top (the base for the first) up to
/// `to`, with its own section; a field left out is the leg's own.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LegSegment {
    /// Top of the segment z [m]
    pub to: f64,
    /// Area of one leg A [m^2]
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub area: Option<f64>,
    /// Second moment of one leg for sway along the bridge I_along [m^4]
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertia_along: Option<f64>,
    /// Second moment of one leg for sway across the bridge I_across [m^4]
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertia_across: Option<f64>,
}

impl Tower {
    /// The legs' segments with every section resolved (a field left out is the leg's own).
    pub fn column_segments(&self) -> Vec<ColumnSegment> {
        self.segments
            .iter()
            .map(|s| ColumnSegment {
                to: s.to,
                area: s.area.unwrap_or(self.area),
                inertia_along: s.inertia_along.unwrap_or(self.inertia_along),
                inertia_across: s.inertia_across.unwrap_or(self.inertia_across),
            })
            .collect()
    }

    /// The knots of a leg meeting the deck at height `z` [m]: `sections` spread from base to top
    /// through `z` and the segments' tops, each segment's top doubled (the curvature jumps where
    /// the section changes, [`crate::structure::column`]). A top within [`BREAK_SNAP`] of a mean
    /// section from `z` is taken at `z` when `z` is a knot of its own (two knots that close make
    /// the basis singular to round-off), once however many tops snap there; the validator keeps
    /// the tops that far from the ends and from each other.
    pub fn leg_knots(&self, z: f64) -> Vec<f64> {
        let snap = BREAK_SNAP * (self.top - self.base) / self.sections.max(1) as f64;
        // `knots_through` drops a break within `snap` of an end: then `z` is no knot to snap to.
        let z_is_knot = z > self.base + snap && z < self.top - snap;
        let mut tops: Vec<f64> = self.segments.iter().map(|s| if z_is_knot && (s.to - z).abs() < snap { z } else { s.to }).collect();
        // The tops rise (validated), so tops snapped to `z` are neighbours: one double knot there.
        tops.dedup();
        let mut breaks = tops.clone();
        breaks.push(z);
        let mut knots = knots_through(self.base, self.top, self.sections, &breaks);
        for top in tops {
            // The knot at `top` (knots_through's own value of it, equal to round-off).
            let nearest = (0..knots.len()).min_by(|&a, &b| (knots[a] - top).abs().total_cmp(&(knots[b] - top).abs()));
            if let Some(k) = nearest {
                knots.insert(k, knots[k]);
            }
        }
        knots
    }
}

/// A horizontal cross-beam joining consecutive legs of a tower, of the tower's material.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CrossBeam {
    /// Height z [m]
    pub height: f64,
    /// Area A [m^2]
    pub area: f64,
    /// Second moment for bending in the vertical plane across the bridge I [m^4]
    pub inertia: f64,
}

/// A stay from a tower leg to the deck (`cables[i]` in the model).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cable {
    /// Index of the tower in `towers`.
    pub tower: usize,
    /// Index of the leg in that tower's `legs`.
    pub leg: usize,
    /// Height of the anchor on the leg z [m]
    pub height: f64,
    /// Position of the deck anchor along the deck y [m]
    pub at: f64,
    /// Section node of the deck anchor.
    pub node: usize,
    /// Area A [m^2]
    pub area: f64,
    /// Name of the material in `deck.materials`.
    pub material: String,
    /// Stress under dead load sigma [Pa], for Ernst's equivalent modulus; absent: no sag.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stress: Option<f64>,
}

/// Young's modulus E [Pa] and density rho [kg/m^3] of a material, as a leg or stay uses it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Elastic {
    /// Young's modulus E [Pa]
    pub young_modulus: f64,
    /// Mass density rho [kg/m^3]
    pub density: f64,
}

/// The deck as the towers and stays see it: its length, its section nodes and the scale of its
/// section, against which the members' stiffness and mass are checked.
#[derive(Clone, Debug, PartialEq)]
pub struct DeckGeometry {
    /// Length of the deck L [m] (y runs from 0 to L)
    pub length: f64,
    /// Section nodes (x, z) [m] (node `n` is the deck's nodal line `n`); for a flat plate its
    /// nodal lines at z = 0.
    pub nodes: Vec<[f64; 2]>,
    /// Axial stiffness of the deck's section E A [N] (sum over its plates of E b t)
    pub axial_stiffness: f64,
    /// Structural mass of the deck's section per length rho A [kg/m] (sum of rho b t)
    pub mass_per_length: f64,
}

impl DeckGeometry {
    /// The geometry of an assembled deck.
    pub fn of(deck: &DeckModel) -> DeckGeometry {
        let (axial_stiffness, mass_per_length) = section_scale(&deck.deck);
        DeckGeometry { length: deck.length(), nodes: deck.layout.lines[..deck.layout.nodes].to_vec(), axial_stiffness, mass_per_length }
    }
}

/// The deck's `(E A [N], rho A [kg/m])`: of the flat plate `E B t`, `rho B t`; of a
/// cross-section the sums over its plates of `E b t`, `rho b t` (plates whose nodes or material
/// do not resolve are left out: their own checks name them).
pub fn section_scale(deck: &Deck) -> (f64, f64) {
    let Some(section) = &deck.cross_section else {
        let area = deck.width * deck.thickness;
        return (deck.young_modulus * area, deck.density * area);
    };
    section.plates.iter().fold((0.0, 0.0), |(ea, ra), p| {
        match (section.nodes.get(p.from), section.nodes.get(p.to), deck.materials.get(&p.material)) {
            (Some(a), Some(b), Some(m)) => {
                let area = (b[0] - a[0]).hypot(b[1] - a[1]) * p.thickness;
                (ea + m.young_modulus * area, ra + m.density * area)
            }
            _ => (ea, ra),
        }
    })
}

/// One leg of a tower in the assembled bridge.
#[derive(Clone, Debug)]
pub struct Leg {
    /// Index of its tower.
    pub tower: usize,
    /// The section node it passes.
    pub node: usize,
    /// Plan position (x, y) [m]
    pub position: [f64; 2],
    /// Height where it meets its deck node z [m]
    pub deck_level: f64,
    /// The column strip.
    pub column: ColumnModel,
    /// Row `j`: the leg's free unknown `j` over the bridge's unknowns.
    map: Vec<Vec<(usize, f64)>>,
}

impl Leg {
    /// Derivative `order` of translation `family` ([`column::U`], ...) at height `z` as a row
    /// over the bridge's unknowns.
    pub fn point_row(&self, family: usize, z: f64, order: usize) -> Vec<(usize, f64)> {
        let local = self.column.point_row(family, z, order);
        combine(local.iter().map(|&(j, w)| (w, self.map[j].as_slice())))
    }

    /// Displacement `(u, v, w)` [m] at height `z` of the bridge vector `x`.
    pub fn displacement(&self, x: &DVector<f64>, z: f64) -> [f64; 3] {
        [column::U, column::V, column::W].map(|f| self.point_row(f, z, 0).iter().map(|&(j, w)| w * x[j]).sum())
    }
}

/// A mode shape of one leg along its height, for plotting and drawing.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LegShape {
    /// Index of the tower.
    pub tower: usize,
    /// The section node the leg passes.
    pub node: usize,
    /// Plan position (x, y) [m]
    pub position: [f64; 2],
    /// Heights z from base to top [m]
    pub z: Vec<f64>,
    /// Displacement across the deck u (x) [m]
    pub u: Vec<f64>,
    /// Displacement along the span v (y) [m]
    pub v: Vec<f64>,
    /// Vertical displacement w [m]
    pub w: Vec<f64>,
}

impl Leg {
    /// The leg's displacements of the bridge vector `x` at `samples` equally spaced heights (at
    /// least 2) from base to top.
    pub fn shape(&self, x: &DVector<f64>, samples: usize) -> LegShape {
        let samples = samples.max(2);
        let (base, top) = (self.column.base(), self.column.top());
        let mut shape =
            LegShape { tower: self.tower, node: self.node, position: self.position, z: vec![], u: vec![], v: vec![], w: vec![] };
        for k in 0..samples {
            let z = base + (top - base) * k as f64 / (samples - 1) as f64;
            let [u, v, w] = self.displacement(x, z);
            shape.z.push(z);
            shape.u.push(u);
            shape.v.push(v);
            shape.w.push(w);
        }
        shape
    }
}

/// A stay of the assembled bridge: its chord and where its anchors sit.
#[derive(Clone, Debug)]
pub struct PlacedStay {
    /// The chord, its section and material.
    pub stay: Stay,
    /// Index into [`BridgeModel::legs`] of the tower anchor's leg.
    pub leg: usize,
    /// Section node of the deck anchor.
    pub node: usize,
}

/// The assembled bridge: deck, legs and stays on one vector of unknowns, the deck's first (the
/// deck itself, [`DeckModel`], is kept by the caller beside it).
#[derive(Clone, Debug)]
pub struct BridgeModel {
    /// Unknowns of the deck, the first of the bridge's.
    pub deck_unknowns: usize,
    /// Every leg of every tower, tower by tower.
    pub legs: Vec<Leg>,
    /// Every stay.
    pub stays: Vec<PlacedStay>,
    /// Consistent mass M [kg].
    pub mass: SymmetricProfile,
    /// Stiffness K [N/m].
    pub stiffness: SymmetricProfile,
}

/// Deck knots for towers at `towers` (positions y [m]): `sections` equal sections spread over the
/// intervals between the towers and the deck's ends, so each tower sits on a knot.
pub fn deck_knots(length: f64, sections: usize, towers: &[Tower]) -> Vec<f64> {
    knots_through(0.0, length, sections, &towers.iter().map(|t| t.at).collect::<Vec<_>>())
}

impl BridgeModel {
    /// Assemble the deck with its towers and stays; `material` gives E and rho of a material name.
    /// Inputs are checked first ([`validate::check`]), every problem named by its field.
    pub fn build(
        deck: &DeckModel,
        towers: &[Tower],
        cables: &[Cable],
        material: &dyn Fn(&str) -> Option<Elastic>,
    ) -> Result<BridgeModel> {
        let geometry = DeckGeometry::of(deck);
        validate::check(&geometry, towers, cables, material)?;
        let elastic = |name: &str| material(name).expect("checked by validate::check");
        let deck_unknowns = deck.unknowns();
        let mut next = deck_unknowns;
        let mut legs = Vec::new();
        for (t, tower) in towers.iter().enumerate() {
            let e = elastic(&tower.material);
            for &node in &tower.legs {
                let [x, z] = geometry.nodes[node];
                let column = ColumnModel::new(&Column {
                    knots: tower.leg_knots(z),
                    segments: tower.column_segments(),
                    area: tower.area,
                    inertia_along: tower.inertia_along,
                    inertia_across: tower.inertia_across,
                    young_modulus: e.young_modulus,
                    density: e.density,
                });
                let map = tie(deck, &column, node, tower, z, &mut next);
                legs.push(Leg { tower: t, node, position: [x, tower.at], deck_level: z, column, map });
            }
        }
        let n = next;
        let (mut k, mut m) = (ProfileBuilder::new(n), ProfileBuilder::new(n));
        for leg in &legs {
            for section in 0..leg.column.basis.sections() {
                let (ks, ms) = leg.column.section_matrices(section);
                let rows: Vec<Vec<(usize, f64)>> = leg
                    .column
                    .section_rows(section)
                    .iter()
                    .map(|r| combine(r.iter().map(|&(j, w)| (w, leg.map[j].as_slice()))))
                    .collect();
                let rows: Vec<&[(usize, f64)]> = rows.iter().map(Vec::as_slice).collect();
                k.add_congruent(&ks, &rows);
                m.add_congruent(&ms, &rows);
            }
        }
        let first_leg: Vec<usize> = {
            let mut first = Vec::new();
            let mut count = 0;
            for tower in towers {
                first.push(count);
                count += tower.legs.len();
            }
            first
        };
        for (t, tower) in towers.iter().enumerate() {
            let e = elastic(&tower.material);
            for beam in &tower.cross_beams {
                let mut ends: Vec<usize> = (0..tower.legs.len()).map(|l| first_leg[t] + l).collect();
                crate::linalg::sort::sort_by(&mut ends, |&a, &b| legs[a].position[0].total_cmp(&legs[b].position[0]));
                for pair in ends.windows(2) {
                    let (a, b) = (&legs[pair[0]], &legs[pair[1]]);
                    let (kb, mb) = cross_beam_matrices(beam, e, b.position[0] - a.position[0]);
                    let rows = cross_beam_rows(a, b, beam.height);
                    let rows: Vec<&[(usize, f64)]> = rows.iter().map(Vec::as_slice).collect();
                    k.add_congruent(&kb, &rows);
                    m.add_congruent(&mb, &rows);
                }
            }
        }
        let mut stays = Vec::new();
        for cable in cables {
            let leg_index = first_leg[cable.tower] + cable.leg;
            let leg = &legs[leg_index];
            let [x, z] = geometry.nodes[cable.node];
            let e = elastic(&cable.material);
            let stay = Stay {
                from: [leg.position[0], leg.position[1], cable.height],
                to: [x, cable.at, z],
                area: cable.area,
                young_modulus: e.young_modulus,
                density: e.density,
                stress: cable.stress,
            };
            let (ks, ms) = stay.matrices();
            let mut rows: Vec<Vec<(usize, f64)>> =
                [column::U, column::V, column::W].iter().map(|&f| leg.point_row(f, cable.height, 0)).collect();
            rows.extend([strip::U, strip::V, strip::W].iter().map(|&d| deck.displacement_weights(cable.node, d, cable.at)));
            let rows: Vec<&[(usize, f64)]> = rows.iter().map(Vec::as_slice).collect();
            k.add_congruent(&ks, &rows);
            m.add_congruent(&ms, &rows);
            stays.push(PlacedStay { stay, leg: leg_index, node: cable.node });
        }
        let (stiffness, mass) =
            ProfileBuilder::build_pair((k, Some(&deck.stiffness_band)), (m, Some(&deck.mass_band)))?;
        Ok(BridgeModel { deck_unknowns, legs, stays, mass, stiffness })
    }

    /// Unknowns of the whole bridge.
    pub fn unknowns(&self) -> usize {
        self.mass.order()
    }

    /// The deck part of a bridge vector (its first [`BridgeModel::deck_unknowns`] entries).
    pub fn deck_part(&self, x: &DVector<f64>) -> DVector<f64> {
        x.rows(0, self.deck_unknowns).into_owned()
    }
}

/// A tie eliminated on a leg unknown: its deck row over the bridge, the tie row over the leg's
/// unknowns, and the pivot's weight in it.
type Tie = (Vec<(usize, f64)>, Vec<(usize, f64)>, f64);

/// The map of a leg's free unknowns onto the bridge's: the ties of `tower.connection` at height
/// `z` eliminated (each on the leg unknown with the largest weight in it), the others numbered
/// from `next` on.
fn tie(deck: &DeckModel, column: &ColumnModel, node: usize, tower: &Tower, z: f64, next: &mut usize) -> Vec<Vec<(usize, f64)>> {
    let free = column.unknowns();
    // Dependent leg unknown -> (deck row over the bridge, the tie row over the leg's unknowns, its pivot).
    let mut dependent: Vec<Option<Tie>> = vec![None; free];
    let mut connection = tower.connection.clone();
    crate::linalg::sort::sort(&mut connection);
    connection.dedup();
    for t in connection {
        let (family, dof) = t.families();
        let row = column.point_row(family, z, 0);
        // The tie rows of different families share no unknown (the base clamp keeps families apart).
        let &(pivot, weight) = row.iter().max_by(|a, b| a.1.abs().total_cmp(&b.1.abs())).expect("a leg reaches the deck");
        dependent[pivot] = Some((deck.displacement_weights(node, dof, tower.at), row, weight));
    }
    let mut global = vec![usize::MAX; free];
    for (j, g) in global.iter_mut().enumerate() {
        if dependent[j].is_none() {
            *g = *next;
            *next += 1;
        }
    }
    (0..free)
        .map(|j| match &dependent[j] {
            None => vec![(global[j], 1.0)],
            Some((deck_row, row, weight)) => {
                let mut out: Vec<(usize, f64)> = deck_row.iter().map(|&(i, w)| (i, w / weight)).collect();
                out.extend(row.iter().filter(|e| e.0 != j).map(|&(i, w)| (global[i], -w / weight)));
                out
            }
        })
        .collect()
}

/// Local unknowns of a cross-beam: `(u_a, w_a, theta_a, v_a, u_b, w_b, theta_b, v_b)`, legs `a`
/// (smaller x) and `b`, `theta = dw/dx = -du/dz` of the leg.
fn cross_beam_rows(a: &Leg, b: &Leg, z: f64) -> Vec<Vec<(usize, f64)>> {
    let mut rows = Vec::with_capacity(8);
    for leg in [a, b] {
        rows.push(leg.point_row(column::U, z, 0));
        rows.push(leg.point_row(column::W, z, 0));
        rows.push(leg.point_row(column::U, z, 1).into_iter().map(|(j, w)| (j, -w)).collect());
        rows.push(leg.point_row(column::V, z, 0));
    }
    rows
}

/// Stiffness [N/m] and consistent mass [kg] of a cross-beam of length `l` [m] on the unknowns of
/// [`cross_beam_rows`]: axial `E A / l`, Hermite bending `E I / l^3` on (w, theta) at both ends;
/// mass `rho A l / 420` Hermite on (w, theta), `rho A l / 6 [[2, 1], [1, 2]]` on u and v.
fn cross_beam_matrices(beam: &CrossBeam, e: Elastic, l: f64) -> (DMatrix<f64>, DMatrix<f64>) {
    let mut k = DMatrix::zeros(8, 8);
    let mut m = DMatrix::zeros(8, 8);
    let (ua, wa, ta, va, ub, wb, tb, vb) = (0, 1, 2, 3, 4, 5, 6, 7);
    let axial = e.young_modulus * beam.area / l;
    let ei = e.young_modulus * beam.inertia / l.powi(3);
    let total = e.density * beam.area * l;
    for (i, j, s) in [(ua, ua, 1.0), (ub, ub, 1.0), (ua, ub, -1.0), (ub, ua, -1.0)] {
        k[(i, j)] += axial * s;
    }
    let bend = [wa, ta, wb, tb];
    let kb = [
        [12.0, 6.0 * l, -12.0, 6.0 * l],
        [6.0 * l, 4.0 * l * l, -6.0 * l, 2.0 * l * l],
        [-12.0, -6.0 * l, 12.0, -6.0 * l],
        [6.0 * l, 2.0 * l * l, -6.0 * l, 4.0 * l * l],
    ];
    let mb = [
        [156.0, 22.0 * l, 54.0, -13.0 * l],
        [22.0 * l, 4.0 * l * l, 13.0 * l, -3.0 * l * l],
        [54.0, 13.0 * l, 156.0, -22.0 * l],
        [-13.0 * l, -3.0 * l * l, -22.0 * l, 4.0 * l * l],
    ];
    for p in 0..4 {
        for q in 0..4 {
            k[(bend[p], bend[q])] += ei * kb[p][q];
            m[(bend[p], bend[q])] += total / 420.0 * mb[p][q];
        }
    }
    for (a, b) in [(ua, ub), (va, vb)] {
        m[(a, a)] += total / 3.0;
        m[(b, b)] += total / 3.0;
        m[(a, b)] += total / 6.0;
        m[(b, a)] += total / 6.0;
    }
    (k, m)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Round-off relative to the largest stiffness entry.
    const TOL: f64 = 1e-12;

    #[test]
    fn cross_beam_takes_rigid_motions_without_energy() {
        let beam = CrossBeam { height: 50.0, area: 4.0, inertia: 3.0 };
        let (k, m) = cross_beam_matrices(&beam, Elastic { young_modulus: 3.5e10, density: 2500.0 }, 12.0);
        let kmax = k.amax();
        // Rotation r about the y axis: u = r z, w = -r x, so a leg's du/dz = r and the beam's
        // dw/dx = -r = -du/dz (the convention of `cross_beam_rows`); legs at x = 3 and 15, z = 50.
        let r = 1e-3;
        let (xa, xb, z) = (3.0, 15.0, 50.0);
        let d = DVector::from_vec(vec![r * z, -r * xa, -r, 0.0, r * z, -r * xb, -r, 0.0]);
        assert!((&k * &d).amax() < TOL * kmax * r * 100.0);
        // Translations along x, y, z too; the mass of a translation is rho A L.
        for t in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]] {
            let d = DVector::from_vec(vec![t[0], t[2], 0.0, t[1], t[0], t[2], 0.0, t[1]]);
            assert!((&k * &d).amax() < TOL * kmax);
            assert!(((d.transpose() * &m * &d)[0] / (2500.0 * 4.0 * 12.0) - 1.0).abs() < TOL);
        }
        // A slope of the wrong sign at one end bends the beam.
        let bent = DVector::from_vec(vec![r * z, -r * xa, r, 0.0, r * z, -r * xb, -r, 0.0]);
        assert!((bent.transpose() * &k * &bent)[0] > 1.0);
    }
}
