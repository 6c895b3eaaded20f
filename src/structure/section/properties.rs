//! Section properties from the strips, so that users can check their input against their
//! drawings. Thin-walled: each strip is a line of thickness `t` (as the strip model sees it:
//! Kirchhoff strips have no rotary inertia through their thickness), except that the second
//! moments add each plate's own `b t^3/12` and the torsion constant the walls' `b t^3/3`.
//!
//! - Area `A = sum b t`, centroid, second moments `I = int (z - z_c)^2 t ds` (vertical bending,
//!   about the horizontal axis), `int (x - x_c)^2 t ds` (lateral) and the product.
//! - Mass `m = sum rho b t + sum m_line`, mass centre, mass moment about it
//!   `I_m = sum rho t int r^2 ds + sum (m_line r^2 + J_line)`.
//! - Torsion (thin-walled beam theory, e.g. Vlasov; Kollbrunner & Basler, *Torsion in
//!   Structures*): with `r` the signed distance from a pole to each wall's line and `omega` the
//!   warping function (linear along each wall), `J = sum b t^3/3 + min_omega int t (r + omega')^2 ds`.
//!   The minimum is zero for an open section (`omega` is the sectorial coordinate) and gives
//!   Bredt's `4 A^2 / sum(b/t)` for one closed cell (`t (r + omega') = q` constant), the
//!   Bredt-Batho shear flows for several.
//! - The shear centre is the pole whose warping function is orthogonal to `x` and `z`
//!   (`int omega x t ds = int omega z t ds = 0`); the warping constant `I_w = int omega^2 t ds`
//!   there, with `int omega t ds = 0`. `omega` is affine in the pole, so three poles give it.
//!
//! Walls all on one line (a flat plate written as a cross-section) leave the shear centre
//! undetermined along that line in thin-walled theory (the system for its two coordinates is
//! singular): the walls' lines carry no shear across the line, the plates' own bending does
//! (`b t^3/12` each, at one curvature), so the shear centre is taken at the `b t^3`-weighted mean
//! of the plates' mid-points, on the line (mid-width for one thickness); the run says so in a
//! warning. Otherwise a singular system, and a warping system that cannot be factored (walls
//! that do not form one connected section, which the geometry's checks already refuse), are
//! errors, not a zero shift or a zero warping function.
//!
//! Area, centroid, second moments and torsion are geometric (not weighted by the materials'
//! moduli); the masses use each plate's density.

use nalgebra::{DMatrix, DVector};
use serde::Serialize;

use super::geometry::Layout;
use crate::{Error, Result};

/// Distance from the line through the two farthest nodal lines, relative to their distance,
/// within which every nodal line counts as on that line ([`walls_on_one_line`]): the relative
/// determinant of the shear-centre system is about this ratio squared, `SINGULAR_SHEAR_CENTRE`.
const COLLINEAR: f64 = 1e-6;

/// Whether every nodal line of `layout` lies on one line (within [`COLLINEAR`]): a flat plate
/// written as a cross-section. Thin-walled theory then leaves the shear centre undetermined along
/// that line, and [`properties`] takes the centre of the plates' own bending stiffness.
pub fn walls_on_one_line(layout: &Layout) -> bool {
    let lines = &layout.lines;
    let mut far = (0.0, 0, 0);
    for (i, p) in lines.iter().enumerate() {
        for (j, q) in lines.iter().enumerate().skip(i + 1) {
            let d = (q[0] - p[0]).hypot(q[1] - p[1]);
            if d > far.0 {
                far = (d, i, j);
            }
        }
    }
    let (length, a, b) = far;
    let (p, q) = (lines[a], lines[b]);
    lines.iter().all(|r| ((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])).abs() <= COLLINEAR * length * length)
}

/// Relative size `|det A| / max|A_ij|^2` of the shear-centre system below which it is singular:
/// `det A / max|A_ij|^2` is about the ratio of the section's principal second moments (of its
/// walls' lines), exactly 0 for walls on one horizontal line and ~1e-16 from rounding when that
/// line is inclined; 1e-12 still solves a box 1e-6 as deep as wide.
const SINGULAR_SHEAR_CENTRE: f64 = 1e-12;

/// Properties of a cross-section per unit length.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SectionProperties {
    /// Area of the plates A [m^2]
    pub area: f64,
    /// Mass per unit length, plates and line masses, m [kg/m]
    pub mass: f64,
    /// Mass moment about the mass centre per unit length I_m [kg m^2/m]
    pub mass_moment: f64,
    /// Mass centre [x, z] [m]
    pub mass_centre: [f64; 2],
    /// Centroid of the area [x, z] [m]
    pub centroid: [f64; 2],
    /// Shear centre (centre of twist) [x, z] [m]
    pub shear_centre: [f64; 2],
    /// Second moment about the horizontal centroidal axis (vertical bending) I_v [m^4]
    pub second_moment_vertical: f64,
    /// Second moment about the vertical centroidal axis (lateral bending) I_l [m^4]
    pub second_moment_lateral: f64,
    /// Product moment int (x - x_c)(z - z_c) dA [m^4]
    pub product_moment: f64,
    /// Saint-Venant torsion constant J [m^4]
    pub torsion_constant: f64,
    /// Warping constant about the shear centre I_w [m^6]
    pub warping_constant: f64,
}

/// `int f g t ds` over a straight wall of length `b` with `f`, `g` linear between their end values.
fn linear_product(b: f64, t: f64, f: [f64; 2], g: [f64; 2]) -> f64 {
    t * b * (2.0 * f[0] * g[0] + f[0] * g[1] + f[1] * g[0] + 2.0 * f[1] * g[1]) / 6.0
}

/// The properties of `layout`; an error when its shear centre or warping function cannot be
/// computed (module docs).
pub fn properties(layout: &Layout) -> Result<SectionProperties> {
    let lines = &layout.lines;
    let strips = &layout.strips;
    let ends = |k: usize| (lines[strips[k].from], lines[strips[k].to]);
    let area: f64 = strips.iter().map(|s| s.width * s.thickness).sum();
    let mut centroid = [0.0; 2];
    for (k, s) in strips.iter().enumerate() {
        let (p, q) = ends(k);
        for c in 0..2 {
            centroid[c] += s.width * s.thickness * 0.5 * (p[c] + q[c]) / area;
        }
    }
    // Second moments: thin lines plus each plate's own b t^3/12 about its axis.
    let (mut iv, mut il, mut ixz) = (0.0, 0.0, 0.0);
    for (k, s) in strips.iter().enumerate() {
        let (p, q) = ends(k);
        let dx = [p[0] - centroid[0], q[0] - centroid[0]];
        let dz = [p[1] - centroid[1], q[1] - centroid[1]];
        let own = s.width * s.thickness.powi(3) / 12.0;
        let [c, sn] = s.direction;
        iv += linear_product(s.width, s.thickness, dz, dz) + own * c * c;
        il += linear_product(s.width, s.thickness, dx, dx) + own * sn * sn;
        ixz += linear_product(s.width, s.thickness, dx, dz) - own * c * sn;
    }
    // Masses.
    let mut mass = 0.0;
    let mut first = [0.0; 2];
    for (k, s) in strips.iter().enumerate() {
        let (p, q) = ends(k);
        let m = s.mass_per_area() * s.width;
        mass += m;
        for c in 0..2 {
            first[c] += m * 0.5 * (p[c] + q[c]);
        }
    }
    for lm in &layout.line_masses {
        mass += lm.mass;
        for c in 0..2 {
            first[c] += lm.mass * lines[lm.node][c];
        }
    }
    let mass_centre = if mass > 0.0 { [first[0] / mass, first[1] / mass] } else { centroid };
    let mut mass_moment = 0.0;
    for (k, s) in strips.iter().enumerate() {
        let (p, q) = ends(k);
        for c in 0..2 {
            let d = [p[c] - mass_centre[c], q[c] - mass_centre[c]];
            mass_moment += s.density * linear_product(s.width, s.thickness, d, d);
        }
    }
    for lm in &layout.line_masses {
        let p = lines[lm.node];
        mass_moment += lm.mass * ((p[0] - mass_centre[0]).powi(2) + (p[1] - mass_centre[1]).powi(2)) + lm.mass_moment;
    }
    // Torsion: the warping function for poles at the centroid and one metre along x and z.
    let open: f64 = strips.iter().map(|s| s.width * s.thickness.powi(3) / 3.0).sum();
    let at = |pole: [f64; 2]| warping(layout, pole);
    let (omega0, closed) = at(centroid)?;
    let (omega_x, _) = at([centroid[0] + 1.0, centroid[1]])?;
    let (omega_z, _) = at([centroid[0], centroid[1] + 1.0])?;
    let product = |omega: &DVector<f64>, c: usize| -> f64 {
        (0..strips.len())
            .map(|k| {
                let (p, q) = ends(k);
                let s = &strips[k];
                linear_product(s.width, s.thickness, [omega[s.from], omega[s.to]], [p[c] - centroid[c], q[c] - centroid[c]])
            })
            .sum()
    };
    let (dx, dz) = (&omega_x - &omega0, &omega_z - &omega0);
    let a = nalgebra::Matrix2::new(product(&dx, 0), product(&dz, 0), product(&dx, 1), product(&dz, 1));
    let rhs = nalgebra::Vector2::new(-product(&omega0, 0), -product(&omega0, 1));
    let size = a.amax();
    let singular = !(a.determinant().abs() > SINGULAR_SHEAR_CENTRE * size * size);
    let shift = match a.lu().solve(&rhs) {
        Some(shift) if !singular && shift.iter().all(|v| v.is_finite()) => shift,
        _ if walls_on_one_line(layout) => {
            // The walls' lines carry no shear across their line; the plates' own bending (b t^3/12
            // each, at one curvature) does, so its resultant is at the b t^3-weighted mean of
            // the plates' mid-points, on the line.
            let (mut weight, mut moment) = (0.0, [0.0; 2]);
            for (k, s) in strips.iter().enumerate() {
                let (p, q) = ends(k);
                let w = s.width * s.thickness.powi(3);
                weight += w;
                for c in 0..2 {
                    moment[c] += w * 0.5 * (p[c] + q[c]);
                }
            }
            nalgebra::Vector2::new(moment[0] / weight - centroid[0], moment[1] / weight - centroid[1])
        }
        _ => {
            return Err(Error::numerical(
                "section properties",
                format!(
                    "the shear centre's system is singular (determinant {:e} of entries up to {:e} m^4) although the walls \
                     are not on one line",
                    a.determinant(),
                    size
                ),
            ))
        }
    };
    let shear_centre = [centroid[0] + shift[0], centroid[1] + shift[1]];
    let mut omega = omega0 + dx * shift[0] + dz * shift[1];
    let mean: f64 = strips.iter().map(|s| linear_product(s.width, s.thickness, [omega[s.from], omega[s.to]], [1.0, 1.0])).sum::<f64>() / area;
    omega.add_scalar_mut(-mean);
    let warping_constant =
        strips.iter().map(|s| linear_product(s.width, s.thickness, [omega[s.from], omega[s.to]], [omega[s.from], omega[s.to]])).sum();
    Ok(SectionProperties {
        area,
        mass,
        mass_moment,
        mass_centre,
        centroid,
        shear_centre,
        second_moment_vertical: iv,
        second_moment_lateral: il,
        product_moment: ixz,
        torsion_constant: open + closed,
        warping_constant,
    })
}

/// The warping function at the nodal lines for `pole` (zero at line 0) and the closed-cell part of
/// the torsion constant `min int t (r + omega')^2 ds`: each strip's `r` is constant (the signed
/// distance of its line from the pole) and `omega'` is `(omega_j - omega_i)/b`, so the minimum is a
/// weighted least-squares problem on the graph of the walls.
fn warping(layout: &Layout, pole: [f64; 2]) -> Result<(DVector<f64>, f64)> {
    let n = layout.lines.len();
    let mut k = DMatrix::<f64>::zeros(n, n);
    let mut f = DVector::<f64>::zeros(n);
    let mut r = Vec::with_capacity(layout.strips.len());
    for s in &layout.strips {
        let p = layout.lines[s.from];
        let [c, sn] = s.direction;
        // r = (P_i - pole) x direction: the moment arm of a shear flow along the wall.
        let arm = (p[0] - pole[0]) * sn - (p[1] - pole[1]) * c;
        r.push(arm);
        // t b (arm + (w_j - w_i)/b)^2 = (t/b) (w_j - w_i)^2 + 2 t arm (w_j - w_i) + t b arm^2.
        let g = s.thickness / s.width;
        let (i, j) = (s.from, s.to);
        k[(i, i)] += g;
        k[(j, j)] += g;
        k[(i, j)] -= g;
        k[(j, i)] -= g;
        f[j] -= s.thickness * arm;
        f[i] += s.thickness * arm;
    }
    // Fix omega_0 = 0 (the graph is connected, so the rest is determined).
    k[(0, 0)] += 1.0;
    for j in 1..n {
        k[(0, j)] = 0.0;
        k[(j, 0)] = 0.0;
    }
    f[0] = 0.0;
    let omega = k.cholesky().map(|c| c.solve(&f)).filter(|o| o.iter().all(|v| v.is_finite())).ok_or_else(|| {
        Error::numerical(
            "section properties",
            format!("the warping function's system ({n} nodal lines) is not positive definite: the walls do not form one connected section"),
        )
    })?;
    let closed = layout
        .strips
        .iter()
        .zip(&r)
        .map(|(s, &arm)| {
            let shear = arm + (omega[s.to] - omega[s.from]) / s.width;
            s.thickness * s.width * shear * shear
        })
        .sum();
    Ok((omega, closed))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::structure::strip::Elasticity;

    /// A flat plate's layout is walls on one line: the shear centre at mid-width (one thickness),
    /// on the line, warping constant 0 (a straight wall does not warp about a pole on it).
    #[test]
    fn a_flat_plate_has_its_shear_centre_at_mid_width() {
        let layout = Layout::plate(&[0.0, 5.0, 10.0, 15.0, 20.0], Elasticity::isotropic(2.1e11, 0.3, 0.02), 0.02, 7850.0);
        assert!(walls_on_one_line(&layout));
        let p = properties(&layout).unwrap();
        assert!((p.shear_centre[0] - 10.0).abs() < 1e-12 && p.shear_centre[1] == 0.0, "{:?}", p.shear_centre);
        assert!(p.warping_constant.abs() < 1e-12, "{}", p.warping_constant);
    }
}
