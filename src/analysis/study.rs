//! What-if studies: the whole analysis ([`analysis::run`]) repeated while one numeric field of
//! the model varies linearly, and the paper's convergence grid (Table 3) as a study over the mesh.
//!
//! A parameter study takes a field by its JSON path (`deck.thickness`, `section.heave_frequency_hz`,
//! `damping_ratio`, `mesh.sections`, ...), `steps` values from `from` to `to` (linear, both ends
//! included), and at each value runs the unchanged analysis on the edited model. Each point reports
//! the critical flutter speed and frequency (or `null` with the reason), the divergence speed, and
//! the validation errors of that point: a value the model rules reject (e.g. `damping_ratio = 1.2`)
//! becomes an invalid point, not a failed study. Whole-number fields (`mesh.strips`,
//! `mesh.sections`, `modes`, `loaded_line`) are rounded and repeated values dropped. When the base
//! deck model lists `analysis.modes`, each point follows the modes of the same names (a wider deck
//! can put `symmetric heave 2` below `torsion 1` and renumber them); [`StudyOptions`] turns this off.
//!
//! Ready-made studies for the presets are data ([`suggested_studies`]). Varying `section.mass`
//! varies the mass only: `mass_moment` (I_alpha) is held, so the radius of gyration
//! `r^2 = I_alpha/(m b^2)` falls as the mass rises; this is the plain "what if the section were
//! heavier" question, and the mass ratio `mu = m/(pi rho b^2)` is the varied quantity. Likewise
//! `section.elastic_axis` moves the axis with `mass_moment` and `mass_offset` held.
//!
//! The convergence grid ([`convergence_grid`], [`table3`]) runs the paper's plate on strips
//! `1..4` x sections `4, 8, 12, 16, 20` for both spline discretisations of the line load and sets
//! each cell beside the paper's Table 3 (notes Sec. 8). In every cell the branches followed are the
//! modes named `symmetric heave 1` and `torsion 1` of that mesh (found by [`analysis::modes`]), so a
//! mesh that reorders the modes still couples the same two.

use serde::{Deserialize, Serialize};
use serde_json::Value;

use crate::analysis::{self, RunResult};
use crate::error::{Error, FieldError};
use crate::model::examples;
use crate::model::{AeroLoad, Model};
use crate::model::validate::{self, Limits};
use crate::Result;

/// Fewest and most points of a study.
pub const STEPS_RANGE: (usize, usize) = (2, 200);

/// Fields that may be absent from a model and varied from their documented default: path and
/// default value ([`crate::fields::FIELDS`]).
fn defaults() -> impl Iterator<Item = (&'static str, f64)> {
    crate::fields::FIELDS.iter().filter_map(|f| Some((f.path, f.default.value()?)))
}

/// One point of a study (read back by [`StudyPlan::finish`] when workers computed the points).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct StudyPoint {
    /// Value of the varied field.
    pub value: f64,
    /// Critical flutter speed U_f [m/s], `null` when there is none (see `reason`).
    pub critical_wind_speed: Option<f64>,
    /// Critical flutter frequency f_f [Hz].
    pub critical_frequency_hz: Option<f64>,
    /// How U_f was found, as in a single run's `flutter.critical_source`: `refined`,
    /// `interpolated` (approximate) or `upper_bound` (U_f is at most this speed); `null` with U_f.
    pub critical_source: Option<crate::flutter::CriticalSource>,
    /// Reduced frequency at flutter K_f = B omega_f / U_f [-].
    pub critical_reduced_frequency: Option<f64>,
    /// Static divergence speed U_d [m/s] within the range, or `null`.
    pub divergence_wind_speed: Option<f64>,
    /// Why `critical_wind_speed` is `null`, e.g. `no flutter in range up to 150 m/s`.
    pub reason: Option<String>,
    /// Validation errors of the model at this value (the point was not run).
    pub errors: Vec<FieldError>,
    /// Warnings of the run at this value.
    pub warnings: Vec<String>,
    /// The branches followed (mode number and name): a study that changes the mode order (a wider
    /// deck, another mesh) may make fixed `analysis.modes` follow other shapes.
    pub branches: Vec<FollowedMode>,
}

/// A branch followed at one point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FollowedMode {
    /// Mode number at this point.
    pub mode: usize,
    /// Its name, e.g. `torsion 1`.
    pub shape: String,
}

/// A whole study.
#[derive(Clone, Debug, Serialize)]
pub struct StudyResult {
    /// JSON path of the varied field.
    pub vary: String,
    /// First value asked for.
    pub from: f64,
    /// Last value asked for.
    pub to: f64,
    /// Number of values asked for (before rounding and dropping repeats of whole numbers).
    pub steps: usize,
    /// Whether the field is a whole number (values rounded, repeats dropped).
    pub integer: bool,
    /// Value of the field in the base model (its documented default if absent).
    pub base_value: f64,
    /// The points, in the order of the values.
    pub points: Vec<StudyPoint>,
    /// Whether the study was stopped by the progress callback before the last point.
    pub cancelled: bool,
    /// Notes on reading the study (e.g. the followed modes changed shape along it).
    pub notes: Vec<String>,
}

/// A ready-made study of a preset.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SuggestedStudy {
    /// JSON path of the varied field.
    pub vary: &'static str,
    /// First value.
    pub from: f64,
    /// Last value.
    pub to: f64,
    /// Number of values.
    pub steps: usize,
    /// What the study shows, one line.
    pub label: &'static str,
}

/// Ready-made studies of the preset `name` (see [`examples::NAMES`]); empty for an unknown name.
pub fn suggested_studies(name: &str) -> Vec<SuggestedStudy> {
    let s = |vary, from, to, steps, label| SuggestedStudy { vary, from, to, steps, label };
    match name {
        "seed-plate" | "seed-plate-full" => vec![
            s("deck.thickness", 0.5, 1.2, 8, "Plate thickness: frequencies and mass grow with t, U_f like t^1.5"),
            s("deck.width", 30.0, 50.0, 11, "Deck width: a wider deck is stiffer in torsion"),
            s("damping_ratio", 0.0, 0.02, 11, "Structural damping ratio: damping delays flutter"),
            s("mesh.sections", 4.0, 20.0, 5, "Spline sections along the span: convergence"),
        ],
        "box-girder" => vec![
            s("deck.span", 400.0, 800.0, 5, "Span: a longer box is softer in torsion and flutters lower"),
            s("damping_ratio", 0.0, 0.02, 5, "Structural damping ratio: damping delays flutter"),
        ],
        "two-span-plate" => vec![
            s("deck.thickness", 0.6, 1.0, 5, "Plate thickness: a thinner plate over two spans flutters in range"),
        ],
        "great-belt-box" => vec![
            s("deck.span", 400.0, 800.0, 5, "Span of the single-span stand-in: longer, softer in torsion"),
            s("damping_ratio", 0.0, 0.01, 5, "Structural damping ratio: damping delays flutter"),
        ],
        "stiff-deck" => vec![
            s("deck.span", 100.0, 400.0, 7, "Span: longer decks are softer in torsion and flutter in range"),
            s("deck.thickness", 0.2, 0.4, 5, "Deck thickness: a thinner deck flutters in range (U_f grows like t^1.5)"),
        ],
        "plate-section" => vec![
            s(
                "section.heave_frequency_hz",
                0.0189,
                0.1589,
                8,
                "Frequency ratio f_h/f_alpha from 0.09 to 0.78: flutter falls as the frequencies approach",
            ),
            s("section.mass", 0.5e5, 2.0e5, 7, "Mass ratio (mass only; mass_moment held, so r^2 falls)"),
            s("section.elastic_axis", -0.4, 0.4, 9, "Elastic-axis position a in half-widths behind mid-width"),
            s("section.torsion_damping_ratio", 0.0, 0.02, 5, "Torsional damping ratio"),
        ],
        "hodges-pierce" | "close-frequencies" => vec![
            s(
                "section.heave_frequency_hz",
                0.1,
                0.8,
                8,
                "Frequency ratio omega_h/omega_alpha from 0.1 to 0.8: flutter falls as the frequencies approach",
            ),
            s("section.mass", 40.0, 150.0, 12, "Mass ratio (mass only; mass_moment held, so r^2 falls)"),
            s("section.elastic_axis", -0.5, 0.3, 9, "Elastic-axis position a in half-widths behind mid-width"),
        ],
        "great-belt-modal" => vec![
            s(
                "modal.modes[1].frequency_hz",
                0.15,
                0.35,
                9,
                "Torsion frequency: a stiffer deck in torsion flutters later (f_alpha/f_h from 1.5 to 3.5)",
            ),
            s("damping_ratio", 0.0, 0.02, 5, "Structural damping ratio of both modes"),
            s("modal.elastic_axis", -0.3, 0.3, 7, "Axis of the modes' heave and rotation behind mid-width"),
        ],
        "great-belt-section" => vec![
            s("section.torsion_frequency_hz", 0.22, 0.34, 7, "Torsion frequency: a stiffer deck in torsion flutters later"),
            s("section.torsion_damping_ratio", 0.0, 0.01, 5, "Torsional damping ratio: damping delays flutter"),
        ],
        "kap-shui-mun" => vec![s(
            "wind_speed.to",
            350.0,
            550.0,
            5,
            "Sweep end: with flat-plate derivatives the bridge flutters near 365 m/s, far beyond the 95 m/s typhoon wind",
        )],
        _ => Vec::new(),
    }
}

/// Split a JSON path `a.b[2].c` into keys and indices.
enum Step {
    Key(String),
    Index(usize),
}

fn steps_of(path: &str) -> Option<Vec<Step>> {
    let mut out = Vec::new();
    for part in path.split('.') {
        let (name, rest) = match part.find('[') {
            Some(i) => (&part[..i], &part[i..]),
            None => (part, ""),
        };
        if name.is_empty() {
            return None;
        }
        out.push(Step::Key(name.to_string()));
        let mut rest = rest;
        while !rest.is_empty() {
            let close = rest.find(']')?;
            if !rest.starts_with('[') {
                return None;
            }
            out.push(Step::Index(rest[1..close].parse().ok()?));
            rest = &rest[close + 1..];
        }
    }
    Some(out)
}

fn get<'a>(v: &'a Value, steps: &[Step]) -> Option<&'a Value> {
    steps.iter().try_fold(v, |v, s| match s {
        Step::Key(k) => v.get(k),
        Step::Index(i) => v.get(*i),
    })
}

/// Set the field at `steps` (creating missing objects on the way; the path was checked to exist
/// or to have a documented default).
fn set(v: &mut Value, steps: &[Step], x: Value) {
    let mut cur = v;
    for s in steps {
        cur = match s {
            Step::Key(k) => {
                if !cur.is_object() {
                    *cur = Value::Object(Default::default());
                }
                cur.as_object_mut().expect("made an object").entry(k.clone()).or_insert(Value::Null)
            }
            Step::Index(i) => match cur.get_mut(*i) {
                Some(c) => c,
                None => return,
            },
        };
    }
    *cur = x;
}

/// The value of field `vary` in `base`: its number, or its documented default when absent.
fn base_value(base: &Value, vary: &str) -> Result<f64> {
    let bad = |rule: String| Error::field("vary", vary, rule);
    let steps = steps_of(vary).ok_or_else(|| bad("is not a JSON path such as deck.thickness or analysis.modes[1]".into()))?;
    match get(base, &steps) {
        Some(Value::Number(n)) => n.as_f64().ok_or_else(|| bad("is not a finite number in the model".into())),
        Some(Value::Null) | None => {
            if let Some((_, d)) = defaults().find(|(p, _)| *p == vary) {
                // A default only where its parent makes sense: no section defaults on a deck.
                let parent_ok = match vary.split_once('.') {
                    Some(("section", _)) => base.get("section").is_some(),
                    _ => true,
                };
                if parent_ok {
                    return Ok(d);
                }
                return Err(bad("the model has no section".into()));
            }
            // Only the defaults this model could take (their parent is in it): not a section's on a deck.
            let applies = |p: &str| match p.rsplit_once('.') {
                None => true,
                Some(("wind_speed", _)) => true,
                Some(("mesh", _)) => base.get("deck").is_some(),
                Some((parent, _)) => steps_of(parent).and_then(|st| get(base, &st).cloned()).is_some_and(|v| !v.is_null()),
            };
            let known: Vec<&str> = defaults().map(|(p, _)| p).filter(|p| applies(p)).collect();
            Err(bad(format!(
                "names no numeric field of this model: vary a number it holds, or one of the fields it may leave out (they have defaults): {}",
                known.join(", ")
            )))
        }
        Some(other) => Err(bad(format!("names a field holding {}, not a number", kind_of(other)))),
    }
}

/// `mesh` and `wind_speed` are objects with every field required: when the base model leaves one
/// out, write it out with its documented defaults before setting one of its fields.
fn fill_default_parent(m: &mut Value, vary: &str) {
    let Some((parent, _)) = vary.split_once('.') else { return };
    if !matches!(parent, "mesh" | "wind_speed") || m.get(parent).is_some_and(|p| !p.is_null()) {
        return;
    }
    let mut obj = serde_json::Map::new();
    for (p, d) in defaults().filter(|(p, _)| p.starts_with(&format!("{parent}."))) {
        let key = &p[parent.len() + 1..];
        let v = if is_integer_field(p) { Value::from(d as u64) } else { Value::from(d) };
        obj.insert(key.to_string(), v);
    }
    m[parent] = Value::Object(obj);
}

fn kind_of(v: &Value) -> &'static str {
    match v {
        Value::Object(_) => "an object",
        Value::Array(_) => "a list",
        Value::String(_) => "text",
        Value::Bool(_) => "true/false",
        _ => "a number",
    }
}

fn is_integer_field(vary: &str) -> bool {
    crate::fields::find(vary).is_some_and(|f| f.integer) || vary.starts_with("analysis.modes[")
}

/// The values of a study: `steps` values from `from` to `to`, both included; whole numbers rounded,
/// repeats dropped.
pub fn values(from: f64, to: f64, steps: usize, integer: bool) -> Vec<f64> {
    let mut v: Vec<f64> = (0..steps)
        .map(|i| if i + 1 == steps { to } else { from + (to - from) * i as f64 / (steps - 1) as f64 })
        .collect();
    if integer {
        v = v.iter().map(|x| x.round()).collect();
        v.dedup();
    }
    v
}

/// Why a run found no critical speed, in words; `None` when it did.
pub fn no_flutter_reason(model: &Model, r: &RunResult) -> Option<String> {
    if r.flutter.critical_wind_speed.is_some() {
        return None;
    }
    if r.flutter.cancelled {
        return Some("the sweep was cancelled".into());
    }
    // A branch already unstable at the first wind speed gives a critical speed (an upper bound,
    // `flutter.critical_source`), so no null U_f has that reason.
    Some(format!("no flutter in range up to {} m/s", model.wind_speed.to))
}

/// Options of a study.
#[derive(Clone, Debug, PartialEq)]
pub struct StudyOptions {
    /// Size guards for every point.
    pub limits: Limits,
    /// When the base model lists `analysis.modes`, follow at every point the modes with the same
    /// names (e.g. `symmetric heave 1`, `torsion 1`) rather than the same numbers: a wider deck or
    /// another mesh reorders the modes, and the listed numbers would then couple other shapes.
    pub keep_shapes: bool,
}

impl Default for StudyOptions {
    fn default() -> Self {
        StudyOptions { limits: Limits::default(), keep_shapes: true }
    }
}

/// Names of the modes the base model lists in `analysis.modes`, if it lists them (deck only).
fn listed_shapes(model: &Model) -> Option<Vec<String>> {
    let list = model.analysis.modes.as_ref()?;
    model.deck.as_ref()?;
    let modes = analysis::modes(model).ok()?.modes;
    list.iter().map(|&n| modes.get(n.checked_sub(1)?).map(|m| m.shape.clone())).collect()
}

/// Replace `analysis.modes` of a point's model by the numbers of the modes named `shapes`; the
/// JSON is left as it is when a name is missing at this point (with a warning).
fn remap_modes(model_json: &mut Value, model: &Model, shapes: &[String], warnings: &mut Vec<String>) {
    let Ok(modes) = analysis::modes(model) else { return };
    let numbers: Option<Vec<usize>> =
        shapes.iter().map(|name| modes.modes.iter().find(|m| &m.shape == name).map(|m| m.number)).collect();
    match numbers {
        Some(n) => model_json["analysis"]["modes"] = serde_json::json!(n),
        None => warnings.push(format!(
            "not every mode of {shapes:?} exists at this value; analysis.modes kept by number"
        )),
    }
}

/// Run one point: the edited JSON, validated with `limits`, then [`analysis::run`].
/// `progress` is the run's (after each wind speed); `None` when it cancelled the run.
fn point(
    value: f64,
    model_json: &Value,
    options: &StudyOptions,
    shapes: Option<&[String]>,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Option<StudyPoint> {
    let limits = &options.limits;
    let mut p = StudyPoint {
        value,
        critical_wind_speed: None,
        critical_frequency_hz: None,
        critical_source: None,
        critical_reduced_frequency: None,
        divergence_wind_speed: None,
        reason: None,
        errors: Vec::new(),
        warnings: Vec::new(),
        branches: Vec::new(),
    };
    let (model, warnings) = match validate::parse(model_json, limits) {
        Ok(x) => x,
        Err(Error::Invalid(list)) => {
            p.reason = Some("invalid model at this value".into());
            p.errors = list;
            return Some(p);
        }
        Err(e) => {
            p.reason = Some(e.to_string());
            return Some(p);
        }
    };
    p.warnings = warnings;
    let model = match shapes {
        Some(shapes) => {
            let mut json = model_json.clone();
            remap_modes(&mut json, &model, shapes, &mut p.warnings);
            match validate::parse(&json, limits) {
                Ok((m, _)) => m,
                Err(e) => {
                    p.reason = Some(format!("invalid model after matching the modes by name: {e}"));
                    return Some(p);
                }
            }
        }
        None => model,
    };
    match analysis::run(&model, progress) {
        Ok(r) if r.flutter.cancelled => return None,
        Ok(r) => {
            p.critical_wind_speed = r.flutter.critical_wind_speed;
            p.critical_frequency_hz = r.flutter.critical_frequency_hz;
            p.critical_source = r.flutter.critical_source;
            p.critical_reduced_frequency = r.flutter.critical_reduced_frequency;
            p.divergence_wind_speed = r.flutter.divergence_wind_speed;
            p.reason = no_flutter_reason(&model, &r);
            p.branches = r.flutter.branches.iter().map(|b| FollowedMode { mode: b.mode, shape: b.shape.clone() }).collect();
            p.warnings.extend(r.warnings);
        }
        Err(Error::Invalid(list)) => {
            p.reason = Some("invalid model at this value".into());
            p.errors = list;
        }
        Err(e) => p.reason = Some(format!("the analysis failed: {e}")),
    }
    Some(p)
}

/// A parameter study with the default [`StudyOptions`] (default [`Limits`], modes kept by name);
/// see [`study_with`].
pub fn study(
    base: &Value,
    vary: &str,
    from: f64,
    to: f64,
    steps: usize,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<StudyResult> {
    study_with(base, vary, from, to, steps, &StudyOptions::default(), progress)
}

/// Run the whole analysis at `steps` values of field `vary` from `from` to `to`.
///
/// The base model must be valid (its errors are returned as they are); `vary` must name a
/// numeric field of it or one with a documented default (the defaults of [`crate::fields::FIELDS`]); `from`, `to` finite;
/// `steps` in [`STEPS_RANGE`]. Errors carry the field paths `vary`, `from`, `to`, `steps`.
/// With `options.keep_shapes`, a base model listing `analysis.modes` has them matched by name at
/// every point (see [`StudyOptions`]). `progress(fraction)` is called after each point; returning
/// `false` stops the study (the result then says `cancelled` and holds the points done).
/// The fraction advances within each point with its sweep (after every wind speed), so a slow
/// (full-mode) point can be cancelled part-way; that point is then dropped.
pub fn study_with(
    base: &Value,
    vary: &str,
    from: f64,
    to: f64,
    steps: usize,
    options: &StudyOptions,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<StudyResult> {
    let plan = StudyPlan::new(base, vary, from, to, steps, options)?;
    let n = plan.len();
    let mut points = Vec::with_capacity(n);
    let mut cancelled = false;
    for i in 0..n {
        let mut inner = |f: f64| progress((i as f64 + f) / n as f64);
        let Some(p) = plan.point(i, &mut inner) else {
            // Cancelled inside this point's sweep: the partial point is dropped.
            cancelled = true;
            break;
        };
        points.push(p);
        if !progress((i + 1) as f64 / n as f64) {
            cancelled = i + 1 < n;
            break;
        }
    }
    Ok(plan.finish(points, cancelled))
}

/// A study checked and ready to run point by point, in any order and on any thread (each point
/// is its own analysis of its own edited model, so the points do not depend on each other):
/// [`study_with`] runs them in turn, [`super::study_threads`] over threads, the page over workers.
pub struct StudyPlan<'a> {
    base: &'a Value,
    vary: String,
    from: f64,
    to: f64,
    steps: usize,
    options: StudyOptions,
    base_value: f64,
    shapes: Option<Vec<String>>,
    integer: bool,
    path: Vec<Step>,
    values: Vec<f64>,
}

impl<'a> StudyPlan<'a> {
    /// Check the study's inputs (as [`study_with`] documents) and find its values.
    pub fn new(base: &'a Value, vary: &str, from: f64, to: f64, steps: usize, options: &StudyOptions) -> Result<StudyPlan<'a>> {
        let limits = &options.limits;
        let mut errors = Vec::new();
        for (name, x) in [("from", from), ("to", to)] {
            if !x.is_finite() {
                errors.push(FieldError::new(name, x, "must be a finite number"));
            }
        }
        if steps < STEPS_RANGE.0 || steps > STEPS_RANGE.1 {
            errors.push(FieldError::new("steps", steps, format!("must be from {} to {}", STEPS_RANGE.0, STEPS_RANGE.1)));
        }
        let base_value = match base_value(base, vary) {
            Ok(v) => Some(v),
            Err(Error::Invalid(mut list)) => {
                errors.append(&mut list);
                None
            }
            Err(e) => return Err(e),
        };
        if !errors.is_empty() {
            return Err(Error::Invalid(errors));
        }
        let base_value = base_value.expect("checked above");
        let (base_model, _) = validate::parse(base, limits)?;
        let shapes = if options.keep_shapes { listed_shapes(&base_model) } else { None };
        let integer = is_integer_field(vary);
        let path = steps_of(vary).expect("checked by base_value");
        let values = values(from, to, steps, integer);
        Ok(StudyPlan { base, vary: vary.to_string(), from, to, steps, options: options.clone(), base_value, shapes, integer, path, values })
    }

    /// Number of points (after rounding and dropping repeats of whole numbers).
    pub fn len(&self) -> usize {
        self.values.len()
    }

    /// Whether the study has no points (never, for a plan that was made).
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// Run point `i` (`0..len()`); `progress` is its sweep's (after each wind speed), `None` when
    /// it cancelled the run.
    pub fn point(&self, i: usize, progress: &mut dyn FnMut(f64) -> bool) -> Option<StudyPoint> {
        let x = self.values[i];
        let mut m = self.base.clone();
        fill_default_parent(&mut m, &self.vary);
        let json = if self.integer && x >= 0.0 {
            Value::from(x as u64)
        } else {
            serde_json::Number::from_f64(x).map(Value::Number).unwrap_or(Value::Null)
        };
        set(&mut m, &self.path, json);
        point(x, &m, &self.options, self.shapes.as_deref(), progress)
    }

    /// The study from its points (in the order of the values, a prefix of them when `cancelled`).
    pub fn finish(self, points: Vec<StudyPoint>, cancelled: bool) -> StudyResult {
        let vary = self.vary;
        let mut notes = Vec::new();
        let mut run_points = points.iter().filter(|p| !p.branches.is_empty());
        if let Some(first) = run_points.next() {
            let shapes = |p: &StudyPoint| p.branches.iter().map(|b| b.shape.clone()).collect::<Vec<_>>();
            let names = |p: &StudyPoint| p.branches.iter().map(|b| format!("mode {} ({})", b.mode, b.shape)).collect::<Vec<_>>();
            if let Some(other) = run_points.find(|p| shapes(p) != shapes(first)) {
                notes.push(format!(
                    "the branches followed change along the study: {} at {} = {}, {} at {} = {}; \
                     the critical speeds belong to different mode pairs",
                    names(first).join(", "),
                    vary,
                    first.value,
                    names(other).join(", "),
                    vary,
                    other.value
                ));
            }
        }
        let (from, to, steps, integer, base_value) = (self.from, self.to, self.steps, self.integer, self.base_value);
        StudyResult { vary, from, to, steps, integer, base_value, points, cancelled, notes }
    }
}

/// The study as CSV: a header and one row per point (empty cells for `null`).
pub fn study_csv(r: &StudyResult) -> String {
    let mut s = format!(
        "{},critical_wind_speed_m_s,critical_frequency_hz,critical_reduced_frequency,divergence_wind_speed_m_s,reason\n",
        r.vary
    );
    let cell = |x: Option<f64>| x.map(|v| format!("{v}")).unwrap_or_default();
    for p in &r.points {
        let mut reason = p.reason.clone().unwrap_or_default();
        if !p.errors.is_empty() {
            let e: Vec<String> = p.errors.iter().map(|e| e.to_string()).collect();
            reason = format!("{reason}: {}", e.join("; "));
        }
        s.push_str(&format!(
            "{},{},{},{},{},\"{}\"\n",
            p.value,
            cell(p.critical_wind_speed),
            cell(p.critical_frequency_hz),
            cell(p.critical_reduced_frequency),
            cell(p.divergence_wind_speed),
            reason.replace('"', "\"\"")
        ));
    }
    s
}

// ---------------------------------------------------------------------------------------------
// Convergence grid (the paper's Table 3)
// ---------------------------------------------------------------------------------------------

/// Strip counts of the paper's Table 3.
pub const TABLE3_STRIPS: [usize; 4] = [1, 2, 3, 4];
/// Section counts of the paper's Table 3.
pub const TABLE3_SECTIONS: [usize; 5] = [4, 8, 12, 16, 20];
/// The paper's Table 3 (notes Sec. 8): `[sections][strips - 1]` = (U_f [m/s], f_f [Hz]), printed by
/// the `table3` subcommand beside its own grid. The tests check against their own copy
/// (tests/reference/table3.json), not this one.
pub const TABLE3_PAPER: [[(f64, f64); 4]; 5] = [
    [(102.3, 0.1071), (102.5, 0.1069), (102.6, 0.1069), (102.9, 0.1069)],
    [(110.1, 0.1060), (110.4, 0.1059), (111.4, 0.1059), (111.6, 0.1058)],
    [(112.8, 0.1058), (113.1, 0.1055), (113.1, 0.1055), (113.1, 0.1056)],
    [(113.1, 0.1055), (113.1, 0.1055), (113.1, 0.1055), (113.1, 0.1055)],
    [(113.1, 0.1055), (113.1, 0.1055), (113.1, 0.1055), (113.1, 0.1055)],
];


/// One cell of the grid.
#[derive(Clone, Debug, Serialize)]
pub struct GridCell {
    /// Strips across the width.
    pub strips: usize,
    /// Spline sections along the span.
    pub sections: usize,
    /// Line-load discretisation.
    pub aero_load: AeroLoad,
    /// Mode numbers followed (symmetric heave 1 and torsion 1 of this mesh).
    pub modes: Vec<usize>,
    /// Critical flutter speed [m/s].
    pub critical_wind_speed: Option<f64>,
    /// Critical flutter frequency [Hz].
    pub critical_frequency_hz: Option<f64>,
    /// The paper's Table 3 value (U_f, f_f) for this mesh, if it lists one.
    pub paper: Option<(f64, f64)>,
    /// Why there is no critical speed, or a note on the cell.
    pub note: Option<String>,
}

/// The convergence grid.
#[derive(Clone, Debug, Serialize)]
pub struct Grid {
    /// Strip counts (columns).
    pub strips: Vec<usize>,
    /// Section counts (rows).
    pub sections: Vec<usize>,
    /// Cells, load by load, then sections, then strips.
    pub cells: Vec<GridCell>,
    /// Notes on reading the grid.
    pub notes: Vec<String>,
}

fn paper_value(strips: usize, sections: usize) -> Option<(f64, f64)> {
    let i = TABLE3_SECTIONS.iter().position(|&s| s == sections)?;
    let j = TABLE3_STRIPS.iter().position(|&s| s == strips)?;
    Some(TABLE3_PAPER[i][j])
}

/// Run `base` (a deck model) on every mesh of `strips` x `sections` for each load discretisation,
/// following in each cell the modes named `symmetric heave 1` and `torsion 1` of that mesh.
/// `progress(fraction)` after each cell; `false` stops (the grid holds the cells done).
pub fn convergence_grid(
    base: &Value,
    strips: &[usize],
    sections: &[usize],
    loads: &[AeroLoad],
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<Grid> {
    let total = strips.len() * sections.len() * loads.len();
    let mut cells = Vec::with_capacity(total);
    let mut notes = Vec::new();
    'outer: for &load in loads {
        for &se in sections {
            for &st in strips {
                let mut v = base.clone();
                v["mesh"] = serde_json::json!({ "strips": st, "sections": se });
                v["aero_load"] = serde_json::to_value(load).expect("serialisable");
                if let Some(a) = v.get_mut("analysis").and_then(Value::as_object_mut) {
                    a.remove("modes");
                }
                let (model, _) = analysis::parse(&v)?;
                let modes = analysis::modes(&model)?;
                let find = |name: &str| modes.modes.iter().find(|m| m.shape == name).map(|m| m.number);
                let (Some(h), Some(t)) = (find("symmetric heave 1"), find("torsion 1")) else {
                    return Err(Error::numerical(
                        "convergence grid",
                        format!("{st} strips x {se} sections: no mode named symmetric heave 1 or torsion 1"),
                    ));
                };
                v["analysis"]["modes"] = serde_json::json!([h, t]);
                let (model, _) = analysis::parse(&v)?;
                let r = analysis::run(&model, &mut |_| true)?;
                let note = no_flutter_reason(&model, &r);
                cells.push(GridCell {
                    strips: st,
                    sections: se,
                    aero_load: load,
                    modes: vec![h, t],
                    critical_wind_speed: r.flutter.critical_wind_speed,
                    critical_frequency_hz: r.flutter.critical_frequency_hz,
                    paper: paper_value(st, se),
                    note,
                });
                if !progress(cells.len() as f64 / total as f64) {
                    notes.push("cancelled before the last cell".into());
                    break 'outer;
                }
            }
        }
    }
    notes.push("lumped is the paper's line-load discretisation (int phi_m dy); consistent is int phi_m phi_n dy".into());
    Ok(Grid { strips: strips.to_vec(), sections: sections.to_vec(), cells, notes })
}

/// The paper's Table 3: its plate (the `seed-plate` preset) on strips 1..4 x sections
/// 4, 8, 12, 16, 20, consistent and lumped loads.
pub fn table3(progress: &mut dyn FnMut(f64) -> bool) -> Result<Grid> {
    let base = examples::example("seed-plate").expect("preset exists");
    convergence_grid(&base, &TABLE3_STRIPS, &TABLE3_SECTIONS, &[AeroLoad::Consistent, AeroLoad::Lumped], progress)
}

/// The grid as a text table: one block per load discretisation, then the paper's values;
/// each cell `U_f / f_f`.
pub fn grid_text(g: &Grid) -> String {
    let mut s = String::from(
        "Convergence of the paper's plate (Naderian et al. 2019, Table 3): U_f [m/s] / f_f [Hz]\n",
    );
    let header = |s: &mut String, title: &str| {
        s.push_str(&format!("\n{title}\n{:>9}", "sections"));
        for st in &g.strips {
            s.push_str(&format!(" | {:>17}", format!("{st} strip{}", if *st == 1 { "" } else { "s" })));
        }
        s.push('\n');
    };
    let fmt = |u: Option<f64>, f: Option<f64>| match (u, f) {
        (Some(u), Some(f)) => format!("{u:8.2} / {f:.4}"),
        _ => "none".to_string(),
    };
    let mut loads: Vec<AeroLoad> = Vec::new();
    for c in &g.cells {
        if !loads.contains(&c.aero_load) {
            loads.push(c.aero_load);
        }
    }
    for load in &loads {
        let name = match load {
            AeroLoad::Consistent => "aero_load = consistent (this tool's default)",
            AeroLoad::Lumped => "aero_load = lumped (the paper's)",
        };
        header(&mut s, name);
        for se in &g.sections {
            s.push_str(&format!("{se:>9}"));
            for st in &g.strips {
                let cell = g.cells.iter().find(|c| c.aero_load == *load && c.sections == *se && c.strips == *st);
                let text = cell.map(|c| fmt(c.critical_wind_speed, c.critical_frequency_hz)).unwrap_or_default();
                s.push_str(&format!(" | {text:>17}"));
            }
            s.push('\n');
        }
    }
    header(&mut s, "paper, Table 3");
    for se in &g.sections {
        s.push_str(&format!("{se:>9}"));
        for st in &g.strips {
            let text = paper_value(*st, *se).map(|(u, f)| format!("{u:8.1} / {f:.4}")).unwrap_or_default();
            s.push_str(&format!(" | {text:>17}"));
        }
        s.push('\n');
    }
    s.push('\n');
    for n in &g.notes {
        s.push_str(&format!("note: {n}\n"));
    }
    s
}
