//! The structure: spline finite strips from shape functions to natural modes (paper Sec. 3-4.5,
//! notes Sec. 2-4), one step per module, in the order the method takes them:
//!
//! [`deck`] (what the step takes: plate or cross-section, spans, mesh, supports, diaphragms) ->
//! [`section`] (the cross-section's nodal lines and strips, its properties, the strips' rotation)
//! -> [`segments`] (properties that change along the deck) -> [`spans`] (knots along a continuous deck) -> [`splines`] (longitudinal cubic B-splines) ->
//! [`quadrature`] -> [`strip`] (strip stiffness and mass) -> [`supports`] (supports and
//! diaphragms by elimination) -> [`assembly`] (global banded matrices) -> [`modal`] (free
//! vibration). The aerodynamic side: [`kinematics`] (the rigid-body motion of the cross-section
//! that the self-excited forces see) -> [`section_load`] (those forces on the unknowns).
//! The bridge around the deck: [`column`] (column strips: towers, piers) and [`cable`] (cable
//! strips: stays) joined to it in [`bridge`]. The beam and plate formulas the tests
//! compare with are the tests' own (`tests/common/closed_form.rs`).

pub mod assembly;
pub mod bridge;
pub mod cable;
pub mod column;
pub mod deck;
pub mod kinematics;
pub mod modal;
pub mod quadrature;
pub mod section;
pub mod section_load;
pub mod segments;
pub mod spans;
pub mod splines;
pub mod strip;
pub mod supports;
