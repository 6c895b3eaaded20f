//! Multi-mode flutter of a modal model: the natural modes of any bridge, given at nodes along the
//! deck ([`crate::model::modal`]), in the multi-mode system of the strip decks ([`ModalSystem`]).
//!
//! Each mode `i` with nodal shape `phi_i(y) = (p, h, alpha)_i` and generalised mass `M_i` is
//! scaled to unit generalised mass, `psi_i = phi_i / sqrt(M_i)`, so that (Jain, Jones & Scanlan,
//! J. Wind Eng. Ind. Aerodyn. 60 (1996) 69-80; paper Eq. 48-52)
//!
//! ```text
//! eta'' + (diag(2 zeta_i omega_i) - C_ae) eta' + (diag(omega_i^2) - K_ae) eta = 0,
//! K_ae[i][j] = int psi_i(y)^T K_aer(U, K) psi_j(y) dy,   C_ae likewise,
//! ```
//!
//! with `K_aer`, `C_aer` the notes' 3x3 line matrices on `(p, h, alpha)` (all 18 derivatives,
//! moved to the modes' axis `modal.elastic_axis` by [`aero::shift_axis`]; a table's `axis` is
//! then read with `x` from the leading edge and `z` from the modes' axis). `K_aer` depends
//! on `y` only through the local deck width: element `e` between two nodes has the width `B_e`
//! (`modal.segments`, else `modal.width`) and its derivatives at its own reduced frequency
//! `K_e = B_e omega / U`, so
//!
//! ```text
//! K_ae = sum_g sum_ab K_aer,ab(U, K_g; B_g) G^g_ab,   G^g_ab[i][j] = int_{B(y) = B_g} psi_i,a psi_j,b dy:
//! ```
//!
//! nine Gram matrices per distinct width `B_g` (one set for a uniform deck), independent of `U`
//! and `K`. They are computed once per run ([`modal_system`]); each evaluation of the sweep only
//! forms the 3x3 `K_aer`, `C_aer` per width and adds the Gram matrices up
//! ([`ModalSystem::matrices`]). The rule integrates element by element:
//!
//! * `consistent`: shapes linear between nodes and the products integrated exactly, on an element
//!   of length `l` between nodes `r`, `s`: `l/3 (f_r g_r + f_s g_s) + l/6 (f_r g_s + f_s g_r)`;
//! * `trapezoidal`: `l/2 (f_r g_r + f_s g_s)` per element, i.e. `sum_r w_r f_r g_r` with `w_r`
//!   half the length of the elements beside node `r`.
//!
//! Both are second order in the node spacing; they agree as the nodes get denser
//! (`tests/modal_model.rs`). The Gram matrices are those of the strip decks' section motion
//! ([`crate::structure::section_load`]), so the modal model and the strip decks share one kernel,
//! [`ModalSystem`].

use nalgebra::{DMatrix, DVector};
use serde_json::{json, Value};

use super::*;
use crate::model::{Integration, ModalModel};
use crate::structure::modal::ModeShape;

/// The integration weights of a rule over the elements `e` (between nodes `e` and `e + 1`) for
/// which `on(e)` holds, as a symmetric tridiagonal matrix on the nodes: `(diagonal,
/// off-diagonal)`, so that `int f g dy = f^T G g` over those elements for nodal values `f`, `g`.
fn integration_weights(positions: &[f64], rule: Integration, on: impl Fn(usize) -> bool) -> (Vec<f64>, Vec<f64>) {
    let n = positions.len();
    let mut diagonal = vec![0.0; n];
    let mut off = vec![0.0; n.saturating_sub(1)];
    for e in (0..n.saturating_sub(1)).filter(|&e| on(e)) {
        let l = positions[e + 1] - positions[e];
        match rule {
            Integration::Consistent => {
                diagonal[e] += l / 3.0;
                diagonal[e + 1] += l / 3.0;
                off[e] += l / 6.0;
            }
            Integration::Trapezoidal => {
                diagonal[e] += l / 2.0;
                diagonal[e + 1] += l / 2.0;
            }
        }
    }
    (diagonal, off)
}

/// `A^T G B` for the tridiagonal `G = (diagonal, off)` of [`integration_weights`].
fn gram(a: &DMatrix<f64>, (diagonal, off): &(Vec<f64>, Vec<f64>), b: &DMatrix<f64>) -> DMatrix<f64> {
    let mut gb = DMatrix::zeros(b.nrows(), b.ncols());
    for r in 0..b.nrows() {
        let mut row = b.row(r) * diagonal[r];
        if r > 0 {
            row += b.row(r - 1) * off[r - 1];
        }
        if r + 1 < b.nrows() {
            row += b.row(r + 1) * off[r];
        }
        gb.set_row(r, &row);
    }
    a.transpose() * gb
}

/// Kind of a modal model's mode: the largest of `int p^2`, `int h^2` and `(B/2)^2 int alpha^2`.
fn kind_of(m: &ModalModel, mode: &crate::model::ModalMode, weights: &(Vec<f64>, Vec<f64>)) -> ModeKind {
    let column = |v: &Vec<f64>| DMatrix::from_fn(m.positions.len(), 1, |r, _| v.get(r).copied().unwrap_or(0.0));
    let energy = |v: &Vec<f64>| gram(&column(v), weights, &column(v))[(0, 0)];
    let b = m.width / 2.0;
    let (p, h, a) = (energy(&mode.lateral), energy(&mode.vertical), b * b * energy(&mode.torsion));
    if p > h && p > a {
        ModeKind::Lateral
    } else if h >= a {
        ModeKind::Heave
    } else {
        ModeKind::Torsion
    }
}

/// The modes of a modal model as the analysis reports them (number from 1, the given names).
pub(super) fn modal_modes(m: &ModalModel) -> Vec<Mode> {
    let weights = integration_weights(&m.positions, m.integration, |_| true);
    m.modes
        .iter()
        .enumerate()
        .map(|(i, mode)| {
            let w = 2.0 * std::f64::consts::PI * mode.frequency_hz;
            let mut e = DVector::zeros(m.modes.len());
            e[i] = 1.0;
            Mode {
                number: i + 1,
                frequency_hz: mode.frequency_hz,
                angular_frequency: w,
                shape: mode.label(i + 1),
                kind: kind_of(m, mode, &weights),
                symmetric: None,
                vector: e,
            }
        })
        .collect()
}

/// The shapes at the nodes, in the modes' own normalisation, for plotting.
pub(super) fn modal_shapes(m: &ModalModel) -> Vec<NumberedShape> {
    m.modes
        .iter()
        .enumerate()
        .map(|(i, mode)| {
            let at = |c: usize| (0..m.positions.len()).map(|r| mode.at(r)[c]).collect();
            NumberedShape { number: i + 1, shape: ModeShape { y: m.positions.clone(), u: at(0), w: at(1), rotation: at(2) } }
        })
        .collect()
}

/// The chosen modes (1-based numbers): `analysis.modes`, or every mode.
fn chosen(model: &Model, m: &ModalModel) -> Vec<usize> {
    model.analysis.modes.clone().unwrap_or_else(|| (1..=m.modes.len()).collect())
}

/// The multi-mode system of the chosen modes (module docs).
pub(super) fn modal_system<'a>(model: &'a Model, m: &ModalModel, used: &[usize]) -> Result<ModalSystem<'a>> {
    let n = m.positions.len();
    let elements = m.element_widths();
    // Component a (p, h, alpha) of each used mode, scaled to unit generalised mass.
    let components: Vec<DMatrix<f64>> = (0..3)
        .map(|a| {
            DMatrix::from_fn(n, used.len(), |r, c| {
                let mode = &m.modes[used[c] - 1];
                mode.at(r)[a] / mode.generalized_mass.sqrt()
            })
        })
        .collect();
    let mut widths: Vec<f64> = Vec::new();
    for &b in &elements {
        if !widths.contains(&b) {
            widths.push(b);
        }
    }
    let groups = widths
        .into_iter()
        .map(|width| {
            let weights = integration_weights(&m.positions, m.integration, |e| elements[e] == width);
            WidthGroup { width, basis: std::array::from_fn(|a| std::array::from_fn(|b| gram(&components[a], &weights, &components[b]))) }
        })
        .collect();
    let omega: Vec<f64> = used.iter().map(|&k| 2.0 * std::f64::consts::PI * m.modes[k - 1].frequency_hz).collect();
    let damping = used
        .iter()
        .zip(&omega)
        .map(|(&k, w)| 2.0 * m.modes[k - 1].damping_ratio.unwrap_or(model.damping_ratio) * w)
        .collect();
    let forces = Forces::new(model, aero::Reference { width: m.width, offset: m.elastic_axis, mid_width: None, height: 0.0 })?;
    Ok(ModalSystem { forces, width: m.width, omega, damping, groups })
}

/// Selberg, Rocard and van der Put with the equivalent mass and inertia per unit length of the first
/// heave and torsion modes, `m = M_h / int h^2 dy`, `I = M_t / int alpha^2 dy`.
fn modal_estimates(model: &Model, m: &ModalModel, modes: &[Mode]) -> EstimatesResult {
    let weights = integration_weights(&m.positions, m.integration, |_| true);
    let first = |kind| modes.iter().find(|x| x.kind == kind);
    let (Some(h), Some(t)) = (first(ModeKind::Heave), first(ModeKind::Torsion)) else {
        return EstimatesResult::none(&missing_modes(first(ModeKind::Heave).is_some(), first(ModeKind::Torsion).is_some(), modes.len()));
    };
    let integral = |mode: &crate::model::ModalMode, c: usize| {
        let v = DMatrix::from_fn(m.positions.len(), 1, |r, _| mode.at(r)[c]);
        gram(&v, &weights, &v)[(0, 0)]
    };
    let (hm, tm) = (&m.modes[h.number - 1], &m.modes[t.number - 1]);
    estimates(&crate::aero::estimates::SectionProperties {
        width: m.width,
        mass: hm.generalized_mass / integral(hm, 1),
        mass_moment: tm.generalized_mass / integral(tm, 2),
        heave_frequency_hz: h.frequency_hz,
        torsion_frequency_hz: t.frequency_hz,
        air_density: model.air_density,
    })
}

/// The whole run of a modal model (as [`run`] for a deck in multi-mode).
pub(super) fn run_modal(model: &Model, m: &ModalModel, speeds: &[f64], progress: &mut dyn FnMut(f64) -> bool) -> Result<RunResult> {
    let modes = modal_modes(m);
    let used = chosen(model, m);
    let system = modal_system(model, m, &used)?;
    let starts: Vec<BranchStart> = used
        .iter()
        .enumerate()
        .map(|(i, &k)| {
            let mut e = DVector::zeros(used.len());
            e[i] = 1.0;
            branch_start(&modes[k - 1], e)
        })
        .collect();
    let sweep = sweep_of(model, &system, &starts, speeds, progress);
    let mut warnings: Vec<String> = sweep.warnings.clone();
    let mut notes = sweep.notes.clone();
    let widths = m.element_widths();
    let (narrowest, widest) = widths.iter().fold((f64::INFINITY, 0.0_f64), |(a, b), &w| (a.min(w), b.max(w)));
    if let Some(c) = table_coverage_over(model, &sweep, narrowest, widest) {
        c.file(&mut warnings, &mut notes);
    }
    let divergence = system.divergence_speed()?.filter(|u| *u <= model.wind_speed.to);
    let flutter_mode = sweep.critical.as_ref().map(|c| {
        let eta = &c.point.vector;
        let along = |comp: usize| -> Vec<Complex<f64>> {
            (0..m.positions.len())
                .map(|r| {
                    used.iter().enumerate().map(|(i, &k)| eta[i] * (m.modes[k - 1].at(r)[comp] / m.modes[k - 1].generalized_mass.sqrt())).sum()
                })
                .collect()
        };
        flutter_mode(m.positions.clone(), along(1), along(2), m.width / 2.0)
    });
    let estimates = modal_estimates(model, m, &modes);
    Ok(RunResult { unknowns: used.len(), section_properties: None, built_beams: Vec::new(), flutter: flutter_result(&sweep, divergence, flutter_mode, m.width), modes, estimates, warnings, notes, buffeting: None })
}

/// A modal model's system at wind speed `U` and reduced frequency `K`, as its sweep uses it: the
/// chosen mode numbers, the structural `(K_s, C_s)` and the aerodynamic `(K_ae, C_ae)` on the
/// modes scaled to unit generalised mass (for the working panel).
pub fn modal_model_matrices(model: &Model, m: &ModalModel, wind_speed: f64, k: f64) -> Result<(Vec<usize>, [DMatrix<f64>; 4])> {
    let used = chosen(model, m);
    let system = modal_system(model, m, &used)?;
    let total = system.matrices(wind_speed, k)?;
    let ks = system.structural_stiffness();
    let cs = DMatrix::from_diagonal(&DVector::from_vec(system.damping.clone()));
    let (ka, ca) = (&ks - &total.stiffness, &cs - &total.damping);
    Ok((used, [ks, cs, ka, ca]))
}

/// Default number of nodes along the span of [`export_modal`] per spline section (plus one): on
/// the seed plate (10 sections, 41 nodes) the trapezoidal rule reproduces the strip deck's
/// critical speed to 5e-8, the consistent one to 5e-4 (`tests/modal_model.rs`).
pub const NODES_PER_SECTION: usize = 4;

/// A deck's natural modes as a modal model (JSON, the model format): the section motion
/// `(p, h, alpha)` the deck's self-excited forces see ([`SectionLoad::motion_at`], about the
/// reference axis [`SectionKinematics::axis_offset`]) at `nodes` equally spaced positions (default
/// [`NODES_PER_SECTION`] per section, plus one), every elastic mode computed, each scaled so its
/// largest of `|p|`, `|h|`, `(B/2) |alpha|` is 1 m with its generalised mass in that scaling; the
/// model's air, damping, derivatives (a table's `axis` moved into the modal model's coordinates:
/// `x` from the leading edge, `z` from the modes' axis) and wind speeds, and `analysis.modes` naming the modes the
/// deck's multi-mode run follows. Running it gives the deck's multi-mode result to the
/// integration rule's accuracy.
pub fn export_modal(model: &Model, nodes: Option<usize>) -> Result<Value> {
    validate::check(model, &Limits::ceiling())?;
    let setup = deck_setup(model)?;
    let deck = &setup.deck;
    let span = deck.deck.span;
    // The width the deck's run uses for K and its axis (a cross-section's extent or aero_width).
    let width = deck.width();
    let load = SectionLoad::new(deck, &setup.kinematics, model.aero_load);
    let nodes = nodes.unwrap_or(NODES_PER_SECTION * model.mesh.sections + 1).max(2);
    let positions: Vec<f64> = (0..nodes).map(|i| span * i as f64 / (nodes - 1) as f64).collect();
    let name = |m: &Mode| format!("{} {}", m.number, m.shape);
    let mut modes = Vec::new();
    for m in setup.modes.iter().filter(|m| m.kind != ModeKind::Rigid) {
        let at: Vec<[f64; 3]> = positions.iter().map(|&y| load.motion_at(&m.vector, y)).collect();
        let largest = at.iter().map(|d| d[0].abs().max(d[1].abs()).max(0.5 * width * d[2].abs())).fold(0.0, f64::max);
        let s = if largest > 0.0 { 1.0 / largest } else { 1.0 };
        modes.push(json!({
            "name": name(m),
            "frequency_hz": m.frequency_hz,
            "generalized_mass": s * s,
            "lateral": at.iter().map(|d| s * d[0]).collect::<Vec<f64>>(),
            "vertical": at.iter().map(|d| s * d[1]).collect::<Vec<f64>>(),
            "torsion": at.iter().map(|d| s * d[2]).collect::<Vec<f64>>(),
        }));
    }
    let chosen: Vec<String> = setup.chosen.iter().map(|&k| name(&setup.modes[k - 1])).collect();
    // A table's axis from the deck's coordinates to the modal model's (x from the leading edge,
    // z from the modes' axis), so that it lies where it did relative to the axis.
    let mut derivatives = model.derivatives.clone();
    if let crate::model::Derivatives::Table(t) = &mut derivatives {
        if let Some(axis) = t.axis.as_mut().filter(|a| a.len() == 2) {
            let k = &setup.kinematics;
            *axis = vec![axis[0] - k.centroid + 0.5 * width, axis[1] - k.height];
        }
    }
    Ok(json!({
        "name": "deck modes",
        "description": format!(
            "The natural modes of a strip deck ({} strips x {} sections) as a modal model: the section motion at {} nodes, trapezoidal integration.",
            model.mesh.strips, model.mesh.sections, nodes
        ),
        "modal": {
            "width": width,
            "elastic_axis": setup.kinematics.axis_offset(width),
            "positions": positions,
            "integration": "trapezoidal",
            "modes": modes,
        },
        "air_density": model.air_density,
        "damping_ratio": model.damping_ratio,
        "derivatives": serde_json::to_value(&derivatives).unwrap_or(Value::Null),
        "analysis": { "modes": chosen },
        "wind_speed": serde_json::to_value(&model.wind_speed).unwrap_or(Value::Null),
    }))
}
