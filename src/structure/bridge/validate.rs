//! Checks of the towers and stays against the deck they stand on, every problem at once, each
//! named by its JSON path (`towers[1].legs[0] = 7: no such section node ...`). The range rule of
//! each number comes from the one table of fields ([`crate::fields`]); the rules here are those
//! that need the deck: positions on it, nodes of its section, heights on the towers.

use super::{Cable, DeckGeometry, Elastic, Tower};
use crate::error::{Error, FieldError};
use crate::fields::num;
use crate::structure::assembly::MAX_UNKNOWNS;
use crate::Result;

/// A stay shorter than this fraction of its anchors' coordinates (and the deck's length) has zero
/// length: the chord is round-off of those coordinates, its direction meaningless.
const ZERO_LENGTH: f64 = 1e-9;

/// Least height of a bearing above its leg's clamped base, as a fraction of a leg section: the
/// tie's weight there falls as (height / section)^2, and dividing by it (the bearing's exact
/// elimination) made the stiffness singular to round-off at 1e-7 of a section (profile Cholesky
/// failed); 1e-3 is far from that and far below any real pier (a 1 cm stub of a 10 m section).
pub const BEARING_CLEARANCE: f64 = 1e-3;

/// Largest ratio of a member's E A (and E I over the deck's E A L^2) and rho A to the deck's.
/// Real bridges stay within 1e-4 to 1e2 (stays to tower legs); a stay 1e12 times the deck's
/// E A stalled the modal iteration and 1e20 broke the profile Cholesky (round-off swamps the
/// deck's stiffness); 1e8 refuses those well before, and passes any real member.
pub const MEMBER_RATIO: f64 = 1e8;

/// Check `towers` and `cables` on `deck`; `material` resolves material names.
pub fn check(
    deck: &DeckGeometry,
    towers: &[Tower],
    cables: &[Cable],
    material: &dyn Fn(&str) -> Option<Elastic>,
) -> Result<()> {
    let mut e = Vec::new();
    let nodes = deck.nodes.len();
    let length = deck.length;
    let number = |e: &mut Vec<FieldError>, template: &str, path: String, v: f64| e.extend(crate::fields::check_at(template, path, v));
    let on_deck = format!("must lie on the deck, from 0 to {} m", num(length));
    let (ea, ra) = (deck.axial_stiffness, deck.mass_per_length);
    let scaled = ea.is_finite() && ea > 0.0 && ra.is_finite() && ra > 0.0 && length.is_finite() && length > 0.0;
    // A member's E A, E I and rho A against the deck's ([`MEMBER_RATIO`]); `path` names the
    // member's own number, `what` says how the product is formed.
    let scale = |e: &mut Vec<FieldError>, path: String, value: f64, product: f64, reference: f64, what: &str, unit: &str| {
        if scaled && !(product.is_finite() && product <= MEMBER_RATIO * reference) {
            e.push(FieldError::new(
                path,
                num(value),
                format!(
                    "{what} = {product:.3e} {unit} is more than {MEMBER_RATIO:e} times the deck's ({reference:.3e} {unit}): \
                     beyond what the analysis resolves (check the units: SI, m2, m4, Pa, kg/m3)"
                ),
            ));
        }
    };
    // The section of a leg or of one of its segments (`template` the field table's name, `q` the
    // path of a field): each value's range, a column's slenderness over `height`, and its E A,
    // E I and rho A against the deck's with material `m`.
    let leg_section = |e: &mut Vec<FieldError>, template: &str, q: &dyn Fn(&str) -> String, values: [(&str, Option<f64>); 3], height: Option<f64>, m: Option<Elastic>| {
        for (f, v) in values {
            let Some(v) = v else { continue };
            number(e, &format!("{template}.{f}"), q(f), v);
            // A leg is a column: its section smaller than its height squared (a square leg as
            // wide as it is tall has A = H^2, I = H^4 / 12); beyond that, and long before
            // E A overflows, it is no column strip.
            if let Some(h) = height {
                let bound = if f == "area" { h * h } else { h.powi(4) };
                if v.is_finite() && v > bound {
                    e.push(FieldError::new(q(f), num(v), format!("must be at most {} for a leg {} m high: a column is slender", num(bound), num(h))));
                }
            }
            if let Some(m) = m {
                if f == "area" {
                    scale(e, q(f), v, m.young_modulus * v, ea, "E A", "N");
                    scale(e, q(f), v, m.density * v, ra, "rho A", "kg/m");
                } else {
                    let what = if f == "inertia_along" { "E I_along (against the deck's E A L^2)" } else { "E I_across (against the deck's E A L^2)" };
                    scale(e, q(f), v, m.young_modulus * v, ea * length * length, what, "N m2");
                }
            }
        }
    };
    let mut leg_unknowns = 0usize;
    for (i, t) in towers.iter().enumerate() {
        let p = |f: &str| format!("towers[{i}].{f}");
        for (f, v) in [("at", t.at), ("base", t.base), ("top", t.top), ("sections", t.sections as f64)] {
            number(&mut e, &format!("towers.{f}"), p(f), v);
        }
        if t.at.is_finite() && !(0.0..=length).contains(&t.at) {
            e.push(FieldError::new(p("at"), num(t.at), on_deck.clone()));
        }
        let height = (t.base.is_finite() && t.top.is_finite() && t.top > t.base).then_some(t.top - t.base);
        if t.base.is_finite() && t.top.is_finite() && t.top <= t.base {
            e.push(FieldError::new(p("top"), num(t.top), format!("must be above the base ({} m)", num(t.base))));
        }
        let m = material(&t.material);
        if m.is_none() {
            e.push(FieldError::new(p("material"), format!("\"{}\"", t.material), "no such material in deck.materials"));
        }
        let values = |area, along, across| [("area", area), ("inertia_along", along), ("inertia_across", across)];
        leg_section(&mut e, "towers", &p, values(Some(t.area), Some(t.inertia_along), Some(t.inertia_across)), height, m);
        if let Some(m) = m {
            let bending = ea * length * length;
            for (k, b) in t.cross_beams.iter().enumerate() {
                let q = |f: &str| format!("towers[{i}].cross_beams[{k}].{f}");
                scale(&mut e, q("area"), b.area, m.young_modulus * b.area, ea, "E A", "N");
                scale(&mut e, q("area"), b.area, m.density * b.area, ra, "rho A", "kg/m");
                scale(&mut e, q("inertia"), b.inertia, m.young_modulus * b.inertia, bending, "E I (against the deck's E A L^2)", "N m2");
            }
        }
        // Segments: tops rising from the base to below the top, each far enough from the last
        // boundary that its section is not round-off ([`crate::structure::splines::BREAK_SNAP`]).
        let snap = crate::structure::splines::BREAK_SNAP * height.unwrap_or(0.0) / t.sections.max(1) as f64;
        let mut below = (t.base, "the base");
        for (k, s) in t.segments.iter().enumerate() {
            let q = |f: &str| format!("towers[{i}].segments[{k}].{f}");
            number(&mut e, "towers.segments.to", q("to"), s.to);
            if s.area.is_none() && s.inertia_along.is_none() && s.inertia_across.is_none() {
                e.push(FieldError::new(
                    format!("towers[{i}].segments[{k}]"),
                    "{...}",
                    "sets no section: give its area, inertia_along or inertia_across (a field left out is the leg's own)",
                ));
            }
            leg_section(&mut e, "towers.segments", &q, values(s.area, s.inertia_along, s.inertia_across), height, m);
            if height.is_some() && s.to.is_finite() {
                if s.to <= below.0 + snap {
                    e.push(FieldError::new(q("to"), num(s.to), format!("must be above {} ({} m) by more than {} m", below.1, num(below.0), num(snap))));
                } else if s.to >= t.top - snap {
                    e.push(FieldError::new(q("to"), num(s.to), format!("must be below the tower's top ({} m) by more than {} m: above the last segment the leg has its own section", num(t.top), num(snap))));
                }
                if s.to > below.0 {
                    below = (s.to, "the segments below");
                }
            }
        }
        if t.legs.is_empty() {
            e.push(FieldError::new(p("legs"), "[]", "a tower needs at least one leg"));
        }
        for (j, &node) in t.legs.iter().enumerate() {
            let path = format!("towers[{i}].legs[{j}]");
            if node >= nodes {
                e.push(FieldError::new(path, node, format!("no such section node: the deck has nodes 0 to {}", nodes.saturating_sub(1))));
                continue;
            }
            if t.legs[..j].contains(&node) {
                e.push(FieldError::new(path, node, "names a node twice: two legs cannot share a node"));
                continue;
            }
            let same_place = towers[..i].iter().enumerate().find_map(|(k, other)| {
                let m = other.legs.iter().position(|&n| n == node)?;
                (other.at == t.at).then_some((k, m))
            });
            if let Some((k, m)) = same_place {
                e.push(FieldError::new(
                    path,
                    node,
                    format!("stands where towers[{k}].legs[{m}] stands (y = {} m, node {node}): two legs cannot share a place", num(t.at)),
                ));
                continue;
            }
            let z = deck.nodes[node][1];
            let clearance = BEARING_CLEARANCE * (t.top - t.base) / t.sections.max(1) as f64;
            if !t.connection.is_empty() && t.base < t.top && z > t.base && z <= t.top && z - t.base < clearance {
                e.push(FieldError::new(
                    path,
                    node,
                    format!(
                        "the leg meets its deck node (z = {} m) {} m above its clamped base ({} m): a bearing there holds the deck as a \
                         support does (give the leg a height below the deck of at least {} m, or restrain the deck by supports)",
                        num(z),
                        num(z - t.base),
                        num(t.base),
                        num(clearance)
                    ),
                ));
                continue;
            }
            if !t.connection.is_empty() && t.base < t.top && !(z > t.base && z <= t.top) {
                e.push(FieldError::new(
                    path,
                    node,
                    format!(
                        "the leg must reach its deck node (z = {} m) to bear it: base ({} m) below it, top ({} m) at or above it",
                        num(z),
                        num(t.base),
                        num(t.top)
                    ),
                ));
            }
        }
        for (k, b) in t.cross_beams.iter().enumerate() {
            let q = |f: &str| format!("towers[{i}].cross_beams[{k}].{f}");
            for (f, v) in [("height", b.height), ("area", b.area), ("inertia", b.inertia)] {
                number(&mut e, &format!("towers.cross_beams.{f}"), q(f), v);
            }
            if b.height.is_finite() && t.base < t.top && !(b.height > t.base && b.height <= t.top) {
                e.push(FieldError::new(q("height"), num(b.height), format!("must lie on the tower, above its base ({} m) and at most its top ({} m)", num(t.base), num(t.top))));
            }
            if t.legs.len() < 2 {
                e.push(FieldError::new(format!("towers[{i}].cross_beams[{k}]"), "{...}", "a cross-beam joins legs: the tower needs at least two"));
            }
        }
        // A break adds at most one section and a doubled segment top one spline.
        let splines = t.sections.saturating_add(4).saturating_add(t.segments.len().saturating_mul(2));
        leg_unknowns = leg_unknowns.saturating_add(t.legs.len().saturating_mul(splines.saturating_mul(3)));
    }
    if leg_unknowns > MAX_UNKNOWNS {
        e.push(FieldError::new("towers", format!("{leg_unknowns} leg unknowns"), format!("the legs (3 (sections + 4 + 2 segments) each) may hold at most {MAX_UNKNOWNS} unknowns")));
    }
    for (i, c) in cables.iter().enumerate() {
        let p = |f: &str| format!("cables[{i}].{f}");
        for (f, v) in [("height", c.height), ("at", c.at), ("area", c.area)] {
            number(&mut e, &format!("cables.{f}"), p(f), v);
        }
        if let Some(s) = c.stress {
            number(&mut e, "cables.stress", p("stress"), s);
        }
        if c.at.is_finite() && !(0.0..=length).contains(&c.at) {
            e.push(FieldError::new(p("at"), num(c.at), on_deck.clone()));
        }
        match material(&c.material) {
            None => e.push(FieldError::new(p("material"), format!("\"{}\"", c.material), "no such material in deck.materials")),
            Some(m) => {
                scale(&mut e, p("area"), c.area, m.young_modulus * c.area, ea, "E A", "N");
                scale(&mut e, p("area"), c.area, m.density * c.area, ra, "rho A", "kg/m");
            }
        }
        if c.node >= nodes {
            e.push(FieldError::new(p("node"), c.node, format!("no such section node: the deck has nodes 0 to {}", nodes.saturating_sub(1))));
        }
        let Some(t) = towers.get(c.tower) else {
            e.push(FieldError::new(p("tower"), c.tower, format!("no such tower: there are {} (numbered from 0)", towers.len())));
            continue;
        };
        let Some(&leg_node) = t.legs.get(c.leg) else {
            e.push(FieldError::new(p("leg"), c.leg, format!("no such leg: tower {} has {} (numbered from 0)", c.tower, t.legs.len())));
            continue;
        };
        if c.height.is_finite() && c.height > t.top {
            e.push(FieldError::new(p("height"), num(c.height), format!("anchors the stay above the top of tower {} ({} m)", c.tower, num(t.top))));
        } else if c.height.is_finite() && c.height <= t.base {
            e.push(FieldError::new(p("height"), num(c.height), format!("must be above the base of tower {} ({} m)", c.tower, num(t.base))));
        }
        if c.node < nodes && leg_node < nodes {
            let ([xa, _], [xb, zb]) = (deck.nodes[leg_node], deck.nodes[c.node]);
            let chord = ((xb - xa).powi(2) + (c.at - t.at).powi(2) + (zb - c.height).powi(2)).sqrt();
            let size = [xa, xb, zb, c.height].iter().fold(length.abs(), |m, v| m.max(v.abs()));
            if chord.is_finite() && chord <= ZERO_LENGTH * size {
                e.push(FieldError::new(format!("cables[{i}]"), format!("{} m", num(chord)), "the stay has zero length: its anchors on the tower and on the deck coincide"));
            }
        }
    }
    if e.is_empty() {
        Ok(())
    } else {
        Err(Error::Invalid(e))
    }
}
