//! Section kinematics: the rigid-body motion of the deck cross-section that the self-excited
//! forces see (notes Sec. 1 and 6), and, by its transpose, where those forces go.
//!
//! Flutter derivatives describe a rigid section: sway `p` (downwind), heave `h` (up) of a
//! reference axis at `x_r` and pitch `alpha` (nose-up). A deck's cross-section also bends across
//! its width (the anticlastic curvature of a heave mode), so its motion is replaced by the rigid
//! motion nearest to it in the least-squares sense over the width, weighted by width:
//!
//! ```text
//! minimise  J = int_0^B [ (u(x) - p)^2 + (w(x) - h + alpha (x - x_r))^2 ] dx
//! ```
//!
//! (wind towards `+x`, so nose-up lifts the leading edge `x = 0`: `w = -alpha (x - x_r)`). With
//! `x_c = B/2` the centroid of the width the normal equations decouple:
//!
//! ```text
//! p     = (1/B) int u dx
//! alpha = -(12/B^3) int w (x - x_c) dx
//! h     = (1/B) int w dx - alpha (x_r - x_c)
//! ```
//!
//! The integrals are exact strip by strip with the transverse shape functions of
//! [`crate::structure::strip`] (`u` linear, `w` the Hermite cubic in `(w, theta)` of the two nodal
//! lines), so `(p, h, alpha)` is a fixed linear map of the nodal-line coefficients `(u, w, theta)`
//! of one spline, the same at every spline: [`SectionKinematics`]. It reproduces a rigid motion
//! exactly, gives no pitch for a curvature symmetric about `x_c` on any mesh symmetric about it
//! (odd strip counts included), and depends on `x_r` only through `h`, exactly as a rigid
//! section's heave moves with its axis (`h_r = h_c - alpha (x_r - x_c)`, the substitution of
//! [`crate::aero::shift_axis`]), so a result does not depend on which axis is chosen once
//! the derivatives are moved to it.
//!
//! Virtual work carries the forces back: sway force `D`, lift `L` and nose-up moment `M` per unit
//! span do the work `D dp + L dh + M dalpha`, i.e. `G^T (D, L, M)` on the coefficients, `G` the
//! map above: the lift spread evenly over the width, the moment as the linear pressure
//! `-12 M (x - x_c) / B^3` (plus, for `x_r != x_c`, the lift's moment about the centroid).
//!
//! Folded cross-sections (webs, boxes) need the same fit over the plates' mid-surface contour `s`
//! with the rigid field `(p + alpha (z - z_r), h - alpha (x - x_r))` of `(u_x, u_z)`, weighted by
//! `ds`; the flat deck is its special case `z = 0`.

use crate::structure::quadrature::GaussRule;
use crate::structure::strip::{self, THETA, U, W};

/// Index of the sway `p` among the section motions `(p, h, alpha)` (the order of
/// [`crate::aero::line_matrices`]).
pub const SWAY: usize = 0;
/// Index of the heave `h`.
pub const HEAVE: usize = 1;
/// Index of the pitch `alpha`.
pub const PITCH: usize = 2;

/// Gauss points across a strip: the integrands are the shape functions times `1` or `x`, of
/// degree at most 4, integrated exactly by 3 points (degree 5).
const ACROSS: usize = 3;

/// The map from nodal-line coefficients to the rigid motion `(p, h, alpha)` of the section (module
/// docs); the same at every spline along the span.
#[derive(Clone, Debug, PartialEq)]
pub struct SectionKinematics {
    /// Reference axis x_r [m] from the leading edge: `h` is the heave there.
    pub axis: f64,
    /// Height of the reference axis z_r [m] (0 on a flat deck): `p` is the sway there.
    pub height: f64,
    /// Centroid of the width x_c [m].
    pub centroid: f64,
    /// For `p`, `h`, `alpha` ([`SWAY`], [`HEAVE`], [`PITCH`]): `(nodal line, coefficient family,
    /// weight)`, the motion being the sum of weight times coefficient [-, -, 1/m for alpha on w].
    pub rows: [Vec<(usize, usize, f64)>; 3],
}

impl SectionKinematics {
    /// The least-squares rigid motion of a flat deck with nodal lines at `nodal_lines` [m]
    /// (increasing, the first at the leading edge) and reference axis `axis` [m].
    pub fn flat(nodal_lines: &[f64], axis: f64) -> SectionKinematics {
        let lines = nodal_lines.len();
        let (first, last) = (nodal_lines[0], nodal_lines[lines - 1]);
        let width = last - first;
        let centroid = 0.5 * (first + last);
        // int N dx of the u shapes, int N dx and int N (x - x_c) dx of the (w, theta) shapes.
        let mut mean_u = vec![0.0; lines];
        let mut mean_w = vec![[0.0; 2]; lines];
        let mut moment_w = vec![[0.0; 2]; lines];
        let rule = GaussRule::new(ACROSS);
        for (strip, pair) in nodal_lines.windows(2).enumerate() {
            let b = pair[1] - pair[0];
            for (xi, weight) in rule.on(0.0, 1.0) {
                let shapes = strip::transverse(b, xi);
                let dx = b * weight;
                let arm = pair[0] + b * xi - centroid;
                for side in 0..2 {
                    mean_u[strip + side] += shapes.linear[side] * dx;
                    for family in 0..2 {
                        let n = shapes.hermite[2 * side + family] * dx;
                        mean_w[strip + side][family] += n;
                        moment_w[strip + side][family] += n * arm;
                    }
                }
            }
        }
        let inertia = width * width * width / 12.0;
        let mut rows: [Vec<(usize, usize, f64)>; 3] = [Vec::new(), Vec::new(), Vec::new()];
        for line in 0..lines {
            rows[SWAY].push((line, U, mean_u[line] / width));
            for (family, dof) in [W, THETA].into_iter().enumerate() {
                let pitch = -moment_w[line][family] / inertia;
                rows[PITCH].push((line, dof, pitch));
                rows[HEAVE].push((line, dof, mean_w[line][family] / width - pitch * (axis - centroid)));
            }
        }
        for row in &mut rows {
            row.retain(|e| e.2 != 0.0);
        }
        SectionKinematics { axis, height: 0.0, centroid, rows }
    }

    /// The least-squares rigid motion of a folded cross-section (module docs, last paragraph):
    /// over the plates' contour `s`, weighted by `ds`, the rigid field
    /// `(u_x, u_z) = (p_c + alpha (z - z_c), h_c - alpha (x - x_c))` about the contour's centroid
    /// `(x_c, z_c)` decouples as for the flat deck:
    /// `p_c = int u_x ds / S`, `h_c = int u_z ds / S`,
    /// `alpha = int [u_x (z - z_c) - u_z (x - x_c)] ds / int [(x - x_c)^2 + (z - z_c)^2] ds`;
    /// then `h = h_c - alpha (x_r - x_c)` and `p = p_c + alpha (z_r - z_c)` at the reference axis
    /// `axis = [x_r, z_r]`. Each strip's `(u_x, u_z)` comes from its local `u` (linear) and `w`
    /// (Hermite) rotated back into the section's axes ([`crate::structure::section::rotation`]):
    /// `u_x = c u_l - s w_l`, `u_z = s u_l + c w_l`. A flat section (`z = 0`, strips along x)
    /// gives [`SectionKinematics::flat`].
    pub fn folded(layout: &crate::structure::section::Layout, axis: [f64; 2]) -> SectionKinematics {
        use crate::structure::section::rotation::local_in_section;
        let lines = layout.lines.len();
        let rule = GaussRule::new(ACROSS);
        let length: f64 = layout.strips.iter().map(|s| s.width).sum();
        let mut centre = [0.0; 2];
        for st in &layout.strips {
            let (p, q) = (layout.lines[st.from], layout.lines[st.to]);
            for c in 0..2 {
                centre[c] += st.width * 0.5 * (p[c] + q[c]) / length;
            }
        }
        // Per (line, section family): int u_x ds, int u_z ds, and the moment int [u_x dz - u_z dx] ds.
        let mut sums = vec![[[0.0f64; 3]; 4]; lines];
        let mut polar = 0.0;
        for st in &layout.strips {
            let (pi, pj) = (layout.lines[st.from], layout.lines[st.to]);
            let [c, s] = st.direction;
            for (xi, weight) in rule.on(0.0, 1.0) {
                let shapes = strip::transverse(st.width, xi);
                let ds = st.width * weight;
                let (dx, dz) = (pi[0] + (pj[0] - pi[0]) * xi - centre[0], pi[1] + (pj[1] - pi[1]) * xi - centre[1]);
                polar += (dx * dx + dz * dz) * ds;
                for side in 0..2 {
                    let line = if side == 0 { st.from } else { st.to };
                    // Local (u_l, w_l) per local coefficient: u from the linear shape, w from the
                    // Hermite shapes of (w, theta) on this side.
                    let local = [(strip::U, shapes.linear[side], 0.0), (strip::W, 0.0, shapes.hermite[2 * side]), (THETA, 0.0, shapes.hermite[2 * side + 1])];
                    for (dof, nu, nw) in local {
                        let ux = c * nu - s * nw;
                        let uz = s * nu + c * nw;
                        for (global, r) in local_in_section(st.direction, dof) {
                            let e = &mut sums[line][global];
                            e[0] += r * ux * ds;
                            e[1] += r * uz * ds;
                            e[2] += r * (ux * dz - uz * dx) * ds;
                        }
                    }
                }
            }
        }
        let mut rows: [Vec<(usize, usize, f64)>; 3] = [Vec::new(), Vec::new(), Vec::new()];
        for (line, families) in sums.iter().enumerate() {
            for (dof, e) in families.iter().enumerate() {
                let pitch = e[2] / polar;
                rows[SWAY].push((line, dof, e[0] / length + pitch * (axis[1] - centre[1])));
                rows[HEAVE].push((line, dof, e[1] / length - pitch * (axis[0] - centre[0])));
                rows[PITCH].push((line, dof, pitch));
            }
        }
        for row in &mut rows {
            row.retain(|e| e.2 != 0.0);
        }
        SectionKinematics { axis: axis[0], height: axis[1], centroid: centre[0], rows }
    }

    /// `(p, h, alpha)` of a section whose coefficient family `dof` on nodal line `line` is
    /// `value(line, dof)`.
    pub fn motion(&self, value: impl Fn(usize, usize) -> f64) -> [f64; 3] {
        self.rows.clone().map(|row| row.iter().map(|&(line, dof, w)| w * value(line, dof)).sum())
    }

    /// Theodorsen's `a` of the reference axis: half-widths behind the centroid,
    /// `a = (x_r - x_c) / (B/2)`, with which [`crate::aero::shift_axis`] moves derivatives given
    /// about mid-width to this axis (`s_x = a/2`).
    pub fn axis_offset(&self, width: f64) -> f64 {
        (self.axis - self.centroid) / (0.5 * width)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Sums of a few dozen products of O(1) numbers: rounding only.
    const ROUNDING: f64 = 1e-13;

    /// `(u, w, theta)` at `x` of the field `u = u(x)`, `w = w(x)` with slope `dw(x)`.
    fn sample(lines: &[f64], u: impl Fn(f64) -> f64, w: impl Fn(f64) -> f64, dw: impl Fn(f64) -> f64) -> impl Fn(usize, usize) -> f64 {
        let lines = lines.to_vec();
        move |line, dof| {
            let x = lines[line];
            match dof {
                U => u(x),
                W => w(x),
                THETA => dw(x),
                _ => 0.0,
            }
        }
    }

    #[test]
    fn rigid_motion_is_reproduced_on_uneven_lines() {
        let lines = [0.0, 3.0, 11.0, 12.5, 20.0];
        for axis in [10.0, 3.0, 0.0] {
            let k = SectionKinematics::flat(&lines, axis);
            let (p, h, alpha) = (0.3, -1.7, 0.02);
            let got = k.motion(sample(&lines, |_| p, |x| h - alpha * (x - axis), |_| -alpha));
            for (g, want) in got.iter().zip([p, h, alpha]) {
                assert!((g - want).abs() < ROUNDING, "axis {axis}: {got:?}");
            }
        }
    }

    #[test]
    fn symmetric_curvature_gives_no_pitch_for_any_strip_count() {
        // w = c (x - B/2)^2: the anticlastic shape of a heave mode; mean c B^2/12.
        let width = 40.0;
        for strips in 1..=5 {
            let lines: Vec<f64> = (0..=strips).map(|i| width * i as f64 / strips as f64).collect();
            let k = SectionKinematics::flat(&lines, width / 2.0);
            let c = 1e-3;
            let [p, h, alpha] = k.motion(sample(&lines, |_| 0.0, |x| c * (x - 20.0).powi(2), |x| 2.0 * c * (x - 20.0)));
            assert_eq!(p, 0.0);
            assert!(alpha.abs() < ROUNDING * c * width, "{strips} strips: alpha {alpha}");
            assert!((h - c * width * width / 12.0).abs() < ROUNDING, "{strips} strips: h {h}");
        }
    }

    #[test]
    fn one_strip_weights_are_the_hermite_integrals() {
        // int_0^b of N3..N6: b/2, b^2/12, b/2, -b^2/12; of X N3..N6: b 3/20, b^2/30, b 7/20, -b^2/20.
        let b = 8.0;
        let k = SectionKinematics::flat(&[0.0, b], 0.0);
        let weight = |row: usize, line: usize, dof: usize| {
            k.rows[row].iter().find(|e| e.0 == line && e.1 == dof).map_or(0.0, |e| e.2)
        };
        let moment = |ix: f64, ixx: f64| ixx - 0.5 * b * ix; // int N (x - b/2) dx
        let inertia = b * b * b / 12.0;
        let expected_pitch = [
            (0, W, -moment(b / 2.0, b * b * 3.0 / 20.0) / inertia),
            (0, THETA, -moment(b * b / 12.0, b * b * b / 30.0) / inertia),
            (1, W, -moment(b / 2.0, b * b * 7.0 / 20.0) / inertia),
            (1, THETA, -moment(-b * b / 12.0, -b * b * b / 20.0) / inertia),
        ];
        for (line, dof, want) in expected_pitch {
            assert!((weight(PITCH, line, dof) - want).abs() < ROUNDING, "pitch {line} {dof}");
        }
        assert!((weight(SWAY, 0, U) - 0.5).abs() < ROUNDING && (weight(SWAY, 1, U) - 0.5).abs() < ROUNDING);
        // Axis at the leading edge: h = mean - alpha (0 - b/2).
        let h_theta = b / 12.0 + expected_pitch[1].2 * 0.5 * b;
        assert!((weight(HEAVE, 0, THETA) - h_theta).abs() < ROUNDING);
        assert_eq!(k.axis_offset(b), -1.0);
    }
}
