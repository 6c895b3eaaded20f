//! The sweep over wind speed: every branch continued from its previous points (quadratic
//! extrapolation, MAC checks, step halving), branches that end or merge reported once.
//!
//! A branch keeps its identity: after wind speeds without a converged point it may resume only
//! where its continuity is certain, and when two branches land on the same root the one that
//! jumped (resumed after a gap, or less correlated with its own previous point) loses it. So a
//! root carries one branch's name, and the critical branch is the one whose own continuation
//! crosses zero. A branch that has lost its root (it turned non-oscillatory, or found a root not
//! continuous with it) is sought again at every later wind speed from its last own point, and
//! resumes where the root found has a mass-weighted MAC of at least [`CONTINUITY_MAC`] with that
//! point (and is no other branch's root): a branch briefly lost that later flutters is seen.

use nalgebra::{Complex, DVector};

use super::critical::find_critical;
use super::point::*;
use super::*;

/// One branch over the sweep; `None` where the point could not be solved.
#[derive(Clone, Debug)]
pub struct Branch {
    /// Mode number the branch starts from.
    pub mode: usize,
    /// Name of that mode.
    pub shape: String,
    /// Converged points, one per wind speed of the sweep.
    pub points: Vec<Option<Point>>,
}

/// The critical flutter point.
#[derive(Clone, Debug)]
pub struct Critical {
    /// Critical wind speed U_f [m/s].
    pub wind_speed: f64,
    /// Index of the branch that flutters.
    pub branch: usize,
    /// The point at U_f: converged there, or (see `source`) interpolated.
    pub point: Point,
    /// Wind speeds tried by the root finder [m/s], in order.
    pub refinement: Vec<f64>,
    /// How U_f and the point were found.
    pub source: CriticalSource,
}

/// How the critical point was found.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CriticalSource {
    /// Regula falsi to [`SPEED_TOLERANCE`], the point converged at U_f.
    Refined,
    /// Approximate: a solve of the refinement (or the one at U_f itself) failed, so U_f is the
    /// zero of the decrement interpolated linearly between the converged points of the last
    /// bracket, and the eigenvalue (frequency) is interpolated linearly there.
    Interpolated,
    /// A bound: U_f is at most this wind speed. The branch was found already unstable with no
    /// stable converged point of its own just before to bracket a crossing: at its first converged
    /// point (the first wind speed, or after points that failed; decrement below zero), or where
    /// it was found again after a non-oscillatory stretch (decrement at most zero). The point is
    /// its converged point there (its decrement is not zero).
    UpperBound,
}

/// Result of a sweep.
#[derive(Clone, Debug)]
pub struct Sweep {
    /// Wind speeds U [m/s] solved: every requested one reached ([`sweep`]), or those chosen by
    /// [`sweep_adaptive`].
    pub wind_speeds: Vec<f64>,
    /// Branches, in the order of the starts.
    pub branches: Vec<Branch>,
    /// Critical flutter point, if any branch's decrement crosses zero within the range.
    pub critical: Option<Critical>,
    /// Warnings met on the way (points not converged, continuity uncertain, ...).
    pub warnings: Vec<String>,
    /// Notes on normal behaviour met on the way: a clearly damped branch (log decrement at least
    /// [`ROUTINE_DECREMENT`] at its last own point) turning overdamped, its two complex roots
    /// meeting on the real axis in the stable half-plane (see [`Track::is_routine`]).
    pub notes: Vec<String>,
    /// Whether the sweep was stopped by the progress callback.
    pub cancelled: bool,
    /// Factorisations of `P` done, refinement of the critical speed included.
    pub factorisations: usize,
    /// Iteration steps done (one solve each), refinement included.
    pub steps: usize,
}

/// The wind speeds from, to, step, with the last one exactly `to`.
pub fn wind_speeds(from: f64, to: f64, step: f64) -> Vec<f64> {
    let n = ((to - from) / step + 1e-9).floor() as usize;
    let mut v: Vec<f64> = (0..=n).map(|i| from + i as f64 * step).collect();
    if let Some(last) = v.last() {
        if to - last > 1e-9 * step.max(1.0) {
            v.push(to);
        }
    }
    v
}

/// One branch during a sweep: its points so far, where it stands, what went wrong on the way and
/// its kept factorisation.
struct Track {
    branch: Branch,
    state: State,
    /// Wind speeds without a converged point, and why.
    failures: Vec<(f64, PointFailure)>,
    /// Wind speeds where continuity stayed uncertain after [`MAX_HALVINGS`] halvings.
    uncertain: Vec<f64>,
    /// Each time the branch lost its root.
    losses: Vec<Loss>,
    /// When the latest point follows wind speeds without a point of the branch: where it resumed
    /// from (see [`Resumption`]); `None` while the branch is followed continuously.
    resumption: Option<Resumption>,
    shift: Shift,
    /// Adaptive steps ([`sweep_adaptive`]): what the step control needs of the branch.
    adaptive: Option<AdaptiveTrack>,
}

/// How a branch's latest point resumed it after wind speeds without a point.
#[derive(Clone)]
struct Resumption {
    /// The wind speed of the point it resumed from [m/s] (NaN: its natural mode, no point yet).
    since: f64,
    /// That point (its last own point, or its natural mode).
    from: Point,
    /// The mass-weighted MAC of the resumed point with `from`, or why it could not be computed.
    mac: Result<f64, String>,
}

/// How well a branch's latest point continues it, for [`resolve_merges`]: any continuous point
/// ranks above any resumed one; within a kind, the higher MAC with its own previous point (or the
/// point it resumed from) ranks higher, and without a MAC the two cannot be told apart.
#[derive(Clone, Copy, Debug)]
enum Continuity {
    /// Continued from its point at the wind speed before; its MAC with it, if known.
    Continuous(Option<f64>),
    /// Resumed after wind speeds without a point; its MAC with the point it resumed from.
    Resumed(Option<f64>),
}

impl Continuity {
    /// Whether `self` ranks below `other` (`None`: they cannot be told apart).
    fn below(self, other: Continuity) -> Option<bool> {
        use Continuity::*;
        match (self, other) {
            (Resumed(_), Continuous(_)) => Some(true),
            (Continuous(_), Resumed(_)) => Some(false),
            (Continuous(Some(x)), Continuous(Some(y))) | (Resumed(Some(x)), Resumed(Some(y))) if x != y => Some(x < y),
            _ => None,
        }
    }
}

/// One loss of a branch's root: after its own point at `since` [m/s] (NaN: it never had one), for
/// `reason`, the wind speed where it was found again, if it was, and the latest seek that did not
/// find it (wind speed, why).
#[derive(Clone)]
struct Loss {
    since: f64,
    /// The branch's last own point before the loss was clearly damped (log decrement at least
    /// [`ROUTINE_DECREMENT`]) and, for a lost frequency, the roots met the real axis in the stable
    /// half-plane (the estimate's real part below zero).
    damped: bool,
    reason: LossReason,
    found: Option<f64>,
    missed: Option<(f64, String)>,
}

/// Why a branch lost its root.
#[derive(Clone)]
enum LossReason {
    /// Its iteration lost the frequency at this wind speed [m/s]: two roots met on the real axis.
    NonOscillatory(f64),
    /// Its iteration found another root (in words).
    Jumped(String),
}

impl Track {
    fn new(start: &BranchStart) -> Track {
        Track {
            branch: Branch { mode: start.mode, shape: start.shape.clone(), points: Vec::new() },
            state: State::Fresh,
            failures: Vec::new(),
            uncertain: Vec::new(),
            losses: Vec::new(),
            resumption: None,
            shift: Shift::default(),
            adaptive: None,
        }
    }

    /// Solve the branch at wind speed `u` from where it stands and record the point (or `None`).
    fn advance(&mut self, system: &dyn Aeroelastic, start: &BranchStart, u: f64) {
        let mut predicted = None;
        let result = match &self.state {
            State::Lost { wind_speed, point } => {
                let (since, last) = (*wind_speed, point.clone());
                if let Some(a) = self.adaptive.as_mut() {
                    a.error = None;
                    if a.wait > 0 {
                        a.wait -= 1;
                        self.branch.points.push(None);
                        return;
                    }
                }
                self.seek(system, since, last, u);
                if let (Some(a), State::Lost { .. }) = (self.adaptive.as_mut(), &self.state) {
                    a.missed();
                }
                return;
            }
            State::Fresh => {
                let z = start.vector.map(|v| Complex::new(v, 0.0));
                let lambda = Complex::new(0.0, start.angular_frequency.max(f64::MIN_POSITIVE));
                solve_point_with(system, u, lambda, &z, &mut self.shift).map(|p| (p, false))
            }
            State::Tracking { wind_speed, point, previous } => {
                if let Some(a) = self.adaptive.as_ref() {
                    predicted = a.predict(system, *wind_speed, point, previous, u);
                }
                continue_branch(system, *wind_speed, point, previous, u, &mut self.shift, self.adaptive.is_some())
            }
        };
        if let Some(a) = self.adaptive.as_mut() {
            a.error = match (&result, predicted) {
                (Ok((p, _)), Some(l)) => Some((p.eigenvalue - l).norm() / p.eigenvalue.norm()),
                _ => None,
            };
        }
        // After wind speeds without a converged point the branch may resume only where its
        // continuity is certain: else it has found some other root, and it ends.
        let resumed = matches!(self.branch.points.last(), Some(None));
        match result {
            Ok((_, true)) if resumed => {
                self.lose_current(LossReason::Jumped(format!("at U = {u:.3} m/s its iteration found a root not continuous with it")), true);
                self.branch.points.push(None);
            }
            Ok((point, unsure)) => {
                if unsure {
                    self.uncertain.push(u);
                }
                self.resumption = resumed.then(|| {
                    let (since, from) = match &self.state {
                        State::Tracking { wind_speed, point, .. } => (*wind_speed, point.clone()),
                        _ => (f64::NAN, natural_point(start)),
                    };
                    let mac = mac(system, &point.vector, &from.vector).map_err(|e| e.to_string());
                    Resumption { since, from, mac }
                });
                let previous = match &self.state {
                    // The two points before this one, oldest first.
                    State::Tracking { wind_speed, point, previous } => {
                        let mut earlier: Vec<(f64, Point)> = previous.iter().rev().take(1).cloned().collect();
                        earlier.push((*wind_speed, point.clone()));
                        earlier
                    }
                    _ => Vec::new(),
                };
                self.state = State::Tracking { wind_speed: u, point: point.clone(), previous };
                self.branch.points.push(Some(point));
            }
            Err(failure) => {
                if let PointFailure::LostFrequency(lambda) = failure {
                    // Two complex roots met on the real axis: the branch is overdamped (or
                    // divergent) here and has no frequency or decrement; it is sought again at
                    // the next wind speeds, from its last own point (its natural mode if none).
                    if matches!(self.state, State::Fresh) {
                        self.state = State::Tracking { wind_speed: f64::NAN, point: natural_point(start), previous: Vec::new() };
                    }
                    self.lose_current(LossReason::NonOscillatory(u), lambda.re < 0.0);
                }
                self.failures.push((u, failure));
                self.branch.points.push(None);
            }
        }
    }

    /// Seek the lost branch at `u` from its last own point `last` (at `since`): one solve from
    /// it, accepted when the root found has a frequency and a mass-weighted MAC of at least
    /// [`CONTINUITY_MAC`] with `last`. The found point is a resumption after a gap, so it ranks
    /// below any continuous branch in [`resolve_merges`] and never takes another branch's root.
    /// A seek that finds nothing records why, for the branch's warning.
    fn seek(&mut self, system: &dyn Aeroelastic, since: f64, last: Point, u: f64) {
        let found = solve_point_with(system, u, last.eigenvalue, &last.vector, &mut self.shift)
            .map_err(|f| f.reason())
            .and_then(|p| {
                let m = mac(system, &p.vector, &last.vector).map_err(|e| e.to_string())?;
                if m < CONTINUITY_MAC {
                    return Err(format!(
                        "the root found there has a mass-weighted MAC of {m:.3} with its last own point, below {CONTINUITY_MAC}"
                    ));
                }
                Ok((p, m))
            });
        let (point, m) = match found {
            Ok(found) => found,
            Err(reason) => {
                if let Some(loss) = self.losses.last_mut() {
                    loss.missed = Some((u, reason));
                }
                self.branch.points.push(None);
                return;
            }
        };
        if let Some(loss) = self.losses.last_mut() {
            loss.found = Some(u);
        }
        self.resumption = Some(Resumption { since, from: last.clone(), mac: Ok(m) });
        let previous = if since.is_finite() { vec![(since, last)] } else { Vec::new() };
        self.state = State::Tracking { wind_speed: u, point: point.clone(), previous };
        self.branch.points.push(Some(point));
    }

    /// How well the latest point continues the branch ([`Continuity`]); `None` without a point.
    fn continuity(&self, system: &dyn Aeroelastic) -> Option<Continuity> {
        let State::Tracking { point, previous, .. } = &self.state else { return None };
        if let Some(r) = &self.resumption {
            return Some(Continuity::Resumed(r.mac.as_ref().ok().copied()));
        }
        let m = previous.last().and_then(|(_, before)| mac(system, &point.vector, &before.vector).ok());
        Some(Continuity::Continuous(m))
    }

    /// Drop the latest point, at `u` (it is the root of the branch of mode `other`): the branch
    /// has lost its root after the point before, or after the point it resumed from (if it was
    /// just found again at `u`, it is still lost, and that seek missed).
    fn lose_last(&mut self, u: f64, other: usize) {
        let (since, before) = match (self.resumption.take(), &self.state) {
            (Some(r), _) => (r.since, r.from),
            (None, State::Tracking { previous, .. }) => match previous.last() {
                Some(last) => last.clone(),
                None => return,
            },
            (None, _) => return,
        };
        self.branch.points.pop();
        self.branch.points.push(None);
        let damped = before.log_decrement() >= ROUTINE_DECREMENT;
        self.state = State::Lost { wind_speed: since, point: before };
        match self.losses.last_mut() {
            Some(loss) if loss.found == Some(u) => {
                if let Some(a) = self.adaptive.as_mut() {
                    a.missed();
                }
                loss.found = None;
                loss.missed = Some((u, format!("the root found there is mode {other}'s branch's")));
            }
            _ => {
                let reason = LossReason::Jumped(format!("at U = {u:.3} m/s its iteration found the root of mode {other}'s branch"));
                self.losses.push(Loss { since, damped, reason, found: None, missed: None });
                if let Some(a) = self.adaptive.as_mut() {
                    a.lost();
                }
            }
        }
    }

    /// The wind speeds of the branch's last own points before it turned non-oscillatory.
    fn non_oscillatory_after(&self) -> Vec<f64> {
        self.losses.iter().filter(|l| matches!(l.reason, LossReason::NonOscillatory(_))).map(|l| l.since).collect()
    }

    /// The branch has lost its root after its current point, for `reason`; `stable`: the roots
    /// met the real axis in the stable half-plane.
    fn lose_current(&mut self, reason: LossReason, stable: bool) {
        let State::Tracking { wind_speed, point, .. } = &self.state else { return };
        let (since, point) = (*wind_speed, point.clone());
        self.resumption = None;
        let damped = stable && point.log_decrement() >= ROUTINE_DECREMENT;
        self.state = State::Lost { wind_speed: since, point };
        self.losses.push(Loss { since, damped, reason, found: None, missed: None });
        if let Some(a) = self.adaptive.as_mut() {
            a.lost();
        }
    }

    /// What went wrong on this branch, in words: where it turned non-oscillatory, where it had no
    /// converged point, where its continuity was uncertain, where it lost its identity.
    fn warnings(&self) -> Vec<String> {
        self.messages(false)
    }

    /// The branch's notes: its routine losses (see [`Track::is_routine`]) and the solves that
    /// failed just before them, in the words of [`Track::warnings`].
    fn notes(&self) -> Vec<String> {
        self.messages(true)
    }

    /// A loss is routine when a clearly damped branch (log decrement at least
    /// [`ROUTINE_DECREMENT`] at its last own point) turns non-oscillatory with its estimate in the
    /// stable half-plane (real part below zero): its complex pair met on the real axis there, the
    /// overdamping of a heave branch as the aerodynamic damping grows with U. A real root crossing
    /// zero is divergence, found on its own ([`crate::flutter::divergence`]); a branch found again
    /// already unstable is warned of where the critical point is sought.
    fn is_routine(loss: &Loss) -> bool {
        loss.damped && matches!(loss.reason, LossReason::NonOscillatory(_))
    }

    /// The routine losses' messages (`routine`) or the others' and the rest of what went wrong.
    fn messages(&self, routine: bool) -> Vec<String> {
        let mode = self.branch.mode;
        let mut out = Vec::new();
        let sought = match self.adaptive {
            None => "it was sought at every later wind speed",
            Some(_) => "it was sought again at solved wind speeds 1, 2, 4, 8, ... apart",
        };
        for loss in self.losses.iter().filter(|l| Track::is_routine(l) == routine) {
            let again = match loss.found {
                Some(f) => format!(
                    "it is found again at U = {f:.3} m/s (mass-weighted MAC with its last own point at least {CONTINUITY_MAC})"
                ),
                None => match &loss.missed {
                    Some((u, why)) => format!("{sought} and not found again (the last seek, at U = {u:.3} m/s: {why})"),
                    None => format!("{sought} and not found again"),
                },
            };
            out.push(match &loss.reason {
                LossReason::NonOscillatory(u) => format!(
                    "branch of mode {mode} becomes non-oscillatory (overdamped or divergent) at U = {u:.3} m/s, with no \
                     frequency or decrement there; {again}"
                ),
                LossReason::Jumped(reason) if loss.since.is_nan() => {
                    format!("branch of mode {mode} has no point of its own: {reason}; {again}")
                }
                LossReason::Jumped(reason) if loss.found.is_none() => {
                    format!("branch of mode {mode} ends after U = {:.3} m/s: {reason}; {again}", loss.since)
                }
                LossReason::Jumped(reason) => {
                    format!("branch of mode {mode} loses its root after U = {:.3} m/s: {reason}; {again}", loss.since)
                }
            });
        }
        // Failed solves between a clearly damped last own point and the routine loss right after
        // it are probably the approach of the two roots to the real axis (they are close there,
        // so the iteration converges slowly): a note with that loss. The margin of
        // ROUTINE_DECREMENT is what makes an unseen crossing in between unlikely; a branch near
        // zero decrement before its failed solves keeps them as warnings.
        let approach = |u: f64| {
            self.losses.iter().any(|l| match l.reason {
                LossReason::NonOscillatory(at) => Track::is_routine(l) && l.since < u && u < at,
                LossReason::Jumped(_) => false,
            })
        };
        let other: Vec<&(f64, PointFailure)> =
            self.failures.iter().filter(|(u, f)| !matches!(f, PointFailure::LostFrequency(_)) && approach(*u) == routine).collect();
        if let Some((u, f)) = other.first() {
            out.push(format!(
                "branch of mode {mode}: no converged point at {} wind speed(s), the first at U = {u:.3} m/s ({}){}",
                other.len(),
                f.reason(),
                if routine { ", probably as its damped roots approach the real axis before it turns overdamped" } else { "" }
            ));
        }
        if routine {
            return out;
        }
        if let Some(u) = self.uncertain.first() {
            out.push(format!(
                "branch of mode {mode}: continuity uncertain at {} wind speed(s), the first at U = {u:.3} m/s \
                 (another branch is close)",
                self.uncertain.len()
            ));
        }
        out
    }
}

/// The natural mode of a start as a point (no wind speed of its own).
fn natural_point(start: &BranchStart) -> Point {
    Point {
        eigenvalue: Complex::new(0.0, start.angular_frequency.max(f64::MIN_POSITIVE)),
        vector: start.vector.map(|v| Complex::new(v, 0.0)),
        iterations: 0,
    }
}

/// Relative distance below which two branches' eigenvalues at one wind speed are the same root.
const SAME_ROOT: f64 = 1e-6;

/// Log decrement [-] a branch's last own point must reach for its loss of frequency to be routine
/// (a note): delta = 1 is a damping ratio of 0.16, so far from the flutter crossing at zero that
/// no crossing is likely hidden in the step to the loss; the heave branches of the examples that
/// turn overdamped are at 4 to 13 there (seed-plate's mode 1 at 78 m/s: 13.0; great-belt-modal's
/// at 74 m/s: 5.6), while a branch at 0.01 is a hair from its own flutter and stays a warning.
const ROUTINE_DECREMENT: f64 = 1.0;

/// Two branches found on the same eigenvalue at the latest wind speed `u`: one of them jumped
/// onto the other's root. The one that resumed after a gap, or else the one less correlated with
/// its own previous point, jumped: it loses its root there (its point dropped), so that a root carries one
/// branch's name and the critical branch is the one whose own continuation crosses zero. Pairs
/// where neither can be told are counted into `merged`: `(pair, first wind speed, how many speeds)`.
fn resolve_merges(system: &dyn Aeroelastic, tracks: &mut [Track], u: f64, merged: &mut Vec<((usize, usize), f64, usize)>) {
    for a in 0..tracks.len() {
        for b in a + 1..tracks.len() {
            let (Some(Some(pa)), Some(Some(pb))) = (tracks[a].branch.points.last(), tracks[b].branch.points.last()) else {
                continue;
            };
            if (pa.eigenvalue - pb.eigenvalue).norm() > SAME_ROOT * pa.eigenvalue.norm() {
                continue;
            }
            let (ca, cb) = (tracks[a].continuity(system), tracks[b].continuity(system));
            let jumper = match (ca, cb) {
                (Some(x), Some(y)) => x.below(y).map(|a_below| if a_below { (a, b) } else { (b, a) }),
                _ => None,
            };
            let Some((j, other)) = jumper else {
                match merged.iter_mut().find(|m| m.0 == (a, b)) {
                    Some(m) => m.2 += 1,
                    None => merged.push(((a, b), u, 1)),
                }
                continue;
            };
            let other_mode = tracks[other].branch.mode;
            tracks[j].lose_last(u, other_mode);
        }
    }
}

/// Follow every branch from its start over the wind speeds, then find and refine the critical
/// flutter speed. `progress(fraction)` is called after each wind speed; returning `false` stops.
pub fn sweep(
    system: &dyn Aeroelastic,
    starts: &[BranchStart],
    speeds: &[f64],
    progress: &mut dyn FnMut(f64) -> bool,
) -> Sweep {
    let mut tracks: Vec<Track> = starts.iter().map(Track::new).collect();
    let mut merged: Vec<((usize, usize), f64, usize)> = Vec::new();
    let mut cancelled = false;
    for (si, &u) in speeds.iter().enumerate() {
        for (track, start) in tracks.iter_mut().zip(starts) {
            track.advance(system, start, u);
        }
        resolve_merges(system, &mut tracks, u, &mut merged);
        if !progress((si + 1) as f64 / speeds.len() as f64) {
            cancelled = true;
            break;
        }
    }
    let speeds_done = speeds[..tracks.first().map_or(0, |t| t.branch.points.len())].to_vec();
    finish(system, tracks, merged, speeds_done, cancelled)
}

/// The sweep's result from its tracks at the wind speeds `speeds_done`: the warnings, the
/// critical point (unless cancelled) and the work counters.
fn finish(
    system: &dyn Aeroelastic,
    tracks: Vec<Track>,
    merged: Vec<((usize, usize), f64, usize)>,
    speeds_done: Vec<f64>,
    cancelled: bool,
) -> Sweep {
    let mut warnings: Vec<String> = tracks.iter().flat_map(Track::warnings).collect();
    let notes: Vec<String> = tracks.iter().flat_map(Track::notes).collect();
    for ((a, b), u, count) in merged {
        warnings.push(format!(
            "branches of modes {} and {} merged (the same eigenvalue) at {count} wind speed(s), the first at U = {u:.3} m/s",
            tracks[a].branch.mode, tracks[b].branch.mode
        ));
    }
    let non_oscillatory: Vec<Vec<f64>> = tracks.iter().map(Track::non_oscillatory_after).collect();
    let (branches, mut shifts): (Vec<Branch>, Vec<Shift>) = tracks.into_iter().map(|t| (t.branch, t.shift)).unzip();
    let critical =
        if cancelled { None } else { find_critical(system, &branches, &non_oscillatory, &speeds_done, &mut warnings, &mut shifts) };
    let factorisations = shifts.iter().map(|s| s.factorisations).sum();
    let steps = shifts.iter().map(|s| s.steps).sum();
    Sweep { wind_speeds: speeds_done, branches, critical, warnings, notes, cancelled, factorisations, steps }
}

/// Continue a branch from its last point at `u0` to wind speed `u`, halving the step when the
/// eigenvector correlation drops below [`CONTINUITY_MAC`]. Returns the point and whether
/// continuity stayed uncertain after [`MAX_HALVINGS`] halvings. `earlier`: up to two points
/// before `u0`, oldest first. `lost_ends`: an attempt that loses the frequency (the branch turns
/// non-oscillatory, [`PointFailure::LostFrequency`]) ends the continuation at once, without the
/// halvings (the adaptive sweep's own step control refuses and halves a step where a branch is
/// lost, down to one grid speed; near a branch point each halving's solve costs a dozen
/// factorisations).
///
/// The eigenvalue is predicted by linear extrapolation from the last two points. A system that
/// keeps factorisations predicts eigenvalue and (phase-aligned) eigenvector by quadratic
/// extrapolation from the last three: its residual iteration converges linearly from the
/// starting error, while Ruhe's steps fix the vector in one inverse iteration anyway.
fn continue_branch(
    system: &dyn Aeroelastic,
    u0: f64,
    p0: &Point,
    earlier: &[(f64, Point)],
    u: f64,
    shift: &mut Shift,
    lost_ends: bool,
) -> Result<(Point, bool), PointFailure> {
    let reuse = system.reuse_factors();
    let mut nodes: Vec<(f64, Point)> = earlier.iter().rev().take(2).rev().cloned().collect();
    nodes.push((u0, p0.clone()));
    let mut target = u;
    let mut halvings = 0;
    let mut uncertain = false;
    loop {
        let (predicted, start) = predict(&nodes, target, reuse);
        let base = &nodes[nodes.len() - 1].1;
        let attempt = solve_point_with(system, target, predicted, &start, shift);
        if lost_ends {
            if let Err(PointFailure::LostFrequency(root)) = attempt {
                return Err(PointFailure::LostFrequency(root));
            }
        }
        let ok = match &attempt {
            Ok(p) => mac(system, &p.vector, &base.vector).is_ok_and(|m| m >= CONTINUITY_MAC),
            Err(_) => false,
        };
        if ok || halvings >= MAX_HALVINGS {
            let p = attempt?;
            uncertain |= !ok;
            if target == u {
                return Ok((p, uncertain));
            }
            // Accept the intermediate point and go on towards u.
            nodes.push((target, p));
            if nodes.len() > 3 {
                nodes.remove(0);
            }
            target = u;
            continue;
        }
        halvings += 1;
        let base_u = nodes[nodes.len() - 1].0;
        target = base_u + 0.5 * (target - base_u);
    }
}

/// Predicted eigenvalue and starting vector at `target` from the converged `nodes` (last = base):
/// see [`continue_branch`]. A prediction with a non-positive frequency falls back to the base.
fn predict(nodes: &[(f64, Point)], target: f64, reuse: bool) -> (Complex<f64>, DVector<Complex<f64>>) {
    let (ub, base) = &nodes[nodes.len() - 1];
    let (lambda, vector) = if reuse && nodes.len() >= 2 {
        // Lagrange interpolation through the last two or three nodes, evaluated at target.
        let used = &nodes[nodes.len().saturating_sub(3)..];
        let weights: Vec<f64> = (0..used.len())
            .map(|k| {
                (0..used.len())
                    .filter(|&m| m != k)
                    .map(|m| (target - used[m].0) / (used[k].0 - used[m].0))
                    .product()
            })
            .collect();
        let lambda = used.iter().zip(&weights).map(|((_, p), &w)| p.eigenvalue * w).sum();
        let mut vector = DVector::from_element(base.vector.len(), Complex::new(0.0, 0.0));
        for ((_, p), &w) in used.iter().zip(&weights) {
            vector.axpy(Complex::new(w, 0.0), &aligned(&p.vector, &base.vector), Complex::new(1.0, 0.0));
        }
        (lambda, vector)
    } else if nodes.len() >= 2 {
        let (up, pp) = &nodes[nodes.len() - 2];
        (base.eigenvalue + (base.eigenvalue - pp.eigenvalue) / (ub - up) * (target - ub), base.vector.clone())
    } else {
        (base.eigenvalue, base.vector.clone())
    };
    if lambda.im > 0.0 && lambda.re.is_finite() {
        (lambda, vector)
    } else {
        (base.eigenvalue, base.vector.clone())
    }
}

// ---- Adaptive steps (issue 22): the sweep's cost independent of the requested grid ----

/// Largest relative error `|lambda - lambda_p| / |lambda|` of a branch's eigenvalue predicted by
/// [`predict`] (quadratic extrapolation from its last three solved speeds, linear from two)
/// against the one converged, for which a step of more than one grid speed is accepted by
/// [`sweep_adaptive`]. Above it the step is refused and halved; below an eighth of it (the
/// predictor's error goes as h^3) the next step doubles. 1e-3: the extrapolation's error on the
/// paper's plate is 2e-5 h^3 (h in m/s) on the heave branch near its branch point
/// (docs/performance.md), where the step falls to the 1 m/s grid's (`seed-plate-full`: 79 of
/// 150 speeds solved, 53 factorisations against the grid's 311), while smooth stretches grow
/// towards the largest step allowed by [`ADAPTIVE_MAX_STEP`].
pub const ADAPTIVE_TOLERANCE: f64 = 1e-3;

/// Largest step of [`sweep_adaptive`] relative to the wind speed it starts from: 0.25, so that
/// the reduced frequency `K = B omega / U` moves by at most about a fifth between solved speeds
/// (the aerodynamic derivatives are read along `K`, and a table's kinks are met within a few
/// steps); the predictor's error decides below that.
pub const ADAPTIVE_MAX_STEP: f64 = 0.25;

/// A branch's state for the step control of [`sweep_adaptive`].
#[derive(Clone, Copy)]
struct AdaptiveTrack {
    /// The relative error of the latest point's predicted eigenvalue (`None`: no prediction,
    /// fewer than two earlier points, or no point).
    error: Option<f64>,
    /// Solved wind speeds to pass before the lost branch is sought again.
    wait: usize,
    /// Solved wind speeds between the lost branch's seeks: 1, 2, 4, ...
    interval: usize,
}

impl AdaptiveTrack {
    /// The eigenvalue at `u` predicted from the point at `u0` and the ones before it (as
    /// [`continue_branch`] predicts it), when there is at least one before.
    fn predict(&self, system: &dyn Aeroelastic, u0: f64, p0: &Point, earlier: &[(f64, Point)], u: f64) -> Option<Complex<f64>> {
        if earlier.is_empty() {
            return None;
        }
        let mut nodes: Vec<(f64, Point)> = earlier.iter().rev().take(2).rev().cloned().collect();
        nodes.push((u0, p0.clone()));
        Some(predict(&nodes, u, system.reuse_factors()).0)
    }

    /// The branch has just lost its root: seek it at the next solved speed.
    fn lost(&mut self) {
        self.wait = 0;
        self.interval = 1;
    }

    /// A seek missed: the next one after twice as many solved speeds.
    fn missed(&mut self) {
        self.interval *= 2;
        self.wait = self.interval - 1;
    }
}

/// What a track was before a trial step of [`sweep_adaptive`], to go back to when it is refused.
struct Saved {
    points: usize,
    had_point: bool,
    state: State,
    failures: usize,
    uncertain: usize,
    losses: Vec<Loss>,
    resumption: Option<Resumption>,
    adaptive: Option<AdaptiveTrack>,
}

impl Track {
    fn save(&self) -> Saved {
        Saved {
            points: self.branch.points.len(),
            had_point: matches!(self.branch.points.last(), Some(Some(_))),
            state: self.state.clone(),
            failures: self.failures.len(),
            uncertain: self.uncertain.len(),
            losses: self.losses.clone(),
            resumption: self.resumption.clone(),
            adaptive: self.adaptive,
        }
    }

    /// Whether the step since `saved` changed how the branch stands: it gained or lost its point,
    /// failed, lost continuity certainty, or lost or found its root.
    fn changed_since(&self, saved: &Saved) -> bool {
        let has_point = matches!(self.branch.points.last(), Some(Some(_)));
        let found = |l: &[Loss]| l.last().map(|l| l.found);
        (saved.points > 0 && has_point != saved.had_point)
            || self.failures.len() > saved.failures
            || self.uncertain.len() > saved.uncertain
            || self.losses.len() != saved.losses.len()
            || found(&self.losses) != found(&saved.losses)
    }

    /// Go back to `saved` (the kept factorisation and the work counters stay: the work was done).
    fn restore(&mut self, saved: Saved) {
        self.branch.points.truncate(saved.points);
        self.state = saved.state;
        self.failures.truncate(saved.failures);
        self.uncertain.truncate(saved.uncertain);
        self.losses = saved.losses;
        self.resumption = saved.resumption;
        self.adaptive = saved.adaptive;
    }
}

/// As [`sweep`], solving only some of the wind speeds `speeds` (a grid, increasing), chosen so
/// that the cost does not grow with the grid's fineness: from the last solved speed the next one
/// is `jump` grid speeds on (1 at the start). A step of more than one grid speed is refused (every
/// branch put back as it was, the step halved) when a branch's converged eigenvalue is further
/// than [`ADAPTIVE_TOLERANCE`] from its prediction, or when any branch changes how it stands
/// (gains or loses its point, fails, finds or loses its root): so each such event is located on
/// the grid's own speed, as the grid sweep locates it. An accepted step with every prediction
/// within an eighth of the tolerance doubles the jump, up to [`ADAPTIVE_MAX_STEP`] of the wind
/// speed. The last speed of the grid is always solved.
///
/// The branches are reported at the speeds solved (`Sweep::wind_speeds`), each point converged
/// there as in [`sweep`]; a crossing of the decrement between two solved speeds is refined by the
/// same regula falsi ([`find_critical`]), so U_F does not depend on the grid. A lost branch is
/// sought again at solved speeds 1, 2, 4, ... apart after its loss, not at every one.
pub fn sweep_adaptive(
    system: &dyn Aeroelastic,
    starts: &[BranchStart],
    speeds: &[f64],
    progress: &mut dyn FnMut(f64) -> bool,
) -> Sweep {
    let mut tracks: Vec<Track> = starts
        .iter()
        .map(|s| Track { adaptive: Some(AdaptiveTrack { error: None, wait: 0, interval: 1 }), ..Track::new(s) })
        .collect();
    let mut merged: Vec<((usize, usize), f64, usize)> = Vec::new();
    let mut solved: Vec<f64> = Vec::new();
    let mut last: Option<usize> = None;
    let mut jump = 1usize;
    let mut cancelled = false;
    let n = speeds.len();
    loop {
        let next = match last {
            None if n == 0 => break,
            None => 0,
            Some(i) if i + 1 >= n => break,
            Some(i) => {
                // At most ADAPTIVE_MAX_STEP of the speed, and never less than one grid speed.
                let mut j = jump.min(n - 1 - i);
                while j > 1 && speeds[i + j] - speeds[i] > ADAPTIVE_MAX_STEP * speeds[i] {
                    j -= 1;
                }
                i + j
            }
        };
        let span = last.map_or(0, |i| next - i);
        let u = speeds[next];
        let saved: Vec<Saved> = tracks.iter().map(Track::save).collect();
        let saved_merged = merged.clone();
        for (track, start) in tracks.iter_mut().zip(starts) {
            track.advance(system, start, u);
        }
        resolve_merges(system, &mut tracks, u, &mut merged);
        let worst = tracks.iter().filter_map(|t| t.adaptive.and_then(|a| a.error)).fold(None, |w: Option<f64>, e| Some(w.map_or(e, |w| w.max(e))));
        let changed = tracks.iter().zip(&saved).any(|(t, s)| t.changed_since(s));
        if span > 1 && (changed || worst.is_some_and(|e| !(e <= ADAPTIVE_TOLERANCE))) {
            for (track, s) in tracks.iter_mut().zip(saved) {
                track.restore(s);
            }
            merged = saved_merged;
            jump = span / 2;
            continue;
        }
        solved.push(u);
        last = Some(next);
        jump = if worst.is_none_or(|e| e <= ADAPTIVE_TOLERANCE / 8.0) { 2 * span.max(1) } else { span.max(1) };
        if !progress((next + 1) as f64 / n as f64) {
            cancelled = true;
            break;
        }
    }
    let mut out = finish(system, tracks, merged, solved, cancelled);
    // What the user asked for and what was solved: a note, not a warning.
    out.notes.push(format!(
        "adaptive steps (analysis.steps = \"adaptive\"): {} of the {n} requested wind speeds solved; the branches are \
         reported at the speeds solved",
        out.wind_speeds.len()
    ));
    out
}
