//! `analysis.steps` (issue 22: the full-mode sweep's cost independent of the requested grid):
//! its names, its refusal of a name it does not know, and what an adaptive run reports. The
//! critical speed against the grid and the factorisation count are unit tests beside the
//! full-mode system (`src/analysis/full_mode.rs`); the bridge in tests/bridge_full_mode.rs.

use serde_json::json;
use stripflutter::analysis;
use stripflutter::model::examples;

/// An unknown `analysis.steps` is refused, naming the field and the names it takes.
#[test]
fn an_unknown_analysis_steps_is_refused_naming_the_field() {
    let mut v = examples::example("seed-plate-full").unwrap();
    v["analysis"]["steps"] = json!("fast");
    let e = analysis::parse(&v).map(|_| ()).unwrap_err().to_string();
    assert!(e.contains("analysis.steps") && e.contains("grid") && e.contains("adaptive"), "{e}");
}

/// The paper's plate full-mode, 1 to 150 m/s on the 1 m/s grid, adaptive: each branch reported at
/// the speeds solved (grid speeds, increasing, the range's ends among them, fewer than the grid's),
/// the critical speed refined (`critical_source` "refined") between solved speeds and equal to the
/// grid run's to 1e-6 (issue 22), and the run says how many speeds it solved.
#[test]
fn the_adaptive_sweep_reports_the_speeds_it_solved_and_the_grid_s_critical_speed() {
    let v = examples::example("seed-plate-full").unwrap();
    let (model, _) = analysis::parse(&v).unwrap();
    let grid = analysis::run(&model, &mut |_| true).unwrap();
    let mut a = v.clone();
    a["analysis"]["steps"] = json!("adaptive");
    let (model, _) = analysis::parse(&a).unwrap();
    let adaptive = analysis::run(&model, &mut |_| true).unwrap();
    let (ug, ua) = (grid.flutter.critical_wind_speed.unwrap(), adaptive.flutter.critical_wind_speed.unwrap());
    assert!((ua / ug - 1.0).abs() < 1e-6, "{ua} against {ug}");
    assert_eq!(adaptive.flutter.critical_source, Some(stripflutter::flutter::CriticalSource::Refined));
    for b in &adaptive.flutter.branches {
        let u = &b.wind_speed;
        assert!(u.len() < 150 && u.len() == b.frequency_hz.len(), "mode {}: {} speeds", b.mode, u.len());
        assert_eq!((u.first(), u.last()), (Some(&1.0), Some(&150.0)));
        assert!(u.windows(2).all(|w| w[1] > w[0] && w[1].fract() == 0.0), "{u:?}");
    }
    let note = format!("{} of the 150 requested wind speeds solved", adaptive.flutter.branches[0].wind_speed.len());
    assert!(adaptive.notes.iter().any(|w| w.contains(&note)), "{:?}", adaptive.notes);
}
