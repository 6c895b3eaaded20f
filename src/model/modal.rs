//! A modal model: the natural modes of any bridge, from its FE program, as input.
//!
//! ```json
//! {"modal": {"width": 31.0, "positions": [0.0, 812.0, 1624.0], "integration": "trapezoidal",
//!   "modes": [{"name": "V1", "frequency_hz": 0.1, "generalized_mass": 1.8e7, "damping_ratio": 0.003,
//!              "lateral": [0, 0, 0], "vertical": [0, 1, 0], "torsion": [0, 0, 0]}]}}
//! ```
//!
//! `positions` are the deck nodes along the span y [m], strictly increasing. Per mode, at each
//! node, `lateral` p [m] (downwind), `vertical` h [m] (up) and `torsion` alpha [rad] (nose-up: the
//! windward edge rises), in the mode's own normalisation, with `generalized_mass`
//! `M_i = phi_i^T M phi_i` [kg] in that normalisation (a component left out is zero). The shapes
//! are those of the axis the derivatives refer to (the deck's mid-width). Where the width changes,
//! `segments` give stretches from node to node with their own width ([`WidthSegment`]). The analysis
//! ([`crate::analysis::modal_model`]) scales each mode by `1/sqrt(M_i)`.
//!
//! FE programs write their own global axes. [`AxisMapping`] says which FE axis runs along the
//! deck, which is up and towards which the wind blows, and [`import_csv`] turns a node table in
//! those axes into (p, h, alpha).

use serde::{Deserialize, Serialize};

use crate::error::{Error, FieldError};
use crate::fields::{self, num, Choice};

/// JSON path of the modal model.
pub const MODAL_PATH: &str = "modal";

/// Rule for the integrals of the self-excited forces along the deck between the nodes.
///
/// Both are second order in the node spacing in general. On smooth shapes that vanish at the
/// ends (simply supported spans) the trapezoidal rule is superconvergent (Euler-Maclaurin: the
/// `h^2` term is the jump of `(f g)'` over the ends, zero there), so it is the default: on the
/// seed plate's modes at 41 nodes it is within 5e-8 of the strip deck's critical speed, the
/// consistent rule within 5e-4 (`tests/modal_model.rs`, `docs/modal-model.md`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Integration {
    /// Shapes linear between nodes, the products integrated exactly (element-wise consistent, as
    /// a linear FE element implies): on an element of length `l`,
    /// `int phi psi = l/3 (phi_a psi_a + phi_b psi_b) + l/6 (phi_a psi_b + phi_b psi_a)`.
    Consistent,
    /// The trapezoidal rule on the nodal products: `int phi psi = sum_i w_i phi_i psi_i`,
    /// `w_i` half the length of the elements beside node i (what FlutterBridge_FD and the Python
    /// tools use).
    #[default]
    Trapezoidal,
}

fn default_elastic_axis() -> f64 {
    fields::default_of("modal.elastic_axis")
}

impl Choice for Integration {
    const ALL: &'static [Integration] = &[Integration::Trapezoidal, Integration::Consistent];
}

/// One natural mode of a modal model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModalMode {
    /// Name of the mode (e.g. `V1`, `T1`); `analysis.modes` may list modes by it.
    #[serde(default)]
    pub name: String,
    /// Natural frequency f [Hz]
    pub frequency_hz: f64,
    /// Generalised mass M = phi^T M phi in the mode's own normalisation [kg]
    pub generalized_mass: f64,
    /// Damping ratio zeta [-]; absent: the model's `damping_ratio`
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping_ratio: Option<f64>,
    /// Lateral displacement p (downwind) at each node [m]; absent: zero
    #[serde(default)]
    pub lateral: Vec<f64>,
    /// Vertical displacement h (up) at each node [m]; absent: zero
    #[serde(default)]
    pub vertical: Vec<f64>,
    /// Rotation alpha (nose-up) at each node [rad]; absent: zero
    #[serde(default)]
    pub torsion: Vec<f64>,
}

impl ModalMode {
    /// `(p, h, alpha)` at node `i` (zero for a component left out).
    pub fn at(&self, i: usize) -> [f64; 3] {
        let get = |v: &Vec<f64>| v.get(i).copied().unwrap_or(0.0);
        [get(&self.lateral), get(&self.vertical), get(&self.torsion)]
    }

    /// The mode's name, or `mode N` (N from 1) when it has none.
    pub fn label(&self, number: usize) -> String {
        if self.name.is_empty() {
            format!("mode {number}")
        } else {
            self.name.clone()
        }
    }
}

/// Natural modes of a deck given at nodes along the span.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModalModel {
    /// Deck width B [m] (the reference of K = B omega / U and of the derivatives)
    pub width: f64,
    /// Axis of the modes' heave and rotation, Theodorsen's a: half-widths behind mid-width [-]
    /// (the derivatives are about mid-width and are moved there)
    #[serde(default = "default_elastic_axis")]
    pub elastic_axis: f64,
    /// Node positions along the span y [m], strictly increasing
    pub positions: Vec<f64>,
    /// The natural modes.
    pub modes: Vec<ModalMode>,
    /// Integration rule along the deck (default `trapezoidal`).
    #[serde(default)]
    pub integration: Integration,
    /// Stretches of the deck with their own width (absent: `width` all along).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub segments: Vec<WidthSegment>,
    /// The FE axes the shapes were imported from (kept so the page can import again alike).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axes: Option<AxisMapping>,
}

/// A stretch of the deck, from node to node, whose width differs from the model's `width`: its
/// elements carry the self-excited forces of their own width `B_s`, with the derivatives at their
/// own reduced frequency `K_s = B_s omega / U`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WidthSegment {
    /// Start of the stretch along the span y [m]: a node position
    pub from: f64,
    /// End of the stretch along the span y [m]: a later node position
    pub to: f64,
    /// Deck width B_s over the stretch [m]
    pub width: f64,
}

/// How far [m], relative to the deck's length, a segment end may lie from the node it names:
/// positions pass through decimal text and FE exports, so ends equal to 1e-9 of the length are
/// the same node, while any two distinct nodes of a real model lie much further apart.
pub const NODE_MATCH: f64 = 1e-9;

impl ModalModel {
    /// Width of each element between consecutive nodes [m]: a segment's where one covers it,
    /// else `width`.
    pub fn element_widths(&self) -> Vec<f64> {
        let ends = |s: &WidthSegment| (self.node_at(s.from), self.node_at(s.to));
        let mut widths = vec![self.width; self.positions.len().saturating_sub(1)];
        for s in &self.segments {
            if let (Some(a), Some(b)) = ends(s) {
                for w in widths.iter_mut().take(b).skip(a) {
                    *w = s.width;
                }
            }
        }
        widths
    }

    /// The node at position `y` ([`NODE_MATCH`]), if there is one.
    fn node_at(&self, y: f64) -> Option<usize> {
        let length = match (self.positions.first(), self.positions.last()) {
            (Some(a), Some(b)) => (b - a).abs(),
            _ => 0.0,
        };
        self.positions.iter().position(|p| (p - y).abs() <= NODE_MATCH * length)
    }
}

/// Every problem of a modal model, with its JSON path (also run on typed models: NaN, unequal
/// lengths and unordered nodes cannot come from the walker alone).
pub fn check(m: &ModalModel) -> Vec<FieldError> {
    let mut e = Vec::new();
    let p = MODAL_PATH;
    let rule = |e: &mut Vec<FieldError>, field: &str, path: String, v: f64| e.extend(fields::check_at(field, path, v));
    rule(&mut e, "modal.width", format!("{p}.width"), m.width);
    rule(&mut e, "modal.elastic_axis", format!("{p}.elastic_axis"), m.elastic_axis);
    let n = m.positions.len();
    if n < 2 {
        e.push(FieldError::new(format!("{p}.positions"), format!("{n} nodes"), "must list at least 2 nodes along the deck"));
    }
    for (i, y) in m.positions.iter().enumerate() {
        if !y.is_finite() {
            e.push(FieldError::new(format!("{p}.positions[{i}]"), num(*y), "must be a finite number"));
        } else if i > 0 && m.positions[i - 1].is_finite() && *y <= m.positions[i - 1] {
            e.push(FieldError::new(
                format!("{p}.positions[{i}]"),
                num(*y),
                format!("must be greater than the node before ({}): positions increase along the deck", num(m.positions[i - 1])),
            ));
        }
    }
    check_segments(m, &mut e);
    if m.modes.is_empty() {
        e.push(FieldError::new(format!("{p}.modes"), "[]", "must list at least one mode"));
    }
    for (j, mode) in m.modes.iter().enumerate() {
        let mp = format!("{p}.modes[{j}]");
        rule(&mut e, "modal.modes.frequency_hz", format!("{mp}.frequency_hz"), mode.frequency_hz);
        rule(&mut e, "modal.modes.generalized_mass", format!("{mp}.generalized_mass"), mode.generalized_mass);
        if let Some(z) = mode.damping_ratio {
            rule(&mut e, "modal.modes.damping_ratio", format!("{mp}.damping_ratio"), z);
        }
        e.extend(crate::model::validate::resolved_frequency(&format!("{mp}.frequency_hz"), mode.frequency_hz));
        let mut given = 0;
        for (name, v) in [("lateral", &mode.lateral), ("vertical", &mode.vertical), ("torsion", &mode.torsion)] {
            if v.is_empty() {
                continue;
            }
            given += 1;
            if v.len() != n {
                e.push(FieldError::new(
                    format!("{mp}.{name}"),
                    format!("{} values", v.len()),
                    format!("must have one value per node: {n}, as modal.positions"),
                ));
            }
            for (i, x) in v.iter().enumerate() {
                if !x.is_finite() {
                    e.push(FieldError::new(format!("{mp}.{name}[{i}]"), num(*x), "must be a finite number"));
                }
            }
        }
        let all_zero = [&mode.lateral, &mode.vertical, &mode.torsion].iter().all(|v| v.iter().all(|x| *x == 0.0));
        if given == 0 || all_zero {
            e.push(FieldError::new(mp.clone(), mode.label(j + 1), "has no motion: give lateral, vertical or torsion values at the nodes"));
        }
        if !mode.name.is_empty() && m.modes[..j].iter().any(|o| o.name == mode.name) {
            e.push(FieldError::new(format!("{mp}.name"), format!("\"{}\"", mode.name), "is the name of an earlier mode: names must be unique"));
        }
    }
    e
}

/// `modal.segments`: widths by their rule, ends on nodes, each after the one before.
fn check_segments(m: &ModalModel, e: &mut Vec<FieldError>) {
    let mut previous_end: Option<usize> = None;
    for (i, s) in m.segments.iter().enumerate() {
        let sp = format!("{MODAL_PATH}.segments[{i}]");
        e.extend(fields::check_at("modal.segments.width", format!("{sp}.width"), s.width));
        let mut end = |name: &str, y: f64| {
            let node = m.node_at(y);
            if !y.is_finite() {
                e.push(FieldError::new(format!("{sp}.{name}"), num(y), "must be a finite number"));
            } else if node.is_none() {
                e.push(FieldError::new(format!("{sp}.{name}"), num(y), "must be a node position (modal.positions): segments run from node to node"));
            }
            node
        };
        let (from, to) = (end("from", s.from), end("to", s.to));
        if let (Some(a), Some(b)) = (from, to) {
            if b <= a {
                e.push(FieldError::new(format!("{sp}.to"), num(s.to), format!("must be greater than from ({})", num(s.from))));
            } else if let Some(before) = previous_end.filter(|&z| a < z) {
                e.push(FieldError::new(
                    format!("{sp}.from"),
                    num(s.from),
                    format!("must not lie before the end of the segment before ({}): segments follow each other along the deck", num(m.positions[before])),
                ));
            }
            previous_end = Some(b.max(previous_end.unwrap_or(0)));
        }
    }
}

/// A signed global axis of an FE program.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Axis {
    /// +X
    #[serde(rename = "+x")]
    PlusX,
    /// -X
    #[serde(rename = "-x")]
    MinusX,
    /// +Y
    #[serde(rename = "+y")]
    PlusY,
    /// -Y
    #[serde(rename = "-y")]
    MinusY,
    /// +Z
    #[serde(rename = "+z")]
    PlusZ,
    /// -Z
    #[serde(rename = "-z")]
    MinusZ,
}

impl Axis {
    /// Unit vector in the FE axes.
    pub fn vector(self) -> [f64; 3] {
        match self {
            Axis::PlusX => [1.0, 0.0, 0.0],
            Axis::MinusX => [-1.0, 0.0, 0.0],
            Axis::PlusY => [0.0, 1.0, 0.0],
            Axis::MinusY => [0.0, -1.0, 0.0],
            Axis::PlusZ => [0.0, 0.0, 1.0],
            Axis::MinusZ => [0.0, 0.0, -1.0],
        }
    }
}

impl Choice for Axis {
    const ALL: &'static [Axis] = &[Axis::PlusX, Axis::MinusX, Axis::PlusY, Axis::MinusY, Axis::PlusZ, Axis::MinusZ];
}

/// Sense of the FE program's rotations.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RotationSense {
    /// Right-hand rule about each axis (SAP2000, Sofistik, Abaqus, OpenSees).
    #[default]
    RightHand,
    /// Left-hand rule.
    LeftHand,
}

impl Choice for RotationSense {
    const ALL: &'static [RotationSense] = &[RotationSense::RightHand, RotationSense::LeftHand];
}

/// From an FE program's global axes to (p, h, alpha).
///
/// `up` is the FE axis pointing up and `wind_towards` the one the wind blows along; `along` (the
/// deck's axis, whose FE coordinate the node table's first column holds) must be the third axis,
/// either sign. With `e_p` (downwind), `e_h` (up) and `e_s = e_h x e_p` the frame
/// (downwind, span, up) is right-handed, and a nose-up pitch (windward edge up) is a right-hand
/// rotation about `e_s` (a point at `x e_p` moves by `alpha e_s x x e_p = -alpha x e_h`: the
/// windward side, `x < 0`, rises). So for a node's translation `u` and rotation vector `r`:
/// `p = u . e_p`, `h = u . e_h`, `alpha = s r . e_s` (`s = -1` for left-hand rotations).
///
/// Flipping the wind side (`wind_towards` to its opposite) flips `e_p` and `e_s`: `p` and `alpha`
/// change sign, `h` does not.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxisMapping {
    /// The FE axis along the deck (its coordinate is the node position).
    pub along: Axis,
    /// The FE axis pointing up.
    pub up: Axis,
    /// The FE axis the wind blows towards.
    pub wind_towards: Axis,
    /// Sense of the FE rotations (default right-hand).
    #[serde(default)]
    pub rotation: RotationSense,
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

impl AxisMapping {
    /// Problems with the three axes (they must be different FE axes), at `path`.
    pub fn check(&self, path: &str) -> Vec<FieldError> {
        let (a, u, w) = (self.along.vector(), self.up.vector(), self.wind_towards.vector());
        let mut e = Vec::new();
        if dot(a, u) != 0.0 {
            e.push(FieldError::new(format!("{path}.up"), format!("\"{}\"", self.up.name()), "must be another FE axis than along"));
        }
        if dot(a, w) != 0.0 || dot(u, w) != 0.0 {
            e.push(FieldError::new(format!("{path}.wind_towards"), format!("\"{}\"", self.wind_towards.name()), "must be the FE axis that is neither along nor up"));
        }
        e
    }

    /// `(p, h, alpha)` of a node with FE translation `u` [m] and rotation `r` [rad] (struct docs).
    pub fn to_deck(&self, u: [f64; 3], r: [f64; 3]) -> [f64; 3] {
        let ep = self.wind_towards.vector();
        let eh = self.up.vector();
        let es = cross(eh, ep);
        let s = match self.rotation {
            RotationSense::RightHand => 1.0,
            RotationSense::LeftHand => -1.0,
        };
        [dot(u, ep), dot(u, eh), s * dot(r, es)]
    }
}

/// Component names of a node-table column (`ux` .. `rz`), as index: 0..2 translations, 3..5 rotations.
fn component(name: &str) -> Option<usize> {
    ["ux", "uy", "uz", "rx", "ry", "rz"].iter().position(|c| c.eq_ignore_ascii_case(name.trim()))
}

/// Frequency, generalised mass (and optional damping ratio) of one mode, for [`import_csv`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModeProperties {
    /// Name as in the node table's header.
    pub name: String,
    /// Natural frequency f [Hz]
    pub frequency_hz: f64,
    /// Generalised mass in the table's normalisation [kg]
    pub generalized_mass: f64,
    /// Damping ratio zeta [-]; absent: the model's
    #[serde(default)]
    pub damping_ratio: Option<f64>,
}

/// A modal model from an FE node table in CSV and its modes' properties.
///
/// The table: a header, then one line per node. The first column is the node's coordinate along
/// the deck (FE axis `axes.along`) [m]; every other column is named `MODE:COMPONENT` with a
/// component `ux`, `uy`, `uz` (translations [m]) or `rx`, `ry`, `rz` (rotations [rad]) in the FE
/// axes, e.g. `x,V1:uz,V1:uy,V1:rx,T1:uz,T1:uy,T1:rx`. Components not given are zero. An optional
/// column `width` [m] gives the deck width from its node to the next ([`WIDTH_COLUMN`]): where it
/// differs from `width`, the elements form `segments` of their own width. Cells split as
/// derivative tables do (commas, semicolons, tabs or spaces), except that a header with a
/// semicolon (or, without one, a tab) splits every line there only and reads decimal commas
/// (`0,25` is 0.25: a European export). Nodes are sorted along the deck (`axes.along` pointing
/// backwards is taken as given: positions are the coordinate as written), and the
/// [`ImportReport`] says which lines moved. Errors name the line and column
/// (`modal.csv line 4, column 3`).
pub fn import_csv(csv: &str, properties: &[ModeProperties], axes: AxisMapping, width: f64) -> Result<Imported, Error> {
    let mut e = axes.check("modal.axes");
    let cells_of = Separator::of(csv);
    let mut lines = csv.lines().enumerate().filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let Some((_, header)) = lines.next() else {
        return Err(Error::field("modal.csv", "empty", "needs a header and one line per node"));
    };
    let header = cells_of.split(header);
    let mut columns: Vec<(usize, usize)> = Vec::new(); // (mode index, component)
    let mut names: Vec<String> = Vec::new();
    let mut width_column: Option<usize> = None;
    for (c, cell) in header.iter().enumerate().skip(1) {
        if cell.trim().eq_ignore_ascii_case(WIDTH_COLUMN) && width_column.is_none() {
            width_column = Some(c);
            columns.push((usize::MAX, 0));
            continue;
        }
        let parsed = cell.rsplit_once(':').and_then(|(m, comp)| component(comp).map(|k| (m.trim().to_string(), k)));
        match parsed {
            Some((m, k)) => {
                let j = names.iter().position(|n| *n == m).unwrap_or_else(|| {
                    names.push(m.clone());
                    names.len() - 1
                });
                columns.push((j, k));
            }
            None => e.push(FieldError::new(
                format!("modal.csv line 1, column {}", c + 1),
                format!("\"{cell}\""),
                "must name a mode and a component, MODE:ux .. MODE:rz",
            )),
        }
    }
    let mut rows: Vec<(f64, Vec<[f64; 6]>)> = Vec::new();
    let mut row_widths: Vec<f64> = Vec::new();
    let mut line_numbers: Vec<usize> = Vec::new();
    // Lines whose cell count is not the header's (line number, cells).
    let mut miscounted: Vec<(usize, usize)> = Vec::new();
    let mut counted = 0usize;
    for (l, line) in lines {
        let cells = cells_of.split(line);
        counted += 1;
        if cells.len() != header.len() {
            miscounted.push((l + 1, cells.len()));
            continue;
        }
        let mut values = vec![[0.0; 6]; names.len()];
        let mut y = f64::NAN;
        let mut row_width = f64::NAN;
        for (c, cell) in cells.iter().enumerate() {
            let v = match cells_of.number(cell) {
                Ok(v) => v,
                Err(why) => {
                    e.push(FieldError::new(format!("modal.csv line {}, column {}", l + 1, c + 1), format!("\"{cell}\""), why));
                    continue;
                }
            };
            if c == 0 {
                y = v;
            } else if Some(c) == width_column {
                row_width = v;
            } else if let Some(&(j, k)) = columns.get(c - 1) {
                values[j][k] = v;
            }
        }
        rows.push((y, values));
        row_widths.push(row_width);
        line_numbers.push(l + 1);
    }
    // Most lines split otherwise than the header: the separators differ; one message says so
    // (not one per line).
    match miscounted.first() {
        Some(&(line, cells)) if 2 * miscounted.len() > counted => e.push(FieldError::new(
            "modal.csv",
            format!("{} of {counted} lines", miscounted.len()),
            format!(
                "split otherwise than the header: the header (line 1) has {} cells, split at {}; line {line} has {cells}: use one separator throughout",
                header.len(),
                cells_of.name()
            ),
        )),
        _ => e.extend(miscounted.iter().map(|&(line, cells)| {
            FieldError::new(format!("modal.csv line {line}"), format!("{cells} cells"), format!("must have {} cells, as the header", header.len()))
        })),
    }
    let mut modes = Vec::new();
    for (j, name) in names.iter().enumerate() {
        match properties.iter().find(|p| &p.name == name) {
            None => e.push(FieldError::new("modal.properties", format!("\"{name}\""), "no frequency and generalised mass given for this mode of the table")),
            Some(p) => modes.push((j, p)),
        }
    }
    if !e.is_empty() {
        return Err(Error::Invalid(e));
    }
    let moved = out_of_order(&rows.iter().map(|r| r.0).collect::<Vec<f64>>());
    let reordered: Vec<ReorderedLine> = moved.iter().map(|&i| ReorderedLine { line: line_numbers[i], position: rows[i].0 }).collect();
    let mut order: Vec<usize> = (0..rows.len()).collect();
    crate::linalg::sort::sort_by(&mut order, |&a, &b| rows[a].0.total_cmp(&rows[b].0));
    let rows: Vec<(f64, Vec<[f64; 6]>)> = order.iter().map(|&i| rows[i].clone()).collect();
    let row_widths: Vec<f64> = order.iter().map(|&i| row_widths[i]).collect();
    let positions: Vec<f64> = rows.iter().map(|r| r.0).collect();
    let segments = if width_column.is_some() { width_segments(&positions, &row_widths, width) } else { Vec::new() };
    let modes = modes
        .into_iter()
        .map(|(j, p)| {
            let deck: Vec<[f64; 3]> = rows
                .iter()
                .map(|r| {
                    let v = r.1[j];
                    axes.to_deck([v[0], v[1], v[2]], [v[3], v[4], v[5]])
                })
                .collect();
            ModalMode {
                name: p.name.clone(),
                frequency_hz: p.frequency_hz,
                generalized_mass: p.generalized_mass,
                damping_ratio: p.damping_ratio,
                lateral: deck.iter().map(|d| d[0]).collect(),
                vertical: deck.iter().map(|d| d[1]).collect(),
                torsion: deck.iter().map(|d| d[2]).collect(),
            }
        })
        .collect();
    let model = ModalModel { width, elastic_axis: default_elastic_axis(), positions, modes, integration: Integration::default(), segments, axes: Some(axes) };
    let errors = check(&model);
    if errors.is_empty() {
        let report = ImportReport::of(&model, reordered, cells_of);
        Ok(Imported { model, report })
    } else {
        Err(Error::Invalid(errors))
    }
}

// ---------------------------------------------------------------- the import's report (issue 24)

/// Header of the optional node-table column of deck widths [m] (from the node to the next).
pub const WIDTH_COLUMN: &str = "width";

/// Share of a mode's squared amplitude along the deck (torsion as the edge's motion `b alpha`)
/// above which one component names its kind (`vertical`, `torsion`, `lateral`); below it for
/// every component the mode is `mixed`. 0.8: a mode 80 % one way is called that way by engineers
/// reading an FE listing; coupled modes of a cable-stayed deck fall below it.
pub const KIND_SHARE: f64 = 0.8;

/// An end node's amplitude, relative to the mode's largest, above which the report says the table
/// may stop short of a support: a deck mode vanishes (vertical, torsion) at abutments with
/// bearings, so a table whose end nodes move by a tenth of the largest amplitude either does not
/// reach the support or ends at a free or elastic end (a cantilever, a pier with elastic bearings).
pub const OPEN_END: f64 = 0.1;

/// A modal model imported from a node table, and what the import did.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Imported {
    /// The model (a `modal` part).
    pub model: ModalModel,
    /// What the import did to the table and found in it.
    pub report: ImportReport,
}

/// A line of the table that was not in increasing order of its coordinate and was moved by the
/// sort (one of the fewest lines whose removal leaves the rest in order).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ReorderedLine {
    /// Line of the CSV text, from 1
    pub line: usize,
    /// Its coordinate along the deck y [m]
    pub position: f64,
}

/// One mode of the table: the kind its amplitudes show.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ImportedMode {
    /// Its name in the header.
    pub name: String,
    /// `vertical`, `torsion`, `lateral` (one component above [`KIND_SHARE`]) or `mixed`.
    pub kind: String,
    /// Shares of sum p^2, sum h^2 and sum (b alpha)^2 over the nodes [-] (lateral, vertical,
    /// torsion; they add to 1).
    pub shares: [f64; 3],
}

/// An end of the table where a mode still moves ([`OPEN_END`]).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct OpenEnd {
    /// The end node's position y [m]
    pub position: f64,
    /// The mode.
    pub mode: String,
    /// Its amplitude there over its largest along the deck [-] (`max(|p|, |h|, |b alpha|)`).
    pub ratio: f64,
}

/// What [`import_csv`] did: the separator it read, lines it moved, the span the nodes cover, each
/// mode's kind, ends where modes still move, and the segments from a width column; `lines` says
/// it in words.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ImportReport {
    /// How the cells were split: `commas`, `semicolons, decimal commas` or `tabs, decimal commas`.
    pub separator: String,
    /// Lines moved by the sort along the deck.
    pub reordered: Vec<ReorderedLine>,
    /// First and last node positions y [m]
    pub span: [f64; 2],
    /// Nodes read.
    pub nodes: usize,
    /// The modes, in the header's order.
    pub modes: Vec<ImportedMode>,
    /// Ends where a mode still moves.
    pub open_ends: Vec<OpenEnd>,
    /// Width segments made from the `width` column.
    pub segments: usize,
    /// The report in words, one line each.
    pub lines: Vec<String>,
}

impl ImportReport {
    fn of(m: &ModalModel, reordered: Vec<ReorderedLine>, separator: Separator) -> ImportReport {
        let b = m.width / 2.0;
        let (first, last) = (m.positions[0], m.positions[m.positions.len() - 1]);
        let mut modes = Vec::new();
        let mut open_ends = Vec::new();
        for mode in &m.modes {
            let amp = |i: usize| [mode.lateral[i].abs(), mode.vertical[i].abs(), (b * mode.torsion[i]).abs()];
            let mut sums = [0.0; 3];
            let mut largest = 0.0_f64;
            for i in 0..m.positions.len() {
                let a = amp(i);
                for k in 0..3 {
                    sums[k] += a[k] * a[k];
                }
                largest = largest.max(a[0].max(a[1]).max(a[2]));
            }
            let total: f64 = sums.iter().sum();
            let shares = if total > 0.0 { sums.map(|x| x / total) } else { [0.0; 3] };
            let kind = match shares.iter().position(|&x| x >= KIND_SHARE) {
                Some(0) => "lateral",
                Some(1) => "vertical",
                Some(2) => "torsion",
                _ => "mixed",
            };
            modes.push(ImportedMode { name: mode.name.clone(), kind: kind.into(), shares });
            for (i, y) in [(0, first), (m.positions.len() - 1, last)] {
                let a = amp(i);
                let ratio = if largest > 0.0 { a[0].max(a[1]).max(a[2]) / largest } else { 0.0 };
                if ratio > OPEN_END {
                    open_ends.push(OpenEnd { position: y, mode: mode.name.clone(), ratio });
                }
            }
        }
        let segments = m.segments.len();
        let mut lines = vec![format!(
            "{} nodes from y = {} to {} m ({} m covered), cells split at {}",
            m.positions.len(),
            num(first),
            num(last),
            num(last - first),
            separator.name()
        )];
        if reordered.is_empty() {
            lines.push("the lines were in order along the deck".into());
        } else {
            let which: Vec<String> = reordered.iter().take(6).map(|r| format!("line {} (y = {} m)", r.line, num(r.position))).collect();
            lines.push(format!(
                "{} line(s) out of order along the deck were moved into place: {}{}; check a mistyped coordinate",
                reordered.len(),
                which.join(", "),
                if reordered.len() > 6 { ", ..." } else { "" }
            ));
        }
        for md in &modes {
            lines.push(format!(
                "mode {}: {} (shares lateral {:.0} %, vertical {:.0} %, torsion {:.0} % of the squared amplitude, torsion as b alpha)",
                md.name,
                md.kind,
                100.0 * md.shares[0],
                100.0 * md.shares[1],
                100.0 * md.shares[2]
            ));
        }
        for o in &open_ends {
            lines.push(format!(
                "mode {} still moves at the end node y = {} m ({:.0} % of its largest amplitude): the table may stop short of a support there",
                o.mode,
                num(o.position),
                100.0 * o.ratio
            ));
        }
        if segments > 0 {
            lines.push(format!("{segments} width segment(s) from the {WIDTH_COLUMN} column"));
        }
        ImportReport { separator: separator.name().into(), reordered, span: [first, last], nodes: m.positions.len(), modes, open_ends, segments, lines }
    }
}

/// How a node table's cells split: as derivative tables (commas, semicolons, tabs or spaces), or
/// at semicolons (tabs) only with decimal commas, chosen by the header.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Separator {
    Plain,
    Semicolons,
    Tabs,
}

impl Separator {
    /// The header (first line that is neither empty nor a `#` comment) decides.
    fn of(csv: &str) -> Separator {
        let header = csv.lines().find(|l| !l.trim().is_empty() && !l.trim_start().starts_with('#')).unwrap_or("");
        if header.contains(';') {
            Separator::Semicolons
        } else if header.contains('\t') {
            Separator::Tabs
        } else {
            Separator::Plain
        }
    }

    fn split(self, line: &str) -> Vec<&str> {
        match self {
            Separator::Plain => crate::aero::table::split_cells(line),
            Separator::Semicolons => line.split(';').map(str::trim).collect(),
            Separator::Tabs => line.split('\t').map(str::trim).collect(),
        }
    }

    /// A cell's number: with a decimal comma read as a point where cells split at semicolons or
    /// tabs. There a cell that may hold a thousands separator (1 to 3 digits not led by a zero,
    /// then one comma, or in a semicolon table one point, then 3 digits: `1,250`, `1.250`) is
    /// refused with both readings, as the page's number rule (www/js/numbers.js) refuses `1,250`.
    fn number(self, cell: &str) -> Result<f64, String> {
        let text = match self {
            Separator::Plain => cell.to_string(),
            _ => {
                let t = cell.trim();
                let marks: &[char] = if self == Separator::Semicolons { &[',', '.'] } else { &[','] };
                if let Some(at) = t.find(marks) {
                    let (whole, rest) = (&t[..at], &t[at + 1..]);
                    let digits = whole.trim_start_matches(['+', '-']);
                    if (1..=3).contains(&digits.len())
                        && !digits.starts_with('0')
                        && digits.bytes().all(|b| b.is_ascii_digit())
                        && rest.len() == 3
                        && rest.bytes().all(|b| b.is_ascii_digit())
                    {
                        return Err(format!(
                            "is ambiguous: write {whole}{rest} or {whole}.{rest} (the {} may be a decimal mark or a thousands separator; cells split at {})",
                            if t.as_bytes()[at] == b',' { "comma" } else { "point" },
                            self.name()
                        ));
                    }
                }
                t.replace(',', ".")
            }
        };
        text.trim().parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(|| self.not_a_number())
    }

    fn name(self) -> &'static str {
        match self {
            Separator::Plain => "commas (or semicolons, tabs, spaces)",
            Separator::Semicolons => "semicolons, decimal commas read",
            Separator::Tabs => "tabs, decimal commas read",
        }
    }

    fn not_a_number(self) -> String {
        format!("must be a finite number (cells split at {})", self.name())
    }
}

/// Indices of the fewest rows whose removal leaves `y` strictly increasing: the complement of a
/// longest strictly increasing subsequence (patience sorting, O(n log n)).
fn out_of_order(y: &[f64]) -> Vec<usize> {
    let mut tails: Vec<usize> = Vec::new(); // index of the last element of the best run of each length
    let mut before: Vec<Option<usize>> = vec![None; y.len()];
    for i in 0..y.len() {
        let k = tails.partition_point(|&t| y[t] < y[i]);
        before[i] = k.checked_sub(1).map(|j| tails[j]);
        if k == tails.len() {
            tails.push(i);
        } else {
            tails[k] = i;
        }
    }
    let mut kept = vec![false; y.len()];
    let mut at = tails.last().copied();
    while let Some(i) = at {
        kept[i] = true;
        at = before[i];
    }
    (0..y.len()).filter(|&i| !kept[i]).collect()
}

/// Segments of their own width from a width per node (the element from node i to i+1 has the
/// width of node i): runs of equal width that differ from the model's `width`.
fn width_segments(positions: &[f64], widths: &[f64], width: f64) -> Vec<WidthSegment> {
    let mut out: Vec<WidthSegment> = Vec::new();
    for i in 0..positions.len().saturating_sub(1) {
        let w = widths[i];
        if w == width {
            continue;
        }
        match out.last_mut() {
            Some(s) if s.width == w && s.to == positions[i] => s.to = positions[i + 1],
            _ => out.push(WidthSegment { from: positions[i], to: positions[i + 1], width: w }),
        }
    }
    out
}
