//! # stripflutter
//!
//! Spline finite strip flutter analysis of long-span plates and bridge decks (Naderian, Cheung,
//! Mohammadian, Dragomirescu, *Integrated finite strip flutter analysis of bridges*, Computers and
//! Structures 212 (2019) 145-161).
//!
//! One folder per step of the method; dependencies run one way, from the model down to linear
//! algebra (`scripts/module-graph.mjs` checks that no group depends on a group above it, and that
//! this table lists what each group uses):
//!
//! | group | what | depends on |
//! | --- | --- | --- |
//! | [`analysis`] | a whole run (modes, sweep, estimates, buffeting), parameter studies, the working panel | model, buffeting, flutter, aero, structure, linalg, fields |
//! | [`output`] | plots of the results on any plotters backend | aero, linalg |
//! | [`model`] | the JSON model: types, validation, the ready-made examples | aero, buffeting, structure, linalg, fields |
//! | [`buffeting`] | the response to turbulent wind: spectra, coherence, load, transfer function with the self-excited forces, peaks | aero, flutter, fields |
//! | [`flutter`] | the aeroelastic pencil, branch iteration and continuation, critical speed, divergence | linalg |
//! | [`aero`] | Theodorsen's function (Bessel functions from `libm`), flat-plate and tabulated flutter derivatives, classical estimates | fields |
//! | [`structure`] | B-splines, strip matrices, supports, assembly, free vibration | linalg, fields |
//! | [`linalg`] | banded storage and factorisations, dense symmetric eigen kernels, the one stable sort | - |
//! | [`fields`], [`error`] | the model's field rules and choice names; error values | - |
//!
//! The front ends are thin: `src/bin/stripflutter/` (the command line on `clap`, and its benchmark) and the
//! wasm layer (`wasm`, only on `wasm32`), the only code that knows about the browser.
//!
//! Axes (notes Sec. 1): `y` along the span, `x` across the deck with the wind towards `+x`,
//! `z` up. Reduced frequency `K = B omega / U` on the full width `B`; Theodorsen's `k = K/2`.

pub mod aero;
pub mod analysis;
pub mod buffeting;
pub mod error;
pub mod fields;
pub mod flutter;
pub mod linalg;
pub mod model;
pub mod output;
pub mod structure;

#[cfg(target_arch = "wasm32")]
mod wasm;

pub use error::{Error, FieldError, Result};

/// Crate version, as in `Cargo.toml`.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
