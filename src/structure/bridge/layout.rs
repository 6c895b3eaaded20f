//! The usual stay layouts, generated (`stay_layouts` in the model): for one tower and one or both
//! sides, `count` stays per leg with deck anchors at distances `first + k spacing` from the tower
//! (`k = 0 .. count - 1`, nearest first) and tower anchors
//!
//! - `fan`: all at the height `top`;
//! - `semi_fan`: `top - (count - 1 - k) tower_spacing`, the outermost stay at the top;
//! - `harp`: parallel stays, `z_deck + (top - z_deck) d_k / d_max`, the outermost at the top
//!   (`z_deck` the height of the leg's deck node).
//!
//! Each leg's stays go to its own deck node unless `nodes` names another per leg (a single plane
//! of stays on the deck's axis, for instance).
//!
//! Areas: one `area` for every stay, or each stay sized for its dead load: with `dead_load` the
//! weight per unit length of deck `w` [N/m] that this layout's stays of one leg carry (a plane's
//! share) and the working stress `sigma` (`stress`), stay `k` carrying `spacing` of deck at
//! angle `alpha_k` to the horizontal gets `A_k = w spacing / (sigma sin alpha_k)`, so that its
//! dead-load stress is `sigma`.

use serde::{Deserialize, Serialize};

use super::{Cable, DeckGeometry, Tower};
use crate::error::{Error, FieldError};
use crate::fields::{num, rule};
use crate::Result;

/// The geometry of a layout.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LayoutKind {
    /// Every stay from one point at the top.
    Fan,
    /// Tower anchors spread downward from the top at `tower_spacing`.
    SemiFan,
    /// Parallel stays.
    Harp,
}

impl crate::fields::Choice for LayoutKind {
    const ALL: &'static [LayoutKind] = &[LayoutKind::Fan, LayoutKind::SemiFan, LayoutKind::Harp];
}

/// Which side of the tower a layout covers.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    /// Towards y = 0.
    Start,
    /// Towards y = L.
    End,
    /// Both, mirrored about the tower.
    #[default]
    Both,
}

impl crate::fields::Choice for Side {
    const ALL: &'static [Side] = &[Side::Start, Side::End, Side::Both];
}

/// A generated set of stays (`stay_layouts[i]`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StayLayout {
    /// Index of the tower in `towers`.
    pub tower: usize,
    /// Fan, semi-fan or harp.
    pub layout: LayoutKind,
    /// Side of the tower (default both).
    #[serde(default)]
    pub side: Side,
    /// Stays per leg and side.
    pub count: usize,
    /// Distance along the deck from the tower to the nearest deck anchor d_0 [m]
    pub first: f64,
    /// Spacing of the deck anchors along the deck s [m]
    pub spacing: f64,
    /// Height of the highest tower anchor z_top [m]
    pub top: f64,
    /// Spacing of the tower anchors (semi-fan) [m]
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tower_spacing: Option<f64>,
    /// Legs (indices in the tower's `legs`) that carry stays; default all.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub legs: Option<Vec<usize>>,
    /// Deck node of each leg's stays (one per entry of `legs`); default each leg's own node.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub nodes: Option<Vec<usize>>,
    /// Area of each stay A [m^2]; absent: sized for `dead_load` at `stress`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub area: Option<f64>,
    /// Dead weight of deck per unit length carried by one leg's stays w [N/m], to size each stay
    /// for its dead load at `stress` (instead of `area`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dead_load: Option<f64>,
    /// Name of the material in `deck.materials`.
    pub material: String,
    /// Stress under dead load sigma [Pa], for Ernst's modulus; absent: no sag.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stress: Option<f64>,
}

/// Most stays a bridge may have (listed and generated together). The largest cable-stayed bridges
/// have a few hundred (Kap Shui Mun 176); 4e5 stays took 8 s to assemble on a 356-unknown deck,
/// 4e7 would fill the memory before any check. 1e4 keeps a run within a second.
pub const MAX_STAYS: usize = 10_000;

impl StayLayout {
    /// The stays of this layout on `towers` over `deck`, or every problem with its field under
    /// `path` (e.g. `stay_layouts[0]`).
    pub fn cables(&self, path: &str, towers: &[Tower], deck: &DeckGeometry) -> Result<Vec<Cable>> {
        let mut e = Vec::new();
        let p = |f: &str| format!("{path}.{f}");
        for (f, v) in [("first", self.first), ("spacing", self.spacing), ("top", self.top), ("count", self.count as f64)] {
            if let Some(r) = rule(&format!("stay_layouts.{f}"), v) {
                e.push(FieldError::new(p(f), num(v), r));
            }
        }
        match (self.area, self.dead_load) {
            (Some(_), Some(_)) => e.push(FieldError::new(p("dead_load"), num(self.dead_load.unwrap_or_default()), "give area or dead_load, not both")),
            (None, None) => e.push(FieldError::new(p("area"), "missing", "is required (or dead_load with stress, to size each stay)")),
            (None, Some(_)) if self.stress.is_none() => {
                e.push(FieldError::new(p("stress"), "missing", "sizing the stays for their dead load needs the working stress"))
            }
            _ => {}
        }
        for (f, v) in [("tower_spacing", self.tower_spacing), ("stress", self.stress), ("area", self.area), ("dead_load", self.dead_load)] {
            if let Some(r) = v.and_then(|v| rule(&format!("stay_layouts.{f}"), v)) {
                e.push(FieldError::new(p(f), num(v.unwrap_or_default()), r));
            }
        }
        let Some(tower) = towers.get(self.tower) else {
            e.push(FieldError::new(p("tower"), self.tower, format!("no such tower: there are {} (numbered from 0)", towers.len())));
            return Err(Error::Invalid(e));
        };
        let legs: Vec<usize> = self.legs.clone().unwrap_or_else(|| (0..tower.legs.len()).collect());
        for (j, &l) in legs.iter().enumerate() {
            if l >= tower.legs.len() {
                e.push(FieldError::new(format!("{path}.legs[{j}]"), l, format!("no such leg: tower {} has {}", self.tower, tower.legs.len())));
            }
        }
        if let Some(nodes) = &self.nodes {
            if nodes.len() != legs.len() {
                e.push(FieldError::new(p("nodes"), format!("{} values", nodes.len()), format!("must hold one node per leg ({})", legs.len())));
            }
            for (j, &n) in nodes.iter().enumerate() {
                if n >= deck.nodes.len() {
                    e.push(FieldError::new(
                        format!("{path}.nodes[{j}]"),
                        n,
                        format!("no such section node: the deck has nodes 0 to {}", deck.nodes.len().saturating_sub(1)),
                    ));
                }
            }
        }
        if self.layout == LayoutKind::SemiFan && self.tower_spacing.is_none() {
            e.push(FieldError::new(p("tower_spacing"), "missing", "a semi-fan needs the spacing of its anchors on the tower"));
        }
        let sides: &[f64] = match self.side {
            Side::Start => &[-1.0],
            Side::End => &[1.0],
            Side::Both => &[-1.0, 1.0],
        };
        let total = self.count.saturating_mul(legs.len()).saturating_mul(sides.len());
        if total > MAX_STAYS {
            e.push(FieldError::new(
                p("count"),
                self.count,
                format!("makes {total} stays ({} legs x {} sides x count): at most {MAX_STAYS} stays in a bridge", legs.len(), sides.len()),
            ));
        }
        if !e.is_empty() {
            return Err(Error::Invalid(e));
        }
        let reach = self.first + (self.count - 1) as f64 * self.spacing;
        for &s in sides {
            let y = tower.at + s * reach;
            if !(0.0..=deck.length).contains(&y) {
                e.push(FieldError::new(
                    p("spacing"),
                    num(self.spacing),
                    format!(
                        "puts the outermost deck anchor at y = {} m, beyond the deck (0 to {} m): first + (count - 1) spacing = {} m",
                        num(y),
                        num(deck.length),
                        num(reach)
                    ),
                ));
            }
        }
        if self.top > tower.top {
            e.push(FieldError::new(p("top"), num(self.top), format!("anchors stays above the top of tower {} ({} m)", self.tower, num(tower.top))));
        }
        let lowest = match self.layout {
            LayoutKind::SemiFan => self.top - (self.count - 1) as f64 * self.tower_spacing.unwrap_or(0.0),
            LayoutKind::Fan | LayoutKind::Harp => self.top,
        };
        if lowest <= tower.base {
            e.push(FieldError::new(p("tower_spacing"), num(self.tower_spacing.unwrap_or(0.0)), format!("puts the lowest tower anchor at z = {} m, at or below the base of tower {} ({} m)", num(lowest), self.tower, num(tower.base))));
        }
        if !e.is_empty() {
            return Err(Error::Invalid(e));
        }
        let mut out = Vec::new();
        for (j, &leg) in legs.iter().enumerate() {
            // A leg on no node of the deck is the tower's error (towers[i].legs); no stays on it.
            if tower.legs[leg] >= deck.nodes.len() {
                continue;
            }
            let node = self.nodes.as_ref().map_or(tower.legs[leg], |n| n[j]);
            let deck_z = deck.nodes.get(tower.legs[leg]).map_or(0.0, |n| n[1]);
            for &s in sides {
                for k in 0..self.count {
                    let d = self.first + k as f64 * self.spacing;
                    let height = match self.layout {
                        LayoutKind::Fan => self.top,
                        LayoutKind::SemiFan => self.top - (self.count - 1 - k) as f64 * self.tower_spacing.unwrap_or(0.0),
                        LayoutKind::Harp => deck_z + (self.top - deck_z) * d / reach,
                    };
                    let at = tower.at + s * d;
                    let area = match (self.area, self.dead_load, self.stress) {
                        (Some(a), _, _) => a,
                        (None, Some(w), Some(sigma)) => {
                            let [x_leg, x_node] = [tower.legs[leg], node].map(|n| deck.nodes.get(n).map_or(0.0, |p| p[0]));
                            let deck_z = deck.nodes.get(node).map_or(0.0, |p| p[1]);
                            let chord = ((x_node - x_leg).powi(2) + d * d + (height - deck_z).powi(2)).sqrt();
                            w * self.spacing / (sigma * (height - deck_z).abs() / chord)
                        }
                        _ => 0.0, // reported above
                    };
                    out.push(Cable {
                        tower: self.tower,
                        leg,
                        height,
                        at,
                        node,
                        area,
                        material: self.material.clone(),
                        stress: self.stress,
                    });
                }
            }
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::structure::bridge::Translation;

    /// Round-off of a few sums of O(100) m.
    const TOL: f64 = 1e-9;

    fn tower() -> Tower {
        Tower {
            name: "west".into(),
            at: 160.0,
            legs: vec![0, 4],
            base: -50.0,
            top: 100.0,
            area: 20.0,
            inertia_along: 100.0,
            inertia_across: 200.0,
            material: "concrete".into(),
            sections: 8,
            connection: vec![Translation::U, Translation::W],
            cross_beams: vec![],
            segments: vec![],
        }
    }

    fn layout(kind: LayoutKind) -> StayLayout {
        StayLayout {
            tower: 0,
            layout: kind,
            side: Side::Both,
            count: 4,
            first: 20.0,
            spacing: 10.0,
            top: 95.0,
            tower_spacing: Some(3.0),
            legs: None,
            nodes: None,
            area: Some(0.01),
            dead_load: None,
            material: "strand".into(),
            stress: None,
        }
    }

    fn deck() -> DeckGeometry {
        DeckGeometry { length: 750.0, nodes: (0..5).map(|i| [i as f64 * 8.0, 0.0]).collect(), axial_stiffness: 1e12, mass_per_length: 4e4 }
    }

    #[test]
    fn fan_semi_fan_and_harp_heights() {
        let towers = [tower()];
        let fan = layout(LayoutKind::Fan).cables("stay_layouts[0]", &towers, &deck()).unwrap();
        // 2 legs x 2 sides x 4 stays.
        assert_eq!(fan.len(), 16);
        assert!(fan.iter().all(|c| c.height == 95.0));
        assert_eq!(fan.iter().map(|c| c.at).filter(|&y| y < 160.0).count(), 8);
        assert!(fan.iter().any(|c| (c.at - 110.0).abs() < TOL) && fan.iter().any(|c| (c.at - 210.0).abs() < TOL));
        let semi = layout(LayoutKind::SemiFan).cables("stay_layouts[0]", &towers, &deck()).unwrap();
        let heights: Vec<f64> = semi.iter().take(4).map(|c| c.height).collect();
        assert_eq!(heights, vec![86.0, 89.0, 92.0, 95.0]);
        let harp = layout(LayoutKind::Harp).cables("stay_layouts[0]", &towers, &deck()).unwrap();
        // Parallel: height / distance the same for every stay, 95 / 50.
        for c in &harp {
            assert!((c.height / (c.at - 160.0).abs() - 95.0 / 50.0).abs() < TOL);
        }
        assert!(harp.iter().all(|c| c.node == 0 || c.node == 4));
    }

    #[test]
    fn stays_sized_for_their_dead_load() {
        let towers = [tower()];
        let mut l = layout(LayoutKind::Fan);
        l.area = None;
        l.dead_load = Some(3.0e5);
        l.stress = Some(5.0e8);
        let stays = l.cables("stay_layouts[0]", &towers, &deck()).unwrap();
        // The nearest stay: from (0, 160, 95) to the deck at (0, 140, 0), sin = 95 / sqrt(95^2 + 20^2);
        // it carries 10 m of 300 kN/m, 3 MN vertical, 3 MN / sin at 500 MPa.
        let sin = 95.0 / (95.0f64 * 95.0 + 20.0 * 20.0).sqrt();
        let expected = 3.0e5 * 10.0 / (5.0e8 * sin);
        let nearest = stays.iter().find(|c| c.leg == 0 && (c.at - 140.0).abs() < TOL).unwrap();
        assert!((nearest.area / expected - 1.0).abs() < 1e-12, "{} against {expected}", nearest.area);
        l.stress = None;
        assert!(l.cables("stay_layouts[0]", &towers, &deck()).is_err());
    }

    #[test]
    fn layouts_off_the_deck_or_the_tower_are_named() {
        let towers = [tower()];
        let mut l = layout(LayoutKind::SemiFan);
        l.spacing = 60.0;
        l.top = 120.0;
        l.tower_spacing = Some(60.0);
        let Err(Error::Invalid(list)) = l.cables("stay_layouts[2]", &towers, &deck()) else { panic!("accepted") };
        let fields: Vec<&str> = list.iter().map(|e| e.field.as_str()).collect();
        assert!(fields.contains(&"stay_layouts[2].spacing"), "{list:?}");
        assert!(fields.contains(&"stay_layouts[2].top"), "{list:?}");
        assert!(fields.contains(&"stay_layouts[2].tower_spacing"), "{list:?}");
    }
}
