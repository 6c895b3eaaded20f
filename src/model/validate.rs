//! One validation pass for the whole model, shared by the command line and the page.
//!
//! [`parse`] reports every problem at once, each with its JSON path, the value and the rule
//! (`mesh.sections = 0: must be at least 1`), in two steps that share no rule:
//!
//! 1. **Shape** ([`walk`], on the JSON value): names (unknown fields, with the names expected),
//!    types (a number, a whole number, text, a list, an object), required fields, fields that
//!    exclude each other (`span` or `spans`, one source of derivatives) and choice names (from
//!    each enum's [`crate::fields::Choice`] list). CSV text of a table is read here, by the
//!    table's own reader, which names each cell; its rows then replace the text, so the table is
//!    read once.
//! 2. **Rules** ([`check`], on the typed model): each written once, next to the type that owns
//!    it, and called once from here. The range of every number comes from the one table of fields
//!    ([`crate::fields::FIELDS`], applied by [`crate::fields::check`]) in the owner's check; the
//!    rules across fields are the owners' too: [`crate::model::WindSpeed::check`] (`to` not below
//!    `from`), [`crate::model::Section::check`], [`crate::structure::assembly::validate`] (a
//!    deck's fields, spans, positions, segments and diaphragms, with
//!    [`crate::structure::section::geometry::check`] and
//!    [`crate::structure::segments::check_properties`]), [`crate::model::bridge::members`]
//!    (towers and stays, [`crate::structure::bridge::validate::check`]),
//!    [`crate::model::modal::check`] (a modal model's node tables) and
//!    [`crate::aero::DerivativeTable::validate`]. What stays here is what belongs to the model as a
//!    whole: the size guards ([`Limits`]), supports against the section's nodes, the loaded line,
//!    the followed modes, the method against the model's kind, and the scale of a flat plate.
//!    The builders (the deck's assembly, the bridge) run the same one copy of their rules, so
//!    that they refuse a bad typed input with the same message.
//!
//! When some groups have shape problems, the rest is still checked in the same round
//! ([`sound_part`]): the model without the single values that are wrong in themselves (a number
//! written as text, an unknown name) is parsed and checked, or, when that does not parse, the
//! model without the groups that have problems; so one round names every problem, as before
//! the rules moved out of the walk.
//!
//! The walk is hand-written rather than serde's own errors with `serde_path_to_error` or
//! `serde_ignored`: `serde_path_to_error` names the path of the first problem only (on
//! `{"deck": {"span": 300, "width": "40 m", "colour": "red"}, "mesh": {"strips": -1}}` it stops at
//! `deck.width`, where the walk names all four problems), and `serde_ignored` reports unknown
//! fields but stops at the first type error too; one round with every problem is what the page
//! and the command line promise (docs/model-format.md). The walk is also the smaller: the module
//! (`cargo build --release --target wasm32-unknown-unknown --lib --no-default-features`, before
//! wasm-bindgen) is 2 607 017 bytes with it, 2 792 105 with the walk removed and the typed parse
//! through `serde_path_to_error` (its wrapper is instantiated for every type of the model).

use serde_json::Value;

use crate::error::{Error, FieldError};
use crate::fields;
use crate::fields::num;
use crate::fields::Choice;
use crate::model::{AeroLoad, Method, Model, NamedSupport, Restraint, Support, TheodorsenKind};

/// Size guards. The page keeps the defaults; the command line can lift them (`--max-unknowns`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Largest number of spline unknowns 4 (strips + 1) (sections + 3) accepted.
    pub max_unknowns: usize,
    /// Largest number of wind speeds in a sweep.
    pub max_wind_speeds: usize,
    /// Largest number of natural modes asked for (also the largest mode number in `analysis.modes`).
    pub max_modes: usize,
    /// Largest number of rows of a measured derivative table (JSON rows, or CSV data rows: blank
    /// lines, comments and the header not counted), [`Limits::table_rows`].
    pub max_table_rows: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Limits { max_unknowns: 6000, max_wind_speeds: 10_000, max_modes: 200, max_table_rows: 10_000 }
    }
}

impl Limits {
    /// The defaults with the unknowns guard at the hard ceiling of the assembly
    /// ([`crate::structure::assembly::MAX_UNKNOWNS`]): what the analysis itself re-checks on a typed model,
    /// since the size policy (the default 6000, `--max-unknowns`) belongs to the caller of [`parse`].
    pub fn ceiling() -> Limits {
        Limits { max_unknowns: crate::structure::assembly::MAX_UNKNOWNS, ..Limits::default() }
    }

    /// The problem of a derivative table of `rows` rows at `path` beyond [`Limits::max_table_rows`]:
    /// the one row limit, for JSON rows (`derivatives.table.reduced_velocity`) and for CSV data
    /// rows counted before the text is read (`derivatives.table.csv`).
    pub fn table_rows(&self, path: &str, rows: usize) -> Option<FieldError> {
        (rows > self.max_table_rows).then(|| FieldError::new(path, format!("{rows} rows"), format!("the table may hold at most {} rows", self.max_table_rows)))
    }
}

/// A value wrong in itself, at `path`: a number (written as text, a fraction for a count) or a
/// name (an unknown field, a choice that does not exist).
struct Leaf {
    path: String,
    number: bool,
}

#[derive(Clone, Copy)]
enum Kind {
    Number,
    Count,
    Object,
    NumberList,
    CountList,
    Text,
    Any,
}

fn describe(v: &Value) -> String {
    match v {
        Value::String(s) => format!("\"{s}\""),
        Value::Array(a) if a.len() > 6 => format!("[... {} values]", a.len()),
        Value::Object(_) => "{...}".to_string(),
        other => other.to_string(),
    }
}

struct Walker {
    errors: Vec<FieldError>,
    /// Paths of single values that are wrong in themselves (a number written as text, an unknown
    /// name, a choice that does not exist): left out, the rest of their object still parses.
    leaves: Vec<Leaf>,
    /// The table read from `derivatives.table.csv`, when it reads: the typed parse takes it as
    /// rows and columns instead of reading the text again.
    csv_table: Option<crate::aero::DerivativeTable>,
}

impl Walker {
    fn err(&mut self, field: &str, value: impl std::fmt::Display, rule: &str) {
        self.errors.push(FieldError::new(field, value, rule));
    }

    /// As [`Walker::err`] for a value wrong in itself ([`Walker::leaves`]); `number`: a number.
    fn leaf(&mut self, field: &str, value: impl std::fmt::Display, rule: &str, number: bool) {
        self.leaves.push(Leaf { path: field.to_string(), number });
        self.err(field, value, rule);
    }

    /// Check that `obj` has only `fields`, that the required ones are present, and their types.
    fn object(&mut self, path: &str, v: &Value, fields: &[(&str, Kind, bool)]) {
        self.object_as(path, path, v, fields)
    }

    /// As [`Walker::object`] for an object whose numbers take their rules from the fields under
    /// `template` (one entry of a list, `deck.cross_section.plates`, or of a map, `deck.materials.*`).
    fn object_as(&mut self, path: &str, template: &str, v: &Value, fields: &[(&str, Kind, bool)]) {
        let Some(map) = v.as_object() else {
            self.err(path, describe(v), "must be an object");
            return;
        };
        for key in map.keys() {
            if !fields.iter().any(|(f, _, _)| f == key) {
                let names: Vec<&str> = fields.iter().map(|(f, _, _)| *f).collect();
                self.leaf(&join(path, key), describe(&map[key]), &format!("unknown field; expected one of {}", names.join(", ")), false);
            }
        }
        for (name, kind, required) in fields {
            let p = join(path, name);
            match map.get(*name) {
                None | Some(Value::Null) => {
                    if *required {
                        self.err(&p, "missing", "is required");
                    }
                }
                Some(x) => self.kind_as(&p, &join(template, name), x, *kind),
            }
        }
    }

    fn kind(&mut self, path: &str, v: &Value, kind: Kind) {
        self.kind_as(path, path, v, kind)
    }

    /// Check the type of `v` at `path` (a whole number as the field at `rule_path` counts).
    fn kind_as(&mut self, path: &str, rule_path: &str, v: &Value, kind: Kind) {
        match kind {
            Kind::Number => {
                if !v.is_number() {
                    let rule = if v.is_string() { "must be a number, not text (write 3.5e10, not \"35 GPa\")" } else { "must be a number" };
                    self.leaf(path, describe(v), rule, true);
                }
            }
            Kind::Count => {
                if v.as_u64().is_none() {
                    // Whole numbers from 0 or from 1, as the field counts (its range rule, from
                    // the field table, is the typed check's: `towers.sections` counts from 1).
                    let template: String = rule_path.split('[').enumerate().map(|(k, part)| if k == 0 { part } else { part.split_once(']').map_or(part, |p| p.1) }).collect();
                    let least = if fields::find(&template).is_some_and(|f| f.rule == fields::Rule::AtLeastOne) { 1 } else { 0 };
                    self.leaf(path, describe(v), &format!("must be a whole number, at least {least}"), true);
                }
            }
            Kind::Object => {
                if !v.is_object() {
                    self.err(path, describe(v), "must be an object");
                }
            }
            Kind::Text => {
                if !v.is_string() {
                    self.leaf(path, describe(v), "must be text", false);
                }
            }
            Kind::NumberList | Kind::CountList => match v.as_array() {
                None => self.err(path, describe(v), "must be a list"),
                Some(a) => {
                    for (i, x) in a.iter().enumerate() {
                        let p = format!("{path}[{i}]");
                        match kind {
                            Kind::NumberList => self.kind(&p, x, Kind::Number),
                            _ => self.kind(&p, x, Kind::Count),
                        }
                    }
                }
            },
            Kind::Any => {}
        }
    }

    /// `v`, if given, is the JSON name of one of `T`'s values.
    fn choice<T: Choice>(&mut self, path: &str, v: Option<&Value>) {
        if let Some(v) = v {
            if v.as_str().and_then(T::from_name).is_none() {
                self.leaf(path, describe(v), &format!("must be one of {}", T::names().join(", ")), false);
            }
        }
    }
}

/// The numeric fields directly inside `parent` as the walker checks them: name, kind, and
/// required when they have no default ([`crate::fields::FIELDS`]).
fn numeric(parent: &str) -> Vec<(&'static str, Kind, bool)> {
    fields::children(parent)
        .map(|f| (fields::name(f), if f.integer { Kind::Count } else { Kind::Number }, f.default == fields::Absent::Required))
        .collect()
}

fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

/// Parse and validate a model: every problem at once as [`Error::Invalid`], or the typed model
/// with plausibility warnings.
///
/// The shape comes first ([`walk`]); a model whose shape is sound is parsed into its types once
/// and its rules checked ([`check`]). When some groups are not sound, the groups that do not need
/// them are parsed and checked all the same ([`sound_part`]), so one round names every problem.
pub fn parse(value: &Value, limits: &Limits) -> Result<(Model, Vec<String>), Error> {
    let Walked { mut errors, leaves, csv_table } = walk(value, limits);
    let mut resolved = match value.as_object().and_then(modal_names) {
        Some(Ok(v)) => v,
        _ => value.clone(),
    };
    // A CSV table is read once, by the walk: its rows and columns replace the text.
    if let (Some(table), Some(Value::Object(t))) = (csv_table, resolved.pointer_mut("/derivatives/table")) {
        t.remove("csv");
        t.insert("reduced_velocity".into(), serde_json::json!(table.reduced_velocity));
        t.insert("columns".into(), serde_json::json!(table.columns));
    }
    if !errors.is_empty() {
        let mut more = sound_part(&resolved, &errors, &leaves, limits);
        as_written(value, &mut more);
        errors.extend(more);
        return Err(Error::Invalid(errors));
    }
    let mut model: Model = serde_json::from_value(resolved)
        .map_err(|e| Error::Invalid(vec![FieldError::new("model", "{...}", e.to_string())]))?;
    // Beam properties are built into their section once, here; what no section reaches is
    // named by the same build in `check`.
    if let Some(d) = model.deck.as_mut().filter(|d| d.beam.is_some() && d.cross_section.is_none()) {
        if let Ok(built) = crate::structure::section::beam::build_deck(d) {
            *d = built;
        }
    }
    let mut warnings = match check(&model, limits) {
        Err(Error::Invalid(mut list)) => {
            as_written(value, &mut list);
            return Err(Error::Invalid(list));
        }
        other => other?,
    };
    crate::linalg::sort::sort(&mut warnings);
    warnings.dedup();
    Ok((model, warnings))
}

/// Top-level groups whose rules read another group: left out of [`sound_part`] when that one is
/// (the mesh, supports, loaded line and towers are checked against the deck, the followed modes of
/// `analysis` against a modal model's modes).
const NEEDS: [(&str, &str); 8] = [
    ("mesh", "deck"),
    ("supports", "deck"),
    ("loaded_line", "deck"),
    ("towers", "deck"),
    ("cables", "deck"),
    ("stay_layouts", "deck"),
    ("deck", "mesh"),
    ("analysis", "modal"),
];

/// The first name of a path: `deck` for `deck.spans[2]`, `towers` for `towers[0].at`.
fn group(field: &str) -> &str {
    field.split(['.', '[']).next().unwrap_or(field)
}

/// The typed rules of what is sound in `root` when the walk found problems (`errors`): the model
/// without the values wrong in themselves (`leaves`: each left out, its object parsed without it)
/// parsed and [`check`]ed, or, when that does not parse, without every group that has a problem
/// (and those that need it, [`NEEDS`]). Problems at or under a path the walk named are its own.
fn sound_part<'a>(root: &Value, errors: &'a [FieldError], leaves: &'a [Leaf], limits: &Limits) -> Vec<FieldError> {
    let Some(map) = root.as_object() else { return Vec::new() };
    let named = |e: &FieldError| {
        errors.iter().any(|w| e.field == w.field || e.field.strip_prefix(w.field.as_str()).is_some_and(|rest| rest.starts_with(['.', '['])))
    };
    let typed = |value: Value, keep: &dyn Fn(&FieldError) -> bool| -> Option<Vec<FieldError>> {
        let model = serde_json::from_value::<Model>(value).ok()?;
        Some(match check(&model, limits) {
            Err(Error::Invalid(list)) => list.into_iter().filter(|e| !named(e) && keep(e)).collect(),
            _ => Vec::new(),
        })
    };
    let broken_by = |list: Vec<&'a str>| {
        let mut broken = list;
        while let Some(&(g, _)) = NEEDS.iter().find(|(g, need)| broken.contains(need) && !broken.contains(g)) {
            broken.push(g);
        }
        broken
    };
    let without = |broken: &[&str]| -> Value {
        Value::Object(map.iter().filter(|(k, _)| !broken.contains(&k.as_str())).map(|(k, v)| (k.clone(), v.clone())).collect())
    };
    let all = broken_by(errors.iter().map(|e| group(&e.field)).collect());
    if all.iter().any(|g| g.is_empty() || *g == "model") {
        return Vec::new();
    }
    // The groups with a problem beyond a single value left out, and those single values. A
    // number left out reads as its default (0 for a deck's), so in its group only the range rules
    // of the other numbers are sure (each a problem of its value alone), not the rules across them.
    let structural = broken_by(errors.iter().filter(|e| !leaves.iter().any(|l| l.path == e.field)).map(|e| group(&e.field)).collect());
    let numbers_left_out = broken_by(leaves.iter().filter(|l| l.number).map(|l| group(&l.path)).collect());
    let mut repaired = without(&structural);
    for leaf in leaves {
        remove(&mut repaired, &leaf.path);
    }
    let keep = |e: &FieldError| {
        let g = group(&e.field);
        !structural.contains(&g) && (!numbers_left_out.contains(&g) || fields::Rule::is_range_words(&e.rule))
    };
    if let Some(list) = typed(repaired, &keep) {
        return list;
    }
    typed(without(&all), &|e| !all.contains(&group(&e.field))).unwrap_or_default()
}

/// The steps of a path (`deck.cross_section.plates[2].thickness`: `deck`, `cross_section`,
/// `plates`, `2`, `thickness`).
fn steps(path: &str) -> Vec<&str> {
    let mut parts: Vec<&str> = Vec::new();
    for dotted in path.split('.') {
        match dotted.find('[') {
            Some(i) => {
                parts.push(&dotted[..i]);
                parts.extend(dotted[i..].split(['[', ']']).filter(|p| !p.is_empty()));
            }
            None => parts.push(dotted),
        }
    }
    parts
}

/// The value at `path` in `v`, if it is there.
fn at<'v>(v: &'v Value, path: &str) -> Option<&'v Value> {
    steps(path).into_iter().try_fold(v, |here, p| match here {
        Value::Object(m) => m.get(p),
        Value::Array(a) => p.parse::<usize>().ok().and_then(|i| a.get(i)),
        _ => None,
    })
}

/// Each range problem's value as the model writes it (`0.0`, `1e-300`), where its path holds
/// that number in `root` (the typed checks print the typed value, `0`; a number alone against
/// its field's range reads best as the user wrote it, as the messages always have).
fn as_written(root: &Value, errors: &mut [FieldError]) {
    for e in errors.iter_mut().filter(|e| fields::Rule::is_range_words(&e.rule)) {
        if let (Some(x), Ok(typed)) = (at(root, &e.field).filter(|x| x.is_number()), e.value.parse::<f64>()) {
            if x.as_f64() == Some(typed) {
                e.value = x.to_string();
            }
        }
    }
}

/// Remove the value at `path` (`deck.cross_section.plates[2].thickness`) from `v`, if it is there.
fn remove(v: &mut Value, path: &str) {
    let parts = steps(path);
    let Some((last, front)) = parts.split_last() else { return };
    let mut here = v;
    for p in front {
        let next = match here {
            Value::Object(m) => m.get_mut(*p),
            Value::Array(a) => p.parse::<usize>().ok().and_then(|i| a.get_mut(i)),
            _ => None,
        };
        let Some(next) = next else { return };
        here = next;
    }
    match here {
        Value::Object(m) => {
            m.remove(*last);
        }
        // A list keeps its length (the indices of the rest stay as written): its bad item
        // becomes a value the list's type refuses, so the fallback leaves the group out.
        Value::Array(a) => {
            if let Some(x) = last.parse::<usize>().ok().and_then(|i| a.get_mut(i)) {
                *x = Value::Null;
            }
        }
        _ => {}
    }
}

/// Every problem of the shape of the raw JSON: names, types, required fields and choices, group
/// by group (the rules are [`check`]'s).
/// What [`walk`] found: the problems, the single values among them ([`Walker::leaves`]), and the
/// table read from CSV text.
struct Walked {
    errors: Vec<FieldError>,
    leaves: Vec<Leaf>,
    csv_table: Option<crate::aero::DerivativeTable>,
}

fn walk(value: &Value, limits: &Limits) -> Walked {
    let mut w = Walker { errors: Vec::new(), leaves: Vec::new(), csv_table: None };
    use Kind::*;
    let mut top = numeric("");
    top.extend([
        ("name", Text, false),
        ("description", Text, false),
        ("deck", Object, false),
        ("section", Object, false),
        ("modal", Object, false),
        ("mesh", Object, false),
        ("supports", Object, false),
        ("derivatives", Object, false),
        ("aero_load", Any, false),
        ("analysis", Object, false),
        ("wind_speed", Object, false),
        ("towers", Any, false),
        ("cables", Any, false),
        ("stay_layouts", Any, false),
        ("buffeting", Object, false),
    ]);
    w.object("", value, &top);
    let Some(root) = value.as_object() else {
        return Walked { errors: w.errors, leaves: w.leaves, csv_table: None };
    };
    let kinds: Vec<&str> = ["deck", "section", "modal"].into_iter().filter(|k| root.get(*k).is_some()).collect();
    match kinds.as_slice() {
        [] => w.err("deck", "missing", "a model needs a deck (finite strips), a section (typical section) or a modal model (modes at nodes)"),
        [_] => {}
        [_, second, ..] => w.err(second, "{...}", &format!("give one of deck, section or modal: {} given, {}", kinds.join(" and "), not_all(kinds.len()))),
    }
    // A modal model's analysis.modes may name modes: resolved to numbers once, here and in parse.
    let resolved = modal_names(root);
    if let Some(Err(list)) = &resolved {
        w.errors.extend(list.iter().cloned());
    }
    let resolved_root = match &resolved {
        Some(Ok(v)) => v.as_object(),
        _ => None,
    };
    let root = resolved_root.unwrap_or(root);
    if let Some(m) = root.get("modal").filter(|d| d.is_object()) {
        w.modal(m);
    }
    let group = |name: &str| root.get(name).filter(|v| v.is_object());
    if let Some(d) = group("deck") {
        deck(&mut w, d);
    }
    if let Some(s) = group("section") {
        w.object("section", s, &numeric("section"));
    }
    if let Some(m) = group("mesh") {
        let mut f: Vec<_> = numeric("mesh").into_iter().filter(|f| f.0 != "sections").collect();
        f.extend([("sections", Any, false), ("nodal_lines", NumberList, false), ("knots", NumberList, false)]);
        w.object("mesh", m, &f);
        match m.get("sections") {
            Some(Value::Array(_)) => w.kind_as("mesh.sections", "mesh.sections", &m["sections"], CountList),
            Some(x) => w.kind("mesh.sections", x, Count),
            None => {}
        }
    }
    if let Some(s) = group("supports") {
        w.supports(s);
    }
    w.choice::<AeroLoad>("aero_load", root.get("aero_load"));
    if let Some(a) = group("analysis") {
        let mut f = numeric("analysis");
        f.extend([("method", Any, false), ("modes", CountList, false), ("damping", Any, false), ("steps", Any, false)]);
        w.object("analysis", a, &f);
        w.choice::<Method>("analysis.method", a.get("method"));
        w.choice::<crate::model::Damping>("analysis.damping", a.get("damping"));
        w.choice::<crate::model::Steps>("analysis.steps", a.get("steps"));
    }
    if let Some(s) = group("wind_speed") {
        w.wind_speed(s);
    }
    if let Some(d) = group("derivatives") {
        w.derivatives(d, limits);
    }
    w.bridge(root);
    if let Some(b) = group("buffeting") {
        w.buffeting(b);
    }
    Walked { errors: w.errors, leaves: w.leaves, csv_table: w.csv_table }
}

/// The flat plate's own fields (they do not belong in a cross-section deck).
const PLATE_FIELDS: [&str; 5] = ["width", "thickness", "young_modulus", "poisson_ratio", "density"];

/// Walk `deck`: a flat plate (its fields) or a cross-section with materials; one `span` or a
/// list of `spans`; diaphragms.
fn deck(w: &mut Walker, d: &Value) {
    use Kind::*;
    let Some(map) = d.as_object() else { return };
    let section = map.contains_key("cross_section");
    let beam = map.contains_key("beam");
    let mut f: Vec<(&str, Kind, bool)> = numeric("deck")
        .into_iter()
        .filter(|f| f.0 != "span")
        .map(|f| if (section || beam) && PLATE_FIELDS.contains(&f.0) && !(beam && f.0 == "width") { (f.0, Any, false) } else { f })
        .collect();
    f.extend([("span", Number, false), ("spans", Any, false), ("diaphragms", Any, false), ("segments", Any, false), ("knots_at_changes", Any, false)]);
    if section {
        f.extend([("cross_section", Object, true), ("materials", Object, true), ("beam", Any, false)]);
    } else if beam {
        f.extend([("beam", Object, true), ("materials", Object, true), ("cross_section", Any, false)]);
    } else {
        // A flat plate names no materials itself; its towers and stays do.
        f.push(("materials", Object, false));
        f.push(("beam", Object, false));
    }
    w.object("deck", d, &f);
    if section && beam {
        w.err("deck.beam", "{...}", "give a cross_section or beam properties, not both (the beam's section is built)");
    } else if section || beam {
        let (kind, rule) = if beam {
            ("beam", "belongs to a flat plate deck: a beam deck's properties and material give it")
        } else {
            ("cross_section", "belongs to a flat plate deck: a cross-section's plates and materials give it")
        };
        for name in PLATE_FIELDS.iter().filter(|n| map.contains_key(**n) && !(kind == "beam" && **n == "width")) {
            w.err(&format!("deck.{name}"), describe(&map[*name]), rule);
        }
    }
    if let Some(b) = map.get("beam").filter(|b| b.is_object()) {
        beam_walk(w, "deck.beam", b);
    }
    match (map.get("span"), map.get("spans")) {
        (None, None) => w.err("deck.span", "missing", "is required (or deck.spans, a list of span lengths)"),
        (Some(_), Some(_)) => w.err("deck.spans", "[...]", "give deck.span or deck.spans, not both"),
        (None, Some(Value::Array(list))) => {
            for (k, x) in list.iter().enumerate() {
                w.kind_as(&format!("deck.spans[{k}]"), "deck.span", x, Number);
            }
        }
        (None, Some(other)) => w.err("deck.spans", describe(other), "must be a list of span lengths [m]"),
        _ => {}
    }
    match map.get("diaphragms") {
        Some(Value::String(_)) => w.choice::<crate::model::NamedDiaphragms>("deck.diaphragms", map.get("diaphragms")),
        Some(Value::Array(_)) => w.kind("deck.diaphragms", &map["diaphragms"], NumberList),
        Some(other) => w.err("deck.diaphragms", describe(other), "must be supports, none, continuous or a list of positions y [m]"),
        None => {}
    }
    if let Some(c) = map.get("cross_section").filter(|c| c.is_object()) {
        const P: &str = "deck.cross_section";
        w.object(P, c, &[("nodes", Any, true), ("plates", Any, true), ("line_masses", Any, false)]);
        match c.get("nodes") {
            Some(Value::Array(nodes)) => {
                for (k, n) in nodes.iter().enumerate() {
                    let p = format!("{P}.nodes[{k}]");
                    match n.as_array() {
                        Some(xz) if xz.len() == 2 => w.kind(&p, n, NumberList),
                        _ => w.err(&p, describe(n), "must be a pair [x, z] of numbers [m]"),
                    }
                }
            }
            Some(other) => w.err(&format!("{P}.nodes"), describe(other), "must be a list of nodes [x, z]"),
            None => {}
        }
        for (list, fields) in [
            ("plates", vec![("from", Count, true), ("to", Count, true), ("thickness", Number, true), ("material", Text, true), ("strips", Count, false)]),
            ("line_masses", vec![("node", Count, true), ("mass", Number, true), ("mass_moment", Number, false)]),
        ] {
            match c.get(list) {
                Some(Value::Array(items)) => {
                    for (i, item) in items.iter().enumerate() {
                        w.object_as(&format!("{P}.{list}[{i}]"), &format!("{P}.{list}"), item, &fields);
                    }
                }
                Some(other) => w.err(&format!("{P}.{list}"), describe(other), "must be a list of objects"),
                None => {}
            }
        }
    }
    if let Some(Value::Object(materials)) = map.get("materials") {
        let fields = numeric("deck.materials.*");
        for (name, m) in materials {
            w.object_as(&format!("deck.materials.{name}"), "deck.materials.*", m, &fields);
        }
    }
    w.choice::<crate::structure::segments::KnotsAtChanges>("deck.knots_at_changes", map.get("knots_at_changes"));
    match map.get("segments") {
        Some(Value::Array(list)) => {
            for (k, item) in list.iter().enumerate() {
                segment(w, &format!("deck.segments[{k}]"), item);
            }
        }
        Some(other) => w.err("deck.segments", describe(other), "must be a list of segments"),
        None => {}
    }
}

/// Walk a beam deck's properties at `path` (`deck.beam` or `deck.segments[k].beam`): its numbers
/// (rules of `deck.beam.*`), its material's name and the soft wall's choice.
fn beam_walk(w: &mut Walker, path: &str, b: &Value) {
    let mut fields = numeric("deck.beam");
    fields.extend([("material", Kind::Text, true), ("soft_wall", Kind::Any, false)]);
    w.object_as(path, "deck.beam", b, &fields);
    w.choice::<crate::structure::section::beam::SoftWall>(&format!("{path}.soft_wall"), b.get("soft_wall"));
}

/// Walk one of `deck.segments`: where it applies, and the properties it changes.
fn segment(w: &mut Walker, path: &str, item: &Value) {
    use Kind::*;
    const P: &str = "deck.segments";
    let mut fields = numeric(P);
    fields.extend([("name", Text, false), ("spans", CountList, false), ("materials", Object, false), ("plates", Any, false), ("line_masses", Any, false), ("beam", Object, false)]);
    w.object_as(path, P, item, &fields);
    let Some(map) = item.as_object() else { return };
    if let Some(b) = map.get("beam").filter(|b| b.is_object()) {
        beam_walk(w, &format!("{path}.beam"), b);
    }
    if let Some(Value::Object(materials)) = map.get("materials") {
        let fields = numeric("deck.materials.*");
        for (name, m) in materials {
            w.object_as(&format!("{path}.materials.{name}"), "deck.materials.*", m, &fields);
        }
    }
    for (list, template, fields) in [
        ("plates", "deck.segments.plates", {
            let mut f = numeric("deck.segments.plates");
            f.push(("material", Text, false));
            f
        }),
        ("line_masses", "deck.cross_section.line_masses", vec![("node", Count, true), ("mass", Number, true), ("mass_moment", Number, false)]),
    ] {
        match map.get(list) {
            Some(Value::Array(items)) => {
                for (i, x) in items.iter().enumerate() {
                    w.object_as(&format!("{path}.{list}[{i}]"), template, x, &fields);
                }
            }
            Some(other) => w.err(&format!("{path}.{list}"), describe(other), "must be a list of objects"),
            None => {}
        }
    }
}

impl Walker {
    /// `towers`, `cables` and `stay_layouts`: lists of objects, each with its fields, types and
    /// names (their rules against the deck come with the typed check).
    fn bridge(&mut self, root: &serde_json::Map<String, Value>) {
        use crate::model::{LayoutKind, Side, Translation};
        use Kind::*;
        for (name, extra) in [
            ("towers", vec![("name", Text, false), ("legs", CountList, true), ("material", Text, true), ("connection", Any, false), ("cross_beams", Any, false), ("segments", Any, false)]),
            ("cables", vec![("material", Text, true)]),
            (
                "stay_layouts",
                vec![("layout", Any, true), ("side", Any, false), ("legs", CountList, false), ("nodes", CountList, false), ("material", Text, true)],
            ),
        ] {
            let Some(v) = root.get(name) else { continue };
            let Some(list) = v.as_array() else {
                self.err(name, describe(v), "must be a list");
                continue;
            };
            let mut f = numeric(name);
            f.extend(extra);
            for (i, item) in list.iter().enumerate() {
                let path = format!("{name}[{i}]");
                self.object(&path, item, &f);
                let Some(obj) = item.as_object() else { continue };
                match name {
                    "towers" => {
                        match obj.get("connection") {
                            Some(Value::Array(a)) => {
                                for (k, t) in a.iter().enumerate() {
                                    self.choice::<Translation>(&format!("{path}.connection[{k}]"), Some(t));
                                }
                            }
                            Some(other) => self.err(&format!("{path}.connection"), describe(other), "must be a list of \"u\", \"v\", \"w\""),
                            None => {}
                        }
                        for (list, what) in [("cross_beams", "cross-beams"), ("segments", "leg segments")] {
                            match obj.get(list) {
                                Some(Value::Array(a)) => {
                                    for (k, b) in a.iter().enumerate() {
                                        self.object(&format!("{path}.{list}[{k}]"), b, &numeric(&format!("towers.{list}")));
                                    }
                                }
                                Some(other) => self.err(&format!("{path}.{list}"), describe(other), &format!("must be a list of {what}")),
                                None => {}
                            }
                        }
                    }
                    "stay_layouts" => {
                        self.choice::<LayoutKind>(&format!("{path}.layout"), obj.get("layout"));
                        self.choice::<Side>(&format!("{path}.side"), obj.get("side"));
                    }
                    _ => {}
                }
            }
        }
    }

    /// `supports`: a `start` and an `end`, each a support name or `{"restrain": [...]}`.
    fn supports(&mut self, s: &Value) {
        self.object("supports", s, &[("start", Kind::Any, true), ("end", Kind::Any, true), ("interior", Kind::Any, false)]);
        for end in ["start", "end"] {
            self.support(&format!("supports.{end}"), s.get(end));
        }
        match s.get("interior") {
            Some(Value::Array(list)) => {
                for (k, x) in list.iter().enumerate() {
                    self.support(&format!("supports.interior[{k}]"), Some(x));
                }
            }
            other => self.support("supports.interior", other),
        }
    }

    /// One support: a name, `{"restrain": [...], "nodes": [...]}` or `{"support": name, "nodes": [...]}`.
    fn support(&mut self, p: &str, v: Option<&Value>) {
        match v {
            Some(Value::String(_)) => self.choice::<NamedSupport>(p, v),
            Some(o @ Value::Object(map)) if map.contains_key("support") => {
                self.object(p, o, &[("support", Kind::Any, true), ("nodes", Kind::CountList, true)]);
                self.choice::<NamedSupport>(&format!("{p}.support"), map.get("support"));
            }
            Some(o @ Value::Object(_)) => self.restraints(p, o),
            Some(other) => self.err(
                p,
                describe(other),
                &format!(
                    "must be one of {}, {{\"restrain\": [...]}} or {{\"support\": name, \"nodes\": [...]}}",
                    NamedSupport::names().join(", ")
                ),
            ),
            None => {}
        }
    }

    /// A custom support at `path`: `{"restrain": [names of restrained quantities], "nodes": [...]}`.
    fn restraints(&mut self, path: &str, o: &Value) {
        self.object(path, o, &[("restrain", Kind::Any, true), ("nodes", Kind::CountList, false)]);
        match o.get("restrain") {
            Some(Value::Array(a)) => {
                for (i, r) in a.iter().enumerate() {
                    self.choice::<Restraint>(&format!("{path}.restrain[{i}]"), Some(r));
                }
            }
            Some(other) => self.err(&format!("{path}.restrain"), describe(other), "must be a list of restrained quantities"),
            None => {}
        }
    }

    /// `wind_speed`: its numbers (`to` not below `from` is [`crate::model::WindSpeed::check`]'s).
    /// `buffeting` (issue 23): its objects, numbers, lists and choices.
    fn buffeting(&mut self, b: &Value) {
        use Kind::*;
        const P: &str = "buffeting";
        let mut f: Vec<(&str, Kind, bool)> = numeric(P).into_iter().filter(|f| !matches!(f.0, "wind_speeds" | "positions")).collect();
        f.extend([
            ("wind_speeds", NumberList, true),
            ("positions", NumberList, false),
            ("turbulence", Object, true),
            ("static_coefficients", Object, true),
            ("admittance", Object, false),
            ("frequency_hz", Object, false),
        ]);
        self.object(P, b, &f);
        if let Some(t) = b.get("turbulence").filter(|t| t.is_object()) {
            const T: &str = "buffeting.turbulence";
            self.object(T, t, &[("spectrum", Any, false), ("intensity", Object, true), ("length_scale", Object, true), ("coherence_decay", Object, false)]);
            self.choice::<crate::buffeting::Spectrum>("buffeting.turbulence.spectrum", t.get("spectrum"));
            for name in ["intensity", "length_scale", "coherence_decay"] {
                if let Some(c) = t.get(name).filter(|c| c.is_object()) {
                    let path = format!("{T}.{name}");
                    self.object(&path, c, &numeric(&path));
                }
            }
        }
        if let Some(c) = b.get("static_coefficients").filter(|c| c.is_object()) {
            self.object("buffeting.static_coefficients", c, &numeric("buffeting.static_coefficients"));
        }
        if let Some(a) = b.get("admittance").filter(|a| a.is_object()) {
            let mut f = numeric("buffeting.admittance");
            f.push(("kind", Any, false));
            self.object("buffeting.admittance", a, &f);
            self.choice::<crate::buffeting::AdmittanceKind>("buffeting.admittance.kind", a.get("kind"));
        }
        if let Some(g) = b.get("frequency_hz").filter(|g| g.is_object()) {
            self.object("buffeting.frequency_hz", g, &numeric("buffeting.frequency_hz"));
        }
    }

    fn wind_speed(&mut self, s: &Value) {
        self.object("wind_speed", s, &numeric("wind_speed"));
    }

    /// `derivatives`: Theodorsen's (which approximation), a measured table or quasi-steady
    /// coefficients, exactly one.
    fn derivatives(&mut self, d: &Value, limits: &Limits) {
        self.object("derivatives", d, &[("theodorsen", Kind::Any, false), ("table", Kind::Any, false), ("quasi_steady", Kind::Object, false)]);
        let given: Vec<&str> = ["theodorsen", "table", "quasi_steady"].into_iter().filter(|k| d.get(*k).is_some()).collect();
        match given.as_slice() {
            ["theodorsen"] => self.choice::<TheodorsenKind>("derivatives.theodorsen", d.get("theodorsen")),
            ["table"] => table(self, &d["table"], limits),
            ["quasi_steady"] => {
                if d["quasi_steady"].is_object() {
                    self.object(crate::aero::QUASI_STEADY_PATH, &d["quasi_steady"], &numeric(crate::aero::QUASI_STEADY_PATH));
                }
            }
            [] => {
                let kinds: Vec<String> = TheodorsenKind::names().iter().map(|n| format!("\"{n}\"")).collect();
                self.err("derivatives", "{}", &format!("give \"theodorsen\": {}, a \"table\" or \"quasi_steady\" coefficients", kinds.join(" | ")))
            }
            more => self.err("derivatives", "{...}", &format!("give one source of derivatives: {} given, {}", more.join(" and "), not_all(more.len()))),
        }
    }
}

/// "not both" or "not all three".
fn not_all(n: usize) -> &'static str {
    if n == 2 {
        "not both"
    } else {
        "not all three"
    }
}

/// The model with a modal model's `analysis.modes` names replaced by mode numbers (`None` when
/// there is nothing to resolve; unknown names as errors with their path).
fn modal_names(root: &serde_json::Map<String, Value>) -> Option<Result<Value, Vec<FieldError>>> {
    let list = root.get("analysis")?.get("modes")?.as_array()?;
    if !list.iter().any(Value::is_string) {
        return None;
    }
    let modes = root.get("modal")?.get("modes")?.as_array()?;
    let names: Vec<Option<&str>> = modes.iter().map(|m| m.get("name").and_then(Value::as_str)).collect();
    let mut numbers = Vec::new();
    let mut errors = Vec::new();
    for (i, v) in list.iter().enumerate() {
        match v.as_str() {
            None => numbers.push(v.clone()),
            Some(s) => match names.iter().position(|n| *n == Some(s)) {
                Some(k) => numbers.push(Value::from(k + 1)),
                None => {
                    let known: Vec<String> =
                        names.iter().enumerate().map(|(k, n)| n.map_or(format!("mode {}", k + 1), |n| format!("\"{n}\""))).collect();
                    errors.push(FieldError::new(
                        format!("analysis.modes[{i}]"),
                        format!("\"{s}\""),
                        format!("no mode of that name; the modes are {}", known.join(", ")),
                    ));
                    numbers.push(Value::from(1));
                }
            },
        }
    }
    if !errors.is_empty() {
        return Some(Err(errors));
    }
    let mut out = Value::Object(root.clone());
    out["analysis"]["modes"] = Value::Array(numbers);
    Some(Ok(out))
}

impl Walker {
    /// `modal`: names and types of the model and of each mode (the numbers' rules and the node
    /// table's consistency are [`crate::model::modal::check`]'s, on the typed model).
    fn modal(&mut self, m: &Value) {
        use Kind::*;
        let mut f = numeric("modal");
        f.extend([("positions", NumberList, true), ("modes", Any, true), ("integration", Any, false), ("segments", Any, false), ("axes", Object, false)]);
        self.object("modal", m, &f);
        self.choice::<crate::model::Integration>("modal.integration", m.get("integration"));
        match m.get("segments") {
            Some(Value::Array(list)) => {
                for (j, s) in list.iter().enumerate() {
                    self.object_as(&format!("modal.segments[{j}]"), "modal.segments", s, &numeric("modal.segments"));
                }
            }
            Some(other) => self.err("modal.segments", describe(other), "must be a list of segments {\"from\", \"to\", \"width\"}"),
            None => {}
        }
        match m.get("modes") {
            Some(Value::Array(list)) => {
                for (j, mode) in list.iter().enumerate() {
                    let mut f = numeric("modal.modes");
                    f.extend([("name", Text, false), ("lateral", NumberList, false), ("vertical", NumberList, false), ("torsion", NumberList, false)]);
                    self.object(&format!("modal.modes[{j}]"), mode, &f);
                }
            }
            Some(other) => self.err("modal.modes", describe(other), "must be a list of modes"),
            None => {}
        }
        if let Some(a) = m.get("axes").filter(|a| a.is_object()) {
            self.object("modal.axes", a, &[("along", Any, true), ("up", Any, true), ("wind_towards", Any, true), ("rotation", Any, false)]);
            for k in ["along", "up", "wind_towards"] {
                self.choice::<crate::model::modal::Axis>(&format!("modal.axes.{k}"), a.get(k));
            }
            self.choice::<crate::model::modal::RotationSense>("modal.axes.rotation", a.get("rotation"));
        }
    }
}

/// Walk `derivatives.table`: its fields and types; CSV text is read by the table's own reader
/// ([`crate::aero::DerivativeTable::from_csv`], every cell named by its path), since the typed
/// parse could only say that the text failed. The table's rules (rows increasing, columns of
/// equal length, the row limit) are the typed check's ([`crate::aero::DerivativeTable::validate`]).
fn table(w: &mut Walker, t: &Value, limits: &Limits) {
    use crate::aero::{DerivativeTable, Extrapolation, Interpolation, TableConvention, TABLE_PATH};
    use Kind::*;
    w.object(
        TABLE_PATH,
        t,
        &[
            ("convention", Any, true),
            ("interpolation", Any, false),
            ("extrapolation", Any, false),
            ("csv", Text, false),
            ("reduced_velocity", NumberList, false),
            ("columns", Object, false),
            ("axis", NumberList, false),
        ],
    );
    let Some(t) = t.as_object() else { return };
    w.choice::<TableConvention>(&format!("{TABLE_PATH}.convention"), t.get("convention"));
    w.choice::<Interpolation>(&format!("{TABLE_PATH}.interpolation"), t.get("interpolation"));
    w.choice::<Extrapolation>(&format!("{TABLE_PATH}.extrapolation"), t.get("extrapolation"));
    match (t.get("csv"), t.get("reduced_velocity")) {
        (Some(_), Some(_)) => w.err(TABLE_PATH, "{...}", "give either csv or reduced_velocity with columns, not both"),
        (Some(_), None) if t.contains_key("columns") => {
            w.err(TABLE_PATH, "{...}", "give either csv or reduced_velocity with columns, not both")
        }
        (None, None) => w.err(&format!("{TABLE_PATH}.reduced_velocity"), "missing", "a table needs reduced_velocity (with columns) or csv"),
        (Some(Value::String(text)), None) => {
            // The row limit before reading a cell (the typed check applies the same limit to
            // the rows the table holds).
            if let Some(e) = limits.table_rows(&format!("{TABLE_PATH}.csv"), crate::aero::table::csv_data_rows(text)) {
                w.errors.push(e);
            } else {
                match DerivativeTable::from_csv(text, TableConvention::ThisTool) {
                    Ok(table) => w.csv_table = Some(table),
                    Err(crate::Error::Invalid(list)) => w.errors.extend(list),
                    Err(other) => w.err(&format!("{TABLE_PATH}.csv"), "(text)", &other.to_string()),
                }
            }
        }
        (None, Some(Value::Array(_))) => {
            if let Some(columns) = t.get("columns").and_then(Value::as_object) {
                for (name, c) in columns {
                    w.kind(&format!("{TABLE_PATH}.columns.{name}"), c, NumberList);
                }
            }
        }
        _ => {} // wrong types, reported by `object` above
    }
}

/// Natural frequencies the analysis resolves, Hz (the longest bridges are near 0.03 Hz); below,
/// a slender deck's bending is lost to rounding against its membrane stiffness and the modes come
/// out at 0 Hz (stiffness below rounding) or the matrices overflow; no structure is there.
pub const FREQUENCY_RANGE_HZ: (f64, f64) = (1e-4, 1e6);

/// The problem of a positive, finite natural frequency `f` [Hz] at `path` outside
/// [`FREQUENCY_RANGE_HZ`] (a section's, a modal model's mode's); its range rule is the field's.
pub fn resolved_frequency(path: &str, f: f64) -> Option<FieldError> {
    let (lo, hi) = FREQUENCY_RANGE_HZ;
    (f > 0.0 && f.is_finite() && !(lo..=hi).contains(&f)).then(|| FieldError::new(path, num(f), format!("must lie in {lo:e} to {hi:e} Hz (check the units)")))
}

/// Smallest share of `mass_moment` left for the moment about the mass centre,
/// `I_alpha - m (x_alpha b)^2`: closer, the section's mass matrix is singular to rounding and its
/// modes come out at 0 Hz or at random (found by the robustness tests).
pub const MASS_MARGIN: f64 = 1e-6;

/// Largest ratio of the larger plan dimension of a deck to its thickness (the seed plate: 300).
pub const MAX_SLENDERNESS: f64 = 1e5;

/// Largest ratio of width to span or span to width of a deck.
pub const MAX_ASPECT: f64 = 1e4;

/// Scale rules of a deck whose fields are each in range: a plate (thinner than wide), a sane
/// aspect ratio, and a first bending frequency `f = pi/(2 L^2) sqrt(D/(rho t))`,
/// `D = E t^3 / (12 (1 - nu^2))` (a simply supported strip) in [`FREQUENCY_RANGE_HZ`].
fn deck_scale(d: &crate::model::Deck) -> Vec<FieldError> {
    let mut e = Vec::new();
    e.extend(crate::structure::segments::flat_thickness("deck.thickness", d.thickness, d.width));
    let slender = d.span.max(d.width) / d.thickness;
    if slender > MAX_SLENDERNESS {
        e.push(FieldError::new(
            "deck.thickness",
            num(d.thickness),
            format!(
                "max(span, width) / thickness = {slender:.3e}: must be at most {MAX_SLENDERNESS:e}; thinner, the bending \
                 stiffness is below rounding against the membrane stiffness and the modes come out at 0 Hz"
            ),
        ));
    }
    let aspect = d.width / d.span;
    if !(1.0 / MAX_ASPECT..=MAX_ASPECT).contains(&aspect) {
        e.push(FieldError::new(
            "deck.width",
            num(d.width),
            format!("width / span = {aspect:.3e}: must lie in {:e} to {:e}", 1.0 / MAX_ASPECT, MAX_ASPECT),
        ));
    }
    let rigidity = d.young_modulus * d.thickness.powi(3) / (12.0 * (1.0 - d.poisson_ratio * d.poisson_ratio));
    let f = std::f64::consts::PI / (2.0 * d.span * d.span) * (rigidity / (d.density * d.thickness)).sqrt();
    let (lo, hi) = FREQUENCY_RANGE_HZ;
    if !(f.is_finite() && (lo..=hi).contains(&f)) {
        e.push(FieldError::new(
            "deck",
            format!("span {} m, thickness {} m, E {} Pa, density {} kg/m3", num(d.span), num(d.thickness), num(d.young_modulus), num(d.density)),
            format!(
                "give a first bending frequency pi/(2 L^2) sqrt(E t^2/(12 (1 - nu^2) rho)) = {f:.3e} Hz, outside {lo:e} to {hi:e} Hz: \
                 beyond what the analysis resolves (check the units: SI, m, Pa, kg/m3)"
            ),
        ));
    }
    e
}

/// The checks of a flat plate deck beyond the structure step's own: its scale rules and
/// plausibility warnings. Its fields, spans, strips, given positions, segments and diaphragms are
/// the structure step's rules ([`crate::structure::assembly::validate`], the one copy, which the
/// deck's builder runs too).
fn check_plate(d: &crate::model::Deck, m: &crate::model::Mesh, e: &mut Vec<FieldError>, warnings: &mut Vec<String>) {
    if d.poisson_ratio > 0.45 && d.poisson_ratio < 0.5 {
        warnings.push(format!("deck.poisson_ratio = {}: above 0.45, nearly incompressible", num(d.poisson_ratio)));
    }
    if d.thickness > 0.0 && d.width > 0.0 && d.thickness < d.width / 1000.0 {
        warnings.push(format!(
            "deck.thickness = {}: thinner than 1/1000 of the width; the deck is a membrane and bending stiffness is tiny",
            num(d.thickness)
        ));
    }
    let before = e.len();
    if let Err(Error::Invalid(list)) = crate::structure::assembly::validate(d, m) {
        // The assembly's hard ceiling of unknowns is said by the size guard of [`check`].
        e.extend(list.into_iter().filter(|x| x.field != "mesh.sections" || !x.rule.contains("more than")));
    }
    let plate_fields = ["deck.span", "deck.spans", "deck.width", "deck.thickness", "deck.young_modulus", "deck.density", "deck.poisson_ratio"];
    if !e[before..].iter().any(|x| plate_fields.iter().any(|f| x.field.starts_with(f))) {
        // The scale rules on the longest span.
        let longest = d.span_lengths().iter().fold(0.0f64, |a, &b| a.max(b));
        e.extend(deck_scale(&crate::model::Deck { span: longest, ..d.clone() }));
    }
}

/// Nodal lines of a cross-section deck: its nodes, and each plate's lines inside it (strips - 1).
fn section_lines(section: &crate::model::CrossSection) -> usize {
    section.nodes.len().saturating_add(section.plates.iter().map(|p| p.strips.saturating_sub(1)).fold(0usize, |a, b| a.saturating_add(b)))
}

/// Spline unknowns the size limit counts: 4 per nodal line (u, v, w, theta) per spline
/// coefficient, of which there are `sections + 3` (cubic B3-splines).
fn spline_unknowns(lines: usize, sections: usize) -> usize {
    4usize.saturating_mul(lines).saturating_mul(sections.saturating_add(3))
}

/// A deck model's unknowns as [`check`] counts them against [`Limits::max_unknowns`] (nodal
/// lines: a flat plate's `strips + 1`, a cross-section's [`section_lines`]); None without a deck.
/// For the page's size warning (one rule, not a page formula).
pub fn deck_unknowns(model: &Model) -> Option<usize> {
    let d = model.deck.as_ref()?;
    let lines = d.cross_section.as_ref().map_or(model.mesh.strips.saturating_add(1), section_lines);
    Some(spline_unknowns(lines, model.mesh.sections))
}

/// Every rule of a typed model (see the module doc): the range of each number and the rules
/// across fields, each called once from here; also run by [`crate::analysis::run`] and
/// [`crate::analysis::modes`], since a typed model may hold NaN, infinities or a zero step that
/// JSON cannot. Returns plausibility warnings.
pub fn check(model: &Model, limits: &Limits) -> Result<Vec<String>, Error> {
    let mut f = Findings::default();
    // A deck given by its beam properties is checked as the section built from them (parse
    // builds it; a typed model that skipped parse is built here for its checks).
    let built_deck;
    let mut deck = model.deck.as_ref();
    if let Some(d) = deck {
        f.errors.extend(crate::structure::section::beam::check_segments(d));
        if d.beam.is_some() && d.cross_section.is_none() {
            match crate::structure::section::beam::build_deck(d) {
                Ok(built) => {
                    built_deck = built;
                    deck = Some(&built_deck);
                }
                Err(list) => {
                    f.errors.extend(list);
                    deck = None;
                }
            }
        }
    }
    if let Some(d) = deck {
        let mut e = std::mem::take(&mut f.errors);
        let mut warnings = std::mem::take(&mut f.warnings);
        let m = &model.mesh;
        let lines = match &d.cross_section {
            None => {
                check_plate(d, m, &mut e, &mut warnings);
                if let Some(line) = model.loaded_line {
                    if line > m.strips {
                        e.push(FieldError::new("loaded_line", line, format!("must be at most the number of strips ({})", m.strips)));
                    }
                }
                m.strips.saturating_add(1)
            }
            Some(section) => {
                let lines = section_lines(section);
                // The structure step's own checks: the section, its materials, spans and knots;
                // only when the size guard below passes (they lay out every nodal line: a plate
                // of 1e9 strips would fill the memory before the guard said a word).
                if 4usize.saturating_mul(lines).saturating_mul(m.sections.saturating_add(3)) <= limits.max_unknowns {
                    if let Err(Error::Invalid(list)) = crate::structure::assembly::validate(d, m) {
                        e.extend(list.into_iter().filter(|x| x.field != "mesh.sections" || !x.rule.contains("more than")));
                    }
                }
                let nodes = section.nodes.len();
                if let Some(line) = model.loaded_line {
                    if line >= nodes {
                        e.push(FieldError::new("loaded_line", line, format!("must name a node of the section (0 to {})", nodes.saturating_sub(1))));
                    }
                }
                lines
            }
        };
        let n = spline_unknowns(lines, m.sections);
        if n > limits.max_unknowns {
            e.push(FieldError::new(
                "mesh.sections",
                m.sections,
                format!(
                    "{} x {} sections make {} unknowns, above the limit of {} (the command line can lift it with --max-unknowns)",
                    if d.cross_section.is_none() { format!("{} strips", m.strips) } else { format!("{lines} nodal lines") },
                    m.sections,
                    n,
                    limits.max_unknowns
                ),
            ));
        }
        let nodes = d.cross_section.as_ref().map_or(lines, |c| c.nodes.len());
        let joints = d.spans.as_ref().map_or(0, |s| s.len().saturating_sub(1));
        let mut places: Vec<(String, &Support)> =
            vec![("supports.start".to_string(), &model.supports.start), ("supports.end".to_string(), &model.supports.end)];
        match &model.supports.interior {
            None => {}
            Some(crate::model::Interior::All(s)) => places.push(("supports.interior".to_string(), s)),
            Some(crate::model::Interior::Each(list)) => {
                if list.len() != joints {
                    e.push(FieldError::new(
                        "supports.interior",
                        format!("{} supports", list.len()),
                        format!("must hold one support per joint between spans ({joints}), or one for all"),
                    ));
                }
                places.extend(list.iter().enumerate().map(|(k, s)| (format!("supports.interior[{k}]"), s)));
            }
        }
        for (path, s) in places {
            if let Support::Custom { restrain, .. } = s {
                let mut seen = restrain.clone();
                crate::linalg::sort::sort(&mut seen);
                seen.dedup();
                if seen.len() != restrain.len() {
                    e.push(FieldError::new(
                        format!("{path}.restrain"),
                        serde_json::to_string(restrain).unwrap_or_default(),
                        "names a quantity twice",
                    ));
                }
            }
            if let Some(list) = s.nodes() {
                if list.is_empty() {
                    e.push(FieldError::new(format!("{path}.nodes"), "[]", "must name at least one node on bearings"));
                }
                for (i, &node) in list.iter().enumerate() {
                    if node >= nodes {
                        e.push(FieldError::new(format!("{path}.nodes[{i}]"), node, format!("no such node: the section has nodes 0 to {}", nodes.saturating_sub(1))));
                    }
                }
            }
        }
            f.errors = e;
        f.warnings = warnings;
    }
    if let Some(s) = &model.section {
        f.errors.extend(s.check());
    }
    if let Some(m) = &model.modal {
        f.modal(m, &model.analysis);
    }
    f.air_and_modes(model, limits);
    let (errors, warnings) = model.wind_speed.check(limits.max_wind_speeds);
    f.errors.extend(errors);
    f.warnings.extend(warnings);
    f.analysis(&model.analysis, limits);
    f.bridge(model);
    if let Some(b) = &model.buffeting {
        f.buffeting(model, b);
    }
    match &model.derivatives {
        crate::model::Derivatives::Table(t) => f.table(t, limits),
        crate::model::Derivatives::QuasiSteady(c) => f.quasi_steady(c),
        crate::model::Derivatives::Theodorsen(_) => {}
    }
    if f.errors.is_empty() {
        Ok(f.warnings)
    } else {
        Err(Error::Invalid(f.errors))
    }
}

/// Below this dead-load stress of a stay [Pa] (1 MPa) a warning says it was likely given in MPa:
/// working stresses of stays are 400-700 MPa, and even a lightly loaded stay carries far above 1 MPa.
const PLAUSIBLE_STAY_STRESS: f64 = 1.0e6;

/// What [`check`] found so far: errors stop the run, warnings do not.
#[derive(Default)]
struct Findings {
    errors: Vec<FieldError>,
    warnings: Vec<String>,
}

impl Findings {
    /// The field's rule from [`crate::fields::FIELDS`], if `value` breaks it.
    fn rule(&mut self, path: &str, value: f64) {
        self.errors.extend(fields::check(path, value));
    }

    fn error(&mut self, field: impl Into<String>, value: impl std::fmt::Display, rule: impl Into<String>) {
        self.errors.push(FieldError::new(field, value, rule));
    }

    /// The number of modes, the air density and the structural damping.
    fn air_and_modes(&mut self, model: &Model, limits: &Limits) {
        self.rule("modes", model.modes as f64);
        if model.modes > limits.max_modes {
            self.error("modes", model.modes, format!("must be at most {}", limits.max_modes));
        }
        self.rule("air_density", model.air_density);
        if model.air_density > 0.0 && (model.air_density - 1.225).abs() > 0.5 {
            self.warnings.push(format!("air_density = {} kg/m3: far from air at sea level (1.2 kg/m3)", num(model.air_density)));
        }
        self.rule("damping_ratio", model.damping_ratio);
    }

    /// The followed modes (numbered from 1, each once, within the limit) and the cut-off.
    fn analysis(&mut self, analysis: &crate::model::Analysis, limits: &Limits) {
        if let Some(modes) = &analysis.modes {
            if modes.is_empty() {
                self.error("analysis.modes", "[]", "must list at least one mode");
            }
            for (i, &m) in modes.iter().enumerate() {
                if m < 1 {
                    self.error(format!("analysis.modes[{i}]"), m, "mode numbers start at 1");
                }
                if m > limits.max_modes {
                    self.error(format!("analysis.modes[{i}]"), m, format!("must be at most {} (the limit of modes)", limits.max_modes));
                }
                if modes[..i].contains(&m) {
                    self.error(format!("analysis.modes[{i}]"), m, "is listed twice");
                }
            }
        }
        if let Some(c) = analysis.cutoff_hz {
            self.rule("analysis.cutoff_hz", c);
        }
        if analysis.method == crate::model::Method::FullMode && analysis.damping == Some(crate::model::Damping::Modal) {
            self.error("analysis.damping", "\"modal\"", "full-mode damps all unknowns, so its damping is Rayleigh's: give \"rayleigh\" or leave it out");
        }
    }

    /// Towers, stays and stay layouts: on a deck, multi-mode, each member against the deck
    /// ([`crate::model::bridge::members`]).
    fn bridge(&mut self, model: &Model) {
        if !crate::model::bridge::is_bridge(model) {
            return;
        }
        let Some(deck) = &model.deck else {
            self.error("towers", "[...]", "towers and stays stand with a deck, not with a section model");
            return;
        };
        if deck.beam.is_some() && deck.cross_section.is_none() {
            // Its section is not built (the beam's own errors say why): no nodes to stand on.
            return;
        }
        // A stay's working stress is hundreds of MPa; below 1 MPa it was likely given in MPa.
        let stresses = model.cables.iter().enumerate().map(|(i, c)| (format!("cables[{i}].stress"), c.stress));
        let stresses = stresses.chain(model.stay_layouts.iter().enumerate().map(|(i, l)| (format!("stay_layouts[{i}].stress"), l.stress)));
        for (field, stress) in stresses {
            if let Some(s) = stress.filter(|&s| s > 0.0 && s < PLAUSIBLE_STAY_STRESS) {
                self.warnings.push(format!("{field} = {} Pa: below 1 MPa, a stay's working stress is hundreds of MPa (given in MPa?)", num(s)));
            }
        }
        if let Some(geometry) = crate::model::bridge::geometry(deck, &model.mesh) {
            if let Err(Error::Invalid(list)) = crate::model::bridge::members(model, deck, &geometry) {
                self.errors.extend(list);
            }
        }
    }

    /// A modal model's own rules ([`crate::model::modal::check`]), its axes, and mode numbers in
    /// `analysis.modes` within its modes.
    fn modal(&mut self, m: &crate::model::ModalModel, analysis: &crate::model::Analysis) {
        self.errors.extend(crate::model::modal::check(m));
        if let Some(axes) = &m.axes {
            self.errors.extend(axes.check("modal.axes"));
        }
        if analysis.method == crate::model::Method::FullMode {
            self.error("analysis.method", "\"full_mode\"", "a modal model has only its modes: use multi_mode");
        }
        for (i, &k) in analysis.modes.iter().flatten().enumerate() {
            if k > m.modes.len() {
                self.error(format!("analysis.modes[{i}]"), k, format!("no such mode: the modal model has modes 1 to {}", m.modes.len()));
            }
        }
    }

    /// Quasi-steady coefficients: each finite, the depth ratio positive.
    /// The `buffeting` block: its own rules ([`crate::buffeting::Buffeting::check`]), then
    /// against the model: positions on the span (a section has none), the frequency grid against a section's or a
    /// modal model's frequencies (a deck's modes are checked when computed), and the modal
    /// model's one width.
    fn buffeting(&mut self, model: &Model, b: &crate::buffeting::Buffeting) {
        let (errors, warnings) = b.check();
        self.errors.extend(errors);
        self.warnings.extend(warnings);
        let span = if let Some(m) = &model.modal {
            m.positions.first().zip(m.positions.last()).map(|(a, z)| (*a, *z))
        } else if let Some(d) = &model.deck {
            let length = d.spans.as_ref().map_or(d.span, |s| s.iter().sum());
            Some((0.0, length))
        } else {
            None
        };
        match span {
            None if !b.positions.is_empty() => self.error(
                "buffeting.positions",
                format!("{} positions", b.positions.len()),
                "a section has no span (unit length, one point): leave positions out",
            ),
            Some((lo, hi)) => {
                for (i, &y) in b.positions.iter().enumerate() {
                    if y.is_finite() && !(lo..=hi).contains(&y) {
                        self.error(format!("buffeting.positions[{i}]"), num(y), format!("is outside the span ({} to {} m)", num(lo), num(hi)));
                    }
                }
            }
            None => {}
        }
        let modes: Option<Vec<f64>> = if let Some(s) = &model.section {
            Some([Some(s.heave_frequency_hz), Some(s.torsion_frequency_hz), s.lateral_frequency_hz].into_iter().flatten().collect())
        } else {
            model.modal.as_ref().map(|m| {
                let used = model.analysis.modes.clone().unwrap_or_else(|| (1..=m.modes.len()).collect());
                used.iter().filter_map(|&k| m.modes.get(k.wrapping_sub(1))).map(|x| x.frequency_hz).collect()
            })
        };
        if let Some(modes) = modes.filter(|m| m.iter().all(|f| f.is_finite() && *f > 0.0)) {
            self.errors.extend(b.check_modes(&modes));
        }
        if model.modal.as_ref().is_some_and(|m| !m.segments.is_empty()) {
            self.error("buffeting", "{...}", "with modal.segments (widths along the deck) is not implemented: the load is integrated with the one modal.width");
        }
    }

    fn quasi_steady(&mut self, c: &crate::aero::StaticCoefficients) {
        let p = crate::aero::QUASI_STEADY_PATH;
        for (name, v) in c.named() {
            self.rule(&format!("{p}.{name}"), v);
        }
    }

    /// A measured table: at most `max_table_rows` rows, then its own rules.
    fn table(&mut self, t: &crate::aero::DerivativeTable, limits: &Limits) {
        match limits.table_rows(&format!("{}.reduced_velocity", crate::aero::TABLE_PATH), t.reduced_velocity.len()) {
            Some(e) => self.errors.push(e),
            None => self.errors.extend(t.validate()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn seed() -> Value {
        crate::model::examples::example("seed-plate").unwrap()
    }

    /// The problems of `v` in one round, as `(path, rule)`.
    fn problems(v: &Value) -> Vec<(String, String)> {
        match parse(v, &Limits::default()) {
            Err(Error::Invalid(list)) => list.into_iter().map(|e| (e.field, e.rule)).collect(),
            Err(other) => panic!("not an input error: {other}"),
            Ok(_) => panic!("accepted"),
        }
    }

    fn has(list: &[(String, String)], field: &str, phrase: &str) -> bool {
        list.iter().any(|(f, r)| f == field && r.contains(phrase))
    }

    /// The rules that moved out of the walk to their types (`wind_speed.to` at least `from`, the
    /// table's rows, each number's range) still fire, with their paths, in the same round as the
    /// walk's own problems elsewhere and in the same group (a number written as text).
    #[test]
    fn moved_rules_fire_in_the_same_round_as_shape_problems() {
        let mut v = seed();
        v["colour"] = json!("red");
        v["deck"]["thickness"] = json!("1 m");
        v["deck"]["span"] = json!(0);
        v["mesh"]["sections"] = json!(0);
        v["wind_speed"] = json!({"from": 50, "to": 10, "step": 1});
        v["derivatives"] = json!({"table": {"convention": "this_tool", "reduced_velocity": [2, 1], "columns": {"H1": [0.1, 0.2]}}});
        let list = problems(&v);
        for (field, phrase) in [
            ("colour", "unknown field"),
            ("deck.thickness", "not text"),
            ("deck.span", "greater than 0"),
            ("mesh.sections", "at least 1"),
            ("wind_speed.to", "at least wind_speed.from (50)"),
            ("derivatives.table.reduced_velocity[1]", ""),
        ] {
            assert!(has(&list, field, phrase), "{field} ({phrase}) not in {list:?}");
        }
        // The thickness left out reads as 0: no rule of it beyond the walk's.
        assert_eq!(list.iter().filter(|(f, _)| f == "deck.thickness").count(), 1, "{list:?}");
    }

    /// A number left out of its group makes that group's rules across fields unsure: with the
    /// width written as text (left out, it reads as 0), a segment 0.5 m thick is not said to be
    /// thicker than the deck is wide, while the range of another field is still named.
    #[test]
    fn a_number_left_out_gives_no_rule_across_fields() {
        let mut v = seed();
        v["deck"]["width"] = json!("40 m");
        v["deck"]["density"] = json!(-1);
        v["deck"]["segments"] = json!([{"from": 0, "to": 100, "thickness": 0.5}]);
        let list = problems(&v);
        assert!(has(&list, "deck.width", "not text"), "{list:?}");
        assert!(has(&list, "deck.density", "greater than 0"), "{list:?}");
        assert!(list.iter().all(|(f, _)| !f.starts_with("deck.segments") && f != "deck"), "{list:?}");
    }

    /// A group whose shape is wrong beyond one value (spans not a list) is left out with the
    /// groups checked against it; the other groups' rules still fire, and nothing is said of a
    /// span the model did not write.
    #[test]
    fn a_broken_group_is_left_out_and_the_rest_still_checked() {
        let mut v = seed();
        v["deck"].as_object_mut().unwrap().remove("span");
        v["deck"]["spans"] = json!("300 m");
        v["wind_speed"] = json!({"from": 50, "to": 10});
        v["section"] = Value::Null;
        let list = problems(&v);
        assert!(has(&list, "deck.spans", "list of span lengths"), "{list:?}");
        assert!(has(&list, "wind_speed.to", "at least wind_speed.from"), "{list:?}");
        assert!(list.iter().all(|(f, _)| f != "deck.span"), "{list:?}");
    }

    /// CSV text is read once, by the walk: the parsed model holds the table the table's own
    /// reader gives (its rows and columns, with the model's interpolation), and a bad cell is
    /// named by its path.
    #[test]
    fn a_csv_table_is_read_once_with_its_paths() {
        let csv = "U/fB, H1, A2\n2, -1.0, 0.1\n4, -2.0, 0.2\n6, -3.5, 0.25";
        let mut v = seed();
        v["derivatives"] = json!({"table": {"convention": "this_tool", "interpolation": "linear", "csv": csv}});
        let (model, _) = parse(&v, &Limits::default()).unwrap();
        let crate::model::Derivatives::Table(t) = &model.derivatives else { panic!("not a table") };
        let read = crate::aero::DerivativeTable::from_csv(csv, crate::aero::TableConvention::ThisTool).unwrap();
        assert_eq!((&t.reduced_velocity, &t.columns), (&read.reduced_velocity, &read.columns));
        assert_eq!(t.interpolation, crate::aero::Interpolation::Linear);
        v["derivatives"]["table"]["csv"] = json!("U/fB, H1\n2, -1.0\n4, x");
        let list = problems(&v);
        assert!(list.iter().any(|(f, _)| f == "derivatives.table.columns.H1[1]"), "{list:?}");
    }
}
