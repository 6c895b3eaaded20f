//! A deck given by its beam properties (`deck.beam`, and `deck.segments[k].beam`): mass `m`
//! [kg/m], mass moment `I_m` [kg m^2/m] about the mass centre, second moments `I_v` (vertical
//! bending, about the horizontal axis) and `I_l` (lateral) [m^4] and Saint-Venant torsion
//! constant `J` [m^4], with a material's `E`, `nu` and `G = E / (2 (1 + nu))` (or its
//! `shear_modulus`). The tool builds the equivalent strip section itself: a single-cell box of
//! the deck's width `B`, depth `d`, flanges `t_t`, `t_b` and webs `t_w`.
//!
//! Nodes (the towers' `legs` and the supports' `nodes` name them): 0 `[0, 0]` and 1 `[B, 0]` the
//! top corners, 2 `[B, -d]` and 3 `[0, -d]` the bottom corners. Plates, one strip each: 0 (0-1)
//! the top flange, 1 (1-2) a web, 2 (2-3) the bottom flange, 3 (3-0) the other web. One strip
//! per wall keeps the warping `v` linear across each wall: plane sections in bending (no shear
//! lag, which more strips on a flange 35 m wide would add: a beam has none) and Bredt's linear
//! warping in torsion.
//!
//! The equations (thin walls on their centre lines, each plate's own `b t^3 / 12` kept, as
//! [`super::properties`] computes them):
//!
//! - **Flanges from the two inertias.** With `A_t = B t_t` at `z = 0`, `A_b = B t_b` at
//!   `z = -d`, webs `t_w d` at `x = 0, B`, centroid `z_c`:
//!   `I_l = (t_t + t_b) B^3 / 12 + 2 t_w d (B/2)^2 + 2 d t_w^3 / 12` and
//!   `I_v = A_t z_c^2 + A_b (d + z_c)^2 + B (t_t^3 + t_b^3) / 12 + 2 t_w (d^3/12 + d (d/2 + z_c)^2)`.
//!   The deck's own beam takes equal walls `t_t = t_b = t_w = t` and solves `t` and `d`
//!   (`I_v / I_l` grows with `d`: bisection). A segment keeps the deck's depth (the nodal lines
//!   run straight along the deck), takes `t_w = (t_t + t_b) / 2`, solves `t_t + t_b` from `I_l`
//!   and splits it, the thicker flange at the top, for `I_v` (equal flanges give the most).
//! - **Shear-stiff walls, one soft wall for the torsion.** Every wall has the material's `G`
//!   except the soft wall ([`SoftWall`]: the bottom flange by default, or both flanges), whose
//!   in-plane shear modulus `G_s = g G` makes Bredt's formula give `J`:
//!   `J = 4 A^2 / sum(s / (g_i t_i)) + sum g_i s t_i^3 / 3` with `A = B d` the enclosed area, `s`
//!   each wall's length and `g_i = 1` except the soft wall's `g` (solved by fixed point; `g` in
//!   (0, 1]: a soft wall lowers the closed box's `J`, none raises it). The webs carry the vertical
//!   shear at the full `G`, so the flanges act as one beam in vertical bending; with the bottom
//!   flange soft the top flange still carries the lateral shear. What stays tied: the lateral
//!   shear stiffness `G (B t_t + g B t_b)` follows from `J` ([`BuiltBeam::notes`]).
//! - **Warping and the shear centre, reported.** As `g` falls the box opens and warping carries
//!   its torsion: the first torsion frequency of a span `L` held against twist is
//!   `f_SV sqrt(1 + (pi/L)^2 E Gamma / (G J))` (Vlasov), so a `J` whose built box's `Gamma`
//!   ([`Walls::warping`]) makes that share exceed [`WARPING_SHARE`] (2 % on the frequency) is
//!   refused, naming the least `J`. A soft bottom flange also moves the shear centre up, off the
//!   mass centre (reported as [`BuiltBeam::shear_centre_offset`]), which couples lateral bending
//!   and torsion: not refused (on the 600 m test deck, torsion 1 is +3.3 % at J = 1 m4 from it).
//! - **The walls' Poisson ratio is 0** (`E` along, `G` given): a beam's `E I` and `G J` have no
//!   Poisson stiffening, while plates held in their plane by continuous diaphragms would stiffen
//!   by `1 / (1 - nu^2)`. The diaphragms default to `continuous` (the section keeps its shape,
//!   as a beam's does).
//! - **Mass and mass moment.** The walls carry the whole mass at one density `rho = m / A` (`A`
//!   the walls' area), so the mass centre is the centroid, and the mass moment `m I_p / A` (`I_p`
//!   their polar second moment about it); the rest, `I_m - m I_p / A`, is pure mass moment (line
//!   masses of no mass, a quarter at each corner). A smaller `I_m` is refused: the walls spread
//!   the mass as little as this box can.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::error::FieldError;
use crate::fields::{check_at, num, Choice};
use crate::structure::deck::{Deck, Diaphragms, NamedDiaphragms};
use crate::structure::section::{CrossSection, LineMass, Material, Plate};
use crate::structure::segments::PlateChange;

/// A deck's beam properties (`deck.beam`, `deck.segments[k].beam`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BeamDeck {
    /// Name of its material in `deck.materials` (E, nu, and G if given; its density is not used).
    pub material: String,
    /// Mass per unit length m [kg/m]
    pub mass: f64,
    /// Mass moment about the mass centre per unit length I_m [kg m^2/m]
    pub mass_moment: f64,
    /// Second moment for vertical bending (about the horizontal axis) I_v [m^4]
    pub inertia_vertical: f64,
    /// Second moment for lateral bending (about the vertical axis) I_l [m^4]
    pub inertia_lateral: f64,
    /// Saint-Venant torsion constant J [m^4]
    pub torsion_constant: f64,
    /// The wall whose in-plane shear is set by J (default the bottom flange).
    #[serde(default, skip_serializing_if = "is_default")]
    pub soft_wall: SoftWall,
}

fn is_default(s: &SoftWall) -> bool {
    *s == SoftWall::default()
}

/// Which wall of the built box carries the soft shear that gives J (`deck.beam.soft_wall`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SoftWall {
    /// The bottom flange only: the top flange keeps the lateral shear stiff.
    #[default]
    BottomFlange,
    /// Both flanges: they also soften the lateral shear (the first try).
    Flanges,
}

impl Choice for SoftWall {
    const ALL: &'static [SoftWall] = &[SoftWall::BottomFlange, SoftWall::Flanges];
}

/// Relative tolerance of the solves (bisection and fixed points).
const SOLVE_TOLERANCE: f64 = 1e-12;
/// Largest depth tried for the deck's own box, in widths: beyond it the inertias are refused.
const MAX_DEPTH_RATIO: f64 = 20.0;
/// Largest warping share `(pi / L)^2 E Gamma / (G J)` accepted: the first torsion mode of a
/// span `L` held against twist at both ends has `f = f_SV sqrt(1 + (pi/L)^2 E Gamma / (G J))`
/// (Vlasov; Kollbrunner & Basler, Ch. 5), and 0.0404 keeps it within 2 % of Saint-Venant's
/// `f_SV` (the accuracy issue 22 asks of a beam deck: `sqrt(1.0404) = 1.02`).
const WARPING_SHARE: f64 = 0.0404;

/// The walls of a built box [m]: width B, depth d, top and bottom flanges and the webs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Walls {
    /// Width B [m]
    pub width: f64,
    /// Depth d [m]
    pub depth: f64,
    /// Top flange thickness t_t [m]
    pub top: f64,
    /// Bottom flange thickness t_b [m]
    pub bottom: f64,
    /// Web thickness t_w [m]
    pub web: f64,
}

impl Walls {
    /// `(I_v, I_l, z_c)`: the second moments [m^4] and the centroid's height [m] (module doc).
    fn inertias(&self) -> (f64, f64, f64) {
        let Walls { width: b, depth: d, top: tt, bottom: tb, web: tw } = *self;
        let (at, ab, aw) = (b * tt, b * tb, tw * d);
        let zc = -(ab * d + 2.0 * aw * d / 2.0) / (at + ab + 2.0 * aw);
        let iv = at * zc * zc + ab * (d + zc).powi(2) + b * (tt.powi(3) + tb.powi(3)) / 12.0 + 2.0 * (tw * d.powi(3) / 12.0 + aw * (d / 2.0 + zc).powi(2));
        let il = (tt + tb) * b.powi(3) / 12.0 + 2.0 * aw * (b / 2.0).powi(2) + 2.0 * d * tw.powi(3) / 12.0;
        (iv, il, zc)
    }

    /// The walls' area A [m^2] and polar second moment about the centroid I_p [m^4] (no
    /// `t^3` terms: strips have no rotary inertia through their thickness).
    fn area_and_polar(&self) -> (f64, f64) {
        let Walls { width: b, depth: d, top: tt, bottom: tb, web: tw } = *self;
        let (_, _, zc) = self.inertias();
        let flange = |t: f64, z: f64| t * (b.powi(3) / 12.0 + b * (z - zc).powi(2));
        let web = 2.0 * tw * (d * (b / 2.0).powi(2) + d.powi(3) / 12.0 + d * (d / 2.0 + zc).powi(2));
        (b * (tt + tb) + 2.0 * tw * d, flange(tt, 0.0) + flange(tb, -d) + web)
    }

    /// Effective torsion constant [m^4] with the soft walls' shear ratio `g` (module doc).
    fn torsion(&self, soft: SoftWall, g: f64) -> f64 {
        let Walls { width: b, depth: d, top: tt, bottom: tb, web: tw } = *self;
        let gt = if soft == SoftWall::Flanges { g } else { 1.0 };
        let walls = [(b, tt, gt), (b, tb, g), (d, tw, 1.0), (d, tw, 1.0)];
        let flexibility: f64 = walls.iter().map(|(s, t, g)| s / (t * g)).sum();
        let open: f64 = walls.iter().map(|(s, t, g)| g * s * t.powi(3) / 3.0).sum();
        4.0 * (b * d).powi(2) / flexibility + open
    }
}

impl Walls {
    /// The built box's warping constant `Gamma` [m^6] and its shear centre's height `z_s` [m]
    /// with the soft walls' ratio `g`: Vlasov's closed-cell warping function, with each wall's
    /// own shear modulus (Bredt's shear flow `q = 2 A G theta' / sum(s / (g_i t_i))`, so that
    /// `d omega / ds = r - 2 A / (g_i t_i sum(s / (g_j t_j)))`, `r` the arm about the box's
    /// centre), linear along each wall as the strips carry it, made orthogonal to `1`, `x`, `z`
    /// over the walls' area (Vlasov, *Thin-walled elastic beams*, Ch. VIII; Kollbrunner & Basler,
    /// *Torsion in Structures*, Ch. 5): `Gamma = int omega_n^2 t ds`; the part of `omega` along
    /// `x` is the shear centre's offset from the centre, `z_s = -d/2 + int omega x dA / I_l'`.
    fn warping(&self, soft: SoftWall, g: f64) -> (f64, f64) {
        let Walls { width: b, depth: d, top: tt, bottom: tb, web: tw } = *self;
        let gt = if soft == SoftWall::Flanges { g } else { 1.0 };
        let corners = [[0.0, 0.0], [b, 0.0], [b, -d], [0.0, -d]];
        // Walls 0-1, 1-2, 2-3, 3-0: (length, thickness, shear ratio, arm about the centre).
        let walls = [(b, tt, gt, d / 2.0), (d, tw, 1.0, b / 2.0), (b, tb, g, d / 2.0), (d, tw, 1.0, b / 2.0)];
        let flexibility: f64 = walls.iter().map(|(s, t, g, _)| s / (g * t)).sum();
        let mut omega = [0.0; 4];
        for k in 0..3 {
            let (s, t, gi, r) = walls[k];
            omega[k + 1] = omega[k] + (r - 2.0 * b * d / (gi * t * flexibility)) * s;
        }
        // int f h t ds over the walls, f and h linear along each wall (endpoint values).
        let integral = |f: &dyn Fn(usize) -> f64, h: &dyn Fn(usize) -> f64| -> f64 {
            (0..4)
                .map(|k| {
                    let (s, t, _, _) = walls[k];
                    let (i, j) = (k, (k + 1) % 4);
                    s * t * (2.0 * f(i) * h(i) + f(i) * h(j) + f(j) * h(i) + 2.0 * f(j) * h(j)) / 6.0
                })
                .sum()
        };
        let one = |_: usize| 1.0;
        let area = integral(&one, &one);
        let (xc, zc) = (integral(&|i| corners[i][0], &one) / area, integral(&|i| corners[i][1], &one) / area);
        let x = |i: usize| corners[i][0] - xc;
        let z = |i: usize| corners[i][1] - zc;
        let w = |i: usize| omega[i];
        let mean = integral(&w, &one) / area;
        let (cx, cz) = (integral(&w, &x) / integral(&x, &x), integral(&w, &z) / integral(&z, &z));
        let normal = |i: usize| omega[i] - mean - cx * x(i) - cz * z(i);
        (integral(&normal, &normal), -d / 2.0 + cx)
    }
}

/// One built section beside the beam properties asked for (`section_view`, the page's drawing).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct BuiltBeam {
    /// Where it applies: `deck.beam` or `deck.segments[k].beam`.
    pub path: String,
    /// The properties asked for.
    pub requested: BeamDeck,
    /// The walls of the built box.
    pub walls: Walls,
    /// The soft wall's in-plane shear modulus G_s [Pa]
    pub soft_shear_modulus: f64,
    /// The material's shear modulus G [Pa]
    pub shear_modulus: f64,
    /// The walls' density rho [kg/m^3]
    pub density: f64,
    /// Built second moments I_v, I_l [m^4] and torsion constant J [m^4] (the module's equations)
    pub inertia_vertical: f64,
    /// Built I_l [m^4]
    pub inertia_lateral: f64,
    /// Built J [m^4]
    pub torsion_constant: f64,
    /// The built box's warping constant Gamma [m^6] (Vlasov's, with the soft wall's G)
    pub warping_constant: f64,
    /// Height of the built box's shear centre above the mass centre e [m] (zero when the
    /// flanges are alike; a soft bottom flange moves it up)
    pub shear_centre_offset: f64,
    /// Vertical shear stiffness of the webs G A_z = 2 G d t_w [N]
    pub vertical_shear_stiffness: f64,
    /// Lateral shear stiffness of the flanges G A_x = G B (g_t t_t + g_b t_b) [N]
    pub lateral_shear_stiffness: f64,
    /// What the beam properties do not fix and the box chose, or could not match.
    pub notes: Vec<String>,
}

/// The material's `(E, G)` [Pa].
fn moduli(m: &Material) -> (f64, f64) {
    (m.young_modulus, m.shear_modulus.unwrap_or(m.young_modulus / (2.0 * (1.0 + m.poisson_ratio))))
}

/// Bisection of an increasing `f` for `f(x) = target` on `[lo, hi]` (`None` when outside).
fn bisect(mut lo: f64, mut hi: f64, target: f64, f: &dyn Fn(f64) -> f64) -> Option<f64> {
    if !(f(lo) <= target && target <= f(hi)) {
        return None;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid) < target {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo <= SOLVE_TOLERANCE * hi.abs() {
            break;
        }
    }
    Some(0.5 * (lo + hi))
}

/// The deck's own box: equal walls `t` and depth `d` from `I_v` and `I_l`.
fn deck_walls(width: f64, iv: f64, il: f64) -> Option<Walls> {
    let walls = |d: f64| {
        // I_l is linear in t but for the webs' own d t^3/6: a fixed point from the thin value.
        let mut t = il / (width.powi(3) / 6.0 + d * width * width / 2.0);
        for _ in 0..50 {
            let next = il / (width.powi(3) / 6.0 + d * width * width / 2.0 + d * t * t / 6.0);
            if (next - t).abs() <= SOLVE_TOLERANCE * t {
                break;
            }
            t = next;
        }
        Walls { width, depth: d, top: t, bottom: t, web: t }
    };
    let d = bisect(1e-6 * width, MAX_DEPTH_RATIO * width, iv, &|d| walls(d).inertias().0)?;
    Some(walls(d))
}

/// The depth d [m] of the box the deck's own beam builds for `I_v`, `I_l` [m^4] on width `B` [m]
/// (the towers' and piers' heights meet its nodes), `None` when no box reaches them.
pub fn deck_depth(width: f64, inertia_vertical: f64, inertia_lateral: f64) -> Option<f64> {
    deck_walls(width, inertia_vertical, inertia_lateral).map(|w| w.depth)
}

/// A segment's box at the deck's depth: `(t_t, t_b, t_w)` from `I_l` and `I_v`, or the most
/// `I_v` this depth gives (`Err`).
fn segment_walls(width: f64, depth: f64, iv: f64, il: f64) -> Result<Walls, (f64, f64)> {
    let at = |sum: f64, split: f64| Walls { width, depth, top: sum / 2.0 + split, bottom: sum / 2.0 - split, web: sum / 2.0 };
    // I_l(sum) is increasing (and independent of the split): bisection from zero.
    let sum = bisect(0.0, il / (width.powi(3) / 12.0), il, &|s| at(s, 0.0).inertias().1).ok_or((f64::NAN, f64::NAN))?;
    let most = at(sum, 0.0).inertias().0;
    let least = at(sum, sum / 2.0 * (1.0 - 1e-9)).inertias().0;
    // I_v falls as the split grows: bisection on its negative.
    match bisect(0.0, sum / 2.0 * (1.0 - 1e-9), -iv, &|s| -at(sum, s).inertias().0) {
        Some(split) => Ok(at(sum, split)),
        None => Err((least, most)),
    }
}

/// The soft walls' ratio `g = G_s / G` in (0, 1] that gives `J`, or the range `(J(0+), J(1))`.
fn soft_ratio(walls: &Walls, soft: SoftWall, j: f64) -> Result<f64, (f64, f64)> {
    let most = walls.torsion(soft, 1.0);
    let least = walls.torsion(soft, 1e-9);
    bisect(1e-9, 1.0, j, &|g| walls.torsion(soft, g)).ok_or((least, most))
}

/// Build one box for `beam` at `path` (the deck's when `depth` is `None`, a segment's at the
/// deck's depth otherwise): its walls, materials, line masses and report, or the properties
/// that no box of this kind reaches.
fn build_one(path: &str, beam: &BeamDeck, width: f64, span: f64, depth: Option<f64>, materials: &BTreeMap<String, Material>) -> Result<Built, Vec<FieldError>> {
    let mut errors = Vec::new();
    for (name, v) in [
        ("mass", beam.mass),
        ("mass_moment", beam.mass_moment),
        ("inertia_vertical", beam.inertia_vertical),
        ("inertia_lateral", beam.inertia_lateral),
        ("torsion_constant", beam.torsion_constant),
    ] {
        errors.extend(check_at(&format!("deck.beam.{name}"), format!("{path}.{name}"), v));
    }
    let material = materials.get(&beam.material);
    if material.is_none() {
        let names: Vec<&str> = materials.keys().map(|s| s.as_str()).collect();
        errors.push(FieldError::new(format!("{path}.material"), format!("\"{}\"", beam.material), format!("no such material in deck.materials ({})", names.join(", "))));
    }
    if !errors.is_empty() {
        return Err(errors);
    }
    let (e, g) = moduli(material.expect("checked above"));
    let (iv, il) = (beam.inertia_vertical, beam.inertia_lateral);
    let walls = match depth {
        None => match deck_walls(width, iv, il) {
            Some(w) => w,
            None => {
                return Err(vec![FieldError::new(
                    format!("{path}.inertia_vertical"),
                    num(iv),
                    format!("with inertia_lateral {} m4 needs a box deeper than {MAX_DEPTH_RATIO} widths ({} m): no thin-walled box of width {} m reaches it", num(il), num(MAX_DEPTH_RATIO * width), num(width)),
                )])
            }
        },
        Some(d) => match segment_walls(width, d, iv, il) {
            Ok(w) => w,
            Err((least, most)) => {
                return Err(vec![FieldError::new(
                    format!("{path}.inertia_vertical"),
                    num(iv),
                    format!(
                        "must lie in {least:.4e} to {most:.4e} m4 with inertia_lateral {} m4: a segment keeps the deck's depth {} m (the nodal lines run straight along the deck), and two flanges of that depth give at most the equal flanges' I_v",
                        num(il),
                        num(d)
                    ),
                )])
            }
        },
    };
    for (name, t, wall) in [("top flange", walls.top, width / 2.0), ("bottom flange", walls.bottom, width / 2.0), ("web", walls.web, walls.depth)] {
        if !(t > 0.0 && t < wall) {
            errors.push(FieldError::new(
                format!("{path}.inertia_lateral"),
                num(il),
                format!("gives a {name} {t:.4e} m thick on a wall {wall:.4e} m wide: not a thin-walled box (the deck's width is too small for these inertias)"),
            ));
        }
    }
    if !errors.is_empty() {
        return Err(errors);
    }
    let soft = beam.soft_wall;
    let ratio = match soft_ratio(&walls, soft, beam.torsion_constant) {
        Ok(r) => r,
        Err((least, most)) => {
            return Err(vec![FieldError::new(
                format!("{path}.torsion_constant"),
                num(beam.torsion_constant),
                format!(
                    "must lie in {least:.4e} to {most:.4e} m4: the box that carries the two inertias (depth {:.4} m, flanges {:.4} and {:.4} m) is closed with every wall at the material's G at most, and a soft {} lowers J towards its open walls' b t^3/3, never raises it",
                    walls.depth,
                    walls.top,
                    walls.bottom,
                    if soft == SoftWall::Flanges { "pair of flanges" } else { "bottom flange" }
                ),
            )])
        }
    };
    // A soft wall near G_s = 0 opens the box: its torsion is then carried by warping, not by
    // the G J asked for.
    let (gamma, shear_centre) = walls.warping(soft, ratio);
    let share = (std::f64::consts::PI / span).powi(2) * e * gamma / (g * beam.torsion_constant);
    if !(share <= WARPING_SHARE) {
        return Err(vec![FieldError::new(
            format!("{path}.torsion_constant"),
            num(beam.torsion_constant),
            format!(
                "must be at least {:.4e} m4 on this span ({} m): the soft wall's G_s is then {:.3e} of G, the box is nearly open and its warping constant {gamma:.4e} m6 carries (pi/L)^2 E Gamma / (G J) = {share:.3e} of the torsion (more than {WARPING_SHARE}, 2 % on the first torsion frequency): no single-cell box of these inertias gives Saint-Venant torsion at this J",
                (std::f64::consts::PI / span).powi(2) * e * gamma / (g * WARPING_SHARE),
                num(span),
                ratio
            ),
        )]);
    }
    let (area, polar) = walls.area_and_polar();
    let (m, im) = (beam.mass, beam.mass_moment);
    let least = m * polar / area;
    if im < least {
        return Err(vec![FieldError::new(
            format!("{path}.mass_moment"),
            num(im),
            format!(
                "must be at least m I_p / A = {least:.4e} kg m2/m: the built box (depth {:.4} m) carries its mass on its walls, radius of gyration {:.4} m about the mass centre, and adds only pure mass moment",
                walls.depth,
                (polar / area).sqrt()
            ),
        )]);
    }
    let (density, extra_moment) = (m / area, im - least);
    let name = |what: &str| format!("{path}: {what}");
    let wall_material = Material { young_modulus: e, poisson_ratio: 0.0, density, young_modulus_across: None, shear_modulus: Some(g) };
    let soft_material = Material { shear_modulus: Some(ratio * g), ..wall_material.clone() };
    let mut mats = BTreeMap::new();
    mats.insert(name("walls"), wall_material);
    mats.insert(name("soft wall"), soft_material);
    let top_material = if soft == SoftWall::Flanges { name("soft wall") } else { name("walls") };
    let plates = vec![(walls.top, top_material), (walls.web, name("walls")), (walls.bottom, name("soft wall")), (walls.web, name("walls"))];
    let line_masses = (0..4).map(|node| LineMass { node, mass: 0.0, mass_moment: extra_moment / 4.0 }).collect();
    let (built_iv, built_il, _) = walls.inertias();
    let gt = if soft == SoftWall::Flanges { ratio } else { 1.0 };
    let lateral = g * width * (gt * walls.top + ratio * walls.bottom);
    let notes = vec![
        format!("depth d = {:.4} m chosen by the box: the beam properties do not fix it", walls.depth),
        format!(
            "lateral shear stiffness G A_x = {lateral:.4e} N is tied to J through the soft {} (G_s = {:.4e} Pa, {:.4} of G): a single-cell box cannot set it apart",
            if soft == SoftWall::Flanges { "flanges" } else { "bottom flange" },
            ratio * g,
            ratio
        ),
        format!("warping constant not requested: the built box's Gamma = {gamma:.4e} m6, (pi/L)^2 E Gamma / (G J) = {share:.3e} on the span"),
        format!("shear centre {:.4} m above the mass centre (not requested: a beam's properties carry no offset; it couples lateral bending and torsion)", shear_centre - walls.inertias().2),
        format!(
            "the section properties' torsion_constant is geometric (every wall at one G): {:.4e} m4 for this box; with the soft wall's G it is J",
            walls.torsion(soft, 1.0)
        ),
    ];
    let report = BuiltBeam {
        path: path.to_string(),
        requested: beam.clone(),
        walls,
        soft_shear_modulus: ratio * g,
        shear_modulus: g,
        density,
        inertia_vertical: built_iv,
        inertia_lateral: built_il,
        torsion_constant: walls.torsion(soft, ratio),
        warping_constant: gamma,
        shear_centre_offset: shear_centre - walls.inertias().2,
        vertical_shear_stiffness: 2.0 * g * walls.depth * walls.web,
        lateral_shear_stiffness: lateral,
        notes,
    };
    Ok(Built { plates, materials: mats, line_masses, report })
}

/// One built box: each plate's `(thickness, material)`, the new materials, line masses, report.
struct Built {
    plates: Vec<(f64, String)>,
    materials: BTreeMap<String, Material>,
    line_masses: Vec<LineMass>,
    report: BuiltBeam,
}

/// The deck with its beam properties built into a `cross_section` (every segment's `beam` into
/// its plates, materials and line masses), the reports in [`Deck::built_beams`]; or every
/// property that no box reaches. A deck without `beam` comes back as it is.
pub fn build_deck(deck: &Deck) -> Result<Deck, Vec<FieldError>> {
    let Some(beam) = &deck.beam else { return Ok(deck.clone()) };
    let width = deck.width;
    if let Some(e) = check_at("deck.width", "deck.width", width) {
        return Err(vec![e]);
    }
    let mut errors = Vec::new();
    let main = match build_one("deck.beam", beam, width, deck.span, None, &deck.materials) {
        Ok(b) => Some(b),
        Err(list) => {
            errors.extend(list);
            None
        }
    };
    let mut out = deck.clone();
    let mut reports = Vec::new();
    if let Some(main) = &main {
        let d = main.report.walls.depth;
        let nodes = vec![[0.0, 0.0], [width, 0.0], [width, -d], [0.0, -d]];
        let ends = [(0, 1), (1, 2), (2, 3), (3, 0)];
        let plates = ends.iter().zip(&main.plates).map(|(&(from, to), (t, m))| Plate { from, to, thickness: *t, material: m.clone(), strips: 1 }).collect();
        out.cross_section = Some(CrossSection { nodes, plates, line_masses: main.line_masses.clone() });
        out.materials.extend(main.materials.clone());
        reports.push(main.report.clone());
        if out.diaphragms.is_none() {
            out.diaphragms = Some(Diaphragms::Named(NamedDiaphragms::Continuous));
        }
    }
    for (k, s) in deck.segments.iter().enumerate() {
        let Some(sb) = &s.beam else { continue };
        let path = format!("{}[{k}].beam", crate::structure::segments::PATH);
        if !s.plates.is_empty() || s.line_masses.is_some() {
            errors.push(FieldError::new(path, "{...}", "builds the segment's plates and line masses: give beam, or plates and line_masses, not both"));
            continue;
        }
        let materials: BTreeMap<String, Material> = deck.materials.iter().chain(&s.materials).map(|(a, b)| (a.clone(), b.clone())).collect();
        let Some(main) = &main else {
            // Without the deck's box there is no depth to build the segment at; its own
            // numbers are still checked.
            if let Err(list) = build_one(&path, sb, width, deck.span, Some(1.0), &materials) {
                errors.extend(list.into_iter().filter(|e| !e.field.ends_with("inertia_vertical") && !e.field.ends_with("torsion_constant") && !e.field.ends_with("mass_moment")));
            }
            continue;
        };
        match build_one(&path, sb, width, deck.span, Some(main.report.walls.depth), &materials) {
            Ok(b) => {
                let seg = &mut out.segments[k];
                seg.materials.extend(b.materials);
                seg.plates = b.plates.into_iter().enumerate().map(|(plate, (t, m))| PlateChange { plate, thickness: Some(t), material: Some(m) }).collect();
                seg.line_masses = Some(b.line_masses);
                reports.push(b.report);
            }
            Err(list) => errors.extend(list),
        }
    }
    if !errors.is_empty() {
        return Err(errors);
    }
    out.built_beams = reports;
    Ok(out)
}

/// The rule of segments' beams against the deck: a segment's `beam` needs a deck given by its
/// beam properties.
pub fn check_segments(deck: &Deck) -> Vec<FieldError> {
    let given = deck.segments.iter().enumerate().filter(|(_, s)| s.beam.is_some() && deck.beam.is_none());
    given.map(|(k, _)| FieldError::new(format!("deck.segments[{k}].beam"), "{...}", "belongs to a deck given by its beam properties (deck.beam)")).collect()
}
