//! Properties that change along the deck (`deck.segments`): a range of the deck (whole spans, or
//! `from`..`to` in y) with other plate properties than the rest: a flat plate's thickness,
//! modulus, Poisson's ratio or density; a cross-section's materials (redefined or added by name),
//! plate thicknesses and materials, and non-structural line masses. The geometry (nodes, plates,
//! strips) is the deck's own everywhere, so the nodal lines run straight through every change.
//!
//! The strip matrices are integrals along y (notes Sec. 3), `k = sum over sections of
//! int_section B^T D(y) B dy`, with `D` and `rho t` constant on each section: a knot sits at
//! every change (at both ends of every range inside the deck) and each section takes the
//! properties of the range it lies in. Where the bending stiffness jumps, the curvature of the
//! true mode jumps too (`E I w''` is continuous, `w''` is not); C2 cubic splines cannot follow that,
//! and the frequencies then converge only as `h` instead of `h^4`. `mesh.knots_at_changes`
//! repeats the knot at each change ([`KnotsAtChanges`]) to restore the rate (the convergence
//! study is `tests/convergence_stepped_beam.rs`).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::error::FieldError;
use crate::fields::{check_at, num, Choice};
use crate::structure::section::{LineMass, Material};
use crate::structure::spans::END_TOLERANCE;

/// Path of the segments in the model.
pub const PATH: &str = "deck.segments";

/// One range of the deck with its own properties (`deck.segments[k]`). Fields left out keep the
/// deck's own values.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Segment {
    /// Label, e.g. `"side spans"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// The spans it covers, by index along the deck (0 = the first span from y = 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spans: Option<Vec<usize>>,
    /// Start of the range y_0 [m] (instead of `spans`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub from: Option<f64>,
    /// End of the range y_1 [m] (instead of `spans`), y_1 > y_0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub to: Option<f64>,
    /// Plate thickness t [m] (flat plate)
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub thickness: Option<f64>,
    /// Young's modulus E [Pa] (flat plate)
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub young_modulus: Option<f64>,
    /// Poisson's ratio nu [-] (flat plate)
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub poisson_ratio: Option<f64>,
    /// Mass density rho [kg/m^3] (flat plate)
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub density: Option<f64>,
    /// Materials in this range (cross-section): a name of `deck.materials` is redefined here, a new
    /// name may be given to plates in `plates`.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub materials: BTreeMap<String, Material>,
    /// Plates with another thickness or material in this range (cross-section).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub plates: Vec<PlateChange>,
    /// The line masses in this range, replacing the section's (cross-section; `[]` for none).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub line_masses: Option<Vec<LineMass>>,
    /// Beam properties in this range (a deck given by `beam`): its box is built at the deck's
    /// depth into `plates`, `materials` and `line_masses`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub beam: Option<crate::structure::section::beam::BeamDeck>,
}

/// A plate of the cross-section with another thickness or material in a segment.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlateChange {
    /// Index of the plate in `deck.cross_section.plates`.
    pub plate: usize,
    /// Plate thickness t [m]
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub thickness: Option<f64>,
    /// Name of its material (in `deck.materials` or the segment's `materials`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub material: Option<String>,
}

/// How many times the knot at a change of properties is repeated (`mesh.knots_at_changes`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum KnotsAtChanges {
    /// One knot: the splines stay C2 across the change (the curvature cannot jump: frequencies
    /// converge as h).
    Single,
    /// A double knot: C1 (value and slope continuous, the curvature free to jump, as the exact
    /// mode's does): the h^4 rate of a uniform deck comes back.
    #[default]
    Double,
    /// A triple knot: C0 for the in-plane families u and v (their slopes jump too where the
    /// membrane stiffness does), with the slopes of w and theta tied across the knot so that the
    /// plate stays conforming (C1 in w).
    Triple,
}

impl Choice for KnotsAtChanges {
    const ALL: &'static [KnotsAtChanges] = &[KnotsAtChanges::Single, KnotsAtChanges::Double, KnotsAtChanges::Triple];
}

impl KnotsAtChanges {
    /// Copies of the knot at a change.
    pub fn multiplicity(self) -> usize {
        match self {
            KnotsAtChanges::Single => 1,
            KnotsAtChanges::Double => 2,
            KnotsAtChanges::Triple => 3,
        }
    }
}

/// A range `[from, to]` of y [m] where segment `segment` applies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Zone {
    /// Start y_0 [m]
    pub from: f64,
    /// End y_1 [m]
    pub to: f64,
    /// Index in `deck.segments`.
    pub segment: usize,
}

/// The ranges of every segment, sorted along the deck, for a deck of spans `lengths` [m]
/// (problems pushed to `errors`: no range or two, a span that does not exist, a range off the deck
/// or of no length, two segments that overlap). Spans next to each other in one segment make one
/// range.
pub fn zones(segments: &[Segment], lengths: &[f64], errors: &mut Vec<FieldError>) -> Vec<Zone> {
    let length: f64 = lengths.iter().sum();
    let starts: Vec<f64> = lengths.iter().scan(0.0, |y, l| {
        let s = *y;
        *y += l;
        Some(s)
    }).collect();
    let tol = END_TOLERANCE * length;
    let mut out: Vec<Zone> = Vec::new();
    for (k, s) in segments.iter().enumerate() {
        let path = format!("{PATH}[{k}]");
        match (&s.spans, s.from, s.to) {
            (Some(list), None, None) => {
                if list.is_empty() {
                    errors.push(FieldError::new(format!("{path}.spans"), "[]", "must name at least one span"));
                }
                let mut sorted = list.clone();
                crate::linalg::sort::sort(&mut sorted);
                for (i, &span) in list.iter().enumerate() {
                    if span >= lengths.len() {
                        errors.push(FieldError::new(
                            format!("{path}.spans[{i}]"),
                            span,
                            format!("no such span: the deck has spans 0 to {}", lengths.len().saturating_sub(1)),
                        ));
                    } else if list[..i].contains(&span) {
                        errors.push(FieldError::new(format!("{path}.spans[{i}]"), span, "names a span twice"));
                    }
                }
                sorted.dedup();
                for span in sorted.into_iter().filter(|&j| j < lengths.len()) {
                    let (from, to) = (starts[span], starts[span] + lengths[span]);
                    match out.last_mut() {
                        Some(z) if z.segment == k && z.to == from => z.to = to,
                        _ => out.push(Zone { from, to: if span + 1 == lengths.len() { length } else { to }, segment: k }),
                    }
                }
            }
            (None, Some(from), Some(to)) => {
                let mut ok = true;
                for (name, y) in [("from", from), ("to", to)] {
                    if !(y.is_finite() && y >= -tol && y <= length + tol) {
                        errors.push(FieldError::new(format!("{path}.{name}"), num(y), format!("must lie on the deck, 0 to {} m", num(length))));
                        ok = false;
                    }
                }
                if ok && to <= from + tol {
                    errors.push(FieldError::new(format!("{path}.to"), num(to), format!("must be greater than from ({} m)", num(from))));
                    ok = false;
                }
                if ok {
                    // Ends within rounding of the deck's ends or a joint are set there exactly (no
                    // section of almost no length beside a joint).
                    let snap = |y: f64| starts.iter().copied().chain([length]).find(|b| (y - b).abs() <= tol).unwrap_or(y);
                    out.push(Zone { from: snap(from), to: snap(to), segment: k });
                }
            }
            (None, None, None) => errors.push(FieldError::new(path, "{...}", "must say where it applies: spans, or from and to [m]")),
            (Some(_), _, _) => errors.push(FieldError::new(format!("{path}.spans"), "[...]", "give spans, or from and to, not both")),
            (None, Some(_), None) => errors.push(FieldError::new(format!("{path}.to"), "missing", "is required with from")),
            (None, None, Some(_)) => errors.push(FieldError::new(format!("{path}.from"), "missing", "is required with to")),
        }
    }
    crate::linalg::sort::sort_by(&mut out, |a, b| a.from.total_cmp(&b.from).then(a.segment.cmp(&b.segment)));
    for pair in out.windows(2) {
        if pair[1].from < pair[0].to - tol {
            let (a, b) = (pair[0].segment.min(pair[1].segment), pair[0].segment.max(pair[1].segment));
            errors.push(FieldError::new(
                format!("{PATH}[{b}]"),
                format!("{} to {} m", num(pair[1].from), num(pair[1].to)),
                format!("overlaps deck.segments[{a}] ({} to {} m): a point of the deck has one set of properties", num(pair[0].from), num(pair[0].to)),
            ));
        }
    }
    out
}

/// The positions inside the deck (0 < y < L) where properties change: the ends of every zone,
/// sorted, each once.
pub fn changes(zones: &[Zone], length: f64) -> Vec<f64> {
    let tol = END_TOLERANCE * length;
    let mut out: Vec<f64> = zones.iter().flat_map(|z| [z.from, z.to]).filter(|&y| y > tol && y < length - tol).collect();
    crate::linalg::sort::sort_by(&mut out, f64::total_cmp);
    out.dedup_by(|a, b| (*a - *b).abs() <= tol);
    out
}

/// The segment whose zone holds the section `[a, b]` (its middle), if any.
pub fn segment_of(zones: &[Zone], a: f64, b: f64) -> Option<usize> {
    let mid = 0.5 * (a + b);
    zones.iter().find(|z| z.from <= mid && mid <= z.to).map(|z| z.segment)
}

/// The problem of a flat plate's thickness `t` [m] at `path` that is not below the deck's width
/// `B` [m] (a finite `t` in its range; `B` finite): the one rule for `deck.thickness` and a flat
/// deck's `deck.segments[k].thickness`.
pub fn flat_thickness(path: impl Into<String>, thickness: f64, width: f64) -> Option<FieldError> {
    (thickness.is_finite() && width.is_finite() && thickness >= width)
        .then(|| FieldError::new(path, num(thickness), format!("must be less than the width ({}): the deck is a thin plate", num(width))))
}

/// The checks of the segments' properties against the deck (every problem pushed to `errors`):
/// on a flat plate only its four fields, on a cross-section only materials, plates and line
/// masses; each number by its field's rule, thicknesses below the plate's width (`width` [m] for
/// a flat plate); plates, nodes and material names that exist.
pub fn check_properties(
    segments: &[Segment],
    cross_section: Option<&crate::structure::section::CrossSection>,
    materials: &BTreeMap<String, Material>,
    width: f64,
    errors: &mut Vec<FieldError>,
) {
    for (k, s) in segments.iter().enumerate() {
        let path = format!("{PATH}[{k}]");
        let plate_fields = [("thickness", s.thickness), ("young_modulus", s.young_modulus), ("poisson_ratio", s.poisson_ratio), ("density", s.density)];
        match cross_section {
            None => {
                for (name, value) in plate_fields {
                    if let Some(v) = value {
                        errors.extend(check_at(&format!("{PATH}.{name}"), format!("{path}.{name}"), v));
                    }
                }
                errors.extend(s.thickness.and_then(|t| flat_thickness(format!("{path}.thickness"), t, width)));
                for (name, given) in [("materials", !s.materials.is_empty()), ("plates", !s.plates.is_empty()), ("line_masses", s.line_masses.is_some())] {
                    if given {
                        errors.push(FieldError::new(format!("{path}.{name}"), "[...]", "belongs to a cross-section deck: a flat plate's segment gives thickness, young_modulus, poisson_ratio or density"));
                    }
                }
            }
            Some(section) => {
                for (name, value) in plate_fields {
                    if let Some(v) = value {
                        errors.push(FieldError::new(format!("{path}.{name}"), num(v), "belongs to a flat plate deck: a cross-section's segment gives materials, plates or line_masses"));
                    }
                }
                errors.extend(crate::structure::section::geometry::check_materials(&format!("{path}.materials"), &s.materials));
                for (i, change) in s.plates.iter().enumerate() {
                    let p = format!("{path}.plates[{i}]");
                    if change.plate >= section.plates.len() {
                        errors.push(FieldError::new(
                            format!("{p}.plate"),
                            change.plate,
                            format!("no such plate: the section has plates 0 to {}", section.plates.len().saturating_sub(1)),
                        ));
                    } else if s.plates[..i].iter().any(|c| c.plate == change.plate) {
                        errors.push(FieldError::new(format!("{p}.plate"), change.plate, "names a plate twice in one segment"));
                    }
                    if let Some(t) = change.thickness {
                        if let Some(e) = check_at("deck.segments.plates.thickness", format!("{p}.thickness"), t) {
                            errors.push(e);
                        } else if let Some(plate) = section.plates.get(change.plate) {
                            let node = |n: usize| section.nodes.get(n).copied().unwrap_or([f64::NAN; 2]);
                            if let Some(r) = crate::structure::section::geometry::thin(t, node(plate.from), node(plate.to)) {
                                errors.push(FieldError::new(format!("{p}.thickness"), num(t), r));
                            }
                        }
                    }
                    if let Some(name) = &change.material {
                        if !materials.contains_key(name) && !s.materials.contains_key(name) {
                            let mut known: Vec<&str> = materials.keys().chain(s.materials.keys()).map(String::as_str).collect();
                            crate::linalg::sort::sort(&mut known);
                            known.dedup();
                            errors.push(FieldError::new(
                                format!("{p}.material"),
                                format!("\"{name}\""),
                                format!("unknown material: name one of deck.materials or this segment's materials ({})", known.join(", ")),
                            ));
                        }
                    }
                }
                for (i, lm) in s.line_masses.iter().flatten().enumerate() {
                    let p = format!("{path}.line_masses[{i}]");
                    if lm.node >= section.nodes.len() {
                        errors.push(FieldError::new(
                            format!("{p}.node"),
                            lm.node,
                            format!("no such node: the section has nodes 0 to {}", section.nodes.len().saturating_sub(1)),
                        ));
                    }
                    for (field, v) in [("mass", lm.mass), ("mass_moment", lm.mass_moment)] {
                        errors.extend(check_at(&format!("deck.cross_section.line_masses.{field}"), format!("{p}.{field}"), v));
                    }
                }
            }
        }
    }
}

/// The deck as it is inside segment `s`: the flat plate's fields or the cross-section's plates,
/// materials and line masses replaced by the segment's (spans, supports and everything else
/// unchanged; no segments of its own).
pub fn deck_in(deck: &crate::structure::deck::Deck, s: &Segment) -> crate::structure::deck::Deck {
    let mut d = deck.clone();
    d.segments = Vec::new();
    d.thickness = s.thickness.unwrap_or(d.thickness);
    d.young_modulus = s.young_modulus.unwrap_or(d.young_modulus);
    d.poisson_ratio = s.poisson_ratio.unwrap_or(d.poisson_ratio);
    d.density = s.density.unwrap_or(d.density);
    d.materials.extend(s.materials.iter().map(|(k, v)| (k.clone(), v.clone())));
    if let Some(section) = d.cross_section.as_mut() {
        for change in &s.plates {
            if let Some(p) = section.plates.get_mut(change.plate) {
                p.thickness = change.thickness.unwrap_or(p.thickness);
                if let Some(m) = &change.material {
                    p.material = m.clone();
                }
            }
        }
        if let Some(list) = &s.line_masses {
            section.line_masses = list.clone();
        }
    }
    d
}

/// Knots with the knot at each change (positions `changes`, each a knot of `knots`) repeated to
/// `multiplicity` copies; also the new index of each old knot (the last copy of a repeated one,
/// so that the section after it has a length).
pub fn repeat_at(knots: &[f64], changes: &[f64], multiplicity: usize) -> (Vec<f64>, Vec<usize>) {
    let mut out = Vec::with_capacity(knots.len() + changes.len() * multiplicity);
    let mut index = Vec::with_capacity(knots.len());
    for &y in knots {
        let copies = if changes.contains(&y) { multiplicity.max(1) } else { 1 };
        out.extend(std::iter::repeat_n(y, copies));
        index.push(out.len() - 1);
    }
    (out, index)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spans(list: &[usize]) -> Segment {
        Segment { spans: Some(list.to_vec()), ..Segment::default() }
    }

    fn range(from: f64, to: f64) -> Segment {
        Segment { from: Some(from), to: Some(to), ..Segment::default() }
    }

    #[test]
    fn neighbouring_spans_make_one_zone_and_changes_lie_inside() {
        let mut e = Vec::new();
        let lengths = [80.0, 80.0, 430.0, 80.0, 80.0];
        let z = zones(&[spans(&[4, 0, 1, 3])], &lengths, &mut e);
        assert!(e.is_empty(), "{e:?}");
        assert_eq!(z.len(), 2);
        assert_eq!((z[0].from, z[0].to), (0.0, 160.0));
        assert_eq!((z[1].from, z[1].to), (590.0, 750.0));
        assert_eq!(changes(&z, 750.0), vec![160.0, 590.0]);
        assert_eq!(segment_of(&z, 100.0, 110.0), Some(0));
        assert_eq!(segment_of(&z, 300.0, 310.0), None);
    }

    #[test]
    fn overlaps_ranges_off_the_deck_and_bad_spans_are_named() {
        let mut e = Vec::new();
        zones(&[range(0.0, 100.0), range(90.0, 150.0), range(-5.0, 10.0), spans(&[7]), range(50.0, 40.0), Segment::default()], &[200.0], &mut e);
        let fields: Vec<&str> = e.iter().map(|x| x.field.as_str()).collect();
        for f in ["deck.segments[1]", "deck.segments[2].from", "deck.segments[3].spans[0]", "deck.segments[4].to", "deck.segments[5]"] {
            assert!(fields.contains(&f), "{f} not in {fields:?}");
        }
        assert!(e.iter().any(|x| x.rule.contains("overlaps deck.segments[0]")), "{e:?}");
    }

    #[test]
    fn ends_within_rounding_of_a_joint_are_set_on_it() {
        let mut e = Vec::new();
        let z = zones(&[range(120.0 + 1e-9, 200.0)], &[120.0, 80.0], &mut e);
        assert!(e.is_empty());
        assert_eq!((z[0].from, z[0].to), (120.0, 200.0));
        assert_eq!(changes(&z, 200.0), vec![120.0]);
    }

    #[test]
    fn repeated_knots_point_old_indices_at_the_last_copy() {
        let (k, index) = repeat_at(&[0.0, 1.0, 2.0, 3.0], &[2.0], 3);
        assert_eq!(k, vec![0.0, 1.0, 2.0, 2.0, 2.0, 3.0]);
        assert_eq!(index, vec![0, 1, 4, 5]);
    }
}
