//! Measured flutter derivative tables against reduced velocity `U/(f B) = 2 pi / K`: JSON or CSV
//! input, sign conventions, interpolation between rows and extrapolation beyond them.
//!
//! Reduced coefficients. In Scanlan's forces (module docs of [`super`]) a derivative enters
//! multiplied by `K` (H1, H2, H5 and the A and P alike) or `K^2` (H3, A3, P3; and H4, H6 with
//! `h/B`, `p/B`), with `K = 1/v`, `v = U/(B omega) = (U/(f B)) / (2 pi)`. The force per unit
//! motion is therefore carried by the *reduced coefficient* `X / v^n`:
//!
//! ```text
//! n = 1:  H1 H2 H5  A1 A2 A5  P1 P2 P5      (damping:   K X = X / v)
//! n = 2:  H3 A3 P3                           (stiffness: K^2 X = X / v^2, e.g. K^2 A3 -> dC_M/d alpha)
//! n = 0:  H4 H6 A4 A6 P4 P6                  (held as they are: their K^2 X -> 0 as K -> 0)
//! ```
//!
//! Outside the table the default extrapolation holds these reduced coefficients at their end-row
//! values, `X(v) = X_end (v / v_end)^n`, as the wind-tunnel literature does. Above the last row
//! the forces then tend to quasi-steady ones (the static moment slope is the top row's `K^2 A3`,
//! which gives divergence), and below the first row they scale with `U^2` like any aerodynamic
//! force. Holding the derivative itself instead (`"extrapolation": "hold"`) keeps the force law's
//! `K^2 = (B omega / U)^2` in front of a fixed `A3`: below the first row the moment
//! `1/2 rho U^2 B^2 K^2 A3 alpha = 1/2 rho B^4 omega^2 A3 alpha` no longer depends on the wind
//! speed (a negative stiffness present even in still air), and above the last row `K^2 A3 -> 0`
//! (no static limit). `"interpolation": "reduced"` interpolates the reduced coefficients linearly
//! in `v` between rows.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::{AeroError, FlutterDerivatives};
use crate::error::{Error, FieldError, Result};
use crate::fields::Choice;

/// JSON path of a table inside the model (`derivatives: {"table": {...}}`), used in field errors.
pub const TABLE_PATH: &str = "derivatives.table";

/// The field table's path of a table's `axis` ([`crate::fields::FIELDS`]).
const AXIS_FIELD: &str = "derivatives.table.axis";

/// The derivative names a table may hold, in [`FlutterDerivatives`] order.
pub const DERIVATIVE_NAMES: [&str; 18] = [
    "H1", "H2", "H3", "H4", "H5", "H6", "A1", "A2", "A3", "A4", "A5", "A6", "P1", "P2", "P3", "P4",
    "P5", "P6",
];

/// The rule an unknown column name breaks (CSV header or JSON columns): [`DERIVATIVE_NAMES`] in short.
const UNKNOWN_COLUMN: &str = "unknown column: must be one of H1..H6, A1..A6, P1..P6";

/// Header names accepted (case-insensitive, spaces and brackets ignored) for the first CSV column.
const REDUCED_VELOCITY_HEADERS: [&str; 4] = ["u/fb", "ur", "u_r", "reduced_velocity"];

/// Sign convention of a measured table.
///
/// * `this_tool`: exactly the notes' Scanlan form (module docs): `h` up, lift `L` up, `alpha`
///   nose-up, moment nose-up, sway `p` and drag `D` downwind, full width `B`, `K = B omega / U`.
/// * `heave_down`: the common Scanlan convention (Scanlan & Tomko 1971; Simiu & Scanlan, *Wind
///   Effects on Structures*): `h` and `L` both positive **downward**, everything else as above.
///
/// Conversion of `heave_down` (starred) to `this_tool`: with `h = -h*` and `L = -L*`,
/// `L = -L* = -1/2 rho U^2 B [K H1* h*'/U + K H2* B a'/U + K^2 H3* a + K^2 H4* h*/B + ...]`
/// `  = 1/2 rho U^2 B [K H1* h'/U - K H2* B a'/U - K^2 H3* a + K^2 H4* h/B - K H5* p'/U - K^2 H6* p/B]`,
/// so `H1 = H1*`, `H4 = H4*` (both signs flip) and `H2, H3, H5, H6` change sign (only the force
/// flips). In `M` only the heave terms flip: `A1 = -A1*`, `A4 = -A4*`; in `D` likewise
/// `P5 = -P5*`, `P6 = -P6*`. In short, a derivative changes sign when exactly one of (its force,
/// its motion) is the vertical one:
///
/// ```text
/// flip:  H2 H3 H5 H6   A1 A4   P5 P6        keep:  H1 H4   A2 A3 A5 A6   P1 P2 P3 P4
/// ```
///
/// Check with the flat plate: Scanlan's classical values in the heave-down convention are
/// `H2* = -pi/(2K)(1 + F + 4G/K)`, `H3* = -2pi/K^2 (F - KG/4)`, `A1* = pi F/(2K)`, `A4* = -pi G/(2K)`,
/// `H1*`, `H4*`, `A2*`, `A3*` as ours: exactly the flips above (tested in `tests/aero_table.rs`,
/// and for a general pitch axis against an independent heave-down implementation in
/// `tests/aero_flat_plate.rs`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TableConvention {
    /// h up, lift up (this tool's Scanlan form).
    ThisTool,
    /// h down, lift down (the common Scanlan convention).
    HeaveDown,
}

impl TableConvention {
    /// Sign that takes a derivative with index `i` in [`DERIVATIVE_NAMES`] order from this
    /// convention to this tool's.
    fn sign(self, i: usize) -> f64 {
        const FLIP: [bool; 18] = [
            false, true, true, false, true, true, // H1..H6
            true, false, false, true, false, false, // A1..A6
            false, false, false, false, true, true, // P1..P6
        ];
        match self {
            TableConvention::ThisTool => 1.0,
            TableConvention::HeaveDown if FLIP[i] => -1.0,
            TableConvention::HeaveDown => 1.0,
        }
    }
}

impl Choice for TableConvention {
    const ALL: &'static [TableConvention] = &[TableConvention::ThisTool, TableConvention::HeaveDown];
}

/// Interpolation between the rows of a table.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Interpolation {
    /// Piecewise cubic Hermite with Fritsch-Carlson monotone slopes (default): no overshoot
    /// between rows, exact at the rows.
    #[default]
    MonotoneCubic,
    /// Piecewise linear in the derivatives.
    Linear,
    /// Piecewise linear in the reduced coefficients `X / v^n` (module docs).
    Reduced,
}

/// What a table gives outside its rows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Extrapolation {
    /// The reduced coefficients `X / v^n` of the end row held (default, module docs).
    #[default]
    Reduced,
    /// The end rows' derivatives held as they are.
    Hold,
}

/// The power `n` of `v = U/(B omega)` in the reduced coefficient `X / v^n` of the derivative
/// with index `i` in [`DERIVATIVE_NAMES`] order (module docs).
pub fn reduced_power(i: usize) -> i32 {
    match i % 6 {
        0 | 1 | 4 => 1,
        2 => 2,
        _ => 0,
    }
}

impl Choice for Interpolation {
    const ALL: &'static [Interpolation] = &[Interpolation::MonotoneCubic, Interpolation::Linear, Interpolation::Reduced];
}

impl Choice for Extrapolation {
    const ALL: &'static [Extrapolation] = &[Extrapolation::Reduced, Extrapolation::Hold];
}

/// A measured derivative table against reduced velocity `U/(f B)` (`f` in Hz, `B` full width).
///
/// JSON form (field `derivatives` of the model):
///
/// ```json
/// {"table": {
///   "convention": "this_tool",
///   "interpolation": "monotone_cubic",
///   "reduced_velocity": [2.0, 4.0, 6.0, 8.0],
///   "columns": {"H1": [-0.5, -1.1, -1.8, -2.6], "A2": [-0.02, -0.05, -0.09, -0.15]}
/// }}
/// ```
///
/// or the same table as CSV text (see [`DerivativeTable::from_csv`]):
///
/// ```json
/// {"table": {"convention": "heave_down", "csv": "U/fB,H1,A2\n2,-0.5,-0.02\n4,-1.1,-0.05\n..."}}
/// ```
///
/// * `convention` (required): `this_tool` or `heave_down`, see [`TableConvention`].
/// * `interpolation` (optional): `monotone_cubic` (default), `linear` or `reduced` (linear in the
///   reduced coefficients, module docs).
/// * `extrapolation` (optional): `reduced` (default: the end rows' reduced coefficients held) or
///   `hold` (the end rows held).
/// * `reduced_velocity`: `U/(f B)` [-] per row, finite, positive, strictly increasing, at least 2.
/// * `columns`: any subset of `H1`..`H6`, `A1`..`A6`, `P1`..`P6` (dimensionless, as in the module
///   docs), each with one finite value per row. Missing derivatives are zero.
/// * `axis` (optional): `[x, z]` [m], where across the section and at what height the moment
///   was measured (see [`super::shift_axis`] and [`super::Reference`]); default mid-width at the
///   height of the model's axis.
///
/// Values are stored as written, in their own convention; they are converted to this tool's
/// convention whenever they are evaluated (by a [`Table`], built once by
/// [`DerivativeTable::checked`]) or by [`DerivativeTable::to_this_tool`]. Outside the tabulated
/// range they are extrapolated (module docs) and a warning is returned. Serialisation always
/// writes the columns form.
///
/// Problems with the columns form are found by [`DerivativeTable::validate`] (all at once, with
/// paths such as `derivatives.table.reduced_velocity[3]`, `derivatives.table.columns.H9`,
/// `derivatives.table.columns.A2[5]`, `derivatives.table.axis[1]`); problems with CSV text fail
/// the parse itself, with every problem and its path in the message (or as [`Error::Invalid`]
/// from `from_csv`). A table that has problems is never evaluated: [`DerivativeTable::checked`]
/// returns them instead of a [`Table`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "TableInput")]
pub struct DerivativeTable {
    /// Sign convention of the values as stored.
    pub convention: TableConvention,
    /// Interpolation between rows.
    pub interpolation: Interpolation,
    /// Extrapolation beyond the first and last rows.
    #[serde(default)]
    pub extrapolation: Extrapolation,
    /// Reduced velocities U/(f B) [-], strictly increasing.
    pub reduced_velocity: Vec<f64>,
    /// Derivative columns by name (`H1`..`P6`), one value per row.
    pub columns: BTreeMap<String, Vec<f64>>,
    /// Where the table's moment was measured, `[x, z]` [m] in the section's coordinates (`x`
    /// across, downwind; `z` up; see [`super::Reference`]); `None`: mid-width, at the height of
    /// the model's axis. The derivatives are moved from there to the model's axis
    /// ([`super::shift_axis`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axis: Option<Vec<f64>>,
}

/// What the JSON may hold: either `csv` or `reduced_velocity` + `columns`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TableInput {
    convention: TableConvention,
    #[serde(default)]
    interpolation: Interpolation,
    #[serde(default)]
    extrapolation: Extrapolation,
    #[serde(default)]
    csv: Option<String>,
    #[serde(default)]
    reduced_velocity: Option<Vec<f64>>,
    #[serde(default)]
    columns: Option<BTreeMap<String, Vec<f64>>>,
    #[serde(default)]
    axis: Option<Vec<f64>>,
}

impl TryFrom<TableInput> for DerivativeTable {
    type Error = String;
    fn try_from(t: TableInput) -> std::result::Result<Self, String> {
        if t.csv.is_some() && (t.reduced_velocity.is_some() || t.columns.is_some()) {
            return Err(format!(
                "{TABLE_PATH}: give either `csv` or `reduced_velocity` with `columns`, not both"
            ));
        }
        match (t.csv, t.reduced_velocity) {
            (Some(text), _) => {
                let mut table = DerivativeTable::from_csv(&text, t.convention).map_err(|e| {
                    format!("{TABLE_PATH}.csv: {}", e.to_string().replace('\n', "; "))
                })?;
                table.interpolation = t.interpolation;
                table.extrapolation = t.extrapolation;
                table.axis = t.axis;
                Ok(table)
            }
            (None, Some(reduced_velocity)) => Ok(DerivativeTable {
                convention: t.convention,
                interpolation: t.interpolation,
                extrapolation: t.extrapolation,
                reduced_velocity,
                columns: t.columns.unwrap_or_default(),
                axis: t.axis,
            }),
            (None, None) => {
                Err(format!("{TABLE_PATH}: needs `reduced_velocity` (with `columns`) or `csv`"))
            }
        }
    }
}

/// Splits one CSV line into trimmed cells: on commas, else semicolons, else tabs, else runs of
/// white space (so spreadsheet pastes work too).
pub(crate) fn split_cells(line: &str) -> Vec<&str> {
    let cells: Vec<&str> = if line.contains(',') {
        line.split(',').collect()
    } else if line.contains(';') {
        line.split(';').collect()
    } else if line.contains('\t') {
        line.split('\t').collect()
    } else {
        line.split_whitespace().collect()
    };
    cells.into_iter().map(str::trim).collect()
}

/// Canonical derivative name for a header cell (`h1`, `H1*`, ` A2 ` -> `H1`, `H1`, `A2`), if any.
fn canonical_name(cell: &str) -> Option<&'static str> {
    let c = cell.trim().trim_end_matches('*').trim().to_ascii_uppercase();
    DERIVATIVE_NAMES.iter().copied().find(|n| *n == c)
}

fn is_reduced_velocity_header(cell: &str) -> bool {
    let c: String = cell
        .chars()
        .filter(|ch| !ch.is_whitespace() && *ch != '(' && *ch != ')')
        .collect::<String>()
        .to_ascii_lowercase();
    REDUCED_VELOCITY_HEADERS.contains(&c.as_str())
}

/// The derivative each CSV column after the first holds, in header order (`None`: unknown or
/// repeated, its cells are skipped); reports a first column that is not the reduced velocity and
/// every unknown or repeated name.
fn csv_header(head: &[&str], header_line: usize, errors: &mut Vec<FieldError>) -> Vec<Option<&'static str>> {
    if !is_reduced_velocity_header(head[0]) {
        errors.push(FieldError::new(
            format!("{TABLE_PATH}.csv"),
            format!("line {header_line}: first column `{}`", head[0]),
            "the first column must be the reduced velocity, headed `U/fB`, `Ur` or `reduced_velocity`",
        ));
    }
    let mut names: Vec<Option<&'static str>> = Vec::new();
    for cell in &head[1..] {
        match canonical_name(cell) {
            Some(n) if names.contains(&Some(n)) => {
                errors.push(FieldError::new(
                    format!("{TABLE_PATH}.columns.{n}"),
                    format!("`{cell}`"),
                    "appears more than once in the header",
                ));
                names.push(None);
            }
            Some(n) => names.push(Some(n)),
            None => {
                errors.push(FieldError::new(
                    format!("{TABLE_PATH}.columns.{cell}"),
                    format!("`{cell}`"),
                    UNKNOWN_COLUMN,
                ));
                names.push(None);
            }
        }
    }
    names
}

/// The data rows (line number, text) under a header of `names` (after the reduced velocity):
/// the reduced velocities and the named columns. A row with the wrong number of cells or a cell
/// that is not a number is reported and kept as NaN, so later rows keep their indices.
fn csv_rows<'a>(
    lines: impl Iterator<Item = (usize, &'a str)>,
    names: &[Option<&'static str>],
    errors: &mut Vec<FieldError>,
) -> (Vec<f64>, BTreeMap<String, Vec<f64>>) {
    let width = names.len() + 1;
    let mut reduced_velocity = Vec::new();
    let mut columns: BTreeMap<String, Vec<f64>> =
        names.iter().flatten().map(|n| (n.to_string(), Vec::new())).collect();
    for (line_no, line) in lines {
        let cells = split_cells(line);
        if cells.len() != width {
            errors.push(FieldError::new(
                format!("{TABLE_PATH}.csv"),
                format!("line {line_no}: {} cells", cells.len()),
                format!("every row must have {width} cells, as the header"),
            ));
            // Keep the row (as NaN) so later rows keep their indices; the table is rejected.
            reduced_velocity.push(f64::NAN);
            columns.values_mut().for_each(|c| c.push(f64::NAN));
            continue;
        }
        let i = reduced_velocity.len(); // data row index, as in the JSON arrays
        reduced_velocity.push(csv_number(cells[0], format!("{TABLE_PATH}.reduced_velocity[{i}]"), errors));
        for (cell, name) in cells[1..].iter().zip(names) {
            if let Some(n) = name {
                let v = csv_number(cell, format!("{TABLE_PATH}.columns.{n}[{i}]"), errors);
                if let Some(c) = columns.get_mut(*n) {
                    c.push(v);
                }
            }
        }
    }
    (reduced_velocity, columns)
}

/// The lines of CSV text a table is read from, `(line number from 1, trimmed text)`: the header
/// and the data rows, without blank lines and `#` comments (and a spreadsheet's byte-order mark).
fn csv_lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    text.lines().enumerate().map(|(i, l)| (i + 1, l.trim())).filter(|(_, l)| !l.is_empty() && !l.starts_with('#'))
}

/// The data rows of CSV text, as [`DerivativeTable::from_csv`] reads them (the lines after the
/// header, without blank lines and comments), counted without reading a cell: what a table's row
/// limit applies to before the text is parsed.
pub fn csv_data_rows(text: &str) -> usize {
    csv_lines(text).count().saturating_sub(1)
}

/// One CSV cell as a number; else the problem at `path` and NaN (the table is then rejected, so
/// the NaN is never returned).
fn csv_number(cell: &str, path: String, errors: &mut Vec<FieldError>) -> f64 {
    match cell.parse::<f64>() {
        Ok(v) => v,
        Err(_) => {
            let shown = if cell.is_empty() { "(empty)" } else { cell };
            errors.push(FieldError::new(path, shown, "must be a number"));
            f64::NAN
        }
    }
}

impl DerivativeTable {
    /// A table in `convention` from CSV text: a header row naming the columns, the first being the
    /// reduced velocity `U/(f B)` (header `U/fB`, `U/(fB)`, `Ur`, `U_r` or `reduced_velocity`, any
    /// case), the others any of `H1`..`H6`, `A1`..`A6`, `P1`..`P6` (any case, a trailing `*`
    /// allowed), then one row per reduced velocity. Cells are separated by commas (or semicolons,
    /// tabs, or spaces); blank lines and lines starting with `#` are skipped. Interpolation is
    /// `monotone_cubic` and extrapolation `reduced`; set the fields to change them.
    ///
    /// Every problem is reported at once as [`Error::Invalid`]: unknown or repeated column
    /// (`derivatives.table.columns.H9`), a row with the wrong number of cells
    /// (`derivatives.table.csv`, with its line number), a cell that is not a number
    /// (`derivatives.table.columns.H1[3]`, row index from 0), and everything
    /// [`DerivativeTable::validate`] checks.
    pub fn from_csv(text: &str, convention: TableConvention) -> Result<DerivativeTable> {
        let mut errors = Vec::new();
        // A byte-order mark (spreadsheet exports) is not part of the first header cell.
        let mut lines = csv_lines(text);
        let Some((header_line, header)) = lines.next() else {
            return Err(Error::field(
                format!("{TABLE_PATH}.csv"),
                "(empty)",
                "needs a header row (e.g. `U/fB,H1,A2`) and at least 2 data rows",
            ));
        };
        let head = split_cells(header);
        let names = csv_header(&head, header_line, &mut errors);
        let (reduced_velocity, columns) = csv_rows(lines, &names, &mut errors);
        let table = DerivativeTable {
            convention,
            interpolation: Interpolation::MonotoneCubic,
            extrapolation: Extrapolation::Reduced,
            reduced_velocity,
            columns,
            axis: None,
        };
        if errors.is_empty() {
            errors = table.validate();
        }
        if errors.is_empty() {
            Ok(table)
        } else {
            Err(Error::Invalid(errors))
        }
    }

    /// Every problem with this table, with JSON paths under `derivatives.table`: fewer than 2
    /// rows; a reduced velocity that is not finite, not positive, or not above the previous one
    /// (`reduced_velocity[i]`); an unknown column name (`columns.H9`); a column whose length
    /// differs from `reduced_velocity` (`columns.H1`); a value that is not finite
    /// (`columns.H1[i]`); an `axis` that is not two finite numbers (`axis`, `axis[i]`). Empty when
    /// the table is valid.
    pub fn validate(&self) -> Vec<FieldError> {
        let mut errors = Vec::new();
        let n = self.reduced_velocity.len();
        if n < 2 {
            errors.push(FieldError::new(
                format!("{TABLE_PATH}.reduced_velocity"),
                format!("{n} row{}", if n == 1 { "" } else { "s" }),
                "a table needs at least 2 rows",
            ));
        }
        for (i, &v) in self.reduced_velocity.iter().enumerate() {
            let path = || format!("{TABLE_PATH}.reduced_velocity[{i}]");
            if !v.is_finite() {
                errors.push(FieldError::new(path(), v, "must be a finite number"));
            } else if v <= 0.0 {
                errors.push(FieldError::new(path(), v, "must be positive (U/(f B) > 0)"));
            } else if i > 0 {
                let prev = self.reduced_velocity[i - 1];
                if prev.is_finite() && v <= prev {
                    errors.push(FieldError::new(
                        path(),
                        v,
                        format!("must be greater than the previous reduced velocity ({prev}): rows sorted, no repeats"),
                    ));
                }
            }
        }
        for (name, values) in &self.columns {
            if !DERIVATIVE_NAMES.contains(&name.as_str()) {
                errors.push(FieldError::new(
                    format!("{TABLE_PATH}.columns.{name}"),
                    format!("{} values", values.len()),
                    UNKNOWN_COLUMN,
                ));
                continue;
            }
            if values.len() != n {
                errors.push(FieldError::new(
                    format!("{TABLE_PATH}.columns.{name}"),
                    format!("{} values", values.len()),
                    format!("must have one value per reduced velocity ({n})"),
                ));
            }
            for (i, &v) in values.iter().enumerate() {
                if !v.is_finite() {
                    errors.push(FieldError::new(
                        format!("{TABLE_PATH}.columns.{name}[{i}]"),
                        v,
                        "must be a finite number",
                    ));
                }
            }
        }
        if let Some(axis) = &self.axis {
            if axis.len() != 2 {
                errors.push(FieldError::new(
                    format!("{TABLE_PATH}.axis"),
                    format!("{} numbers", axis.len()),
                    "must be [x, z]: where across the section and at what height the moment was measured [m]",
                ));
            }
            // The field table's rule for `derivatives.table.axis` (where it lies against the
            // section is the model's reference's check, [`super::Reference::check_axis`]).
            errors.extend(axis.iter().enumerate().filter_map(|(i, &v)| crate::fields::check_at(AXIS_FIELD, format!("{AXIS_FIELD}[{i}]"), v)));
        }
        errors
    }

    /// The table checked once, ready to evaluate ([`Table`]): every problem of
    /// [`DerivativeTable::validate`] as [`Error::Invalid`].
    pub fn checked(&self) -> Result<Table<'_>> {
        let problems = self.validate();
        if !problems.is_empty() {
            return Err(Error::Invalid(problems));
        }
        let columns = DERIVATIVE_NAMES
            .iter()
            .enumerate()
            .filter_map(|(i, name)| self.columns.get(*name).map(|values| (i, values.as_slice())))
            .collect();
        let axis = self.axis.as_ref().map(|a| [a[0], a[1]]);
        Ok(Table { table: self, columns, axis })
    }

    /// The same table with its values in this tool's convention (signs flipped per
    /// [`TableConvention`]) and `convention: this_tool`.
    pub fn to_this_tool(&self) -> DerivativeTable {
        let mut out = self.clone();
        for (name, values) in out.columns.iter_mut() {
            if let Some(i) = DERIVATIVE_NAMES.iter().position(|n| n == name) {
                let s = self.convention.sign(i);
                values.iter_mut().for_each(|v| *v *= s);
            }
        }
        out.convention = TableConvention::ThisTool;
        out
    }
}

/// A [`DerivativeTable`] that has passed [`DerivativeTable::validate`] (built only by
/// [`DerivativeTable::checked`]): at least 2 rows, finite increasing reduced velocities, one
/// finite value per row in each known column, a finite `axis`. Evaluation relies on that and
/// checks nothing more; the columns are found by name once, here.
#[derive(Clone, Debug, PartialEq)]
pub struct Table<'a> {
    table: &'a DerivativeTable,
    /// The table's columns `(index in [`DERIVATIVE_NAMES`], values)`, in that order (the others
    /// are zero).
    columns: Vec<(usize, &'a [f64])>,
    axis: Option<[f64; 2]>,
}

impl Table<'_> {
    /// Where the table's moment was measured, `[x, z]` [m] (`None`: mid-width, at the model's
    /// axis height).
    pub fn axis(&self) -> Option<[f64; 2]> {
        self.axis
    }

    /// Derivatives in this tool's convention at reduced velocity `U/(f B)`, with a warning when
    /// it lies outside the table (then extrapolated, module docs). An infinite reduced velocity
    /// (`K = 0`) holds the last row: the forces carry the factor `K` anyway. A reduced velocity
    /// that is not a number is an error carrying it.
    pub fn at(&self, reduced_velocity: f64) -> std::result::Result<(FlutterDerivatives, Option<String>), AeroError> {
        if reduced_velocity.is_nan() {
            return Err(AeroError::ReducedVelocity(reduced_velocity));
        }
        let t = self.table;
        let x = &t.reduced_velocity;
        let (lo, hi) = (x[0], x[x.len() - 1]);
        let how = match (t.extrapolation, reduced_velocity.is_finite()) {
            (Extrapolation::Reduced, true) => "reduced coefficients held",
            _ => "end row held",
        };
        let warning = if reduced_velocity < lo {
            Some(format!("reduced velocity U/(f B) = {reduced_velocity:.4} is below the table ({lo}..{hi}): {how}"))
        } else if reduced_velocity > hi {
            Some(format!("reduced velocity U/(f B) = {reduced_velocity:.4} is above the table ({lo}..{hi}): {how}"))
        } else {
            None
        };
        let mut d = FlutterDerivatives::default();
        for &(i, values) in &self.columns {
            let v = t.convention.sign(i) * t.value(values, reduced_power(i), reduced_velocity);
            match i / 6 {
                0 => d.h[i % 6] = v,
                1 => d.a[i % 6] = v,
                _ => d.p[i % 6] = v,
            }
        }
        Ok((d, warning))
    }
}

impl DerivativeTable {
    /// One column at reduced velocity `ur` (not NaN), `n` the power of its reduced coefficient;
    /// the table valid ([`Table`]).
    fn value(&self, values: &[f64], n: i32, ur: f64) -> f64 {
        let x = &self.reduced_velocity;
        let (lo, hi) = (x[0], x[x.len() - 1]);
        let end = if ur < lo { Some(0) } else if ur > hi { Some(x.len() - 1) } else { None };
        match end {
            Some(e) if self.extrapolation == Extrapolation::Reduced && ur.is_finite() => {
                values[e] * (ur / x[e]).powi(n)
            }
            Some(e) => values[e],
            None => match self.interpolation {
                Interpolation::Reduced => {
                    let reduced: Vec<f64> = values.iter().zip(x).map(|(v, u)| v / u.powi(n)).collect();
                    interpolate(x, &reduced, ur, Interpolation::Linear) * ur.powi(n)
                }
                method => interpolate(x, values, ur, method),
            },
        }
    }
}

/// Fritsch-Carlson slopes `(m_k, m_k+1)` at the ends of interval `k` for monotone piecewise-cubic
/// Hermite interpolation (F. N. Fritsch and R. E. Carlson, *Monotone piecewise cubic
/// interpolation*, SIAM J. Numer. Anal. 17 (1980) 238-246): start from the three-point
/// (second-order, non-uniform) derivative estimate, set it to zero at local extrema and next to
/// flat intervals, and where `alpha^2 + beta^2 > 9` (`alpha = m_j/delta_j`, `beta = m_j+1/delta_j`)
/// scale both by `3/sqrt(alpha^2 + beta^2)`; that keeps every interval monotone (their region of
/// sufficiency). End slopes: the end secants.
///
/// The limiting pass runs over the intervals in order (interval `j` sees `m_j` as interval `j-1`
/// left it), so `m_k` is final after interval `k` and `m_k+1` after interval `k+1`. This walks
/// that pass up to there, keeping only the current slope: no allocation on an evaluation (the
/// derivatives are evaluated at every reduced frequency of every iteration), the same operations
/// in the same order as the two-pass textbook form (`tests::two_pass_slopes`).
fn monotone_slopes(x: &[f64], y: &[f64], k: usize) -> (f64, f64) {
    let n = x.len();
    let delta = |j: usize| (y[j + 1] - y[j]) / (x[j + 1] - x[j]);
    // The three-point estimate at node j (before limiting).
    let estimate = |j: usize| {
        if j == 0 {
            delta(0)
        } else if j == n - 1 {
            delta(n - 2)
        } else {
            let (h0, h1) = (x[j] - x[j - 1], x[j + 1] - x[j]);
            let (d0, d1) = (delta(j - 1), delta(j));
            if d0 * d1 > 0.0 { (h1 * d0 + h0 * d1) / (h0 + h1) } else { 0.0 }
        }
    };
    let mut current = estimate(0);
    let mut left = 0.0;
    let last = (k + 1).min(n - 2);
    for j in 0..=last {
        let d = delta(j);
        let (mut mj, mut next) = (current, estimate(j + 1));
        if d == 0.0 {
            (mj, next) = (0.0, 0.0);
        } else {
            let (a, b) = (mj / d, next / d);
            let r2 = a * a + b * b;
            if r2 > 9.0 {
                let tau = 3.0 / r2.sqrt();
                (mj, next) = (tau * a * d, tau * b * d);
            }
        }
        if j == k {
            left = mj;
        }
        if j == k + 1 {
            return (left, mj);
        }
        current = next;
    }
    (left, current)
}

/// Interpolates `y(x)` at `xq` in `[x0, x_last]` (`x` strictly increasing, at least 2 points).
fn interpolate(x: &[f64], y: &[f64], xq: f64, method: Interpolation) -> f64 {
    let n = x.len();
    // Interval k with x[k] <= xq <= x[k+1].
    let k = x.partition_point(|&v| v <= xq).saturating_sub(1).min(n - 2);
    let hk = x[k + 1] - x[k];
    let t = ((xq - x[k]) / hk).clamp(0.0, 1.0);
    match method {
        Interpolation::Linear | Interpolation::Reduced => y[k] + t * (y[k + 1] - y[k]),
        Interpolation::MonotoneCubic => {
            let (mk, mk1) = monotone_slopes(x, y, k);
            let (t2, t3) = (t * t, t * t * t);
            let h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
            let h10 = t3 - 2.0 * t2 + t;
            let h01 = -2.0 * t3 + 3.0 * t2;
            let h11 = t3 - t2;
            h00 * y[k] + h10 * hk * mk + h01 * y[k + 1] + h11 * hk * mk1
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A few operations on O(1) numbers: rounding only.
    const ROUNDING: f64 = 1e-14;

    #[test]
    fn header_names() {
        assert_eq!(canonical_name(" h2* "), Some("H2"));
        assert_eq!(canonical_name("P6"), Some("P6"));
        assert_eq!(canonical_name("H7"), None);
        for h in ["U/fB", "U/(f B)", "ur", "Reduced_Velocity", "U_r"] {
            assert!(is_reduced_velocity_header(h), "{h}");
        }
        assert!(!is_reduced_velocity_header("K"));
        assert_eq!(split_cells("1, 2 ,3"), vec!["1", "2", "3"]);
        assert_eq!(split_cells("1;2"), vec!["1", "2"]);
        assert_eq!(split_cells("1\t 2"), vec!["1", "2"]);
        assert_eq!(split_cells(" 1   2 "), vec!["1", "2"]);
    }

    /// The textbook two-pass form of the Fritsch-Carlson slopes (estimate every node, then limit
    /// interval by interval), the reference for the allocation-free walk of `monotone_slopes`.
    fn two_pass_slopes(x: &[f64], y: &[f64]) -> Vec<f64> {
        let n = x.len();
        let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
        let delta: Vec<f64> = (0..n - 1).map(|k| (y[k + 1] - y[k]) / h[k]).collect();
        let mut m = vec![0.0; n];
        m[0] = delta[0];
        m[n - 1] = delta[n - 2];
        for k in 1..n - 1 {
            if delta[k - 1] * delta[k] > 0.0 {
                m[k] = (h[k] * delta[k - 1] + h[k - 1] * delta[k]) / (h[k - 1] + h[k]);
            }
        }
        for k in 0..n - 1 {
            if delta[k] == 0.0 {
                m[k] = 0.0;
                m[k + 1] = 0.0;
                continue;
            }
            let (a, b) = (m[k] / delta[k], m[k + 1] / delta[k]);
            let r2 = a * a + b * b;
            if r2 > 9.0 {
                let tau = 3.0 / r2.sqrt();
                m[k] = tau * a * delta[k];
                m[k + 1] = tau * b * delta[k];
            }
        }
        m
    }

    /// All slopes, node by node, from the per-interval walk.
    fn walked_slopes(x: &[f64], y: &[f64]) -> Vec<f64> {
        let n = x.len();
        let mut m: Vec<f64> = (0..n - 1).map(|k| monotone_slopes(x, y, k).0).collect();
        m.push(monotone_slopes(x, y, n - 2).1);
        m
    }

    #[test]
    fn monotone_slopes_are_the_secant_on_a_line_and_zero_at_extrema() {
        let x = [0.0, 1.0, 3.0, 4.0];
        let m = walked_slopes(&x, &[1.0, 3.0, 7.0, 9.0]);
        assert!(m.iter().all(|s| (s - 2.0).abs() < ROUNDING), "{m:?}");
        let m = walked_slopes(&x, &[0.0, 1.0, 0.0, 2.0]);
        assert_eq!((m[1], m[2]), (0.0, 0.0));
    }

    /// Both ends of every interval equal the two-pass form to the bit, on tables that exercise
    /// every branch: the limiter (steep then flat), flat intervals, extrema, 2 and 3 rows.
    #[test]
    fn monotone_slopes_walk_equals_the_two_pass_form() {
        let x = [0.5, 1.0, 1.7, 2.0, 3.5, 4.0, 6.0, 6.1];
        let tables: [&[f64]; 5] = [
            &[0.0, 10.0, 10.5, 10.6, 30.0, 30.0, 31.0, 80.0],
            &[1.0, -2.0, 3.0, -4.0, 5.0, -6.0, 7.0, -8.0],
            &[0.0, 0.1, 5.0, 5.0, 5.0, 4.0, -3.0, -3.1],
            &[2.0, 1.0],
            &[2.0, 1.0, 7.0],
        ];
        for y in tables {
            let x = &x[..y.len()];
            let (two_pass, walked) = (two_pass_slopes(x, y), walked_slopes(x, y));
            for k in 0..x.len() - 1 {
                assert_eq!(monotone_slopes(x, y, k), (two_pass[k], two_pass[k + 1]), "{y:?} interval {k}");
            }
            assert_eq!(walked, two_pass);
        }
    }
}
