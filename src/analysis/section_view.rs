//! The deck's cross-section as the page draws it: its nodal lines `[x, z]` and strips, and the
//! in-plane motion of every nodal line (u across, w up, the section's axes) at one span position,
//! for each natural mode and for the flutter mode; and, before any run, the section's properties
//! and its reference node for the cross-section editor.
//!
//! Each mode is shown where its in-plane motion is largest: the span position `y`, among
//! [`super::SHAPE_SAMPLES`] equally spaced ones, that maximises `sum over nodal lines (u^2 + w^2)`
//! (for the complex flutter mode `|u|^2 + |w|^2`). The displacements are the splines' values on
//! the nodal lines ([`DeckModel::displacement`]); a drawing joins them by straight strips (the
//! strips' own bending between nodal lines, cubic across each strip, is not drawn).

use nalgebra::{Complex, DVector};
use serde::Serialize;

use super::{loaded_node, SHAPE_SAMPLES};
use crate::model::Model;
use crate::structure::assembly::DeckModel;
use crate::structure::modal::Mode;
use crate::structure::section::{properties::properties, Layout, SectionProperties};
use crate::Result;

/// Components of [`DeckModel::displacement`]: u across, w up.
const U: usize = 0;
const W: usize = 2;

/// The cross-section and its motion in each mode.
#[derive(Clone, Debug, Serialize)]
pub struct SectionView {
    /// Nodal lines `[x, z]` [m]: the section's nodes first (line n is node n; a flat plate's
    /// nodal lines from the windward edge), then the lines inside plates.
    pub lines: Vec<[f64; 2]>,
    /// Number of section nodes (the first `nodes` lines).
    pub nodes: usize,
    /// Strips as `[from, to]` nodal lines.
    pub strips: Vec<[usize; 2]>,
    /// The deck width B of the run's derivatives and reduced frequency [m]
    pub width: f64,
    /// Each natural mode's in-plane motion where it is largest, in the mode's own normalisation
    /// (mass-normalised, as the run computes it).
    pub modes: Vec<SectionShape>,
    /// The flutter mode's in-plane motion where it is largest, normalised and phased as the run's
    /// `flutter_mode` (after a run that found flutter).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flutter: Option<SectionMotion>,
    /// The sections built from beam properties (`deck.beam`, the segments' beams) beside the
    /// properties asked for, with what they could not match (empty for other decks).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub beams: Vec<crate::structure::section::beam::BuiltBeam>,
}

/// A real mode's in-plane motion of the nodal lines at one span position.
#[derive(Clone, Debug, Serialize)]
pub struct SectionShape {
    /// Mode number.
    pub number: usize,
    /// Span position y [m]
    pub y: f64,
    /// Across displacement u of each nodal line [m]
    pub u: Vec<f64>,
    /// Vertical displacement w (up) of each nodal line [m]
    pub w: Vec<f64>,
}

/// A complex mode's in-plane motion of the nodal lines at one span position: the displacement at
/// phase `t` is `Re((real + i imag) e^{i t})`.
#[derive(Clone, Debug, Serialize)]
pub struct SectionMotion {
    /// Span position y [m]
    pub y: f64,
    /// Real part of u of each nodal line [m]
    pub u_real: Vec<f64>,
    /// Imaginary part of u [m]
    pub u_imag: Vec<f64>,
    /// Real part of w of each nodal line [m]
    pub w_real: Vec<f64>,
    /// Imaginary part of w [m]
    pub w_imag: Vec<f64>,
}

/// The section view of a built deck, its `modes` and the normalised flutter vector.
pub fn section_view(deck: &DeckModel, modes: &[Mode], flutter: Option<&DVector<Complex<f64>>>) -> SectionView {
    let layout = &deck.layout;
    let lines = layout.lines.len();
    let ys: Vec<f64> = (0..SHAPE_SAMPLES).map(|k| deck.length() * k as f64 / (SHAPE_SAMPLES - 1) as f64).collect();
    let modes = modes
        .iter()
        .map(|m| {
            let y = largest(&ys, |y| (0..lines).map(|l| in_plane(deck.displacement(&m.vector, l, y))).sum());
            let d: Vec<[f64; 4]> = (0..lines).map(|l| deck.displacement(&m.vector, l, y)).collect();
            SectionShape { number: m.number, y, u: d.iter().map(|d| d[U]).collect(), w: d.iter().map(|d| d[W]).collect() }
        })
        .collect();
    let flutter = flutter.map(|v| {
        let (re, im) = (v.map(|c| c.re), v.map(|c| c.im));
        let at = |y: f64| -> Vec<([f64; 4], [f64; 4])> { (0..lines).map(|l| (deck.displacement(&re, l, y), deck.displacement(&im, l, y))).collect() };
        let y = largest(&ys, |y| at(y).iter().map(|(a, b)| in_plane(*a) + in_plane(*b)).sum());
        let d = at(y);
        SectionMotion {
            y,
            u_real: d.iter().map(|(a, _)| a[U]).collect(),
            u_imag: d.iter().map(|(_, b)| b[U]).collect(),
            w_real: d.iter().map(|(a, _)| a[W]).collect(),
            w_imag: d.iter().map(|(_, b)| b[W]).collect(),
        }
    });
    SectionView {
        lines: layout.lines.clone(),
        nodes: if layout.flat { lines } else { layout.nodes },
        strips: layout.strips.iter().map(|s| [s.from, s.to]).collect(),
        width: deck.width(),
        modes,
        flutter,
        beams: deck.deck.built_beams.clone(),
    }
}

/// `u^2 + w^2` of a displacement `[u, v, w, theta]`.
fn in_plane(d: [f64; 4]) -> f64 {
    d[U] * d[U] + d[W] * d[W]
}

/// The position among `ys` where `size` is largest (the first on a tie).
fn largest(ys: &[f64], size: impl Fn(f64) -> f64) -> f64 {
    let mut best = (ys[0], f64::NEG_INFINITY);
    for &y in ys {
        let s = size(y);
        if s > best.1 {
            best = (y, s);
        }
    }
    best.0
}

/// A cross-section's properties and reference node, as the editor shows them before a run.
#[derive(Clone, Debug, Serialize)]
pub struct SectionSummary {
    /// The properties from the strips (as the run reports them).
    pub properties: SectionProperties,
    /// The section node of the reference axis (`loaded_line` or its default).
    pub loaded_node: usize,
    /// The properties of the section inside each of `deck.segments`, in their order (issue 24:
    /// the editor shows every segment's, not only the base section's).
    pub segments: Vec<SegmentProperties>,
    /// The built section (nodes, plates) of a deck given by its beam properties, for drawing.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub built_section: Option<crate::structure::section::CrossSection>,
    /// The sections built from beam properties beside the properties asked for, with what they
    /// could not match (empty for other decks).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub beams: Vec<crate::structure::section::beam::BuiltBeam>,
}

/// The section's properties inside one deck segment: its plates, materials and line masses
/// replaced by the segment's ([`crate::structure::segments::deck_in`]).
#[derive(Clone, Debug, Serialize)]
pub struct SegmentProperties {
    /// The segment's name, if it has one.
    pub name: Option<String>,
    /// Its range along the deck y [m] (`from`, `to`), when given so.
    pub range: Option<[f64; 2]>,
    /// Its spans, by index, when given so.
    pub spans: Option<Vec<usize>>,
    /// The properties from its strips.
    pub properties: SectionProperties,
}

/// The summary of a deck made of plates; `None` for a flat plate, a section or a modal model.
/// `model` is validated ([`super::parse`]).
pub fn section_summary(model: &Model) -> Result<Option<SectionSummary>> {
    let Some(deck) = &model.deck else { return Ok(None) };
    let Some(section) = &deck.cross_section else { return Ok(None) };
    let layout = Layout::section(section, &deck.materials)?;
    let mut segments = Vec::new();
    for s in &deck.segments {
        let inside = crate::structure::segments::deck_in(deck, s);
        let Some(cs) = &inside.cross_section else { continue };
        let range = s.from.zip(s.to).map(|(a, b)| [a, b]);
        segments.push(SegmentProperties {
            name: s.name.clone(),
            range,
            spans: s.spans.clone(),
            properties: properties(&Layout::section(cs, &inside.materials)?)?,
        });
    }
    let built_section = deck.beam.is_some().then(|| section.clone());
    Ok(Some(SectionSummary { properties: properties(&layout)?, loaded_node: loaded_node(model, &layout)?, segments, built_section, beams: deck.built_beams.clone() }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    /// The editor's properties are the run's: the box-girder preset's `section_properties`.
    #[test]
    fn editor_properties_are_the_runs() {
        let value = crate::model::examples::example("box-girder").unwrap();
        let (model, _) = super::super::parse(&value).unwrap();
        let summary = section_summary(&model).unwrap().unwrap();
        let deck = DeckModel::build(model.deck.as_ref().unwrap(), &model.mesh, &model.supports).unwrap();
        assert_eq!(summary.properties, deck.properties().unwrap());
        assert_eq!(summary.loaded_node, deck.layout.reference_node());
    }

    /// Each segment's properties are those of the deck written with the segment's plates as its
    /// own (the JSON edited by hand here, not through `deck_in`): the box girder with thicker
    /// plates on its first 150 m.
    #[test]
    fn segment_properties_are_the_section_written_with_the_segments_plates() {
        let mut value = crate::model::examples::example("box-girder").unwrap();
        value["deck"]["segments"] = serde_json::json!([{"name": "side spans", "from": 0.0, "to": 150.0,
            "plates": [{"plate": 0, "thickness": 0.04, "material": "steel"},
                       {"plate": 2, "thickness": 0.03, "material": "steel"}]}]);
        let (model, _) = super::super::parse(&value).unwrap();
        let summary = section_summary(&model).unwrap().unwrap();
        assert_eq!(summary.segments.len(), 1);
        let mut side = value.clone();
        let seg = value["deck"]["segments"][0].clone();
        for change in seg["plates"].as_array().unwrap() {
            let i = change["plate"].as_u64().unwrap() as usize;
            side["deck"]["cross_section"]["plates"][i]["thickness"] = change["thickness"].clone();
            side["deck"]["cross_section"]["plates"][i]["material"] = change["material"].clone();
        }
        side["deck"].as_object_mut().unwrap().remove("segments");
        let (side_model, _) = super::super::parse(&side).unwrap();
        let whole = section_summary(&side_model).unwrap().unwrap();
        assert_eq!(summary.segments[0].properties, whole.properties);
        assert_eq!(summary.segments[0].name.as_deref(), Some("side spans"));
        assert_eq!(summary.segments[0].range, Some([0.0, 150.0]));
        // The segment's section is not the base section's (the check has teeth).
        assert!((summary.segments[0].properties.mass / summary.properties.mass - 1.0).abs() > 0.05);
    }

    /// The flutter mode's section motion is phased and scaled as the run's `flutter_mode`: with
    /// continuous diaphragms the section moves rigidly, so the loaded node's w is the heave at the
    /// reference axis, h e^{i phase_h}, at the same span position.
    #[test]
    fn flutter_section_motion_agrees_with_the_flutter_mode() {
        let mut value = crate::model::examples::example("box-girder").unwrap();
        value["wind_speed"] = json!({"from": 120.0, "to": 140.0, "step": 4.0});
        value["mesh"] = json!({"sections": 8});
        let (model, _) = super::super::parse(&value).unwrap();
        let a = super::super::analyse(&model, &mut |_| true).unwrap();
        let fm = a.run.flutter.flutter_mode.as_ref().expect("the box girder flutters near 133 m/s");
        let motion = a.section.as_ref().unwrap().flutter.as_ref().unwrap();
        let k = fm.y.iter().position(|&y| y == motion.y).expect("the section's y is one of the flutter mode's samples");
        let node = section_summary(&model).unwrap().unwrap().loaded_node;
        let w = Complex::new(motion.w_real[node], motion.w_imag[node]);
        let h = Complex::from_polar(fm.heave_amplitude[k], fm.heave_phase[k].unwrap());
        // The same vector through two evaluations of the splines (the section load's map and the
        // displacements): rounding of sums over a few dozen terms.
        const SAME_VECTOR: f64 = 1e-9;
        assert!((w - h).norm() <= SAME_VECTOR * h.norm(), "w at the loaded node {w} vs the flutter mode's heave {h}");
    }

    /// A rigid heave of the whole section shows as the same w on every nodal line, no u.
    #[test]
    fn heave_mode_draws_as_a_translated_section() {
        let model = json!({"deck": {"span": 100.0, "cross_section": {
            "nodes": [[0.0, 0.0], [10.0, 0.0], [10.0, -2.0], [0.0, -2.0]],
            "plates": [{"from": 0, "to": 1, "thickness": 0.02, "material": "s", "strips": 2},
                       {"from": 1, "to": 2, "thickness": 0.02, "material": "s"},
                       {"from": 2, "to": 3, "thickness": 0.02, "material": "s", "strips": 2},
                       {"from": 3, "to": 0, "thickness": 0.02, "material": "s"}]},
            "materials": {"s": {"young_modulus": 2.1e11, "poisson_ratio": 0.3, "density": 7850.0}},
            "diaphragms": "continuous"}, "modes": 4,
            "supports": {"start": "simply_supported_v_free", "end": "simply_supported_v_free"}});
        let (model, _) = super::super::parse(&model).unwrap();
        let deck = DeckModel::build(model.deck.as_ref().unwrap(), &model.mesh, &model.supports).unwrap();
        let modes = crate::structure::modal::natural_modes(&deck, 4).unwrap();
        let heave = modes.iter().find(|m| m.kind == crate::structure::modal::ModeKind::Heave).unwrap();
        let view = section_view(&deck, std::slice::from_ref(heave), None);
        let s = &view.modes[0];
        // A first heave mode of a simply supported span is largest at mid-span.
        assert!((s.y - 50.0).abs() < 1e-9, "y = {}", s.y);
        assert_eq!(view.lines.len(), 6);
        let big = s.w[0].abs();
        // Continuous diaphragms hold the section's shape; a doubly symmetric box with symmetric
        // supports (v free at both ends: the default fixes v at one node, off the axis of symmetry)
        // has no coupling of heave to sway or twist: every line moves by the same w to rounding.
        const ROUNDING: f64 = 1e-9;
        for l in 0..view.lines.len() {
            assert!((s.w[l] - s.w[0]).abs() <= ROUNDING * big, "line {l}: w {} vs {}", s.w[l], s.w[0]);
            assert!(s.u[l].abs() <= ROUNDING * big, "line {l}: u {} w {}", s.u[l], s.w[l]);
        }
    }
}
