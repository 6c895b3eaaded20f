//! The paper's convergence grid (Table 3): its plate on strips 1..4 x sections 4..20, for the
//! consistent and the paper's lumped spline discretisation of the line load.

use std::sync::OnceLock;
use stripflutter::model::AeroLoad;
use stripflutter::analysis::study::{self, Grid, GridCell};

fn grid() -> &'static Grid {
    static GRID: OnceLock<Grid> = OnceLock::new();
    GRID.get_or_init(|| study::table3(&mut |_| true).unwrap())
}

fn cell(load: AeroLoad, strips: usize, sections: usize) -> &'static GridCell {
    grid().cells.iter().find(|c| c.aero_load == load && c.strips == strips && c.sections == sections).unwrap()
}

/// The paper's Table 3 (tests/reference/table3.json cites it): its U_f [m/s] on `strips` x
/// `sections`, lumped load.
fn paper_speed(strips: usize, sections: usize) -> f64 {
    static TABLE: OnceLock<serde_json::Value> = OnceLock::new();
    let t = TABLE.get_or_init(|| serde_json::from_str(include_str!("reference/table3.json")).unwrap());
    let index = |key: &str, n: usize| t[key].as_array().unwrap().iter().position(|x| x.as_u64() == Some(n as u64)).unwrap();
    t["critical_wind_speed"][index("sections", sections)][index("strips", strips)].as_f64().unwrap()
}

fn speed(load: AeroLoad, strips: usize, sections: usize) -> f64 {
    cell(load, strips, sections).critical_wind_speed.unwrap()
}

/// Going from 16 to 20 sections changes U_f by less than 0.3% in every column. Consistent load:
/// the mesh enters only through the two natural modes, whose eigenvalues converge like h^4
/// (tests/convergence_sections.rs), so the change is ~1e-5. Lumped load: replacing the Gram
/// matrix int phi_m phi_n by its row sums is a quadrature error of order h^2 in the generalised
/// force; from the 4-section error (~10%) that leaves 10% x 16 (1/16^2 - 1/20^2) = 0.23% between
/// 16 and 20 sections, inside 0.3%.
const CONVERGED: f64 = 0.003;

#[test]
fn grid_converges_in_the_sections() {
    let g = grid();
    assert_eq!(g.cells.len(), 4 * 5 * 2);
    for load in [AeroLoad::Consistent, AeroLoad::Lumped] {
        for strips in 1..=4 {
            let (u16, u20) = (speed(load, strips, 16), speed(load, strips, 20));
            assert!((u20 / u16 - 1.0).abs() < CONVERGED, "{load:?} {strips} strips: {u16} -> {u20}");
            let (f16, f20) = (
                cell(load, strips, 16).critical_frequency_hz.unwrap(),
                cell(load, strips, 20).critical_frequency_hz.unwrap(),
            );
            assert!((f20 / f16 - 1.0).abs() < CONVERGED, "{load:?} {strips} strips: {f16} -> {f20} Hz");
        }
    }
}

/// The lumped load converges like h^2 to the consistent value: Richardson's extrapolation of the
/// 16- and 20-section lumped speeds, U + (U20 - U16) 16^2/(20^2 - 16^2), lands on the consistent
/// 20-section speed (measured: 1.3e-5 apart). 2e-4 bounds the next (h^4) term of the lumping error
/// by the 4-section error (10%) times (4/20)^4 = 1.6e-4.
#[test]
fn lumped_extrapolates_to_consistent_at_second_order() {
    for strips in [2, 4] {
        let (u16, u20) = (speed(AeroLoad::Lumped, strips, 16), speed(AeroLoad::Lumped, strips, 20));
        let extrapolated = u20 + (u20 - u16) * 256.0 / (400.0 - 256.0);
        let consistent = speed(AeroLoad::Consistent, strips, 20);
        assert!((extrapolated / consistent - 1.0).abs() < 2e-4, "{strips} strips: {extrapolated} vs {consistent}");
        // And the lumped speeds rise monotonically towards it, as the paper's do.
        let u: Vec<f64> = study::TABLE3_SECTIONS.iter().map(|&s| speed(AeroLoad::Lumped, strips, s)).collect();
        assert!(u.windows(2).all(|w| w[1] > w[0]), "{u:?}");
    }
}

/// The paper's coarse-mesh error is ours with the lumped load: U_f(4)/U_f(20) is 0.906 in the
/// paper (102.5/113.1, 2 strips, its main mesh) and U_f(8)/U_f(20) 0.976; the paper gives 4
/// digits, so the ratios are known to ~0.1%, and 0.5% allows for the paper's rounding of the
/// converged value. Its 4-strip column scatters by 1.1% from its 2-strip one at 8 sections
/// (111.6 vs 110.4) although the plate barely deforms across the width, so there 1.5%. The
/// converged speed itself is within Table 2's 2% (tests/flutter_plate.rs).
#[test]
fn lumped_grid_reproduces_the_papers_convergence() {
    for (strips, tolerance) in [(2, 0.005), (4, 0.015)] {
        let u20 = speed(AeroLoad::Lumped, strips, 20);
        let p20 = paper_speed(strips, 20);
        assert!((u20 / p20 - 1.0).abs() < 0.02, "{strips} strips: {u20} vs paper {p20}");
        for sections in [4, 8] {
            let ours = speed(AeroLoad::Lumped, strips, sections) / u20;
            let paper = paper_speed(strips, sections) / p20;
            assert!((ours / paper - 1.0).abs() < tolerance, "{strips} strips, {sections} sections: {ours} vs paper {paper}");
        }
    }
}

/// The self-excited forces follow the rigid-body motion of the cross-section (a width-weighted
/// least-squares fit), not the slope of one nodal line, so the strip count changes U_f only as
/// far as it changes the structure: the torsion mode's stiffness across the width. Measured: 1, 3
/// and 4 strips are +9.1e-5, -8.9e-5 and -1.07e-4 from 2 strips, the same in every cell (both
/// loads, 4 to 20 sections: the structure's change, not the load's). Bound 2e-4, the "0.02 %"
/// docs/model-format.md states (issue 12; with the old single-line kinematics 1 and 3 strips were
/// off by ~1%).
const STRIP_PARITY: f64 = 2e-4;

#[test]
fn strip_parity_does_not_move_the_critical_speed() {
    for load in [AeroLoad::Consistent, AeroLoad::Lumped] {
        for &sections in &study::TABLE3_SECTIONS {
            let two = speed(load, 2, sections);
            for strips in [1, 3, 4] {
                let u = speed(load, strips, sections);
                assert!((u / two - 1.0).abs() < STRIP_PARITY, "{load:?} {sections} sections: {strips} strips {u}, 2 strips {two}");
            }
        }
    }
    // No cell carries a note about where the forces act: there is nothing to warn about.
    assert!(grid().cells.iter().all(|c| c.note.as_deref().is_none_or(|n| !n.contains("mid-width"))));
}

#[test]
fn the_grid_prints_the_papers_table_3() {
    // The CLI prints the paper's values beside its own: they are the table's.
    for c in &grid().cells {
        let (u, _) = c.paper.unwrap();
        assert_eq!(u, paper_speed(c.strips, c.sections), "{} strips, {} sections", c.strips, c.sections);
    }
}

#[test]
fn text_table_lists_every_cell_and_the_paper() {
    let text = study::grid_text(grid());
    assert!(text.contains("aero_load = consistent") && text.contains("aero_load = lumped") && text.contains("paper, Table 3"));
    assert!(text.contains("113.1 / 0.1055"));
    let u = speed(AeroLoad::Lumped, 2, 20);
    assert!(text.contains(&format!("{u:8.2}")));
    // Never NaN in any output.
    assert!(!text.contains("NaN"));
    let json = serde_json::to_string(grid()).unwrap();
    assert!(!json.contains("NaN"));
}

#[test]
fn command_line_table3() {
    let bin = env!("CARGO_BIN_EXE_stripflutter");
    let out = std::process::Command::new(bin).args(["table3", "--json"]).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["cells"].as_array().unwrap().len(), 40);
    // The same grid as the library's (same code, deterministic).
    let lumped_2_20 = v["cells"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["aero_load"] == "lumped" && c["strips"] == 2 && c["sections"] == 20)
        .unwrap();
    // serde_json (without its `float_roundtrip` feature) may read a printed number back a unit in
    // the last place off, so "the same number" is to 1e-15.
    const JSON_READ_BACK: f64 = 1e-15;
    let (cli, lib) = (lumped_2_20["critical_wind_speed"].as_f64().unwrap(), speed(AeroLoad::Lumped, 2, 20));
    assert!((cli - lib).abs() <= JSON_READ_BACK * lib, "{cli} vs {lib}");
    let out = std::process::Command::new(bin).args(["table3", "--bogus"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
}
