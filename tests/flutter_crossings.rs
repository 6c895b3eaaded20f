//! Crossings are never lost (issue 21): a point that does not converge next to the crossing, a
//! refinement that fails, a branch lost (non-oscillatory) and found again. Each case on a tiny
//! synthetic pencil whose flutter speed is known in closed form, with the failure forced where
//! the test wants it, over a chosen range of wind speeds: non-finite matrices (which the old code
//! took for an exact eigenvalue, returning its estimate as converged), or matrices that change on
//! every evaluation (so the iteration cannot converge within its limit).
//!
//! The pencil: two uncoupled modes, `M = I`, `C = diag(c_i(U))`, `K = diag(k_i(U))` with
//! `c_i = 2 zeta omega_i - alpha_i U` (aerodynamic damping falling linearly with U) and
//! `k_i = omega_i^2 (1 + beta U)`. Mode i's roots are `lambda = -c_i/2 +- i sqrt(k_i - c_i^2/4)`,
//! so its decrement `delta_i = pi c_i / sqrt(k_i - c_i^2 / 4)` vanishes exactly at
//! `U_F,i = 2 zeta omega_i / alpha_i`, at the frequency `sqrt(k_i(U_F,i)) / 2 pi`. Mode 1 is made
//! to flutter at 21 m/s, mode 2 at 31 m/s: losing mode 1's crossing reports 31 m/s (the
//! unconservative answer the issue names).

use std::cell::Cell;

use nalgebra::{Complex, DMatrix, DVector};
use stripflutter::flutter::{self, Aeroelastic, BranchStart, CriticalSource, Matrices};

const ZETA: f64 = 0.02;
/// Frequency drift with wind speed [1/(m/s)]: the flutter frequency differs from the grid ends'.
const BETA: f64 = 0.01;
const OMEGA: [f64; 2] = [2.0 * std::f64::consts::PI, 6.0 * std::f64::consts::PI];
/// The closed-form flutter speeds of the two modes [m/s].
const FLUTTER: [f64; 2] = [21.0, 31.0];
/// Wind-speed tolerance of a refined crossing [m/s]: the root finder brackets U_F to 1e-4 m/s
/// (`flutter::SPEED_TOLERANCE`) and interpolates inside; ten times that.
const REFINED: f64 = 1e-3;
/// Relative tolerance of the frequency at a refined U_F: the point converges there to 1e-10;
/// 1e-6 also covers the 1e-3 m/s of [`REFINED`] times df/dU / f = 0.5 BETA / (1 + BETA U_F).
const FREQUENCY: f64 = 1e-5;
/// How closely an interpolated crossing must match the closed-form linear interpolation of the
/// decrement (and of the eigenvalue) between the converged grid points: the grid points converge
/// to 1e-10 in the eigenvalue.
const INTERPOLATION: f64 = 1e-8;

fn alpha(i: usize) -> f64 {
    2.0 * ZETA * OMEGA[i] / FLUTTER[i]
}

fn damping(i: usize, u: f64, overdamped: Option<(f64, f64)>) -> f64 {
    let bump = match overdamped {
        // Far above critical damping 2 sqrt(k): two real roots.
        Some((lo, hi)) if i == 0 && (lo..=hi).contains(&u) => 3.0 * OMEGA[0],
        _ => 0.0,
    };
    2.0 * ZETA * OMEGA[i] - alpha(i) * u + bump
}

fn stiffness(i: usize, u: f64) -> f64 {
    OMEGA[i] * OMEGA[i] * (1.0 + BETA * u)
}

/// The closed-form eigenvalue of mode i at U (upper half plane).
fn root(i: usize, u: f64) -> Complex<f64> {
    let c = damping(i, u, None);
    Complex::new(-c / 2.0, (stiffness(i, u) - c * c / 4.0).sqrt())
}

fn decrement(i: usize, u: f64) -> f64 {
    let l = root(i, u);
    -2.0 * std::f64::consts::PI * l.re / l.im
}

/// How the matrices fail on the poisoned wind speeds.
#[derive(Clone, Copy, Debug)]
enum Poison {
    /// The stiffness is NaN.
    NonFinite,
    /// The stiffness jumps by up to 20 % from one evaluation to the next: no fixed point.
    Jitter,
}

struct Synthetic {
    /// Wind speeds (an open interval) where the matrices fail, and how.
    poisoned: (f64, f64),
    poison: Poison,
    /// Wind speeds (a closed interval) where mode 1 is overdamped.
    overdamped: Option<(f64, f64)>,
    /// Evaluations so far (drives [`Poison::Jitter`]).
    calls: Cell<u64>,
}

impl Synthetic {
    fn new(poisoned: (f64, f64), poison: Poison, overdamped: Option<(f64, f64)>) -> Synthetic {
        Synthetic { poisoned, poison, overdamped, calls: Cell::new(0) }
    }
}

impl Aeroelastic for Synthetic {
    fn dim(&self) -> usize {
        2
    }
    fn width(&self) -> f64 {
        1.0
    }
    fn matrices(&self, u: f64, _k: f64) -> stripflutter::Result<Matrices> {
        let n = self.calls.get() + 1;
        self.calls.set(n);
        let factor = match self.poison {
            _ if !(u > self.poisoned.0 && u < self.poisoned.1) => 1.0,
            Poison::NonFinite => f64::NAN,
            Poison::Jitter => 1.0 + 0.2 * (n as f64).sin(),
        };
        let c = DVector::from_fn(2, |i, _| damping(i, u, self.overdamped));
        let k = DVector::from_fn(2, |i, _| factor * stiffness(i, u));
        Ok(Matrices { mass: DMatrix::identity(2, 2), damping: DMatrix::from_diagonal(&c), stiffness: DMatrix::from_diagonal(&k) })
    }
}

fn sweep(system: &Synthetic) -> flutter::Sweep {
    let starts: Vec<BranchStart> = (0..2)
        .map(|i| BranchStart {
            mode: i + 1,
            shape: format!("mode {}", i + 1),
            angular_frequency: OMEGA[i],
            vector: DVector::from_fn(2, |j, _| if i == j { 1.0 } else { 0.0 }),
        })
        .collect();
    flutter::sweep(system, &starts, &flutter::wind_speeds(2.0, 40.0, 2.0), &mut |_| true)
}

fn frequency_at_flutter(i: usize) -> f64 {
    stiffness(i, FLUTTER[i]).sqrt() / (2.0 * std::f64::consts::PI)
}

#[test]
fn the_closed_form_is_what_the_sweep_finds_without_failures() {
    let s = sweep(&Synthetic::new((0.0, 0.0), Poison::NonFinite, None));
    let c = s.critical.expect("flutters");
    eprintln!("U_F = {}, f = {} (exact {}, {})", c.wind_speed, c.point.frequency_hz(), FLUTTER[0], frequency_at_flutter(0));
    assert_eq!(c.branch, 0);
    assert_eq!(c.source, CriticalSource::Refined);
    assert!((c.wind_speed - FLUTTER[0]).abs() < REFINED, "{}", c.wind_speed);
    assert!((c.point.frequency_hz() / frequency_at_flutter(0) - 1.0).abs() < FREQUENCY);
}

/// The grid point right after the crossing (22 m/s) fails: the bracket is the converged points
/// at 20 and 24 m/s, and the refinement finds 21 m/s. The old code looked only at consecutive
/// grid points and reported mode 2's 31 m/s (iteration not converging), or took the non-finite
/// point's estimate for a converged eigenvalue.
#[test]
fn a_point_that_fails_next_to_the_crossing_does_not_hide_it() {
    for (poison, reason) in [(Poison::NonFinite, "non-finite"), (Poison::Jitter, "did not converge")] {
        let s = sweep(&Synthetic::new((21.9, 22.1), poison, None));
        let i22 = s.wind_speeds.iter().position(|&u| u == 22.0).unwrap();
        assert!(s.branches[0].points[i22].is_none(), "{poison:?}: the point at 22 m/s must fail");
        assert!(s.warnings.iter().any(|w| w.contains(reason)), "{poison:?}: {:?}", s.warnings);
        let c = s.critical.expect("flutters");
        eprintln!("{poison:?}: U_F = {} on branch {} ({:?})", c.wind_speed, c.branch, s.warnings);
        assert_eq!(c.branch, 0, "{poison:?}: the crossing of mode 1 at 21 m/s");
        assert_eq!(c.source, CriticalSource::Refined);
        assert!((c.wind_speed - FLUTTER[0]).abs() < REFINED, "{poison:?}: {}", c.wind_speed);
        assert!((c.point.frequency_hz() / frequency_at_flutter(0) - 1.0).abs() < FREQUENCY);
    }
}

/// Every refinement solve between 20 and 22 m/s fails (non-finite matrices on 20.5-21.5 m/s):
/// the crossing is reported interpolated from the grid, marked so, with a warning: U_F is the zero
/// of the decrement interpolated linearly between 20 and 22 m/s (closed form below) and the
/// frequency the interpolated one there, not an end's. Today's code dropped the crossing and
/// reported mode 2's 31 m/s.
#[test]
fn a_failed_refinement_reports_the_interpolated_crossing() {
    for poison in [Poison::NonFinite, Poison::Jitter] {
        failed_refinement(poison);
    }
}

fn failed_refinement(poison: Poison) {
    let s = sweep(&Synthetic::new((20.5, 21.5), poison, None));
    let c = s.critical.expect("flutters");
    let (da, db) = (decrement(0, 20.0), decrement(0, 22.0));
    let linear = 20.0 + 2.0 * da / (da - db);
    let t = (linear - 20.0) / 2.0;
    let frequency = (root(0, 20.0).im * (1.0 - t) + root(0, 22.0).im * t) / (2.0 * std::f64::consts::PI);
    eprintln!(
        "{poison:?}: U_F = {} (interpolated {linear}, exact {}), f = {} (interpolated {frequency}, exact {}); {:?}",
        c.wind_speed,
        FLUTTER[0],
        c.point.frequency_hz(),
        frequency_at_flutter(0),
        s.warnings
    );
    assert_eq!(c.branch, 0, "{poison:?}: the crossing of mode 1 near 21 m/s");
    assert_eq!(c.source, CriticalSource::Interpolated);
    assert!((c.wind_speed - linear).abs() < INTERPOLATION * linear, "{poison:?}: {} against {linear}", c.wind_speed);
    assert!((c.point.frequency_hz() / frequency - 1.0).abs() < INTERPOLATION);
    // The grid interpolation is what it claims: close to the exact crossing (measured 0.004 m/s
    // and 8e-6 in frequency), where the frequency at either end is 0.45 % off.
    assert!((c.wind_speed - FLUTTER[0]).abs() < 0.01);
    assert!((c.point.frequency_hz() / frequency_at_flutter(0) - 1.0).abs() < 5e-5);
    assert!(s.warnings.iter().any(|w| w.contains("interpolated") && w.contains("mode 1")), "{:?}", s.warnings);
}

/// Mode 1 is overdamped (two real roots) from 9 to 15 m/s: its branch turns non-oscillatory at
/// 10 m/s, is found again at 16 m/s by MAC with its last own point, and flutters at 21 m/s.
/// Today's code ended the branch for good at 10 m/s and reported mode 2's 31 m/s.
#[test]
fn a_branch_lost_and_found_again_is_followed_to_its_crossing() {
    let s = sweep(&Synthetic::new((0.0, 0.0), Poison::NonFinite, Some((9.0, 15.0))));
    let points = &s.branches[0].points;
    for (u, p) in s.wind_speeds.iter().zip(points) {
        assert_eq!(p.is_none(), (9.0..=15.0).contains(u), "mode 1 at {u} m/s: {p:?}");
        if let Some(p) = p {
            assert!((p.eigenvalue - root(0, *u)).norm() < 1e-8 * p.eigenvalue.norm(), "mode 1 at {u} m/s");
        }
    }
    assert!(
        s.warnings.iter().any(|w| w.starts_with("branch of mode 1 becomes non-oscillatory") && w.contains("found again at U = 16")),
        "{:?}",
        s.warnings
    );
    let c = s.critical.expect("flutters");
    assert_eq!(c.branch, 0, "mode 1's crossing at 21 m/s");
    assert_eq!(c.source, CriticalSource::Refined);
    assert!((c.wind_speed - FLUTTER[0]).abs() < REFINED, "{}", c.wind_speed);
}

/// The run JSON says how U_F was found.
#[test]
fn the_run_json_names_how_the_crossing_was_found() {
    let v = stripflutter::model::examples::example("plate-section").unwrap();
    let (model, _) = stripflutter::analysis::parse(&v).unwrap();
    let r = stripflutter::analysis::run(&model, &mut |_| true).unwrap();
    let json = serde_json::to_value(&r).unwrap();
    assert_eq!(json["flutter"]["critical_source"], "refined");
}
