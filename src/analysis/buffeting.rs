//! The buffeting part of a run ([`crate::buffeting`]) on the run's own system: a section's
//! degrees of freedom, a modal model's chosen modes, a deck's chosen natural modes (the
//! multi-mode basis, also when the flutter sweep is full-mode). The response exists only below
//! the system's flutter speed U_F and static divergence speed U_D: the run's and, for a
//! full-mode run, also those of the chosen modes' own multi-mode system (its sweep over the
//! run's wind speeds), the system `H(omega)` is built from; the lower limits. A deck's modes
//! are sampled at [`SAMPLES_PER_SECTION`] points per spline section, the load integrated
//! exactly between the samples; a modal model's shapes are linear between its nodes, as its
//! flutter integrals take them.
//!
//! The static coefficients and the derivatives describe one section, so their high-reduced-
//! velocity limits must agree: `K^2 A3 -> C_M'`, `K^2 H3 -> C_L'` (notes Sec. 5: the flat plate's
//! `pi/2`, `2 pi`; quasi-steady theory, [`crate::aero::quasi_steady`]). A published table in
//! another moment convention fails this in sign; the run then warns ([`sign_warnings`]).

use nalgebra::{DMatrix, DVector};

use super::*;
use crate::buffeting::{self, Geometry, Span};

/// Samples along a deck's span per spline section (plus one) of its mode shapes for the load
/// integral: the shapes are cubic between knots, linear between samples; 8 per section put the
/// interpolation error of a half sine over one section below 0.2 % (`(pi h)^2 / 8` over 8 samples
/// of a quarter wave).
pub const SAMPLES_PER_SECTION: usize = 8;

/// The stability limits of the buffeting are the run's flutter and divergence speeds ...
const RUN_LIMIT: &str = "the run's";
/// ... and, for a full-mode deck run, whose buffeting is computed on the chosen modes, that
/// basis's own multi-mode flutter and divergence speeds, named when they are the lower.
const BASIS_LIMIT: &str = "the chosen modes' (the buffeting's multi-mode basis)";

/// Reduced frequency `K = B omega / U` at which the derivatives' static limits are compared with
/// the static slopes (a table: its top row's reduced velocity instead).
const HIGH_VELOCITY_K: f64 = 0.05;

/// The buffeting of `model` after its run `run` (`setup`: a deck's structure), or `None` without
/// a `buffeting` block.
pub(super) fn run_buffeting(model: &Model, run: &mut RunResult, setup: Option<&DeckSetup>) -> Result<()> {
    let Some(input) = &model.buffeting else { return Ok(()) };
    let flutter_speed = run.flutter.critical_wind_speed;
    let divergence_speed = run.flutter.divergence_wind_speed;
    let at_mid = |lo: f64, hi: f64| if input.positions.is_empty() { vec![0.5 * (lo + hi)] } else { input.positions.clone() };
    let result = match (&model.section, &model.modal, setup) {
        (Some(section), _, _) => {
            let system = SectionSystem::new(model, section)?;
            let n = section_dim(section);
            // (h, alpha[, p]) -> (p, h, alpha): coordinate j is LINE_INDEX[j].
            let unit: [DVector<f64>; 3] = std::array::from_fn(|d| DVector::from_fn(n, |j, _| if [1, 2, 0][j] == d { 1.0 } else { 0.0 }));
            run.warnings.extend(sign_warnings(model, &system.forces, section.width)?);
            let geometry = Geometry {
                system: &system,
                width: section.width,
                axis_offset: section.elastic_axis,
                air_density: model.air_density,
                span: Span::Unit,
                points: vec![(0.0, unit)],
                lateral: n == 3,
                flutter_speed,
                divergence_speed,
                limit_source: RUN_LIMIT,
                sweep_to: model.wind_speed.to,
                mode_frequencies_hz: run.modes.iter().map(|m| m.frequency_hz).collect(),
            };
            buffeting::buffeting(input, &geometry)?
        }
        (None, Some(m), _) => {
            let used = model.analysis.modes.clone().unwrap_or_else(|| (1..=m.modes.len()).collect());
            let system = modal_system(model, m, &used)?;
            let scaled = |r: usize, d: usize, k: usize| {
                let mode = &m.modes[used[k] - 1];
                mode.at(r)[d] / mode.generalized_mass.sqrt()
            };
            let nodes = m.positions.len();
            let shapes: [DMatrix<f64>; 3] = std::array::from_fn(|d| DMatrix::from_fn(nodes, used.len(), |r, k| scaled(r, d, k)));
            let (lo, hi) = (m.positions[0], m.positions[nodes - 1]);
            let points = at_mid(lo, hi)
                .into_iter()
                .map(|y| {
                    // Linear between the nodes around y.
                    let e = m.positions.partition_point(|&p| p <= y).clamp(1, nodes - 1) - 1;
                    let (a, b) = (m.positions[e], m.positions[e + 1]);
                    let t = if b > a { (y - a) / (b - a) } else { 0.0 };
                    let shape: [DVector<f64>; 3] =
                        std::array::from_fn(|d| DVector::from_fn(used.len(), |k, _| (1.0 - t) * scaled(e, d, k) + t * scaled(e + 1, d, k)));
                    (y, shape)
                })
                .collect();
            run.warnings.extend(sign_warnings(model, &system.forces, m.width)?);
            let geometry = Geometry {
                system: &system,
                width: m.width,
                axis_offset: m.elastic_axis,
                air_density: model.air_density,
                span: Span::Nodes { positions: m.positions.clone(), shapes },
                points,
                lateral: true,
                flutter_speed,
                divergence_speed,
                limit_source: RUN_LIMIT,
                sweep_to: model.wind_speed.to,
                mode_frequencies_hz: used.iter().map(|&k| m.modes[k - 1].frequency_hz).collect(),
            };
            buffeting::buffeting(input, &geometry)?
        }
        (None, None, Some(setup)) => {
            let DeckSetup { deck, modes, chosen, kinematics, .. } = setup;
            let used: Vec<&Mode> = chosen.iter().map(|&k| &modes[k - 1]).collect();
            let frequencies: Vec<f64> = used.iter().map(|m| m.frequency_hz).collect();
            let problems = input.check_modes(&frequencies);
            if !problems.is_empty() {
                return Err(Error::Invalid(problems));
            }
            let width = deck.width();
            let psi = DMatrix::from_columns(&used.iter().map(|m| m.vector.clone()).collect::<Vec<_>>());
            let load = SectionLoad::new(deck, kinematics, model.aero_load);
            let forces = Forces::new(model, deck_reference(kinematics, width))?;
            let system = ModalSystem::new(forces.clone(), width, &used, modal_damping(model, modes, &used)?, &psi, &load);
            let length = deck.length();
            let samples = SAMPLES_PER_SECTION * model.mesh.sections.max(1) + 1;
            let positions: Vec<f64> = (0..samples).map(|i| length * i as f64 / (samples - 1) as f64).collect();
            let motion = |y: f64| -> Vec<[f64; 3]> { used.iter().map(|m| load.motion_at(&m.vector, y)).collect() };
            let sampled: Vec<Vec<[f64; 3]>> = positions.iter().map(|&y| motion(y)).collect();
            let shapes: [DMatrix<f64>; 3] = std::array::from_fn(|d| DMatrix::from_fn(samples, used.len(), |r, k| sampled[r][k][d]));
            let points = at_mid(0.0, length)
                .into_iter()
                .map(|y| {
                    let at = motion(y);
                    (y, std::array::from_fn(|d| DVector::from_fn(used.len(), |k, _| at[k][d])))
                })
                .collect();
            run.warnings.extend(sign_warnings(model, &forces, width)?);
            // The response is computed on the chosen modes: with a full-mode flutter sweep its
            // stability limits are also that basis's own (its multi-mode sweep and divergence):
            // the lower of those and the full-mode U_F, U_D.
            let limit = match model.analysis.method {
                Method::MultiMode => (flutter_speed, divergence_speed, RUN_LIMIT),
                Method::FullMode => {
                    let speeds = crate::flutter::wind_speeds(model.wind_speed.from, model.wind_speed.to, model.wind_speed.step);
                    let sweep = sweep_of(model, &system, &modal_starts(&used), &speeds, &mut |_| true);
                    let divergence = system.divergence_speed()?.filter(|u| *u <= model.wind_speed.to);
                    let basis = (sweep.critical.as_ref().map(|c| c.wind_speed), divergence);
                    // The lower of the basis's and the whole system's (either unstable: no
                    // stationary response), named by where it came from.
                    let lower = |a: Option<f64>, b: Option<f64>| match (a, b) {
                        (Some(x), Some(y)) => Some(x.min(y)),
                        (x, y) => x.or(y),
                    };
                    let (uf, ud) = (lower(basis.0, flutter_speed), lower(basis.1, divergence_speed));
                    let from_basis = lower(uf, ud).is_some() && lower(uf, ud) == lower(basis.0, basis.1) && lower(uf, ud) != lower(flutter_speed, divergence_speed);
                    (uf, ud, if from_basis { BASIS_LIMIT } else { RUN_LIMIT })
                }
            };
            let geometry = Geometry {
                system: &system,
                width,
                axis_offset: kinematics.axis_offset(width),
                air_density: model.air_density,
                span: Span::Nodes { positions, shapes },
                points,
                lateral: true,
                flutter_speed: limit.0,
                divergence_speed: limit.1,
                limit_source: limit.2,
                sweep_to: model.wind_speed.to,
                mode_frequencies_hz: frequencies,
            };
            buffeting::buffeting(input, &geometry)?
        }
        (None, None, None) => return Ok(()),
    };
    run.buffeting = Some(result);
    Ok(())
}

/// Warnings where the derivatives' high-reduced-velocity limits `K^2 H3`, `K^2 A3` (about the
/// model's axis) and the static slopes `C_L'`, `C_M' + (a/2) C_L'` (moved to that axis) differ in
/// sign: one of them is in another sign convention (often the moment's).
fn sign_warnings(model: &Model, forces: &Forces, width: f64) -> Result<Vec<String>> {
    let Some(input) = &model.buffeting else { return Ok(Vec::new()) };
    let k = match &model.derivatives {
        Derivatives::Table(t) => t.reduced_velocity.last().map_or(HIGH_VELOCITY_K, |top| 2.0 * std::f64::consts::PI / top),
        _ => HIGH_VELOCITY_K,
    };
    let d = forces.derivatives(width, 1.0, k)?;
    let c = &input.static_coefficients;
    let a = forces.reference.offset;
    let (lift, moment) = (c.lift_slope, c.moment_slope + 0.5 * a * c.lift_slope);
    let (h3, a3) = (k * k * d.h[2], k * k * d.a[2]);
    let mut out = Vec::new();
    for (name, slope, limit, symbol) in [("lift_slope", lift, h3, "H3"), ("moment_slope", moment, a3, "A3")] {
        if slope * limit < 0.0 {
            out.push(format!(
                "buffeting.static_coefficients.{name}: the static slope {slope:.4} (about the model's axis) and the derivatives' K^2 {symbol} = {limit:.4} at K = {k:.4} differ in sign; \
                 one of them is in another convention (h up, alpha nose-up here: a streamlined deck has both positive)"
            ));
        }
    }
    Ok(out)
}
