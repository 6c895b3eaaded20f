//! What the structure step takes as input: the deck (a flat plate, or a cross-section of plates
//! with its materials), its spans, the mesh, the supports, the diaphragms and the spline
//! discretisation of the line load (SI units). The JSON names of these fields are those of
//! `docs/model-format.md`; the whole model ([`crate::model::Model`]) holds them.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::fields::{self, Choice};
pub use crate::structure::section::beam::{BeamDeck, BuiltBeam, SoftWall};
pub use crate::structure::section::{CrossSection, LineMass, Material, Plate};
pub use crate::structure::segments::{KnotsAtChanges, PlateChange, Segment};

/// The deck: the simple form is one isotropic flat plate (`width`, `thickness`, `young_modulus`,
/// `poisson_ratio`, `density`); the general form a `cross_section` of plates with their
/// `materials`; or a `beam` (its properties, with `width` and `materials`), built into a
/// cross-section when parsed. Either runs over one `span` or the list `spans` (continuous over the joints).
/// The plate fields are zero (absent) in the general form.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Deck {
    /// Span L [m] (one span; 0 when `spans` is given)
    #[serde(default, skip_serializing_if = "is_zero")]
    pub span: f64,
    /// Deck width B [m] (flat plate)
    #[serde(default, skip_serializing_if = "is_zero")]
    pub width: f64,
    /// Plate thickness t [m] (flat plate)
    #[serde(default, skip_serializing_if = "is_zero")]
    pub thickness: f64,
    /// Young's modulus E [Pa] (flat plate)
    #[serde(default, skip_serializing_if = "is_zero")]
    pub young_modulus: f64,
    /// Poisson's ratio nu [-], in (-1, 0.5) (flat plate)
    #[serde(default, skip_serializing_if = "is_zero")]
    pub poisson_ratio: f64,
    /// Mass density rho [kg/m^3] (flat plate)
    #[serde(default, skip_serializing_if = "is_zero")]
    pub density: f64,
    /// Span lengths L_1 .. L_s [m] of a continuous deck, supported at every joint.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spans: Option<Vec<f64>>,
    /// Cross-section of plates (the general form).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cross_section: Option<CrossSection>,
    /// Beam properties (a third form): the tool builds the equivalent section
    /// ([`crate::structure::section::beam`]) into `cross_section` when the model is parsed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub beam: Option<BeamDeck>,
    /// The sections built from `beam` and the segments' beams, beside the properties asked for
    /// (filled by [`crate::structure::section::beam::build_deck`]; not part of the JSON).
    #[serde(skip)]
    pub built_beams: Vec<BuiltBeam>,
    /// Materials of the cross-section's plates, by name.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub materials: BTreeMap<String, Material>,
    /// Diaphragms and cross-frames that hold the section's shape (default: at every support).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub diaphragms: Option<Diaphragms>,
    /// Width B for the flutter derivatives [m]; default the extent of the section in x.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub aero_width: Option<f64>,
    /// Ranges of the deck with other properties than the rest (default none).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub segments: Vec<Segment>,
    /// How the knot at each change of properties is repeated (default double).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub knots_at_changes: Option<KnotsAtChanges>,
}

fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

impl Deck {
    /// The span lengths L_1 .. L_s [m]: `spans`, or the one `span`.
    pub fn span_lengths(&self) -> Vec<f64> {
        self.spans.clone().unwrap_or_else(|| vec![self.span])
    }

    /// Total length of the deck sum L_i [m].
    pub fn length(&self) -> f64 {
        self.span_lengths().iter().sum()
    }
}

/// Where the cross-section is held in its own plane (`deck.diaphragms`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Diaphragms {
    /// `"supports"`, `"none"` or `"continuous"`.
    Named(NamedDiaphragms),
    /// Diaphragms at these positions y [m] along the deck.
    At(Vec<f64>),
}

/// The named diaphragm layouts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NamedDiaphragms {
    /// A diaphragm at every support (start, end and every joint).
    Supports,
    /// None: the section distorts freely.
    None,
    /// Closely spaced cross-frames: the section keeps its shape in its own plane everywhere
    /// (the in-plane motion of every node is the rigid motion of the section; warping v is free).
    Continuous,
}

/// Mesh: strips across the width, spline sections along the deck.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(from = "MeshInput", into = "MeshInput")]
pub struct Mesh {
    /// Number of strips across the width (flat plate; a cross-section gives them per plate).
    pub strips: usize,
    /// Number of spline sections along the whole deck (over several spans: spread in proportion
    /// to their lengths, at least one per span, unless `per_span` is given).
    pub sections: usize,
    /// Sections in each span (JSON: `mesh.sections` written as a list); `sections` is their sum.
    pub per_span: Option<Vec<usize>>,
    /// Optional nodal-line positions x [m] from the leading edge, `strips + 1` values from 0 to B.
    pub nodal_lines: Option<Vec<f64>>,
    /// Optional knot positions y [m] along the deck, `sections + 1` values from 0 to L (unequal sections).
    pub knots: Option<Vec<f64>>,
}

/// `mesh.sections` as written: one count for the deck or a list with one per span.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
enum SectionCount {
    Total(usize),
    PerSpan(Vec<usize>),
}

/// The JSON form of [`Mesh`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct MeshInput {
    #[serde(default = "default_strips")]
    strips: usize,
    #[serde(default = "default_sections")]
    sections: SectionCount,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    nodal_lines: Option<Vec<f64>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    knots: Option<Vec<f64>>,
}

impl From<MeshInput> for Mesh {
    fn from(m: MeshInput) -> Mesh {
        let (sections, per_span) = match m.sections {
            SectionCount::Total(n) => (n, None),
            SectionCount::PerSpan(list) => (list.iter().fold(0usize, |a, &b| a.saturating_add(b)), Some(list)),
        };
        Mesh { strips: m.strips, sections, per_span, nodal_lines: m.nodal_lines, knots: m.knots }
    }
}

impl From<Mesh> for MeshInput {
    fn from(m: Mesh) -> MeshInput {
        let sections = match m.per_span {
            Some(list) => SectionCount::PerSpan(list),
            None => SectionCount::Total(m.sections),
        };
        MeshInput { strips: m.strips, sections, nodal_lines: m.nodal_lines, knots: m.knots }
    }
}

fn default_strips() -> usize {
    fields::default_of("mesh.strips") as usize
}
fn default_sections() -> SectionCount {
    SectionCount::Total(fields::default_of("mesh.sections") as usize)
}

impl Mesh {
    /// `strips` strips and `sections` equal sections, nothing else given.
    pub fn uniform(strips: usize, sections: usize) -> Mesh {
        Mesh { strips, sections, per_span: None, nodal_lines: None, knots: None }
    }
}

impl Default for Mesh {
    fn default() -> Self {
        Mesh::uniform(default_strips(), fields::default_of("mesh.sections") as usize)
    }
}

/// One displacement quantity at an end line that a support may restrain.
///
/// `value` entries restrain the quantity itself along the end line, `slope` entries its derivative
/// along the span d/dy.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Restraint {
    /// Lateral displacement u (across the deck, along x).
    U,
    /// du/dy
    DuDy,
    /// Longitudinal displacement v (along the span, y).
    V,
    /// dv/dy
    DvDy,
    /// v at one point only (mid-width of a flat plate, the axial centroid of a cross-section):
    /// stops the deck sliding along the span and nothing else (the end may still rotate and warp).
    VMid,
    /// Vertical displacement w (z, up).
    W,
    /// dw/dy
    DwDy,
    /// theta = dw/dx, slope across the deck.
    Theta,
    /// dtheta/dy
    DthetaDy,
}

impl Choice for Restraint {
    const ALL: &'static [Restraint] = {
        use Restraint::*;
        &[U, DuDy, V, DvDy, VMid, W, DwDy, Theta, DthetaDy]
    };
}

/// Support condition at one end of the deck or at a joint between spans.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Support {
    /// `"simply_supported"`, `"clamped"`, `"free"`, or `"simply_supported_v_free"`, on every node.
    Named(NamedSupport),
    /// `{"restrain": ["u", "w", "theta"], "nodes": [0, 3]}`: the restrained quantities, at the given
    /// section nodes (default: every node).
    Custom {
        /// The restrained quantities.
        restrain: Vec<Restraint>,
        /// Section nodes on bearings (default: all).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        nodes: Option<Vec<usize>>,
    },
    /// `{"support": "simply_supported", "nodes": [2, 3]}`: a named condition at the given nodes.
    Bearings {
        /// The named condition.
        support: NamedSupport,
        /// Section nodes on bearings.
        nodes: Vec<usize>,
    },
}

/// The named end conditions.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NamedSupport {
    /// u = w = theta = 0 on the bearings; v = 0 at the start end only, at one point (`VMid`), so
    /// the section may warp and rotate.
    SimplySupported,
    /// u = w = theta = 0, v free (the paper's plate has this at both ends, hence its 0 Hz mode).
    SimplySupportedVFree,
    /// u = v = w = theta = 0 and dw/dy = dtheta/dy = 0 on the bearings: no displacement and no
    /// slope dw/dy anywhere across the end line.
    Clamped,
    /// Nothing restrained.
    Free,
}

impl Choice for NamedSupport {
    const ALL: &'static [NamedSupport] = {
        use NamedSupport::*;
        &[SimplySupported, SimplySupportedVFree, Clamped, Free]
    };
}

/// Where a support sits along the deck.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum End {
    /// y = 0
    Start,
    /// y = L
    End,
    /// A joint between two spans (named supports restrain there what they restrain at the end).
    Joint,
}

impl Support {
    /// The restrained quantities of this support at the given place, sorted.
    pub fn restraints(&self, end: End) -> Vec<Restraint> {
        use Restraint::*;
        let named = |n: NamedSupport| match n {
            NamedSupport::SimplySupported => match end {
                End::Start => vec![U, VMid, W, Theta],
                End::End | End::Joint => vec![U, W, Theta],
            },
            NamedSupport::SimplySupportedVFree => vec![U, W, Theta],
            NamedSupport::Clamped => vec![U, V, W, Theta, DwDy, DthetaDy],
            NamedSupport::Free => vec![],
        };
        let mut r = match self {
            Support::Named(n) | Support::Bearings { support: n, .. } => named(*n),
            Support::Custom { restrain, .. } => restrain.clone(),
        };
        crate::linalg::sort::sort(&mut r);
        r.dedup();
        r
    }

    /// The section nodes on bearings, `None` for every node.
    pub fn nodes(&self) -> Option<&[usize]> {
        match self {
            Support::Named(_) => None,
            Support::Custom { nodes, .. } => nodes.as_deref(),
            Support::Bearings { nodes, .. } => Some(nodes),
        }
    }
}

/// Supports at the interior joints: one for all, or one per joint.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Interior {
    /// The same support at every joint.
    All(Support),
    /// One support per joint, in order along the deck.
    Each(Vec<Support>),
}

/// Supports at both ends and at the joints between spans.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Supports {
    /// At y = 0.
    pub start: Support,
    /// At y = L.
    pub end: Support,
    /// At the joints between spans (default: simply supported at every joint).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub interior: Option<Interior>,
}

impl Supports {
    /// Supports at the two ends of one span.
    pub fn ends(start: Support, end: Support) -> Supports {
        Supports { start, end, interior: None }
    }

    /// The support at joint `k` (0-based) between spans.
    pub fn joint(&self, k: usize) -> Support {
        match &self.interior {
            None => Support::Named(NamedSupport::SimplySupported),
            Some(Interior::All(s)) => s.clone(),
            Some(Interior::Each(list)) => list.get(k).cloned().unwrap_or(Support::Named(NamedSupport::SimplySupported)),
        }
    }
}

impl Default for Supports {
    fn default() -> Self {
        Supports::ends(Support::Named(NamedSupport::SimplySupported), Support::Named(NamedSupport::SimplySupported))
    }
}

/// Spline discretisation of the self-excited line load (notes Sec. 6).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AeroLoad {
    /// Generalised force int phi_m phi_n dy (A c)_n.
    #[default]
    Consistent,
    /// The paper's diagonal (int phi_m dy) (A c)_m.
    Lumped,
}

impl Choice for AeroLoad {
    const ALL: &'static [AeroLoad] = &[AeroLoad::Consistent, AeroLoad::Lumped];
}

impl Choice for NamedDiaphragms {
    const ALL: &'static [NamedDiaphragms] = &[NamedDiaphragms::Supports, NamedDiaphragms::None, NamedDiaphragms::Continuous];
}
