//! The section divided into nodal lines and flat strips (CUFSM's `template` step), and the checks
//! of a cross-section's input, each problem with its JSON path.
//!
//! Nodal lines are numbered with the section's nodes first (line `n` is node `n`), then the lines
//! inside each plate in plate order, from its `from` node towards its `to` node: a plate of `k`
//! strips adds `k - 1` equally spaced lines. A flat plate deck is the special case of one row of
//! nodes at `z = 0`, every nodal line a node, strip `i` joining lines `i` and `i + 1`.

use std::collections::BTreeMap;

use super::{CrossSection, LineMass, Material};
use crate::error::FieldError;
use crate::fields::{num, rule};
use crate::structure::strip::Elasticity;
use crate::{Error, Result};

/// Path of the cross-section in the model.
pub const PATH: &str = "deck.cross_section";

/// Two nodes closer than this fraction of the section's size coincide (a strip between them would
/// have no width).
const COINCIDENT: f64 = 1e-9;

/// One flat strip of the section between two nodal lines.
#[derive(Clone, Debug, PartialEq)]
pub struct Strip {
    /// Nodal line at the strip's local `X = 0` (side i).
    pub from: usize,
    /// Nodal line at `X = 1` (side j).
    pub to: usize,
    /// Strip width b [m]
    pub width: f64,
    /// Direction cosines `(cos beta, sin beta)` of the strip's local x (from `from` to `to`) in
    /// the section's (x, z) [-]
    pub direction: [f64; 2],
    /// Membrane and bending elasticity.
    pub elasticity: Elasticity,
    /// Plate thickness t [m]
    pub thickness: f64,
    /// Mass density rho [kg/m^3]
    pub density: f64,
    /// Plate of the cross-section it belongs to (`None` for a flat plate deck).
    pub plate: Option<usize>,
}

impl Strip {
    /// Mass per unit area rho t [kg/m^2]
    pub fn mass_per_area(&self) -> f64 {
        self.density * self.thickness
    }
}

/// Nodal lines and strips of the section.
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    /// Position `[x, z]` of each nodal line [m]: the section's nodes first.
    pub lines: Vec<[f64; 2]>,
    /// Number of section nodes (lines `0 .. nodes`).
    pub nodes: usize,
    /// The strips.
    pub strips: Vec<Strip>,
    /// Non-structural line masses (their `node` is also the nodal line).
    pub line_masses: Vec<LineMass>,
    /// A flat plate deck (the simple form), not a cross-section.
    pub flat: bool,
}

impl Layout {
    /// The flat plate deck: nodal lines at `x_i` (z = 0), one strip between neighbours.
    pub fn plate(nodal_lines: &[f64], elasticity: Elasticity, thickness: f64, density: f64) -> Layout {
        let strips = nodal_lines
            .windows(2)
            .enumerate()
            .map(|(i, w)| Strip {
                from: i,
                to: i + 1,
                width: w[1] - w[0],
                direction: [1.0, 0.0],
                elasticity,
                thickness,
                density,
                plate: None,
            })
            .collect();
        Layout { lines: nodal_lines.iter().map(|&x| [x, 0.0]).collect(), nodes: nodal_lines.len(), strips, line_masses: Vec::new(), flat: true }
    }

    /// The cross-section's nodal lines and strips, after [`check`].
    pub fn section(section: &CrossSection, materials: &BTreeMap<String, Material>) -> Result<Layout> {
        let errors = check(section, materials);
        if !errors.is_empty() {
            return Err(Error::Invalid(errors));
        }
        let mut lines: Vec<[f64; 2]> = section.nodes.clone();
        let mut strips = Vec::new();
        for (p, plate) in section.plates.iter().enumerate() {
            let material = &materials[&plate.material];
            let (a, b) = (section.nodes[plate.from], section.nodes[plate.to]);
            let length = (b[0] - a[0]).hypot(b[1] - a[1]);
            let direction = [(b[0] - a[0]) / length, (b[1] - a[1]) / length];
            let count = plate.strips;
            let mut chain = vec![plate.from];
            for k in 1..count {
                let s = k as f64 / count as f64;
                lines.push([a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])]);
                chain.push(lines.len() - 1);
            }
            chain.push(plate.to);
            let elasticity = material.elasticity(plate.thickness);
            for w in chain.windows(2) {
                let (pi, pj) = (lines[w[0]], lines[w[1]]);
                strips.push(Strip {
                    from: w[0],
                    to: w[1],
                    width: (pj[0] - pi[0]).hypot(pj[1] - pi[1]),
                    direction,
                    elasticity,
                    thickness: plate.thickness,
                    density: material.density,
                    plate: Some(p),
                });
            }
        }
        Ok(Layout { lines, nodes: section.nodes.len(), strips, line_masses: section.line_masses.clone(), flat: false })
    }

    /// Extent of the section in x, `(x_min, x_max)` [m]
    pub fn extent(&self) -> (f64, f64) {
        self.lines.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| (lo.min(p[0]), hi.max(p[0])))
    }

    /// The default reference node (loaded line): the middle nodal line of a flat plate; of a
    /// cross-section the top-surface node (highest z) nearest mid-width, the lowest index on a tie.
    pub fn reference_node(&self) -> usize {
        if self.flat {
            return (self.lines.len() - 1) / 2;
        }
        let (lo, hi) = self.extent();
        let mid = 0.5 * (lo + hi);
        let nodes = &self.lines[..self.nodes];
        let top = nodes.iter().map(|p| p[1]).fold(f64::NEG_INFINITY, f64::max);
        let size = self.size();
        let mut best = 0;
        let mut distance = f64::INFINITY;
        for (n, p) in nodes.iter().enumerate() {
            let d = (p[0] - mid).abs();
            if p[1] >= top - COINCIDENT * size && d < distance - COINCIDENT * size {
                best = n;
                distance = d;
            }
        }
        best
    }

    /// Largest extent of the section in x or z [m]
    pub fn size(&self) -> f64 {
        let (lo, hi) = self.extent();
        let (zlo, zhi) = self.lines.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| (a.min(p[1]), b.max(p[1])));
        (hi - lo).max(zhi - zlo)
    }
}

/// Largest ratio of a line mass to the plates' own mass per length (and of a line mass moment to
/// that mass times the section's extent squared). Surfacing and barriers weigh about as much as
/// the steel (the Great Belt box: 3 times); 1e300 kg/m made the mass matrix lose its positive
/// definiteness to round-off; 1e8 refuses units gone far astray, well before that.
pub const LINE_MASS_RATIO: f64 = 1e8;

/// `None` when a plate of thickness `t` [m] between nodes `a` and `b` is thinner than it is wide
/// (a plate, and far from overflowing E t^3), else the rule in words.
pub fn thin(t: f64, a: [f64; 2], b: [f64; 2]) -> Option<String> {
    let width = (b[0] - a[0]).hypot(b[1] - a[1]);
    (width.is_finite() && t >= width).then(|| format!("must be less than the plate's width ({} m): a plate is thin", num(width)))
}

/// Every problem of a cross-section's input, each with its JSON path: coordinates, node indices
/// (out of range, a plate joining a node to itself), thickness (below the plate's width) and strips, materials (unknown
/// names, each material's fields), nodes no plate uses, coincident nodes, and a section in more
/// than one piece.
pub fn check(section: &CrossSection, materials: &BTreeMap<String, Material>) -> Vec<FieldError> {
    let mut e = Vec::new();
    let count = section.nodes.len();
    if count < 2 {
        e.push(FieldError::new(format!("{PATH}.nodes"), format!("{count} nodes"), "must hold at least two nodes"));
    }
    for (k, p) in section.nodes.iter().enumerate() {
        for (c, v) in p.iter().enumerate() {
            if !v.is_finite() {
                e.push(FieldError::new(format!("{PATH}.nodes[{k}][{c}]"), num(*v), "must be a finite number"));
            }
        }
    }
    if section.plates.is_empty() {
        e.push(FieldError::new(format!("{PATH}.plates"), "[]", "must hold at least one plate"));
    }
    let mut used = vec![false; count];
    // Structural mass per length of the plates rho b t [kg/m], the scale of the line masses.
    let mut structural = 0.0;
    let mut parent: Vec<usize> = (0..count).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    for (i, plate) in section.plates.iter().enumerate() {
        let path = format!("{PATH}.plates[{i}]");
        let mut ends_ok = true;
        for (name, n) in [("from", plate.from), ("to", plate.to)] {
            if n >= count {
                ends_ok = false;
                e.push(FieldError::new(
                    format!("{path}.{name}"),
                    n,
                    format!("no such node: the section has nodes 0 to {}", count.saturating_sub(1)),
                ));
            }
        }
        if plate.from == plate.to {
            ends_ok = false;
            e.push(FieldError::new(format!("{path}.to"), plate.to, "joins the node to itself: a plate joins two different nodes"));
        }
        if let Some(r) = rule("deck.cross_section.plates.thickness", plate.thickness) {
            e.push(FieldError::new(format!("{path}.thickness"), num(plate.thickness), r));
        } else if ends_ok {
            if let Some(r) = thin(plate.thickness, section.nodes[plate.from], section.nodes[plate.to]) {
                e.push(FieldError::new(format!("{path}.thickness"), num(plate.thickness), r));
            }
        }
        if let Some(r) = rule("deck.cross_section.plates.strips", plate.strips as f64) {
            e.push(FieldError::new(format!("{path}.strips"), plate.strips, r));
        }
        if !materials.contains_key(&plate.material) {
            let names: Vec<&str> = materials.keys().map(String::as_str).collect();
            e.push(FieldError::new(
                format!("{path}.material"),
                format!("\"{}\"", plate.material),
                if names.is_empty() {
                    "unknown material: deck.materials names none".to_string()
                } else {
                    format!("unknown material; deck.materials names {}", names.join(", "))
                },
            ));
        }
        if ends_ok {
            used[plate.from] = true;
            used[plate.to] = true;
            let (a, b) = (root(&mut parent, plate.from), root(&mut parent, plate.to));
            parent[a] = b;
            let (p, q) = (section.nodes[plate.from], section.nodes[plate.to]);
            let size = section.nodes.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs())).max(1.0);
            let width = (q[0] - p[0]).hypot(q[1] - p[1]);
            if width <= COINCIDENT * size {
                e.push(FieldError::new(
                    format!("{path}.to"),
                    plate.to,
                    format!("node {} is at the same place as node {}: the plate has no width", plate.to, plate.from),
                ));
            }
            if let Some(m) = materials.get(&plate.material) {
                structural += m.density * width * plate.thickness;
            }
        }
    }
    for (k, u) in used.iter().enumerate() {
        if !u && !section.plates.is_empty() {
            e.push(FieldError::new(format!("{PATH}.nodes[{k}]"), format!("{:?}", section.nodes[k]), "no plate uses this node"));
        }
    }
    if count > 0 && used.iter().all(|&u| u) {
        let first = root(&mut parent, 0);
        let apart: Vec<usize> = (0..count).filter(|&k| root(&mut parent, k) != first).collect();
        if !apart.is_empty() {
            e.push(FieldError::new(
                format!("{PATH}.plates"),
                format!("{} plates", section.plates.len()),
                format!("the section is in more than one piece: nodes {apart:?} are not joined to node 0 by plates"),
            ));
        }
    }
    for (i, m) in section.line_masses.iter().enumerate() {
        let path = format!("{PATH}.line_masses[{i}]");
        if m.node >= count {
            e.push(FieldError::new(format!("{path}.node"), m.node, format!("no such node: the section has nodes 0 to {}", count.saturating_sub(1))));
        }
        let extent = section.nodes.iter().fold(0.0f64, |a, p| a.max(p[0].abs()).max(p[1].abs()));
        for (name, v, reference, unit) in
            [("mass", m.mass, structural, "kg/m"), ("mass_moment", m.mass_moment, structural * extent * extent, "kg m2/m")]
        {
            if let Some(r) = rule(&format!("deck.cross_section.line_masses.{name}"), v) {
                e.push(FieldError::new(format!("{path}.{name}"), num(v), r));
            } else if reference.is_finite() && reference > 0.0 && v > LINE_MASS_RATIO * reference {
                e.push(FieldError::new(
                    format!("{path}.{name}"),
                    num(v),
                    format!(
                        "is more than {LINE_MASS_RATIO:e} times the plates' own ({reference:.3e} {unit}): beyond what the analysis \
                         resolves (check the units: SI, kg/m, kg m2/m)"
                    ),
                ));
            }
        }
    }
    e.extend(check_materials("deck.materials", materials));
    e
}

/// Every problem of the materials at `path` (`deck.materials`, or a segment's), each field by its
/// rule (`deck.materials.*` in [`crate::fields::FIELDS`]).
pub fn check_materials(path: &str, materials: &BTreeMap<String, Material>) -> Vec<FieldError> {
    let mut e = Vec::new();
    for (name, m) in materials {
        for (field, v) in [
            ("young_modulus", Some(m.young_modulus)),
            ("poisson_ratio", Some(m.poisson_ratio)),
            ("density", Some(m.density)),
            ("young_modulus_across", m.young_modulus_across),
            ("shear_modulus", m.shear_modulus),
        ] {
            e.extend(v.and_then(|v| crate::fields::check_at(&format!("deck.materials.*.{field}"), format!("{path}.{name}.{field}"), v)));
        }
    }
    e
}
