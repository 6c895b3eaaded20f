//! The critical flutter speed: the lowest wind speed at which a branch's logarithmic decrement
//! crosses zero, refined by the Illinois variant of regula falsi between the branch's converged
//! points that bracket the sign change.
//!
//! A crossing is never dropped. The bracket is a pair of consecutive *converged* points of the
//! branch, so a sign change across wind speeds where the branch had no converged point is still
//! seen; but not across a stretch where the branch was non-oscillatory (real roots, no decrement
//! to interpolate): a branch that comes back from one already unstable became so while not
//! followed (through a real root, i.e. static divergence, or through a crossing of a stretch
//! where it oscillated again unseen). Such a branch, and one already unstable where it is first
//! converged (the first wind speed, or after points that failed), is a critical candidate at the
//! wind speed where it is found unstable: U_F is at most there ([`CriticalSource::UpperBound`],
//! and a warning), and the lowest candidate of all branches wins.
//!
//! Each solve of the refinement must stay on the branch (mass-weighted MAC of at least
//! [`CONTINUITY_MAC`] with the bracket end it starts from); where one fails, the crossing is the
//! zero of the decrement interpolated linearly between the converged ends of the bracket reached
//! so far (their own decrements `delta_a`, `delta_b`: `U_F = U_a - delta_a (U_b - U_a) /
//! (delta_b - delta_a)`), with the eigenvalue interpolated linearly there
//! ([`CriticalSource::Interpolated`], and a warning). The frequency at U_F is that of the point
//! converged at U_F; if that one solve fails, it is interpolated between the two ends of the
//! final bracket, never an end's own, and the result is marked interpolated with a warning.

use super::point::*;
use super::sweep::*;
use super::*;

/// `non_oscillatory[b]`: the wind speeds of branch b's last own points before it turned
/// non-oscillatory.
pub(super) fn find_critical(
    system: &dyn Aeroelastic,
    branches: &[Branch],
    non_oscillatory: &[Vec<f64>],
    speeds: &[f64],
    warnings: &mut Vec<String>,
    shifts: &mut [Shift],
) -> Option<Critical> {
    let mut best: Option<Critical> = None;
    let consider = |best: &mut Option<Critical>, candidate: Critical| {
        if best.as_ref().is_none_or(|c| candidate.wind_speed < c.wind_speed) {
            *best = Some(candidate);
        }
    };
    for (bi, b) in branches.iter().enumerate() {
        let converged: Vec<(usize, &Point)> =
            b.points.iter().enumerate().filter_map(|(k, p)| p.as_ref().map(|p| (k, p))).collect();
        // A branch already unstable where it is first seen crossed zero below: U_F is at most there.
        if let Some(&(k0, p0)) = converged.first() {
            if p0.log_decrement() < 0.0 {
                let u0 = speeds[k0];
                warnings.push(if k0 == 0 {
                    format!(
                        "branch of mode {} is already unstable at the first wind speed U = {u0} m/s (decrement {:.4}): \
                         flutter lies at or below the range's start; U_F <= {u0} m/s is reported \
                         (critical_source = \"upper_bound\"); lower wind_speed.from to find it",
                        b.mode,
                        p0.log_decrement()
                    )
                } else {
                    format!(
                        "branch of mode {}: its first converged point, at U = {u0} m/s, is already unstable (decrement \
                         {:.4}): it crossed zero below, where it had no converged point; U_F <= {u0} m/s is reported \
                         (critical_source = \"upper_bound\")",
                        b.mode,
                        p0.log_decrement()
                    )
                });
                consider(&mut best, upper_bound(bi, u0, p0));
                continue;
            }
        }
        for pair in converged.windows(2) {
            let ((ka, pa), (kb, pb)) = (pair[0], pair[1]);
            if !(pa.log_decrement() > 0.0 && pb.log_decrement() <= 0.0) {
                continue;
            }
            if best.as_ref().is_some_and(|c| c.wind_speed <= speeds[ka]) {
                break;
            }
            let (ua, ub) = (speeds[ka], speeds[kb]);
            if non_oscillatory[bi].contains(&ua) {
                warnings.push(format!(
                    "branch of mode {}: non-oscillatory after U = {ua} m/s, it is found again at U = {ub} m/s already \
                     unstable (decrement {:.4}); with no decrement in between, no crossing can be refined across that \
                     stretch: it became unstable there while not followed (through a real root, static divergence, see \
                     divergence_wind_speed, or a crossing not seen); U_F <= {ub} m/s is reported \
                     (critical_source = \"upper_bound\")",
                    b.mode,
                    pb.log_decrement()
                ));
                consider(&mut best, upper_bound(bi, ub, pb));
                break;
            }
            if kb > ka + 1 {
                warnings.push(format!(
                    "branch of mode {}: its decrement changes sign between its converged points at U = {ua} and {ub} m/s, \
                     across {} wind speed(s) without a converged point; the crossing is sought between them",
                    b.mode,
                    kb - ka - 1
                ));
            }
            let crossing = refine(system, ua, pa, ub, pb, &mut shifts[bi]);
            match &crossing.failed {
                Some(Failed::Refinement(at, reason)) => warnings.push(format!(
                    "branch of mode {}: the decrement changes sign between U = {ua} and {ub} m/s, but the refinement \
                     failed at U = {at:.4} m/s ({reason}); U_F = {:.3} m/s and its frequency are interpolated linearly \
                     between the converged points {:.4} and {:.4} m/s (approximate: critical_source = \"interpolated\")",
                    b.mode, crossing.wind_speed, crossing.bracket.0, crossing.bracket.1
                )),
                Some(Failed::AtCritical(reason)) => warnings.push(format!(
                    "branch of mode {}: U_F = {:.4} m/s is refined (bracket {:.6} to {:.6} m/s), but the solve at U_F \
                     itself failed ({reason}); its frequency and eigenvalue are interpolated linearly between the \
                     bracket's ends (approximate: critical_source = \"interpolated\")",
                    b.mode, crossing.wind_speed, crossing.bracket.0, crossing.bracket.1
                )),
                None => {}
            }
            let source = if crossing.failed.is_some() { CriticalSource::Interpolated } else { CriticalSource::Refined };
            let (wind_speed, point, refinement) = (crossing.wind_speed, crossing.point, crossing.tried);
            consider(&mut best, Critical { wind_speed, branch: bi, point, refinement, source });
            break;
        }
    }
    best
}

/// The critical candidate of branch `bi` found unstable at `u` with point `p`: U_F <= u.
fn upper_bound(bi: usize, u: f64, p: &Point) -> Critical {
    Critical { wind_speed: u, branch: bi, point: p.clone(), refinement: Vec::new(), source: CriticalSource::UpperBound }
}

/// Which solve of a refinement failed, and why.
enum Failed {
    /// A solve of the regula falsi, at this wind speed [m/s].
    Refinement(f64, String),
    /// The one solve at the refined U_F.
    AtCritical(String),
}

/// What [`refine`] found.
struct Crossing {
    /// U_F [m/s].
    wind_speed: f64,
    /// The point at U_F (converged or interpolated).
    point: Point,
    /// Wind speeds tried [m/s].
    tried: Vec<f64>,
    /// The final bracket [m/s].
    bracket: (f64, f64),
    /// Which solve failed and why, if one did.
    failed: Option<Failed>,
}

/// Illinois regula falsi on delta(U) between a bracketing pair of converged points; stops at
/// the first failed solve with the bracket reached so far.
fn refine(system: &dyn Aeroelastic, ua: f64, pa: &Point, ub: f64, pb: &Point, shift: &mut Shift) -> Crossing {
    let (mut a, mut fa, mut sa) = (ua, pa.log_decrement(), pa.clone());
    let (mut b, mut fb, mut sb) = (ub, pb.log_decrement(), pb.clone());
    let mut tried = Vec::new();
    let mut side = 0i8;
    let mut failed = None;
    for _ in 0..100 {
        if (b - a).abs() <= SPEED_TOLERANCE {
            break;
        }
        let mut c = b - fb * (b - a) / (fb - fa);
        if !(c > a.min(b) && c < a.max(b)) {
            c = 0.5 * (a + b);
        }
        tried.push(c);
        // Start from the nearer bracket end, interpolating its eigenvalue.
        let t = (c - a) / (b - a);
        let guess = sa.eigenvalue * (1.0 - t) + sb.eigenvalue * t;
        let from = if t < 0.5 { &sa.vector } else { &sb.vector };
        let pc = match on_branch(system, c, guess, from, shift) {
            Ok(p) => p,
            Err(reason) => {
                failed = Some(Failed::Refinement(c, reason));
                break;
            }
        };
        let fc = pc.log_decrement();
        if fc > 0.0 {
            a = c;
            fa = fc;
            sa = pc;
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        } else {
            b = c;
            fb = fc;
            sb = pc;
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        }
    }
    // The zero of the decrement interpolated linearly between the bracket's converged ends (their
    // own decrements, not Illinois' halved weights).
    let (da, db) = (sa.log_decrement(), sb.log_decrement());
    let u = if (db - da).abs() > 0.0 { a - da * (b - a) / (db - da) } else { 0.5 * (a + b) };
    let t = (u - a) / (b - a);
    let interpolated = Point {
        eigenvalue: sa.eigenvalue * (1.0 - t) + sb.eigenvalue * t,
        vector: if t < 0.5 { sa.vector.clone() } else { sb.vector.clone() },
        iterations: 0,
    };
    let point = if failed.is_some() {
        interpolated
    } else {
        match on_branch(system, u, sb.eigenvalue, &sb.vector, shift) {
            Ok(p) => p,
            Err(reason) => {
                failed = Some(Failed::AtCritical(reason));
                interpolated
            }
        }
    };
    Crossing { wind_speed: u, point, tried, bracket: (a, b), failed }
}

/// The branch's point at `u` from `guess` and the vector `from`, or why there is none: the
/// solve failed, or found a root whose mass-weighted MAC with `from` is below [`CONTINUITY_MAC`].
fn on_branch(
    system: &dyn Aeroelastic,
    u: f64,
    guess: Complex<f64>,
    from: &DVector<Complex<f64>>,
    shift: &mut Shift,
) -> Result<Point, String> {
    let p = solve_point_with(system, u, guess, from, shift).map_err(|f| f.reason())?;
    let m = mac(system, &p.vector, from).map_err(|e| e.to_string())?;
    if m < CONTINUITY_MAC {
        return Err(format!("its root there has a mass-weighted MAC of {m:.3} with the branch, below {CONTINUITY_MAC}"));
    }
    Ok(p)
}
