//! Cross-sections made of flat plates, as in folded-plate strip codes (CUFSM's nodes and
//! elements): the input ([`CrossSection`]: nodes `[x, z]`, plates between them, non-structural line
//! masses; [`Material`]s by name), its checks and its division into nodal lines and strips
//! ([`geometry`]), the section properties the strips give ([`properties`]), and the rotation of a
//! flat shell strip from its own axes into the section's ([`rotation`]).
//!
//! Axes of the section: `x` across from the windward edge, `z` up, `y` along the span. Each nodal
//! line carries `u` (along x), `v` (along y), `w` (along z) and `theta`, the rotation about the
//! span axis taken positive from x towards z (for a flat plate `theta = dw/dx`).

pub mod beam;
pub mod geometry;
pub mod properties;
pub mod rotation;

use serde::{Deserialize, Serialize};

pub use geometry::{Layout, Strip};
pub use properties::SectionProperties;

/// A cross-section of flat plates (`deck.cross_section`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CrossSection {
    /// Nodes `[x, z]` in the section plane [m]: x across from the windward edge, z up.
    pub nodes: Vec<[f64; 2]>,
    /// Plates, each joining two nodes.
    pub plates: Vec<Plate>,
    /// Non-structural masses along nodes (surfacing, barriers, cables).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub line_masses: Vec<LineMass>,
}

/// One flat plate of a cross-section.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Plate {
    /// Index of the node at the plate's start.
    pub from: usize,
    /// Index of the node at its end.
    pub to: usize,
    /// Plate thickness t [m]
    pub thickness: f64,
    /// Name of its material in `deck.materials`.
    pub material: String,
    /// Number of strips across the plate.
    #[serde(default = "default_plate_strips")]
    pub strips: usize,
}

fn default_plate_strips() -> usize {
    crate::fields::default_of("deck.cross_section.plates.strips") as usize
}

/// A non-structural mass per unit length along a node (it moves with the node in u, v and w).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LineMass {
    /// Index of the node.
    pub node: usize,
    /// Mass per unit length m [kg/m]
    pub mass: f64,
    /// Mass moment about the node per unit length J [kg m^2/m]
    #[serde(default)]
    pub mass_moment: f64,
}

/// A plate material: isotropic, or orthotropic for an equivalent plate (a truss side as a shear
/// panel, an orthotropic steel deck).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Material {
    /// Young's modulus along the span E_y [Pa]
    pub young_modulus: f64,
    /// Poisson's ratio nu [-], in (-1, 0.5)
    pub poisson_ratio: f64,
    /// Mass density rho [kg/m^3]
    pub density: f64,
    /// Young's modulus across the plate, in the section plane E_x [Pa]; default E_y
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub young_modulus_across: Option<f64>,
    /// In-plane shear modulus G [Pa]; default E_y / (2 (1 + nu))
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shear_modulus: Option<f64>,
}

impl Material {
    /// Membrane and bending elasticity of a plate of this material and thickness `t` [m]:
    /// isotropic unless `young_modulus_across` or `shear_modulus` is given (then
    /// [`crate::structure::strip::Elasticity::orthotropic`]).
    pub fn elasticity(&self, thickness: f64) -> crate::structure::strip::Elasticity {
        use crate::structure::strip::Elasticity;
        if self.young_modulus_across.is_none() && self.shear_modulus.is_none() {
            return Elasticity::isotropic(self.young_modulus, self.poisson_ratio, thickness);
        }
        let across = self.young_modulus_across.unwrap_or(self.young_modulus);
        let shear = self.shear_modulus.unwrap_or(self.young_modulus / (2.0 * (1.0 + self.poisson_ratio)));
        Elasticity::orthotropic(self.young_modulus, across, self.poisson_ratio, shear, thickness)
    }
}
