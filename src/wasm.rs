//! The browser boundary: the only module that knows about JavaScript.
//!
//! Models come in as JSON text (exactly what the page saves and the command line reads); results
//! go out as plain JS objects through `serde-wasm-bindgen` (maps as objects, `None` as `null`).
//! Every entry point returns a `Result` whose error is a JS object
//! `{kind: "invalid", message, fields: [{field, value, rule}]}` or `{kind: "numerical" | "input", message}`.
//! A panic is logged to the console by the panic hook and its message kept for [`take_panic`]; the
//! page then shows it and replaces the worker.

use std::sync::Mutex;

use serde::Serialize;
use serde_json::{json, Value};
use wasm_bindgen::prelude::*;

use crate::error::Error;
use crate::fields::Choice;
use crate::model::TheodorsenKind;
use crate::output::plot::{self, CoordMap, FlutterModeView, FlutterView, ModeShapeView, Style};

static LAST_PANIC: Mutex<Option<String>> = Mutex::new(None);

/// Runs once when the module is instantiated: route panics to the console and keep the message.
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| {
        console_error_panic_hook::hook(info);
        if let Ok(mut last) = LAST_PANIC.lock() {
            *last = Some(info.to_string());
        }
    }));
}

/// The message of the last panic, if any (the module must be re-instantiated after one).
#[wasm_bindgen(js_name = takePanic)]
pub fn take_panic() -> Option<String> {
    LAST_PANIC.lock().ok().and_then(|mut p| p.take())
}

/// Panics on purpose, so that the browser tests can check that a panic is shown readably and the
/// page stays usable.
#[wasm_bindgen(js_name = selfTestPanic)]
pub fn self_test_panic() {
    panic!("deliberate panic for the self-test");
}

fn to_js<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, JsValue> {
    let ser = serde_wasm_bindgen::Serializer::new().serialize_maps_as_objects(true);
    value.serialize(&ser).map_err(|e| failure("output", &e.to_string()))
}

/// A JS error object `{kind, message}`.
fn failure(kind: &str, message: &str) -> JsValue {
    let v = json!({ "kind": kind, "message": message });
    let ser = serde_wasm_bindgen::Serializer::new().serialize_maps_as_objects(true);
    v.serialize(&ser).unwrap_or_else(|_| JsValue::from_str(message))
}

fn error_to_js(e: &Error) -> JsValue {
    let v = match e {
        Error::Invalid(fields) => json!({ "kind": "invalid", "message": e.to_string(), "fields": fields }),
        Error::Numerical { step, reason } => {
            json!({ "kind": "numerical", "message": e.to_string(), "step": step, "reason": reason })
        }
    };
    let ser = serde_wasm_bindgen::Serializer::new().serialize_maps_as_objects(true);
    v.serialize(&ser).unwrap_or_else(|_| JsValue::from_str(&e.to_string()))
}

fn parse_model(model_json: &str) -> Result<(crate::model::Model, Vec<String>), JsValue> {
    let value: Value = serde_json::from_str(model_json).map_err(|e| failure("input", &format!("the model is not valid JSON: {e}")))?;
    crate::analysis::parse(&value).map_err(|e| error_to_js(&e))
}

/// Crate version, as in `Cargo.toml`.
#[wasm_bindgen]
pub fn version() -> String {
    crate::VERSION.to_string()
}

#[derive(Serialize)]
struct Complex {
    re: f64,
    im: f64,
}

/// Theodorsen's function C(k) = F + i G: `kind` is `"jones"` or `"exact"`; returns `{re, im}`.
#[wasm_bindgen]
pub fn theodorsen(kind: &str, k: f64) -> Result<JsValue, JsValue> {
    let Some(kind) = TheodorsenKind::from_name(kind) else {
        let names = TheodorsenKind::names().join(" or ");
        return Err(failure("input", &format!("unknown Theodorsen kind `{kind}`: use {names}")));
    };
    if !(k.is_finite() && k > 0.0) {
        return Err(failure("input", &format!("reduced frequency k = {k}: must be a positive number")));
    }
    let (re, im) = crate::aero::theodorsen(kind, k).map_err(|e| error_to_js(&Error::from(e)))?;
    to_js(&Complex { re, im })
}

/// The model's numeric fields (`[{path, unit, quantity, default, integer, rule}]`, from
/// [`crate::fields::FIELDS`]): the page takes units, placeholders and the quantity a typed unit
/// must measure from here instead of repeating them.
#[wasm_bindgen]
pub fn fields() -> Result<JsValue, JsValue> {
    to_js(crate::fields::FIELDS)
}

/// The names the bridge editor offers (`{layout, side, connection}`, from the model's enums).
#[wasm_bindgen(js_name = bridgeChoices)]
pub fn bridge_choices() -> Result<JsValue, JsValue> {
    use crate::structure::bridge::{layout, Translation};
    to_js(&json!({ "layout": layout::LayoutKind::names(), "side": layout::Side::names(), "connection": Translation::names() }))
}

/// The bridge's wireframe (see [`crate::analysis::wireframe`]): deck outline, supports, towers and
/// every stay (layouts expanded), or the validation's error object naming the field.
#[wasm_bindgen(js_name = bridgeDrawing)]
pub fn bridge_drawing(model_json: &str) -> Result<JsValue, JsValue> {
    let (model, _) = parse_model(model_json)?;
    to_js(&crate::analysis::wireframe::wireframe(&model).map_err(|e| error_to_js(&e))?)
}

/// Names of the ready-made models, in display order.
#[wasm_bindgen(js_name = exampleNames)]
pub fn example_names() -> Vec<String> {
    crate::model::examples::NAMES.iter().map(|s| s.to_string()).collect()
}

/// The model JSON text of example `name`, or `undefined`.
#[wasm_bindgen]
pub fn example(name: &str) -> Option<String> {
    crate::model::examples::example(name).and_then(|v| serde_json::to_string_pretty(&v).ok())
}

/// The most spline unknowns a model may have (the validator's limit, [`crate::model::validate::Limits`]):
/// the page's size warning says a model above it will be refused.
#[wasm_bindgen(js_name = maxUnknowns)]
pub fn max_unknowns() -> usize {
    crate::model::validate::Limits::default().max_unknowns
}

/// The unknowns a deck model has as the validator counts them (see
/// [`crate::model::validate::deck_unknowns`]), for the page's size warning; null without a deck
/// or when the model does not read (its run will say why).
#[wasm_bindgen(js_name = modelUnknowns)]
pub fn model_unknowns(model_json: &str) -> Option<usize> {
    let value: Value = serde_json::from_str(model_json).ok()?;
    let (model, _) = crate::model::validate::parse(&value, &crate::model::validate::Limits::ceiling()).ok()?;
    crate::model::validate::deck_unknowns(&model)
}

/// Validate a model: `{model, warnings}` (the model with defaults filled in) or an error object.
#[wasm_bindgen]
pub fn validate(model_json: &str) -> Result<JsValue, JsValue> {
    let (model, warnings) = parse_model(model_json)?;
    to_js(&json!({ "model": model, "warnings": warnings }))
}

/// Natural modes: `{modes, unknowns, shapes, warnings}`.
#[wasm_bindgen]
pub fn modes(model_json: &str) -> Result<JsValue, JsValue> {
    let (model, warnings) = parse_model(model_json)?;
    let r = crate::analysis::modes(&model).map_err(|e| error_to_js(&e))?;
    let mut v = serde_json::to_value(&r).map_err(|e| failure("output", &e.to_string()))?;
    v["warnings"] = json!(warnings);
    to_js(&v)
}

/// A deck's natural modes as a modal model (JSON text of the model format), at `nodes` equally
/// spaced nodes (`0`: the default, 4 per section and one); see [`crate::analysis::export_modal`].
#[wasm_bindgen(js_name = modalModel)]
pub fn modal_model(model_json: &str, nodes: u32) -> Result<String, JsValue> {
    let (model, _) = parse_model(model_json)?;
    let v = crate::analysis::export_modal(&model, (nodes > 0).then_some(nodes as usize)).map_err(|e| error_to_js(&e))?;
    serde_json::to_string_pretty(&v).map_err(|e| failure("output", &e.to_string()))
}

/// A modal model and what the import did (`{model, report}`, JSON text: the `modal` part and its
/// [`crate::model::modal::ImportReport`]) from an FE node table in CSV, the modes'
/// properties (`[{name, frequency_hz, generalized_mass, damping_ratio?}]`, JSON text), the axis
/// mapping (`{along, up, wind_towards, rotation?}`, JSON text) and the deck width [m]; see
/// [`crate::model::modal::import_csv`]. Errors name the line, column or field.
#[wasm_bindgen(js_name = importModalCsv)]
pub fn import_modal_csv(csv: &str, properties_json: &str, axes_json: &str, width: f64) -> Result<String, JsValue> {
    let properties: Vec<crate::model::modal::ModeProperties> =
        serde_json::from_str(properties_json).map_err(|e| failure("invalid", &format!("modal.properties: {e}")))?;
    let axes: crate::model::modal::AxisMapping =
        serde_json::from_str(axes_json).map_err(|e| failure("invalid", &format!("modal.axes: {e}")))?;
    let imported = crate::model::modal::import_csv(csv, &properties, axes, width).map_err(|e| error_to_js(&e))?;
    serde_json::to_string_pretty(&imported).map_err(|e| failure("output", &e.to_string()))
}

/// Wrap a JS progress callback: a falsy return value (other than `undefined`) cancels.
fn progress_of(progress: &js_sys::Function) -> impl FnMut(f64) -> bool + '_ {
    move |fraction: f64| -> bool {
        match progress.call1(&JsValue::NULL, &JsValue::from_f64(fraction)) {
            Ok(v) => v.is_undefined() || v.is_truthy(),
            Err(_) => true,
        }
    }
}

/// The whole analysis. `progress(fraction)` is called as the sweep advances; a falsy return value
/// cancels. Returns the run result with `elapsed_ms` and the validation warnings added.
#[wasm_bindgen]
pub fn run(model_json: &str, progress: &js_sys::Function) -> Result<JsValue, JsValue> {
    let t0 = js_sys::Date::now();
    let (model, warnings) = parse_model(model_json)?;
    let mut report = progress_of(progress);
    let r = crate::analysis::run(&model, &mut report).map_err(|e| error_to_js(&e))?;
    to_js(&run_value(&r, warnings, js_sys::Date::now() - t0)?)
}

/// The page's run: `{modes, run, section}` (modes as [`modes`] gives them, for every mode the run
/// computed; run as [`run`]; section the deck's cross-section view, see
/// [`crate::analysis::section_view`], `null` for other models) from one structure build. The
/// analysis is kept (one per worker) for [`working`].
#[wasm_bindgen]
pub fn analyse(model_json: &str, progress: &js_sys::Function) -> Result<JsValue, JsValue> {
    let t0 = js_sys::Date::now();
    let (model, warnings) = parse_model(model_json)?;
    let mut report = progress_of(progress);
    // The previous run's structure is released before this one is built.
    keep(None);
    let a = crate::analysis::analyse(&model, &mut report).map_err(|e| error_to_js(&e))?;
    let mut modes = serde_json::to_value(&a.modes).map_err(|e| failure("output", &e.to_string()))?;
    modes["warnings"] = json!(warnings);
    let run = run_value(&a.run, warnings, js_sys::Date::now() - t0)?;
    let section = serde_json::to_value(&a.section).map_err(|e| failure("output", &e.to_string()))?;
    if !a.run.flutter.cancelled {
        keep(Some(Kept { model_json: model_json.to_string(), model, analysis: a }));
    }
    to_js(&json!({ "modes": modes, "run": run, "section": section }))
}

/// A cross-section deck's properties and reference node before any run: `{properties,
/// loaded_node}`, `null` for other models, or the validation's error object (see
/// [`crate::analysis::section_view::section_summary`]). Cheap: the page calls it as the user types.
#[wasm_bindgen(js_name = sectionProperties)]
pub fn section_properties(model_json: &str) -> Result<JsValue, JsValue> {
    let (model, _) = parse_model(model_json)?;
    to_js(&crate::analysis::section_view::section_summary(&model).map_err(|e| error_to_js(&e))?)
}

/// The intermediate numbers of the last [`analyse`] of `model_json` (see
/// [`crate::analysis::working`]), from its kept structure; another model is analysed first.
#[wasm_bindgen]
pub fn working(model_json: &str) -> Result<JsValue, JsValue> {
    let fresh = KEPT.with(|k| k.borrow().as_ref().map_or(true, |k| k.model_json != model_json));
    if fresh {
        let (model, _) = parse_model(model_json)?;
        let analysis = crate::analysis::analyse(&model, &mut |_| true).map_err(|e| error_to_js(&e))?;
        keep(Some(Kept { model_json: model_json.to_string(), model, analysis }));
    }
    KEPT.with(|k| {
        let kept = k.borrow();
        let kept = kept.as_ref().ok_or_else(|| failure("input", "no analysis to show the working of"))?;
        let w = kept.analysis.working(&kept.model).map_err(|e| error_to_js(&e))?;
        to_js(&w)
    })
}

/// The last analysis of this instance, for [`working`].
struct Kept {
    model_json: String,
    model: crate::model::Model,
    analysis: crate::analysis::Analysis,
}

thread_local! {
    static KEPT: std::cell::RefCell<Option<Kept>> = const { std::cell::RefCell::new(None) };
}

fn keep(k: Option<Kept>) {
    KEPT.with(|cell| *cell.borrow_mut() = k);
}

/// A run result as the page reads it: with the validation warnings first and `elapsed_ms`.
fn run_value(r: &crate::analysis::RunResult, mut warnings: Vec<String>, elapsed_ms: f64) -> Result<Value, JsValue> {
    let mut v = serde_json::to_value(r).map_err(|e| failure("output", &e.to_string()))?;
    if let Some(list) = v.get("warnings").and_then(|w| w.as_array()) {
        warnings.extend(list.iter().filter_map(|w| w.as_str().map(str::to_string)));
    }
    v["warnings"] = json!(warnings);
    v["elapsed_ms"] = json!(elapsed_ms);
    Ok(v)
}

/// A parameter study (see [`crate::analysis::study::study`]): the analysis at `steps` values of the numeric
/// field `vary` (a JSON path such as `deck.thickness`) from `from` to `to`. `progress(fraction)`
/// after each point; a falsy return value stops it (the result then says `cancelled`).
#[wasm_bindgen]
pub fn study(model_json: &str, vary: &str, from: f64, to: f64, steps: u32, progress: &js_sys::Function) -> Result<JsValue, JsValue> {
    let value: Value = serde_json::from_str(model_json).map_err(|e| failure("input", &format!("the model is not valid JSON: {e}")))?;
    let mut report = progress_of(progress);
    let r = crate::analysis::study::study(&value, vary, from, to, steps as usize, &mut report).map_err(|e| error_to_js(&e))?;
    to_js(&r)
}

/// The share `start, start + stride, ...` of a parameter study's points (the same points as
/// [`study`] computes, for a pool of workers: worker `k` of `P` takes `start = k`, `stride = P`):
/// `{count, points, cancelled}`, `count` the study's number of points. `progress(fraction)` of
/// this share; a falsy return value stops it (`cancelled`, the running point dropped).
#[wasm_bindgen(js_name = studyPoints)]
#[allow(clippy::too_many_arguments)]
pub fn study_points(
    model_json: &str,
    vary: &str,
    from: f64,
    to: f64,
    steps: u32,
    start: u32,
    stride: u32,
    progress: &js_sys::Function,
) -> Result<JsValue, JsValue> {
    let value: Value = serde_json::from_str(model_json).map_err(|e| failure("input", &format!("the model is not valid JSON: {e}")))?;
    let options = crate::analysis::study::StudyOptions::default();
    let plan = crate::analysis::study::StudyPlan::new(&value, vary, from, to, steps as usize, &options).map_err(|e| error_to_js(&e))?;
    let mine: Vec<usize> = (start as usize..plan.len()).step_by(stride.max(1) as usize).collect();
    let mut report = progress_of(progress);
    let (mut points, mut cancelled) = (Vec::with_capacity(mine.len()), false);
    for (j, &i) in mine.iter().enumerate() {
        let mut inner = |f: f64| report((j as f64 + f) / mine.len() as f64);
        match plan.point(i, &mut inner) {
            Some(p) => points.push(p),
            None => {
                cancelled = true;
                break;
            }
        }
    }
    to_js(&serde_json::json!({ "count": plan.len(), "points": points, "cancelled": cancelled }))
}

/// The study of [`study`] from its points computed elsewhere ([`study_points`], in the order of
/// the values): the result with its notes.
#[wasm_bindgen(js_name = studyFinish)]
pub fn study_finish(model_json: &str, vary: &str, from: f64, to: f64, steps: u32, points: JsValue, cancelled: bool) -> Result<JsValue, JsValue> {
    let value: Value = serde_json::from_str(model_json).map_err(|e| failure("input", &format!("the model is not valid JSON: {e}")))?;
    let points: Vec<crate::analysis::study::StudyPoint> =
        serde_wasm_bindgen::from_value(points).map_err(|e| failure("input", &format!("study points: {e}")))?;
    let options = crate::analysis::study::StudyOptions::default();
    let plan = crate::analysis::study::StudyPlan::new(&value, vary, from, to, steps as usize, &options).map_err(|e| error_to_js(&e))?;
    to_js(&plan.finish(points, cancelled))
}

/// The ready-made studies for example `name`: `[{vary, from, to, steps, label}]` (maybe empty).
#[wasm_bindgen(js_name = suggestedStudies)]
pub fn suggested_studies(name: &str) -> Result<JsValue, JsValue> {
    to_js(&crate::analysis::study::suggested_studies(name))
}

/// The model's flutter derivatives against reduced velocity (see
/// [`crate::aero::derivative_curves`]), for the derivatives plot; invalid models give their messages.
#[wasm_bindgen(js_name = derivativeCurves)]
pub fn derivative_curves(model_json: &str) -> Result<JsValue, JsValue> {
    let value: serde_json::Value = serde_json::from_str(model_json).map_err(|e| failure("input", &e.to_string()))?;
    let (model, _) = crate::analysis::parse(&value).map_err(|e| error_to_js(&e))?;
    to_js(&crate::aero::derivative_curves(&model.derivatives, DERIVATIVE_SAMPLES).map_err(|e| error_to_js(&e))?)
}

/// Points per curve of the derivatives plot.
const DERIVATIVE_SAMPLES: usize = 120;

/// A drawn chart: maps canvas pixels (device pixels) back to data for the hover readout.
#[wasm_bindgen]
pub struct Chart {
    map: CoordMap<'static>,
}

#[wasm_bindgen]
impl Chart {
    /// Data coordinates `[x, y]` under canvas pixel (x, y), or `undefined` outside the axes.
    #[wasm_bindgen(js_name = toData)]
    pub fn to_data(&self, x: f64, y: f64) -> Option<Vec<f64>> {
        self.map.to_data((x.round() as i32, y.round() as i32)).map(|(a, b)| vec![a, b])
    }
    /// `[x_min, x_max, y_min, y_max]` of the axes.
    pub fn ranges(&self) -> Vec<f64> {
        vec![self.map.x_range.0, self.map.x_range.1, self.map.y_range.0, self.map.y_range.1]
    }
}

/// Draw a chart on `canvas` (whose pixel size the page has set to CSS size x devicePixelRatio).
/// `kind`: `log_decrement` | `frequency` (data: the run's `flutter` object), `mode_shape` (data:
/// one entry of `shapes`), `flutter_mode` | `flutter_phase` (data: `flutter.flutter_mode`),
/// `study_speed` | `study_frequency` (data: a study result with `unit` and `wind_to`, see
/// [`plot::StudyView`]), `buffeting_rms` | `buffeting_peak` | `buffeting_spectra` | `buffeting_span`
/// (data: [`plot::BuffetingView`], the run's `buffeting` with `flutter_speed`,
/// `mode_frequencies_hz` and `point`). A `flutter` object may hold `baseline` (another run's `flutter`), drawn dashed.
/// `title` is used by `mode_shape`; `half_width` (B/2) scales rotations into edge displacements.
#[wasm_bindgen(js_name = drawChart)]
pub fn draw_chart(
    canvas: web_sys::HtmlCanvasElement,
    kind: &str,
    data_json: &str,
    scale: f64,
    half_width: f64,
    title: &str,
) -> Result<Chart, JsValue> {
    let bad = |e: serde_json::Error| failure("input", &format!("{kind} chart data: {e}"));
    let spec = match kind {
        "log_decrement" => plot::log_decrement_plot(&serde_json::from_str::<FlutterView>(data_json).map_err(bad)?),
        "frequency" => plot::frequency_plot(&serde_json::from_str::<FlutterView>(data_json).map_err(bad)?),
        "mode_shape" => plot::mode_shape_plot(&serde_json::from_str::<ModeShapeView>(data_json).map_err(bad)?, title, half_width),
        "flutter_mode" => plot::flutter_mode_plot(&serde_json::from_str::<FlutterModeView>(data_json).map_err(bad)?, half_width),
        "flutter_phase" => plot::flutter_phase_plot(&serde_json::from_str::<FlutterModeView>(data_json).map_err(bad)?),
        "study_speed" => plot::study_plot(&serde_json::from_str::<plot::StudyView>(data_json).map_err(bad)?, false),
        "study_frequency" => plot::study_plot(&serde_json::from_str::<plot::StudyView>(data_json).map_err(bad)?, true),
        "derivatives" => plot::derivatives_plot(&serde_json::from_str(data_json).map_err(bad)?),
        "buffeting_rms" => plot::buffeting_speed_plot(&serde_json::from_str(data_json).map_err(bad)?, false, half_width),
        "buffeting_peak" => plot::buffeting_speed_plot(&serde_json::from_str(data_json).map_err(bad)?, true, half_width),
        "buffeting_spectra" => plot::buffeting_spectra_plot(&serde_json::from_str(data_json).map_err(bad)?, half_width),
        "buffeting_span" => plot::buffeting_span_plot(&serde_json::from_str(data_json).map_err(bad)?, half_width),
        other => return Err(failure("input", &format!("unknown chart kind `{other}`"))),
    };
    let backend = plotters_canvas::CanvasBackend::with_canvas_object(canvas)
        .ok_or_else(|| failure("input", "the canvas has no 2D context"))?;
    let root = plotters::prelude::IntoDrawingArea::into_drawing_area(backend);
    let scale = if scale.is_finite() && scale > 0.0 { scale } else { 1.0 };
    let map = plot::draw(&root, &spec, Style { scale }).map_err(|e| failure("plot", &e.to_string()))?;
    Ok(Chart { map })
}
