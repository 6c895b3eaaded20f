//! The critical flutter speed: the lowest wind speed at which a branch's logarithmic decrement
//! crosses zero, refined by the Illinois variant of regula falsi between the branch's converged
//! points that bracket the sign change.
//!
//! A crossing is never dropped. The bracket is a pair of consecutive *converged* points of the
//! branch, so a sign change across wind speeds where the branch had no converged point is still
//! seen; but not across a stretch where the branch was non-oscillatory (real roots, no decrement
//! to interpolate): a branch that comes back from one already unstable became so while not
//! followed (through a real root, i.e. static divergence, or through a crossing of a stretch
//! where it oscillated again unseen), and a warning says so. Each solve of the refinement must stay on the branch (mass-weighted MAC of at least
//! [`CONTINUITY_MAC`] with the bracket end it starts from); where one fails, the crossing is the
//! zero of the decrement interpolated linearly between the converged ends of the bracket reached
//! so far, with the eigenvalue interpolated linearly there ([`CriticalSource::Interpolated`],
//! and a warning). The frequency at U_F is that of the point converged at U_F, or (if that one
//! solve fails) interpolated between the two ends of the final bracket, never an end's own.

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
    for (bi, b) in branches.iter().enumerate() {
        let converged: Vec<(usize, &Point)> =
            b.points.iter().enumerate().filter_map(|(k, p)| p.as_ref().map(|p| (k, p))).collect();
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
                     unstable (decrement {:.4}); with no decrement in between, no flutter crossing is taken across that \
                     stretch: it became unstable there while not followed, through a real root (static divergence, see \
                     divergence_wind_speed) or a crossing not seen, which U_F does not include",
                    b.mode,
                    pb.log_decrement()
                ));
                continue;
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
            if let Some((at, reason)) = &crossing.failed {
                warnings.push(format!(
                    "branch of mode {}: the decrement changes sign between U = {ua} and {ub} m/s, but the refinement \
                     failed at U = {at:.4} m/s ({reason}); U_F = {:.3} m/s and its frequency are interpolated linearly \
                     between the converged points {:.4} and {:.4} m/s (approximate: critical_source = \"interpolated\")",
                    b.mode, crossing.wind_speed, crossing.bracket.0, crossing.bracket.1
                ));
            }
            if best.as_ref().is_none_or(|c| crossing.wind_speed < c.wind_speed) {
                let source = if crossing.failed.is_some() { CriticalSource::Interpolated } else { CriticalSource::Refined };
                best = Some(Critical {
                    wind_speed: crossing.wind_speed,
                    branch: bi,
                    point: crossing.point,
                    refinement: crossing.tried,
                    source,
                });
            }
            break;
        }
    }
    best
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
    /// Where and why a refinement solve failed, if one did.
    failed: Option<(f64, String)>,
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
                failed = Some((c, reason));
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
    // The zero of the decrement interpolated linearly in the bracket (Illinois' weighted ends).
    let u = if (fb - fa).abs() > 0.0 { a - fa * (b - a) / (fb - fa) } else { 0.5 * (a + b) };
    let t = (u - a) / (b - a);
    let interpolated = Point {
        eigenvalue: sa.eigenvalue * (1.0 - t) + sb.eigenvalue * t,
        vector: if t < 0.5 { sa.vector.clone() } else { sb.vector.clone() },
        iterations: 0,
    };
    let point = if failed.is_some() {
        interpolated
    } else {
        on_branch(system, u, sb.eigenvalue, &sb.vector, shift).unwrap_or(interpolated)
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
