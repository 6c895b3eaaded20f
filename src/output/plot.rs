//! Plots of the results, drawn by plotters on any [`DrawingBackend`]: SVG natively (the tests in
//! `tests/plot_svg.rs`) and an HTML canvas in the browser (`plotters-canvas`, see the wasm layer).
//!
//! The inputs are views of the result JSON (`run` / `modes` output), deserialised with serde, so the
//! plots depend only on the documented JSON shapes. Every plot is first described as an [`XyPlot`]
//! (curves, markers, labels), then drawn by [`draw`], which returns a [`CoordMap`] that maps a
//! backend pixel back to data coordinates (for the page's hover readout), built with plotters'
//! `into_coord_trans`.
//!
//! Values that are not available are `null` in the JSON (`None` here) and leave a gap in the curve.

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Deserialize;

/// A backend pixel (plotters' `BackendCoord`).
pub type BackendCoord = (i32, i32);

/// A distinguishable palette (Tableau 10), indexed by curve.
pub const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// The `flutter` part of a run result.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(default)]
pub struct FlutterView {
    /// U_F [m/s]
    pub critical_wind_speed: Option<f64>,
    /// f_F [Hz]
    pub critical_frequency_hz: Option<f64>,
    /// The mode number of the branch that goes unstable first.
    pub critical_branch: Option<usize>,
    /// U_D [m/s]
    pub divergence_wind_speed: Option<f64>,
    /// One branch per followed natural mode.
    pub branches: Vec<BranchView>,
    /// The flutter mode at U_F along the span.
    pub flutter_mode: Option<FlutterModeView>,
    /// A pinned earlier result, drawn dashed and lighter under this one (the page's Compare).
    pub baseline: Option<Box<FlutterView>>,
}

/// One aeroelastic branch against wind speed.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(default)]
pub struct BranchView {
    /// Natural mode number the branch starts from.
    pub mode: usize,
    /// Its shape name, e.g. `torsion 1`.
    pub shape: String,
    /// U [m/s]
    pub wind_speed: Vec<Option<f64>>,
    /// f [Hz]
    pub frequency_hz: Vec<Option<f64>>,
    /// delta [-]
    pub log_decrement: Vec<Option<f64>>,
    /// zeta [-]
    pub damping_ratio: Vec<Option<f64>>,
}

impl BranchView {
    /// Legend text, e.g. `mode 3: torsion 1`.
    pub fn label(&self) -> String {
        if self.shape.is_empty() {
            format!("mode {}", self.mode)
        } else {
            format!("mode {}: {}", self.mode, self.shape)
        }
    }
}

/// The flutter mode along the span (amplitudes and phases of heave and rotation).
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(default)]
pub struct FlutterModeView {
    /// y [m]
    pub y: Vec<Option<f64>>,
    /// |h| (normalised)
    pub heave_amplitude: Vec<Option<f64>>,
    /// arg h [rad]
    pub heave_phase: Vec<Option<f64>>,
    /// |theta| (normalised)
    pub rotation_amplitude: Vec<Option<f64>>,
    /// arg theta [rad]
    pub rotation_phase: Vec<Option<f64>>,
}

/// One natural mode shape along the span (deck centre line).
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(default)]
pub struct ModeShapeView {
    /// Mode number.
    pub number: usize,
    /// y [m]
    pub y: Vec<Option<f64>>,
    /// Vertical displacement w.
    pub w: Vec<Option<f64>>,
    /// Lateral displacement u.
    pub u: Vec<Option<f64>>,
    /// Rotation theta [rad].
    pub rotation: Vec<Option<f64>>,
}

/// One curve: a label for the legend and its points, split at missing values.
#[derive(Clone, Debug, PartialEq)]
pub struct Curve {
    /// Legend text.
    pub label: String,
    /// Unbroken runs of finite points.
    pub segments: Vec<Vec<(f64, f64)>>,
    /// Palette index.
    pub color: usize,
    /// Drawn thicker (the critical branch).
    pub emphasis: bool,
    /// Drawn dashed and lighter, under the others (a pinned baseline for comparison).
    pub baseline: bool,
    /// Each point also marked with a dot (sparse data such as a parameter study).
    pub dots: bool,
}

impl Curve {
    /// A curve from paired columns; pairs with a missing or non-finite value break the line.
    pub fn from_columns(label: impl Into<String>, x: &[Option<f64>], y: &[Option<f64>], color: usize) -> Curve {
        let mut segments = vec![];
        let mut run = vec![];
        for (a, b) in x.iter().zip(y) {
            match (a, b) {
                (Some(a), Some(b)) if a.is_finite() && b.is_finite() => run.push((*a, *b)),
                _ => {
                    if !run.is_empty() {
                        segments.push(std::mem::take(&mut run));
                    }
                }
            }
        }
        if !run.is_empty() {
            segments.push(run);
        }
        Curve { label: label.into(), segments, color, emphasis: false, baseline: false, dots: false }
    }

    fn points(&self) -> impl Iterator<Item = &(f64, f64)> {
        self.segments.iter().flatten()
    }

    /// Number of points drawn.
    pub fn points_len(&self) -> usize {
        self.segments.iter().map(Vec::len).sum()
    }
}

/// A labelled point, e.g. the critical flutter point.
#[derive(Clone, Debug, PartialEq)]
pub struct Marker {
    /// Data coordinates.
    pub x: f64,
    /// Data coordinates.
    pub y: f64,
    /// Text next to the point.
    pub label: String,
    /// An open circle in the curve's colour (e.g. "no flutter in range" at the top of a study
    /// plot) rather than the filled red critical point.
    pub hollow: bool,
}

/// A complete description of one x-y chart.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct XyPlot {
    /// Caption above the chart.
    pub title: String,
    /// x axis description, with unit.
    pub x_label: String,
    /// y axis description, with unit.
    pub y_label: String,
    /// The curves, in legend order.
    pub curves: Vec<Curve>,
    /// Draw the line y = 0 (and include it in the range).
    pub zero_line: bool,
    /// Highlighted points.
    pub markers: Vec<Marker>,
    /// Values with |y| above this do not widen the y range (they are still drawn, clipped): the
    /// decrement of a branch whose frequency has dropped to zero is meaningless and can be huge.
    pub y_cap: Option<f64>,
}

impl XyPlot {
    /// Data ranges with a margin; a degenerate range is widened so that the axes stay drawable.
    ///
    /// The y range is robust: it spans the 2nd to 98th percentile of the curve values (all of them
    /// when there are few), widened by half that spread, so that a branch whose decrement runs away
    /// after divergence does not flatten every other curve; markers and (with `zero_line`) zero are
    /// always inside. Parts of curves outside the range are clipped.
    pub fn ranges(&self) -> ((f64, f64), (f64, f64)) {
        let finite = |p: &&(f64, f64)| p.0.is_finite() && p.1.is_finite();
        let pts: Vec<(f64, f64)> = self.curves.iter().flat_map(|c| c.points()).filter(finite).copied().collect();
        let marks: Vec<(f64, f64)> = self.markers.iter().map(|m| (m.x, m.y)).filter(|p| p.0.is_finite() && p.1.is_finite()).collect();
        let widen = |(lo, hi): (f64, f64)| -> (f64, f64) {
            if !lo.is_finite() || !hi.is_finite() {
                return (0.0, 1.0);
            }
            if hi - lo <= 1e-12 * lo.abs().max(hi.abs()) || hi <= lo {
                let d = if lo == 0.0 { 1.0 } else { 0.1 * lo.abs() };
                return (lo - d, hi + d);
            }
            (lo, hi)
        };
        let min_max = |vals: &mut dyn Iterator<Item = f64>| {
            vals.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)))
        };
        let x = widen(min_max(&mut pts.iter().chain(&marks).map(|p| p.0)));

        let cap = self.y_cap.unwrap_or(f64::INFINITY);
        let mut ys: Vec<f64> = pts.iter().map(|p| p.1).filter(|y| y.abs() <= cap).collect();
        crate::linalg::sort::sort_by(&mut ys, |a, b| a.total_cmp(b));
        let (mut lo, mut hi) = if ys.is_empty() {
            (f64::INFINITY, f64::NEG_INFINITY)
        } else if ys.len() < 50 {
            (ys[0], ys[ys.len() - 1])
        } else {
            let q = |f: f64| ys[((ys.len() - 1) as f64 * f).round() as usize];
            let (a, b) = (q(0.02), q(0.98));
            let pad = 0.5 * (b - a);
            (ys[0].max(a - pad), ys[ys.len() - 1].min(b + pad))
        };
        for m in &marks {
            lo = lo.min(m.1);
            hi = hi.max(m.1);
        }
        if self.zero_line {
            lo = lo.min(0.0);
            hi = hi.max(0.0);
        }
        let (lo, hi) = widen((lo, hi));
        let m = 0.05 * (hi - lo);
        (x, (lo - m, hi + m))
    }
}

/// Clip a polyline to `y0 <= y <= y1`: the runs inside, with the crossing points interpolated.
pub fn clip_y(seg: &[(f64, f64)], y0: f64, y1: f64) -> Vec<Vec<(f64, f64)>> {
    let inside = |p: &(f64, f64)| p.1 >= y0 && p.1 <= y1;
    let cross = |a: (f64, f64), b: (f64, f64), y: f64| {
        let t = (y - a.1) / (b.1 - a.1);
        (a.0 + t * (b.0 - a.0), y)
    };
    let mut out = vec![];
    let mut run: Vec<(f64, f64)> = vec![];
    for (i, &p) in seg.iter().enumerate() {
        if i > 0 {
            let a = seg[i - 1];
            // Points where the segment a-p crosses the bounds, in order along the segment.
            let mut hits: Vec<(f64, (f64, f64))> = vec![];
            for y in [y0, y1] {
                if (a.1 - y) * (p.1 - y) < 0.0 {
                    hits.push(((y - a.1) / (p.1 - a.1), cross(a, p, y)));
                }
            }
            crate::linalg::sort::sort_by(&mut hits, |u, v| u.0.total_cmp(&v.0));
            let mut now_inside = inside(&a);
            for (_, h) in hits {
                if now_inside {
                    run.push(h);
                    out.push(std::mem::take(&mut run));
                } else {
                    run.push(h);
                }
                now_inside = !now_inside;
            }
        }
        if inside(&p) {
            run.push(p);
        } else if !run.is_empty() {
            out.push(std::mem::take(&mut run));
        }
    }
    if !run.is_empty() {
        out.push(run);
    }
    out.retain(|r| !r.is_empty());
    out
}

/// A tick this much smaller than its axis's span is rounding noise of a tick at zero (`-1.388e-17`
/// on an axis from -1 to 1) and is labelled 0: ticks are multiples of a step of at least 1e-3 of
/// the span, so no real tick is anywhere near this small.
const TICK_NOISE: f64 = 1e-9;

/// [`tick`] for a tick on an axis spanning `span`: noise around zero is shown as `0`.
pub fn tick_on(v: f64, span: f64) -> String {
    if v.abs() <= TICK_NOISE * span.abs() {
        return "0".into();
    }
    tick(v)
}

/// Axis tick text: up to 4 significant digits, no trailing zeros (`20`, `0.15`, `3.5e10`).
pub fn tick(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return "0".into();
    }
    let a = v.abs();
    if !(1e-5..1e6).contains(&a) {
        let s = format!("{v:.3e}");
        let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
        let m = if m.contains('.') { m.trim_end_matches('0').trim_end_matches('.') } else { m };
        return format!("{m}e{e}");
    }
    let digits = (4 - 1 - a.log10().floor() as i32).max(0) as usize;
    let s = format!("{v:.digits$}");
    let s = if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s };
    if s == "-0" { "0".into() } else { s }
}

/// Sizes of text and lines, multiplied by `scale` (the page passes `devicePixelRatio`).
#[derive(Clone, Copy, Debug)]
pub struct Style {
    /// Device pixels per CSS pixel [-]
    pub scale: f64,
}

impl Default for Style {
    fn default() -> Self {
        Style { scale: 1.0 }
    }
}

impl Style {
    fn px(&self, v: f64) -> u32 {
        (v * self.scale).round().max(1.0) as u32
    }
    fn font(&self, v: f64) -> (&'static str, f64) {
        ("sans-serif", v * self.scale)
    }
}

/// Maps a backend pixel (device pixels on a canvas) back to data coordinates; `None` outside the
/// plotting area.
pub struct CoordMap<'b> {
    map: Box<dyn Fn(BackendCoord) -> Option<(f64, f64)> + 'b>,
    /// x range of the axes.
    pub x_range: (f64, f64),
    /// y range of the axes.
    pub y_range: (f64, f64),
}

impl CoordMap<'_> {
    /// Data coordinates under backend pixel `p`, or `None` outside the axes.
    pub fn to_data(&self, p: BackendCoord) -> Option<(f64, f64)> {
        let (x, y) = (self.map)(p)?;
        let inside = |v: f64, (a, b): (f64, f64)| v.is_finite() && v >= a.min(b) && v <= a.max(b);
        (inside(x, self.x_range) && inside(y, self.y_range)).then_some((x, y))
    }
}

/// Drawing failed (a backend error), in words.
#[derive(Clone, Debug, PartialEq)]
pub struct PlotError(pub String);

impl std::fmt::Display for PlotError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "plot: {}", self.0)
    }
}

impl std::error::Error for PlotError {}

fn err<E: std::fmt::Display>(e: E) -> PlotError {
    PlotError(e.to_string())
}

/// The axes a plot is drawn in: `f64` data coordinates on both.
type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// Draw `plot` on `root` (cleared to white first).
pub fn draw<'b, DB>(root: &DrawingArea<DB, Shift>, plot: &XyPlot, style: Style) -> Result<CoordMap<'b>, PlotError>
where
    DB: DrawingBackend + 'b,
{
    root.fill(&WHITE).map_err(err)?;
    let ((x0, x1), (y0, y1)) = plot.ranges();
    let mut chart = axes(root, plot, style, (x0, x1), (y0, y1))?;
    if plot.zero_line {
        let line = BLACK.stroke_width(style.px(1.0));
        chart.draw_series(std::iter::once(PathElement::new(vec![(x0, 0.0), (x1, 0.0)], line))).map_err(err)?;
    }
    let mut any_label = false;
    // Baseline curves first, so that the current ones are drawn over them.
    let order = plot.curves.iter().filter(|c| c.baseline).chain(plot.curves.iter().filter(|c| !c.baseline));
    for curve in order {
        any_label |= draw_curve(&mut chart, curve, style, (y0, y1))?;
    }
    // Hollow markers first, so that the critical points are drawn over them.
    for m in plot.markers.iter().filter(|m| m.hollow).chain(plot.markers.iter().filter(|m| !m.hollow)) {
        draw_marker(&mut chart, m, style, (x0, x1))?;
    }
    if any_label {
        chart
            .configure_series_labels()
            .label_font(style.font(12.0))
            .legend_area_size(style.px(26.0))
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(160, 160, 160))
            .position(legend_corner(plot, (x0, x1), (y0, y1)))
            .draw()
            .map_err(err)?;
    }
    root.present().map_err(err)?;
    let map = chart.into_coord_trans();
    Ok(CoordMap { map: Box::new(map), x_range: (x0, x1), y_range: (y0, y1) })
}

/// The caption, the axes over `x` by `y` and their grid, labels and ticks.
fn axes<'a, DB: DrawingBackend>(
    root: &'a DrawingArea<DB, Shift>,
    plot: &XyPlot,
    style: Style,
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
) -> Result<Chart<'a, DB>, PlotError> {
    let (w, _) = root.dim_in_pixel();
    let mut builder = ChartBuilder::on(root);
    builder
        .margin(style.px(10.0))
        .x_label_area_size(style.px(42.0))
        .y_label_area_size(style.px(64.0).min(w / 3));
    if !plot.title.is_empty() {
        builder.caption(&plot.title, style.font(15.0));
    }
    let mut chart = builder.build_cartesian_2d(x0..x1, y0..y1).map_err(err)?;
    chart
        .configure_mesh()
        .x_desc(plot.x_label.as_str())
        .y_desc(plot.y_label.as_str())
        .label_style(style.font(12.0))
        .axis_desc_style(style.font(13.0))
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(215, 215, 215))
        .x_labels(8)
        .y_labels(8)
        .x_label_formatter(&|v| tick_on(*v, x1 - x0))
        .y_label_formatter(&|v| tick_on(*v, y1 - y0))
        .draw()
        .map_err(err)?;
    Ok(chart)
}

/// One curve, clipped to the y range `(y0, y1)`: solid, or dashed and lighter for a baseline,
/// with dots if asked; its legend entry on the first segment. Returns whether it has one.
fn draw_curve<DB: DrawingBackend>(chart: &mut Chart<'_, DB>, curve: &Curve, style: Style, (y0, y1): (f64, f64)) -> Result<bool, PlotError> {
    let full = PALETTE[curve.color % PALETTE.len()];
    let color = if curve.baseline { full.mix(0.55).to_rgba() } else { full.to_rgba() };
    let width = style.px(if curve.emphasis && !curve.baseline { 3.0 } else { 1.8 });
    let (dash, gap) = (style.px(7.0), style.px(5.0));
    let mut labelled = false;
    let mut first = true;
    for seg in curve.segments.iter().flat_map(|s| clip_y(s, y0, y1)) {
        let line = color.stroke_width(width);
        let ann = if curve.baseline {
            chart.draw_series(DashedLineSeries::new(seg.clone(), dash, gap, line)).map_err(err)?
        } else {
            chart.draw_series(LineSeries::new(seg.clone(), line)).map_err(err)?
        };
        if first && !curve.label.is_empty() {
            let len = style.px(18.0) as i32;
            let dashed = curve.baseline;
            ann.label(curve.label.as_str()).legend(move |(x, y)| {
                let pts = if dashed { vec![(x, y), (x + len / 3, y)] } else { vec![(x, y), (x + len, y)] };
                PathElement::new(pts, line)
            });
            labelled = true;
        }
        first = false;
        if curve.dots {
            let r = style.px(3.5) as i32;
            chart.draw_series(seg.iter().map(|&p| Circle::new(p, r, ShapeStyle::from(&color).filled()))).map_err(err)?;
        }
    }
    Ok(labelled)
}

/// Share of the plot's width and height a legend box takes, for choosing its corner (a legend of
/// two or three lines of ~25 characters on a plot of 600 x 330 px).
const LEGEND_SHARE: (f64, f64) = (0.5, 0.3);

/// The corner of the axes whose legend-sized box covers the fewest data points (upper left on a
/// tie), so that the legend does not hide the curves.
fn legend_corner(plot: &XyPlot, (x0, x1): (f64, f64), (y0, y1): (f64, f64)) -> SeriesLabelPosition {
    let (w, h) = ((x1 - x0) * LEGEND_SHARE.0, (y1 - y0) * LEGEND_SHARE.1);
    let corners = [
        (SeriesLabelPosition::UpperLeft, x0, y1 - h),
        (SeriesLabelPosition::UpperRight, x1 - w, y1 - h),
        (SeriesLabelPosition::LowerLeft, x0, y0),
        (SeriesLabelPosition::LowerRight, x1 - w, y0),
    ];
    let covered = |&(_, cx, cy): &(SeriesLabelPosition, f64, f64)| {
        let points = plot.curves.iter().flat_map(|c| c.segments.iter().flatten());
        points.filter(|(x, y)| (cx..=cx + w).contains(x) && (cy..=cy + h).contains(y)).count()
    };
    let mut best = 0;
    for i in 1..corners.len() {
        if covered(&corners[i]) < covered(&corners[best]) {
            best = i;
        }
    }
    corners.into_iter().nth(best).map(|c| c.0).unwrap_or(SeriesLabelPosition::UpperLeft)
}

/// Share of the x range from the right edge within which a marker's label is written to its left
/// (so that it is not clipped at the edge).
const LABEL_LEFT_SHARE: f64 = 0.3;

/// A marker with its label: an open circle, or the filled red critical point.
fn draw_marker<DB: DrawingBackend>(chart: &mut Chart<'_, DB>, m: &Marker, style: Style, (x0, x1): (f64, f64)) -> Result<(), PlotError> {
    let r = style.px(5.0) as i32;
    let dy = -(style.px(18.0) as i32);
    let (fill, ring, text_size) = if m.hollow {
        (WHITE.filled(), PALETTE[0].stroke_width(style.px(2.0)), 12.0)
    } else {
        (ShapeStyle::from(&RED).filled(), BLACK.stroke_width(style.px(1.0)), 13.0)
    };
    // Near the right edge the label goes to the left of the point (width: ~0.6 em a character).
    let dx = if m.x > x1 - LABEL_LEFT_SHARE * (x1 - x0) {
        -(r + 2) - (f64::from(style.px(text_size)) * 0.6 * m.label.chars().count() as f64) as i32
    } else {
        r + 2
    };
    chart
        .draw_series(std::iter::once(
            EmptyElement::at((m.x, m.y))
                + Circle::new((0, 0), r, fill)
                + Circle::new((0, 0), r, ring)
                + Text::new(m.label.clone(), (dx, dy), style.font(text_size).into_font().color(&BLACK)),
        ))
        .map_err(err)?;
    Ok(())
}

fn branch_curves(f: &FlutterView, y: impl Fn(&BranchView) -> &[Option<f64>]) -> Vec<Curve> {
    let mut curves: Vec<Curve> = f
        .branches
        .iter()
        .enumerate()
        .map(|(i, b)| {
            let mut c = Curve::from_columns(b.label(), &b.wind_speed, y(b), i);
            c.emphasis = f.critical_branch == Some(b.mode);
            c
        })
        .collect();
    if let Some(base) = &f.baseline {
        for (i, b) in base.branches.iter().enumerate() {
            let mut c = Curve::from_columns(format!("baseline {}", b.label()), &b.wind_speed, y(b), i);
            c.baseline = true;
            curves.push(c);
        }
    }
    curves
}

/// Logarithmic decrement of every branch against wind speed, with the zero line and the critical
/// point (U_F, 0). Where a branch's frequency has dropped to zero (an overdamped, non-oscillating
/// root) the decrement is undefined and the curve is broken.
pub fn log_decrement_plot(f: &FlutterView) -> XyPlot {
    let mut f = f.clone();
    for b in &mut f.branches {
        let top = b.frequency_hz.iter().flatten().fold(0.0_f64, |m, v| m.max(v.abs()));
        for (d, fr) in b.log_decrement.iter_mut().zip(&b.frequency_hz) {
            if matches!(fr, Some(v) if v.abs() <= 1e-6 * top) {
                *d = None;
            }
        }
    }
    if let Some(base) = &mut f.baseline {
        for b in &mut base.branches {
            let top = b.frequency_hz.iter().flatten().fold(0.0_f64, |m, v| m.max(v.abs()));
            for (d, fr) in b.log_decrement.iter_mut().zip(&b.frequency_hz) {
                if matches!(fr, Some(v) if v.abs() <= 1e-6 * top) {
                    *d = None;
                }
            }
        }
    }
    let f = &f;
    let mut markers = vec![];
    if let Some(u) = f.critical_wind_speed.filter(|u| u.is_finite()) {
        markers.push(Marker { x: u, y: 0.0, label: format!("flutter U = {u:.1} m/s"), hollow: false });
    }
    XyPlot {
        title: "Damping of each branch".into(),
        x_label: "wind speed U [m/s]".into(),
        y_label: "logarithmic decrement [-]".into(),
        curves: branch_curves(f, |b| &b.log_decrement),
        zero_line: true,
        markers,
        y_cap: Some(2.0),
    }
}

/// Frequency of every branch against wind speed, with the critical point (U_F, f_F).
pub fn frequency_plot(f: &FlutterView) -> XyPlot {
    let mut markers = vec![];
    if let (Some(u), Some(fr)) = (f.critical_wind_speed, f.critical_frequency_hz) {
        if u.is_finite() && fr.is_finite() {
            markers.push(Marker { x: u, y: fr, label: format!("flutter f = {fr:.3} Hz"), hollow: false });
        }
    }
    XyPlot {
        title: "Frequency of each branch".into(),
        x_label: "wind speed U [m/s]".into(),
        y_label: "frequency [Hz]".into(),
        curves: branch_curves(f, |b| &b.frequency_hz),
        zero_line: false,
        markers,
        y_cap: None,
    }
}

fn scaled(v: &[Option<f64>], s: f64) -> Vec<Option<f64>> {
    v.iter().map(|x| x.map(|x| x * s)).collect()
}

/// One natural mode along the span: w, u and the edge displacement theta B/2 from the rotation,
/// normalised so that the largest of them reaches 1.
pub fn mode_shape_plot(m: &ModeShapeView, title: &str, half_width: f64) -> XyPlot {
    let rotation = scaled(&m.rotation, half_width);
    let peak = [&m.w, &m.u, &rotation].iter().flat_map(|c| c.iter().flatten()).fold(0.0_f64, |a, v| a.max(v.abs()));
    let unit = if peak > 0.0 && peak.is_finite() { 1.0 / peak } else { 1.0 };
    let mut curves = vec![
        Curve::from_columns("w (vertical)", &m.y, &scaled(&m.w, unit), 0),
        Curve::from_columns("u (lateral)", &m.y, &scaled(&m.u, unit), 1),
        Curve::from_columns("θ·B/2 (rotation)", &m.y, &scaled(&rotation, unit), 3),
    ];
    // Drop components that are absent or negligible next to the largest one (round-off).
    let size = |c: &Curve| c.points().fold(0.0_f64, |m, p| m.max(p.1.abs()));
    let largest = curves.iter().map(size).fold(0.0, f64::max);
    curves.retain(|c| size(c) > 1e-6 * largest && size(c) > 0.0);
    XyPlot {
        title: title.to_string(),
        x_label: "position along the span y [m]".into(),
        y_label: "mode shape (normalised)".into(),
        curves,
        zero_line: true,
        markers: vec![],
        y_cap: None,
    }
}

/// The flutter mode: heave amplitude and rotation amplitude (as edge displacement theta B/2) along the span.
pub fn flutter_mode_plot(m: &FlutterModeView, half_width: f64) -> XyPlot {
    XyPlot {
        title: "Flutter mode: amplitudes".into(),
        x_label: "position along the span y [m]".into(),
        y_label: "amplitude (largest = B/2) [m]".into(),
        curves: vec![
            Curve::from_columns("|h| heave", &m.y, &m.heave_amplitude, 0),
            Curve::from_columns("|θ|·B/2 rotation", &m.y, &scaled(&m.rotation_amplitude, half_width), 3),
        ],
        zero_line: true,
        markers: vec![],
        y_cap: None,
    }
}

/// The flutter mode: phases of heave and rotation along the span, in degrees.
pub fn flutter_phase_plot(m: &FlutterModeView) -> XyPlot {
    let deg = 180.0 / std::f64::consts::PI;
    let spread = |v: &[Option<f64>]| {
        let (lo, hi) = v.iter().flatten().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), x| (l.min(*x), h.max(*x)));
        (hi - lo) * deg
    };
    // Phases that differ along the span by rounding only: say the plot is constant.
    let constant = spread(&m.heave_phase) < PHASE_NOISE_DEG && spread(&m.rotation_phase) < PHASE_NOISE_DEG;
    XyPlot {
        title: if constant { "Flutter mode: phases (constant along the span)".into() } else { "Flutter mode: phases".into() },
        x_label: "position along the span y [m]".into(),
        y_label: "phase [deg]".into(),
        curves: vec![
            Curve::from_columns("heave", &m.y, &scaled(&m.heave_phase, deg), 0),
            Curve::from_columns("rotation", &m.y, &scaled(&m.rotation_phase, deg), 3),
        ],
        zero_line: false,
        markers: vec![],
        y_cap: None,
    }
}

/// A phase spread along the span below this [deg] is rounding noise (the mode of a uniform deck
/// moves in phase everywhere: its computed spread is ~1e-12 deg), not a travelling wave.
const PHASE_NOISE_DEG: f64 = 1e-6;

/// One point of a parameter study (the `points` of a study result).
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(default)]
pub struct StudyPointView {
    /// Value of the varied field.
    pub value: Option<f64>,
    /// U_F [m/s], `null` when nothing flutters in range.
    pub critical_wind_speed: Option<f64>,
    /// f_F [Hz].
    pub critical_frequency_hz: Option<f64>,
    /// Why there is no flutter point.
    pub reason: Option<String>,
    /// Validation errors of the model at this value (the point was not run): not a "no flutter".
    pub errors: Vec<serde_json::Value>,
}

/// A parameter study, as the page passes it: the study result plus the top of the wind speeds
/// searched (where "no flutter in range" points are drawn).
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(default)]
pub struct StudyView {
    /// The varied field's JSON path.
    pub vary: String,
    /// Its unit, for the axis (may be empty).
    pub unit: String,
    /// The points.
    pub points: Vec<StudyPointView>,
    /// Highest wind speed searched [m/s].
    pub wind_to: Option<f64>,
}

/// Critical flutter speed (`frequency == false`) or frequency against the varied parameter. Points
/// without flutter in range are open circles at the top of the plot: at U = the highest wind speed
/// searched for the speed plot, at the top of the range for the frequency plot, with a note.
pub fn study_plot(s: &StudyView, frequency: bool) -> XyPlot {
    let x: Vec<Option<f64>> = s.points.iter().map(|p| p.value).collect();
    let y: Vec<Option<f64>> = s.points.iter().map(|p| if frequency { p.critical_frequency_hz } else { p.critical_wind_speed }).collect();
    let label = if frequency { "flutter frequency f_F" } else { "flutter speed U_F" };
    let mut c = Curve::from_columns(label, &x, &y, if frequency { 1 } else { 0 });
    c.dots = true;
    let found: Vec<f64> = y.iter().flatten().copied().filter(|v| v.is_finite()).collect();
    let top = if frequency {
        found.iter().copied().fold(f64::NEG_INFINITY, f64::max)
    } else {
        s.wind_to.filter(|v| v.is_finite()).unwrap_or_else(|| found.iter().copied().fold(f64::NEG_INFINITY, f64::max))
    };
    let top = if top.is_finite() { top } else { 1.0 };
    let mut markers = vec![];
    let mut first = true;
    for p in &s.points {
        let none = if frequency { p.critical_frequency_hz.is_none() } else { p.critical_wind_speed.is_none() };
        // A value at which the model is invalid was not run: it is no "no flutter" point.
        let run = p.errors.is_empty() && !p.reason.as_deref().is_some_and(|r| r.starts_with("invalid model"));
        if let (Some(v), true) = (p.value.filter(|v| v.is_finite()), none && run) {
            let label = if first { if frequency { "no flutter in range".to_string() } else { format!("no flutter up to {} m/s", tick(top)) } } else { String::new() };
            markers.push(Marker { x: v, y: top, label, hollow: true });
            first = false;
        }
    }
    let x_label = if s.unit.is_empty() { s.vary.clone() } else { format!("{} [{}]", s.vary, s.unit) };
    XyPlot {
        title: if frequency { "Flutter frequency against the parameter".into() } else { "Flutter speed against the parameter".into() },
        x_label,
        y_label: if frequency { "f_F [Hz]".into() } else { "U_F [m/s]".into() },
        curves: vec![c],
        zero_line: false,
        markers,
        y_cap: None,
    }
}

/// The flutter derivatives against reduced velocity ([`crate::aero::derivative_curves`]): one
/// curve per non-zero derivative, H in the first colours, A after them, P last.
pub fn derivatives_plot(c: &crate::aero::DerivativeCurves) -> XyPlot {
    let x: Vec<Option<f64>> = c.reduced_velocity.iter().map(|v| Some(*v)).collect();
    let curves = c
        .columns
        .iter()
        .enumerate()
        .map(|(i, (name, values))| {
            let y: Vec<Option<f64>> = values.iter().map(|v| Some(*v)).collect();
            Curve::from_columns(name.clone(), &x, &y, i)
        })
        .collect();
    XyPlot {
        title: "Flutter derivatives".into(),
        x_label: "reduced velocity U/(f B) [-]".into(),
        y_label: "derivative [-] (h up, alpha nose-up)".into(),
        curves,
        zero_line: true,
        markers: vec![],
        y_cap: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rising() -> XyPlot {
        // A curve rising steeply at the left (as a heave branch's decrement does): the upper left
        // is covered, the upper right is empty.
        let x: Vec<Option<f64>> = (0..=40).map(|i| Some(i as f64)).collect();
        let y: Vec<Option<f64>> = (0..=40).map(|i| Some(if i < 10 { i as f64 } else { 0.0 })).collect();
        XyPlot {
            title: String::new(),
            x_label: String::new(),
            y_label: String::new(),
            curves: vec![Curve::from_columns("heave", &x, &y, 0)],
            zero_line: false,
            markers: vec![],
            y_cap: None,
        }
    }

    #[test]
    fn legend_goes_where_the_curves_are_not() {
        assert!(matches!(legend_corner(&rising(), (0.0, 40.0), (0.0, 10.0)), SeriesLabelPosition::UpperRight));
        let empty = XyPlot { curves: vec![], ..rising() };
        assert!(matches!(legend_corner(&empty, (0.0, 40.0), (0.0, 10.0)), SeriesLabelPosition::UpperLeft));
    }
}

// ---------------------------------------------------------------------------------------------
// Buffeting (issue 23): RMS and peak against wind speed, response spectra, RMS along the span.
// ---------------------------------------------------------------------------------------------

/// Lateral, vertical and torsional values as the run's `buffeting` result holds them.
#[derive(Clone, Debug, Default, Deserialize)]
pub struct MotionView {
    /// Lateral p [m] (absent for a section without sway).
    #[serde(default)]
    pub lateral: Option<Vec<Option<f64>>>,
    /// Vertical h [m].
    pub vertical: Vec<Option<f64>>,
    /// Torsion alpha [rad].
    pub torsion: Vec<Option<f64>>,
}

/// One position of the buffeting result.
#[derive(Clone, Debug, Default, Deserialize)]
pub struct BuffetingPointView {
    /// Position y [m].
    pub position: f64,
    /// RMS at each wind speed.
    pub rms: MotionView,
    /// Expected peak at each wind speed.
    pub peak: MotionView,
}

/// The spectra at one position.
#[derive(Clone, Debug, Default, Deserialize)]
pub struct SpectrumPointView {
    /// Position y [m].
    pub position: f64,
    /// S_p [m^2/Hz].
    #[serde(default)]
    pub lateral: Option<Vec<f64>>,
    /// S_h [m^2/Hz].
    pub vertical: Vec<f64>,
    /// S_alpha [rad^2/Hz].
    pub torsion: Vec<f64>,
}

/// The response spectra of the result.
#[derive(Clone, Debug, Default, Deserialize)]
pub struct SpectraView {
    /// Wind speed U [m/s].
    pub wind_speed: f64,
    /// Frequencies f [Hz].
    pub frequency_hz: Vec<f64>,
    /// At each position.
    pub points: Vec<SpectrumPointView>,
}

/// What the buffeting plots draw: the run's `buffeting` result, its flutter speed, the natural
/// modes' frequencies and which position.
#[derive(Clone, Debug, Default, Deserialize)]
pub struct BuffetingView {
    /// Wind speeds U [m/s].
    pub wind_speed: Vec<f64>,
    /// The positions.
    pub points: Vec<BuffetingPointView>,
    /// The spectra, if any.
    #[serde(default)]
    pub spectra: Option<SpectraView>,
    /// The run's critical wind speed U_F [m/s].
    #[serde(default)]
    pub flutter_speed: Option<f64>,
    /// The modes' frequencies f [Hz], marked on the spectra.
    #[serde(default)]
    pub mode_frequencies_hz: Vec<f64>,
    /// Index of the position drawn.
    #[serde(default)]
    pub point: usize,
}

/// The three components at one position as curves, torsion as `alpha B/2` [m].
fn motion_curves(x: &[Option<f64>], m: &MotionView, half_width: f64) -> Vec<Curve> {
    let mut curves = Vec::new();
    if let Some(p) = &m.lateral {
        curves.push(Curve::from_columns("lateral", x, p, 2));
    }
    curves.push(Curve::from_columns("vertical", x, &m.vertical, 0));
    let t: Vec<Option<f64>> = m.torsion.iter().map(|v| v.map(|a| a * half_width)).collect();
    curves.push(Curve::from_columns("torsion x B/2", x, &t, 1));
    curves
}

/// RMS (or, with `peak`, the expected peak) against wind speed at the view's position, the
/// flutter speed marked where it lies within the speeds drawn (the curves stop below it).
pub fn buffeting_speed_plot(v: &BuffetingView, peak: bool, half_width: f64) -> XyPlot {
    let x: Vec<Option<f64>> = v.wind_speed.iter().map(|u| Some(*u)).collect();
    let p = v.points.get(v.point).cloned().unwrap_or_default();
    let mut markers = Vec::new();
    if let Some(uf) = v.flutter_speed {
        if v.wind_speed.iter().any(|&u| u >= uf) || v.wind_speed.last().is_some_and(|&u| uf <= 1.2 * u) {
            markers.push(Marker { x: uf, y: 0.0, label: format!("U_F = {} m/s", tick(uf)), hollow: false });
        }
    }
    XyPlot {
        title: format!("Buffeting {} at y = {} m", if peak { "peak" } else { "RMS" }, tick(p.position)),
        x_label: "wind speed U [m/s]".into(),
        y_label: format!("{} [m; torsion alpha B/2]", if peak { "expected peak" } else { "RMS" }),
        curves: motion_curves(&x, if peak { &p.peak } else { &p.rms }, half_width),
        zero_line: true,
        markers,
        y_cap: None,
    }
}

/// The response spectra at the view's position on log-log axes (drawn as log10 of both), the
/// modes' frequencies marked along the top.
pub fn buffeting_spectra_plot(v: &BuffetingView, half_width: f64) -> XyPlot {
    let Some(s) = &v.spectra else { return XyPlot { title: "no spectra: every wind speed is at or above flutter".into(), ..XyPlot::default() } };
    let p = s.points.get(v.point).cloned().unwrap_or_default();
    let log = |x: f64| (x > 0.0 && x.is_finite()).then(|| x.log10());
    let x: Vec<Option<f64>> = s.frequency_hz.iter().map(|f| log(*f)).collect();
    let mut curves = Vec::new();
    if let Some(l) = &p.lateral {
        curves.push(Curve::from_columns("lateral [m2/Hz]", &x, &l.iter().map(|v| log(*v)).collect::<Vec<_>>(), 2));
    }
    curves.push(Curve::from_columns("vertical [m2/Hz]", &x, &p.vertical.iter().map(|v| log(*v)).collect::<Vec<_>>(), 0));
    let hw2 = half_width * half_width;
    curves.push(Curve::from_columns("torsion x (B/2)^2 [m2/Hz]", &x, &p.torsion.iter().map(|v| log(v * hw2)).collect::<Vec<_>>(), 1));
    let top = curves.iter().flat_map(|c| c.points()).map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    let (lo, hi) = (s.frequency_hz.first().copied().unwrap_or(0.0), s.frequency_hz.last().copied().unwrap_or(0.0));
    let markers = v
        .mode_frequencies_hz
        .iter()
        .filter(|f| **f >= lo && **f <= hi && top.is_finite())
        .filter_map(|f| log(*f).map(|x| Marker { x, y: top, label: format!("{} Hz", tick(*f)), hollow: true }))
        .collect();
    XyPlot {
        title: format!("Response spectra at U = {} m/s, y = {} m (log10 of both axes)", tick(s.wind_speed), tick(p.position)),
        x_label: "log10 f [Hz]".into(),
        y_label: "log10 S".into(),
        curves,
        zero_line: false,
        markers,
        y_cap: None,
    }
}

/// RMS of the vertical and torsional motion along the span, one curve per wind speed below flutter.
pub fn buffeting_span_plot(v: &BuffetingView, half_width: f64) -> XyPlot {
    let x: Vec<Option<f64>> = v.points.iter().map(|p| Some(p.position)).collect();
    let mut curves = Vec::new();
    for (i, u) in v.wind_speed.iter().enumerate() {
        let h: Vec<Option<f64>> = v.points.iter().map(|p| p.rms.vertical.get(i).copied().flatten()).collect();
        let t: Vec<Option<f64>> = v.points.iter().map(|p| p.rms.torsion.get(i).copied().flatten().map(|a| a * half_width)).collect();
        if h.iter().all(Option::is_none) {
            continue;
        }
        let mut c = Curve::from_columns(format!("vertical, U = {} m/s", tick(*u)), &x, &h, i);
        c.dots = true;
        curves.push(c);
        let mut c = Curve::from_columns(format!("torsion x B/2, U = {} m/s", tick(*u)), &x, &t, i);
        c.dots = true;
        c.baseline = true;
        curves.push(c);
    }
    XyPlot {
        title: "Buffeting RMS along the span".into(),
        x_label: "position y [m]".into(),
        y_label: "RMS [m; torsion alpha B/2 dashed]".into(),
        curves,
        zero_line: true,
        markers: Vec::new(),
        y_cap: None,
    }
}
