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
/// 1e-5 also covers the 1e-3 m/s of [`REFINED`] times df/dU / f = 0.5 BETA / (1 + BETA U_F)
/// (4.1e-3 per m/s at 21 m/s, so 4.1e-6).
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
    /// How many evaluations, from the first, have a NaN stiffness wherever they are.
    nan_calls: u64,
    /// Evaluations so far (drives [`Poison::Jitter`] and [`Synthetic::nan_calls`]).
    calls: Cell<u64>,
}

impl Synthetic {
    fn new(poisoned: (f64, f64), poison: Poison, overdamped: Option<(f64, f64)>) -> Synthetic {
        Synthetic { poisoned, poison, overdamped, nan_calls: 0, calls: Cell::new(0) }
    }
    /// Poisoned at the one wind speed `u` (the open interval between its neighbouring doubles).
    fn poisoned_at(u: f64) -> Synthetic {
        Synthetic::new((u.next_down(), u.next_up()), Poison::NonFinite, None)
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
            _ if n <= self.nan_calls => f64::NAN,
            _ if !(u > self.poisoned.0 && u < self.poisoned.1) => 1.0,
            Poison::NonFinite => f64::NAN,
            Poison::Jitter => 1.0 + 0.2 * (n as f64).sin(),
        };
        let c = DVector::from_fn(2, |i, _| damping(i, u, self.overdamped));
        let k = DVector::from_fn(2, |i, _| factor * stiffness(i, u));
        Ok(Matrices { mass: DMatrix::identity(2, 2), damping: DMatrix::from_diagonal(&c), stiffness: DMatrix::from_diagonal(&k) })
    }
}

/// The start of branch `mode` on the natural mode `i` (0 or 1) of the pencil.
fn start(mode: usize, i: usize) -> BranchStart {
    BranchStart {
        mode,
        shape: format!("mode {}", i + 1),
        angular_frequency: OMEGA[i],
        vector: DVector::from_fn(2, |j, _| if i == j { 1.0 } else { 0.0 }),
    }
}

fn sweep(system: &Synthetic) -> flutter::Sweep {
    sweep_from(system, 2.0)
}

/// The two modes' branches from `from` to 40 m/s in steps of 2 m/s.
fn sweep_from(system: &Synthetic, from: f64) -> flutter::Sweep {
    flutter::sweep(system, &[start(1, 0), start(2, 1)], &flutter::wind_speeds(from, 40.0, 2.0), &mut |_| true)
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
    // Its last own point (8 m/s) has the closed-form decrement 0.078, a hair from zero next to
    // the routine-loss margin of 1: the loss can hide an instability, so it stays a warning.
    assert!(decrement(0, 8.0) < 0.1, "{}", decrement(0, 8.0));
    assert!(
        s.warnings.iter().any(|w| w.starts_with("branch of mode 1 becomes non-oscillatory") && w.contains("found again at U = 16")),
        "{:?}",
        s.warnings
    );
    assert!(!s.notes.iter().any(|w| w.contains("non-oscillatory")), "{:?}", s.notes);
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

/// Mode 1 is overdamped from 9 to 22.5 m/s, across its crossing at 21 m/s: its branch is found
/// again at 24 m/s already unstable (closed-form decrement below zero there) and stays so. No
/// crossing can be refined across the stretch without a decrement, so U_F is bounded by 24 m/s
/// (`upper_bound`), which is above the closed-form 21 and below mode 2's 31 m/s. The old code
/// dropped the branch and reported mode 2's refined 31 m/s (unconservative).
#[test]
fn a_branch_found_again_unstable_bounds_the_critical_speed() {
    let s = sweep(&Synthetic::new((0.0, 0.0), Poison::NonFinite, Some((9.0, 22.5))));
    let i24 = s.wind_speeds.iter().position(|&u| u == 24.0).unwrap();
    let found = s.branches[0].points[i24].as_ref().expect("mode 1 is found again at 24 m/s");
    assert!(decrement(0, 24.0) < 0.0 && found.log_decrement() < 0.0);
    assert!((found.eigenvalue - root(0, 24.0)).norm() < 1e-8 * found.eigenvalue.norm());
    let c = s.critical.expect("a critical candidate");
    eprintln!("U_F <= {} on branch {} ({:?}); {:?}", c.wind_speed, c.branch, c.source, s.warnings);
    assert_eq!((c.branch, c.source, c.wind_speed), (0, CriticalSource::UpperBound, 24.0));
    assert!(c.wind_speed >= FLUTTER[0] && c.wind_speed < FLUTTER[1]);
    assert!(
        s.warnings.iter().any(|w| w.contains("found again at U = 24 m/s already unstable") && w.contains("upper_bound")),
        "{:?}",
        s.warnings
    );
}

/// From 22 m/s mode 1 is unstable at the first wind speed (U_F,1 = 21 m/s lies below the range):
/// U_F <= 22 m/s (`upper_bound`), with a warning to lower `wind_speed.from`. The old code gave
/// only the warning and reported mode 2's crossing at 31 m/s as the critical speed.
#[test]
fn a_branch_unstable_at_the_first_speed_bounds_the_critical_speed() {
    let s = sweep_from(&Synthetic::new((0.0, 0.0), Poison::NonFinite, None), 22.0);
    let c = s.critical.expect("a critical candidate");
    assert_eq!((c.branch, c.source, c.wind_speed), (0, CriticalSource::UpperBound, 22.0));
    assert!((c.point.eigenvalue - root(0, 22.0)).norm() < 1e-8 * c.point.eigenvalue.norm());
    assert!(s.warnings.iter().any(|w| w.contains("already unstable at the first wind speed U = 22 m/s")), "{:?}", s.warnings);
}

/// The third solve of the refinement fails (the matrices are NaN at exactly that wind speed, taken
/// from the clean run's refinement). The first two solves moved the bracket [20, 22] m/s to
/// [a, b], the same end twice, so Illinois halved the other end's weight: U_F must still be the
/// zero of the line through the ends' own closed-form decrements, `a - d_a (b - a) / (d_b - d_a)`.
/// The old code used the halved weight (U_F off by ~1e-5 m/s, far beyond rounding).
#[test]
fn a_refinement_failing_after_a_halving_interpolates_the_ends_own_decrements() {
    let clean = sweep(&Synthetic::new((0.0, 0.0), Poison::NonFinite, None)).critical.unwrap();
    let tried = &clean.refinement;
    assert!(tried.len() >= 3, "{tried:?}");
    let (mut a, mut b) = (20.0, 22.0);
    for &c in &tried[..2] {
        if decrement(0, c) > 0.0 {
            a = c;
        } else {
            b = c;
        }
    }
    // The premise: the same end moved twice (so a halving happened).
    let moved = |c: f64| decrement(0, c) > 0.0;
    assert_eq!(moved(tried[0]), moved(tried[1]), "{tried:?}");
    let (da, db) = (decrement(0, a), decrement(0, b));
    let linear = a - da * (b - a) / (db - da);
    let s = sweep(&Synthetic::poisoned_at(tried[2]));
    let c = s.critical.expect("flutters");
    eprintln!("tried {tried:?}; bracket [{a}, {b}]; U_F = {} against {linear}", c.wind_speed);
    assert_eq!(c.source, CriticalSource::Interpolated);
    assert_eq!(c.refinement, tried[..3].to_vec());
    assert!((c.wind_speed - linear).abs() < INTERPOLATION * linear, "{} against {linear}", c.wind_speed);
}

/// The one solve at the refined U_F fails (NaN matrices at exactly that wind speed, the clean
/// run's U_F): U_F stays the refined one, but the frequency is interpolated between the final
/// bracket's ends, so the result says `interpolated`, with a warning. The old code reported
/// `refined` with no warning. The interpolated frequency is still the closed form's to
/// [`FREQUENCY`] (the bracket is 1e-4 m/s wide).
#[test]
fn a_failed_solve_at_the_critical_speed_is_marked_interpolated() {
    let clean = sweep(&Synthetic::new((0.0, 0.0), Poison::NonFinite, None)).critical.unwrap();
    assert!(!clean.refinement.contains(&clean.wind_speed));
    let s = sweep(&Synthetic::poisoned_at(clean.wind_speed));
    let c = s.critical.expect("flutters");
    eprintln!("U_F = {} ({:?}), f = {}; {:?}", c.wind_speed, c.source, c.point.frequency_hz(), s.warnings);
    assert_eq!(c.source, CriticalSource::Interpolated);
    assert!((c.wind_speed - FLUTTER[0]).abs() < REFINED, "{}", c.wind_speed);
    assert!((c.point.frequency_hz() / frequency_at_flutter(0) - 1.0).abs() < FREQUENCY);
    assert!(s.warnings.iter().any(|w| w.contains("the solve at U_F itself failed")), "{:?}", s.warnings);
}

/// Two branches start on mode 1 (labels 1 and 2; label 3 is mode 2). The first evaluation is NaN,
/// so branch 1 has no point at 2 m/s while branch 2 converges there; at 4 m/s branch 1 starts
/// again from its natural mode and lands on branch 2's root. A branch resumed after a gap ranks
/// below one followed continuously, so branch 1 loses that root (and every later one: it is
/// sought again and finds branch 2's root each time); branch 2 flutters at 21 m/s. The old code
/// could not rank a resumed branch with no earlier point of its own, so both kept the root
/// ("merged"): a resumption on another branch's root.
#[test]
fn a_resumed_branch_never_takes_a_followed_branch_root() {
    let mut system = Synthetic::new((0.0, 0.0), Poison::NonFinite, None);
    system.nan_calls = 1;
    let s = flutter::sweep(&system, &[start(1, 0), start(2, 0), start(3, 1)], &flutter::wind_speeds(2.0, 40.0, 2.0), &mut |_| true);
    eprintln!("{:?}", s.warnings);
    assert!(s.branches[0].points.iter().all(Option::is_none), "{:?}", s.branches[0].points);
    assert!(s.branches[1].points.iter().all(Option::is_some));
    assert!(!s.warnings.iter().any(|w| w.contains("merged")), "{:?}", s.warnings);
    // Its warning says why it lost the root, and why the last seek missed.
    let lost = |w: &&String| {
        w.starts_with("branch of mode 1") && w.contains("root of mode 2's branch") && w.contains("the root found there is mode 2's branch's")
    };
    assert!(s.warnings.iter().any(|w| lost(&w)), "{:?}", s.warnings);
    let c = s.critical.expect("flutters");
    assert_eq!((c.branch, c.source), (1, CriticalSource::Refined));
    assert!((c.wind_speed - FLUTTER[0]).abs() < REFINED, "{}", c.wind_speed);
}

/// From 22 m/s, with the matrices NaN on 21-25 m/s: mode 1 (U_F,1 = 21 m/s, below the range) has
/// no point at 22 and 24 m/s and its first converged point, at 26 m/s, is already unstable
/// (closed-form decrement below zero): U_F <= 26 m/s (`upper_bound`), with a warning. The old
/// code had no crossing for the branch and reported mode 2's 31 m/s.
#[test]
fn a_branch_first_converged_unstable_after_failed_points_bounds_the_critical_speed() {
    let s = sweep_from(&Synthetic::new((21.0, 25.0), Poison::NonFinite, None), 22.0);
    assert!(s.branches[0].points[..2].iter().all(Option::is_none));
    assert!(decrement(0, 26.0) < 0.0);
    let c = s.critical.expect("a critical candidate");
    assert_eq!((c.branch, c.source, c.wind_speed), (0, CriticalSource::UpperBound, 26.0));
    assert!((c.point.eigenvalue - root(0, 26.0)).norm() < 1e-8 * c.point.eigenvalue.norm());
    assert!(
        s.warnings.iter().any(|w| w.contains("its first converged point, at U = 26 m/s, is already unstable")),
        "{:?}",
        s.warnings
    );
}

/// A loss is routine (a note, issue 24) only when the branch was damped just before it: mode 1
/// overdamped from 24 to 26 m/s, after its flutter at 21 m/s, loses its frequency at 24 m/s from
/// an unstable point (decrement below zero at 22 m/s, the grid point before): that stays a warning, and the crossing at
/// 21 m/s is still found.
#[test]
fn a_loss_from_an_unstable_point_stays_a_warning() {
    let s = sweep(&Synthetic::new((0.0, 0.0), Poison::NonFinite, Some((24.0, 26.0))));
    assert!(decrement(0, 22.0) < 0.0);
    assert!(s.warnings.iter().any(|w| w.starts_with("branch of mode 1 becomes non-oscillatory") && w.contains("U = 24.000")), "{:?}", s.warnings);
    assert!(!s.notes.iter().any(|w| w.contains("non-oscillatory")), "{:?}", s.notes);
    let c = s.critical.expect("flutters");
    assert!((c.wind_speed - FLUTTER[0]).abs() < REFINED, "{}", c.wind_speed);
}

/// Failed solves before a loss are not a note when the branch was close to zero decrement
/// (review H2, M1): mode 1's last own point, 20 m/s, has the closed-form decrement 0.0037 (its
/// flutter is at 21 m/s); its solve at 22 m/s fails (non-finite matrices), where the closed-form
/// root is unstable; it is overdamped from 24 m/s to the end (its iteration fails at 24 m/s and
/// loses the frequency at 26 m/s). No converged point shows the
/// instability, so the failed point and the loss can hide it: both must be warnings. Before the
/// fix both were notes ("as its damped roots approach the real axis").
#[test]
fn failed_solves_before_a_loss_near_zero_decrement_stay_warnings() {
    let s = sweep(&Synthetic::new((21.0, 23.0), Poison::NonFinite, Some((24.0, 40.0))));
    assert!(decrement(0, 20.0) > 0.0 && decrement(0, 20.0) < 0.01, "{}", decrement(0, 20.0));
    assert!(decrement(0, 22.0) < 0.0);
    let i22 = s.wind_speeds.iter().position(|&u| u == 22.0).unwrap();
    assert!(s.branches[0].points[i22].is_none());
    assert!(s.warnings.iter().any(|w| w.starts_with("branch of mode 1: no converged point") && w.contains("U = 22.000")), "{:?}", s.warnings);
    assert!(s.warnings.iter().any(|w| w.starts_with("branch of mode 1 becomes non-oscillatory")), "{:?}", s.warnings);
    assert!(s.notes.is_empty(), "{:?}", s.notes);
}
