//! The plots draw on plotters' SVG backend: one polyline per branch (per unbroken run), the legend
//! names the modes, the critical point is marked, and the hover map inverts the axes.

use plotters::prelude::*;
use stripflutter::output::plot::{self, Curve, FlutterView, ModeShapeView, Style, XyPlot};

fn flutter_json() -> FlutterView {
    // Two branches over 0..40 m/s; the torsion branch's decrement crosses zero at 30 m/s.
    let u: Vec<f64> = (0..=40).map(|i| i as f64).collect();
    let heave: Vec<f64> = u.iter().map(|u| 0.02 + 0.004 * u).collect();
    let torsion: Vec<f64> = u.iter().map(|u| 0.06 - 0.002 * u).collect();
    let json = serde_json::json!({
        "critical_wind_speed": 30.0,
        "critical_frequency_hz": 0.5,
        "critical_branch": 2,
        "divergence_wind_speed": null,
        "branches": [
            {"mode": 1, "shape": "symmetric heave 1", "wind_speed": u, "frequency_hz": vec![0.3; 41],
             "log_decrement": heave, "damping_ratio": vec![0.0; 41]},
            {"mode": 2, "shape": "torsion 1", "wind_speed": u, "frequency_hz": vec![0.6; 41],
             "log_decrement": torsion, "damping_ratio": vec![0.0; 41]}
        ],
        "flutter_mode": null
    });
    serde_json::from_value(json).unwrap()
}

/// The SVG of a plot, its axis ranges ((x0, x1), (y0, y1)) and the probe point, if any.
type Drawn = (String, ((f64, f64), (f64, f64)), Option<(f64, f64)>);

fn svg_of(p: &XyPlot, size: (u32, u32)) -> Drawn {
    let mut svg = String::new();
    let probe;
    let ranges;
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        let map = plot::draw(&root, p, Style::default()).expect("draws");
        ranges = (map.x_range, map.y_range);
        probe = map.to_data((size.0 as i32 / 2, size.1 as i32 / 2));
        assert_eq!(map.to_data((-50, -50)), None, "outside the axes");
    }
    (svg, ranges, probe)
}

#[test]
fn log_decrement_plot_has_a_polyline_per_branch_a_legend_and_the_critical_point() {
    let f = flutter_json();
    let p = plot::log_decrement_plot(&f);
    assert_eq!(p.curves.len(), 2);
    assert!(p.curves[1].emphasis && !p.curves[0].emphasis, "the critical branch is emphasised");
    let (svg, ((x0, x1), (y0, y1)), probe) = svg_of(&p, (800, 500));
    // One polyline per branch, plus the zero line and the two legend samples (paths).
    let polylines = svg.matches("<polyline").count();
    assert!(polylines >= 2, "{polylines} polylines in\n{svg}");
    assert!(svg.contains("mode 1: symmetric heave 1"), "legend names mode 1");
    assert!(svg.contains("mode 2: torsion 1"), "legend names mode 2");
    assert!(svg.contains("flutter U = 30.0 m/s"), "critical point labelled");
    assert!(svg.contains("<circle"), "critical point drawn");
    assert!(svg.contains("logarithmic decrement"), "y axis described");
    // x range is exactly the data; y range includes zero and the data.
    assert_eq!((x0, x1), (0.0, 40.0));
    assert!(y0 < -0.02 && y1 > 0.18, "y range {y0}..{y1}");
    // The centre pixel maps back inside the axes.
    let (px, py) = probe.expect("centre is inside the axes");
    assert!(px > x0 && px < x1 && py > y0 && py < y1);
}

#[test]
fn hover_map_inverts_the_axes() {
    // A single straight line from (0,0) to (10,10): the pixel of the data point (5, 5) maps back to it.
    let p = XyPlot {
        curves: vec![Curve::from_columns("line", &[Some(0.0), Some(10.0)], &[Some(0.0), Some(10.0)], 0)],
        ..Default::default()
    };
    let mut svg = String::new();
    let root = SVGBackend::with_string(&mut svg, (600, 400)).into_drawing_area();
    let map = plot::draw(&root, &p, Style::default()).unwrap();
    // Scan pixels, find the one mapping closest to (5, y) and check the x resolution is one pixel.
    let ((x0, x1), _) = (map.x_range, map.y_range);
    let mut best = None;
    for px in 0..600 {
        if let Some((x, _)) = map.to_data((px, 200)) {
            let d = (x - 5.0).abs();
            if best.is_none_or(|(bd, _)| d < bd) {
                best = Some((d, px));
            }
        }
    }
    let (d, _) = best.expect("some pixel row 200 is inside the axes");
    assert!(d <= (x1 - x0) / 400.0, "nearest x to 5 is {d} away");
}

#[test]
fn missing_values_break_the_line() {
    let c = Curve::from_columns(
        "gappy",
        &[Some(0.0), Some(1.0), Some(2.0), Some(3.0), Some(4.0)],
        &[Some(1.0), None, Some(3.0), Some(f64::NAN), Some(5.0)],
        0,
    );
    assert_eq!(c.segments, vec![vec![(0.0, 1.0)], vec![(2.0, 3.0)], vec![(4.0, 5.0)]]);
}

#[test]
fn empty_and_degenerate_data_still_draw() {
    let empty = plot::log_decrement_plot(&FlutterView::default());
    let (svg, ((x0, x1), (y0, y1)), _) = svg_of(&empty, (400, 300));
    assert!(svg.starts_with("<svg"));
    assert!(x1 > x0 && y1 > y0);
    let flat = XyPlot {
        curves: vec![Curve::from_columns("flat", &[Some(2.0), Some(2.0)], &[Some(1.0), Some(1.0)], 0)],
        ..Default::default()
    };
    let (_, ((x0, x1), (y0, y1)), _) = svg_of(&flat, (400, 300));
    assert!(x1 > x0 && y1 > y0);
}

#[test]
fn mode_shape_plot_keeps_the_nonzero_components() {
    let y: Vec<Option<f64>> = (0..=20).map(|i| Some(i as f64 * 5.0)).collect();
    let w: Vec<Option<f64>> = (0..=20).map(|i| Some((std::f64::consts::PI * i as f64 / 20.0).sin())).collect();
    let m: ModeShapeView = serde_json::from_value(serde_json::json!({
        "number": 1, "y": y, "w": w, "u": vec![0.0; 21], "rotation": vec![0.0; 21]
    }))
    .unwrap();
    let p = plot::mode_shape_plot(&m, "mode 1: symmetric heave 1, 0.300 Hz", 5.0);
    assert_eq!(p.curves.len(), 1, "u and rotation are zero and dropped");
    let (svg, ((x0, x1), _), _) = svg_of(&p, (600, 300));
    assert_eq!((x0, x1), (0.0, 100.0));
    assert!(svg.contains("<polyline"));
    assert!(svg.contains("mode 1: symmetric heave 1, 0.300 Hz"));
}

#[test]
fn a_runaway_branch_does_not_flatten_the_others() {
    // Branch 2's decrement runs away to -1e7 over its last points (as after divergence).
    let u: Vec<f64> = (0..=100).map(|i| i as f64).collect();
    let calm: Vec<f64> = u.iter().map(|u| 0.05 - 0.001 * u).collect();
    let wild: Vec<f64> = u.iter().map(|&u| if u > 97.0 { -1e7 } else { 0.02 }).collect();
    let f: FlutterView = serde_json::from_value(serde_json::json!({
        "branches": [
            {"mode": 1, "wind_speed": u, "log_decrement": calm},
            {"mode": 2, "wind_speed": u, "log_decrement": wild}
        ]
    }))
    .unwrap();
    let ((_, _), (y0, y1)) = plot::log_decrement_plot(&f).ranges();
    assert!(y0 > -1.0 && y1 < 1.0, "y range {y0}..{y1} follows the calm data");
    assert!(y0 <= -0.05 && y1 >= 0.05, "y range {y0}..{y1} holds the calm branch");
}

#[test]
fn clipping_interpolates_the_crossings() {
    let seg = [(0.0, 0.0), (1.0, 2.0), (2.0, 0.0)];
    assert_eq!(plot::clip_y(&seg, -1.0, 1.0), vec![vec![(0.0, 0.0), (0.5, 1.0)], vec![(1.5, 1.0), (2.0, 0.0)]]);
    // A segment passing straight through the band from above to below.
    assert_eq!(plot::clip_y(&[(0.0, 2.0), (4.0, -2.0)], -1.0, 1.0), vec![vec![(1.0, 1.0), (3.0, -1.0)]]);
    assert_eq!(plot::clip_y(&[(0.0, 0.5), (1.0, 0.25)], -1.0, 1.0), vec![vec![(0.0, 0.5), (1.0, 0.25)]]);
}

#[test]
fn tick_labels_are_short() {
    assert_eq!(plot::tick(20.0), "20");
    assert_eq!(plot::tick(0.15), "0.15");
    assert_eq!(plot::tick(-0.0004), "-0.0004");
    assert_eq!(plot::tick(3.5e10), "3.5e10");
    assert_eq!(plot::tick(1.0 / 3.0), "0.3333");
    assert_eq!(plot::tick(0.0), "0");
}

#[test]
fn decrements_of_a_zero_frequency_branch_do_not_set_the_range() {
    // A branch whose frequency falls towards zero has a decrement -2 pi mu / omega without bound
    // (here 1e33 on the upper half of the sweep, alternating in sign): such values must not set the
    // y range, or the torsion branch that flutters becomes a flat line at zero.
    let u: Vec<f64> = (1..=150).map(|i| i as f64).collect();
    let torsion: Vec<f64> = u.iter().map(|u| 0.1 - 0.001 * u).collect();
    let heave: Vec<f64> = u.iter().map(|&u| if u > 80.0 { if (u as i32) % 2 == 0 { 1e33 } else { -6e33 } } else { 0.01 }).collect();
    let f: FlutterView = serde_json::from_value(serde_json::json!({
        "critical_wind_speed": 100.0,
        "branches": [
            {"mode": 1, "wind_speed": u, "log_decrement": heave},
            {"mode": 4, "wind_speed": u, "log_decrement": torsion}
        ]
    }))
    .unwrap();
    let (_, (y0, y1)) = plot::log_decrement_plot(&f).ranges();
    assert!(y0 > -0.1 && y1 < 0.2 && y0 < -0.05 && y1 > 0.099, "y range {y0}..{y1}");
}

#[test]
fn decrement_is_broken_where_the_frequency_is_zero() {
    let f: FlutterView = serde_json::from_value(serde_json::json!({
        "branches": [{"mode": 1, "wind_speed": [1.0, 2.0, 3.0, 4.0],
                      "frequency_hz": [0.2, 0.1, 0.0, 0.0], "log_decrement": [0.1, 0.2, 1e30, -1e30]}]
    }))
    .unwrap();
    let p = plot::log_decrement_plot(&f);
    assert_eq!(p.curves[0].segments, vec![vec![(1.0, 0.1), (2.0, 0.2)]]);
}

#[test]
fn a_baseline_adds_lighter_dashed_curves_under_the_current_ones() {
    let mut f = flutter_json();
    let n = f.branches.len();
    f.baseline = Some(Box::new(flutter_json()));
    for p in [plot::log_decrement_plot(&f), plot::frequency_plot(&f)] {
        assert_eq!(p.curves.len(), 2 * n);
        assert_eq!(p.curves.iter().filter(|c| c.baseline).count(), n);
        assert!(p.curves.iter().filter(|c| c.baseline).all(|c| c.label.starts_with("baseline ") && !c.emphasis));
        // It draws.
        let (svg, _, _) = svg_of(&p, (640, 400));
        assert!(svg.contains("baseline mode"));
    }
}

#[test]
fn a_study_plot_marks_points_without_flutter_as_open_circles_at_the_top() {
    let view: plot::StudyView = serde_json::from_value(serde_json::json!({
        "vary": "section.heave_frequency_hz", "unit": "Hz", "wind_to": 25.0,
        "points": [
            { "value": 0.1, "critical_wind_speed": 14.0, "critical_frequency_hz": 0.6 },
            { "value": 0.2, "critical_wind_speed": 13.0, "critical_frequency_hz": 0.62 },
            { "value": 0.3, "critical_wind_speed": null, "critical_frequency_hz": null, "reason": "no branch loses its damping" }
        ]
    }))
    .unwrap();
    let p = plot::study_plot(&view, false);
    assert_eq!(p.curves.len(), 1);
    assert!(p.curves[0].dots);
    assert_eq!(p.curves[0].points_len(), 2);
    assert_eq!(p.markers.len(), 1);
    assert!(p.markers[0].hollow);
    assert_eq!((p.markers[0].x, p.markers[0].y), (0.3, 25.0));
    assert!(p.markers[0].label.contains("no flutter up to 25 m/s"));
    assert_eq!(p.x_label, "section.heave_frequency_hz [Hz]");
    let q = plot::study_plot(&view, true);
    assert_eq!((q.markers[0].x, q.markers[0].y), (0.3, 0.62));
    let (svg, _, _) = svg_of(&p, (640, 400));
    assert!(svg.contains("no flutter up to 25 m/s"));
}

#[test]
fn derivatives_plot_draws_one_curve_per_flat_plate_derivative() {
    use stripflutter::{aero, model::{Derivatives, TheodorsenKind}};
    let curves = aero::derivative_curves(&Derivatives::Theodorsen(TheodorsenKind::Jones), 40).unwrap();
    // The flat plate has exactly H1-H4 and A1-A4 (notes Sec. 5).
    let names: Vec<&str> = curves.columns.keys().map(String::as_str).collect();
    assert_eq!(names, ["A1", "A2", "A3", "A4", "H1", "H2", "H3", "H4"]);
    // Each value is the flat plate's at K = 2 pi / (U/fB): R. T. Jones' C(k) (notes Eq. 54-55)
    // and the notes' H1 and A2, written out here; the same formulas in another order, so 1e-12.
    let pi = std::f64::consts::PI;
    for i in [3, 17, 31] {
        let kk = 2.0 * pi / curves.reduced_velocity[i];
        let k = kk / 2.0;
        let (a, b) = (0.0455 / k, 0.3 / k);
        let f = 1.0 - 0.165 / (1.0 + a * a) - 0.335 / (1.0 + b * b);
        let g = -(0.165 * a / (1.0 + a * a) + 0.335 * b / (1.0 + b * b));
        let (h1, a2) = (-2.0 * pi * f / kk, -pi / (8.0 * kk) * (1.0 - f - 4.0 * g / kk));
        assert!((curves.columns["H1"][i] - h1).abs() <= 1e-12 * h1.abs(), "H1 at {i}");
        assert!((curves.columns["A2"][i] - a2).abs() <= 1e-12 * a2.abs().max(1.0), "A2 at {i}");
    }
    let plot = stripflutter::output::plot::derivatives_plot(&curves);
    assert_eq!(plot.curves.len(), 8);
}

#[test]
fn rounding_noise_at_zero_is_labelled_zero() {
    // plotters' tick at zero on an axis from -1 to 1 can come out as -1.388e-17.
    assert_eq!(plot::tick_on(-1.3877787807814457e-17, 2.0), "0");
    assert_eq!(plot::tick_on(0.25, 2.0), "0.25");
    // A genuinely small axis keeps its small ticks.
    assert_eq!(plot::tick_on(2e-12, 1e-11), "2e-12");
}

#[test]
fn normalised_mode_shape_reaches_one() {
    // A mass-normalised mode is ~1e-3 m/sqrt(kg): the plot says "normalised", so its peak is 1.
    let y: Vec<Option<f64>> = (0..=20).map(|i| Some(i as f64 * 5.0)).collect();
    let w: Vec<Option<f64>> = (0..=20).map(|i| Some(-2.5e-3 * (std::f64::consts::PI * i as f64 / 20.0).sin())).collect();
    let m: ModeShapeView = serde_json::from_value(serde_json::json!({
        "number": 1, "y": y, "w": w, "u": vec![0.0; 21], "rotation": vec![0.0; 21]
    }))
    .unwrap();
    let p = plot::mode_shape_plot(&m, "mode 1", 5.0);
    let peak = p.curves.iter().flat_map(|c| c.segments.iter().flatten()).fold(0.0_f64, |a, q| a.max(q.1.abs()));
    assert!((peak - 1.0).abs() < 1e-12, "peak {peak}");
}

#[test]
fn phases_constant_along_the_span_are_said_to_be() {
    let view = |spread: f64| -> plot::FlutterModeView {
        serde_json::from_value(serde_json::json!({
            "y": [0.0, 150.0, 300.0], "heave_amplitude": [0.0, 1.0, 0.0], "rotation_amplitude": [0.0, 0.5, 0.0],
            "heave_phase": [0.3, 0.3 + spread, 0.3], "rotation_phase": [1.2, 1.2, 1.2 - spread]
        }))
        .unwrap()
    };
    assert_eq!(plot::flutter_phase_plot(&view(1e-14)).title, "Flutter mode: phases (constant along the span)");
    assert_eq!(plot::flutter_phase_plot(&view(0.2)).title, "Flutter mode: phases");
}

#[test]
fn invalid_study_points_are_not_no_flutter_markers() {
    let view: plot::StudyView = serde_json::from_value(serde_json::json!({
        "vary": "section.torsion_frequency_hz", "unit": "Hz", "wind_to": 25.0,
        "points": [
            {"value": -1.0, "critical_wind_speed": null, "reason": "invalid model at this value",
             "errors": [{"field": "section.torsion_frequency_hz", "value": "-1", "rule": "must be greater than 0"}]},
            {"value": 1.0, "critical_wind_speed": 13.7, "critical_frequency_hz": 0.65},
            {"value": 3.0, "critical_wind_speed": null, "reason": "no flutter in range up to 25 m/s"}
        ]
    }))
    .unwrap();
    let p = plot::study_plot(&view, false);
    assert_eq!(p.markers.len(), 1, "only the valid point without flutter is an open circle");
    assert_eq!(p.markers[0].x, 3.0);
}

/// The buffeting plots of a run (the 11a flat-plate section up to and past its flutter speed):
/// RMS against wind speed with one curve per component (torsion as alpha B/2) that stops at the
/// flutter speed, U_F marked; the spectra on log10 axes with each mode's frequency marked; all
/// draw on SVG.
#[test]
fn buffeting_plots_draw_and_stop_at_flutter() {
    let model = serde_json::json!({
        "section": {"width": 31.0, "mass": 22740.0, "mass_moment": 2.47e6, "heave_frequency_hz": 0.1, "torsion_frequency_hz": 0.278,
                    "heave_damping_ratio": 0.003, "torsion_damping_ratio": 0.003},
        "air_density": 1.22, "derivatives": {"theodorsen": "exact"}, "wind_speed": {"from": 5.0, "to": 85.0, "step": 1.0},
        "buffeting": {"wind_speeds": [15.0, 45.0, 80.0],
            "turbulence": {"intensity": {"u": 0.0, "w": 0.05}, "length_scale": {"u": 200.0, "w": 20.0}},
            "static_coefficients": {"depth_ratio": 0.129, "drag": 0.0, "lift_slope": 6.283, "moment_slope": 1.571},
            "frequency_hz": {"from": 0.001, "to": 1.0, "count": 1000}}
    });
    let (m, _) = stripflutter::analysis::parse(&model).unwrap();
    let r = serde_json::to_value(stripflutter::analysis::run(&m, &mut |_| true).unwrap()).unwrap();
    let mut view = r["buffeting"].clone();
    view["flutter_speed"] = r["flutter"]["critical_wind_speed"].clone();
    view["mode_frequencies_hz"] = serde_json::json!([0.1, 0.278]);
    let v: plot::BuffetingView = serde_json::from_value(view).unwrap();
    let rms = plot::buffeting_speed_plot(&v, false, 15.5);
    assert_eq!(rms.curves.iter().map(|c| c.label.as_str()).collect::<Vec<_>>(), ["vertical", "torsion x B/2"]);
    // 80 m/s is past U_F (77.2 m/s): each curve is one run of the two speeds below it.
    assert!(rms.curves.iter().all(|c| c.points_len() == 2), "{:?}", rms.curves);
    assert_eq!(rms.markers.len(), 1);
    assert!(rms.markers[0].label.starts_with("U_F = 77.2"), "{}", rms.markers[0].label);
    let spectra = plot::buffeting_spectra_plot(&v, 15.5);
    assert_eq!(spectra.markers.len(), 2);
    assert!((spectra.markers[1].x - 0.278f64.log10()).abs() < 1e-12);
    for p in [rms, plot::buffeting_speed_plot(&v, true, 15.5), spectra] {
        let (svg, _, _) = svg_of(&p, (640, 400));
        assert!(svg.contains("<polyline"), "{}", p.title);
    }
}
