//! Measured derivative tables: CSV and JSON input, validation with field paths, convention
//! conversion, interpolation, extrapolation warnings, and tabulated flat-plate derivatives.

use std::f64::consts::PI;
use stripflutter::aero::{
    flat_plate, tabulate_flat_plate, AeroError, DerivativeTable, Extrapolation, FlutterDerivatives,
    Interpolation, Source,
    TableConvention::{HeaveDown, ThisTool},
};
use stripflutter::model::{Derivatives, TheodorsenKind::Exact};
use stripflutter::Error;

/// Interpolation at a row, or of data the interpolant reproduces exactly (lines, and quadratics
/// away from the end intervals), is exact up to rounding of a few operations on O(1) numbers.
const EXACT_TOL: f64 = 1e-12;

/// The brief's accuracy target for 30 rows over U/(f B) = 0.5..40: 0.5 % of the derivative's
/// largest magnitude over the mid range 2..30. Scaled by the largest magnitude, not pointwise,
/// because H2, H4 and A2 cross zero in that range, where a relative error means nothing.
const TABULATED_FLAT_PLATE_TOL: f64 = 5e-3;

/// The table checked, then evaluated at `U/(f B) = ur`.
fn at(t: &DerivativeTable, ur: f64) -> (FlutterDerivatives, Option<String>) {
    t.checked().unwrap().at(ur).unwrap()
}

fn field_paths(e: Error) -> Vec<String> {
    match e {
        Error::Invalid(list) => list.into_iter().map(|f| f.field).collect(),
        other => panic!("expected Invalid, got {other:?}"),
    }
}

#[test]
fn csv_with_any_accepted_header_reads_back_its_rows() {
    for head in ["U/fB", "Ur", "reduced_velocity", "U/(f B)", "u_r"] {
        let text = format!("# Kap Shui Mun-like\n{head}, H1 ,a2*, P4\n2, -0.5, -0.02, 0.1\n\n4,-1.1,-0.05,0.2\n8;-2.6;-0.15;0.3\n");
        let t = DerivativeTable::from_csv(&text, ThisTool).unwrap();
        assert_eq!(t.reduced_velocity, vec![2.0, 4.0, 8.0]);
        assert_eq!(t.columns["H1"], vec![-0.5, -1.1, -2.6]);
        assert_eq!(t.columns["A2"], vec![-0.02, -0.05, -0.15]);
        assert_eq!(t.interpolation, Interpolation::MonotoneCubic);
        let (d, w) = at(&t, 4.0);
        assert!(w.is_none());
        assert_eq!((d.h[0], d.a[1], d.p[3]), (-1.1, -0.05, 0.2));
        // Missing columns are zero.
        assert!(d.h[1..].iter().all(|&v| v == 0.0) && d.a[2..].iter().all(|&v| v == 0.0));
    }
    // A byte-order mark and Windows line ends (spreadsheet export).
    let t = DerivativeTable::from_csv("\u{feff}Ur,H1\r\n1,2\r\n3,4\r\n", ThisTool).unwrap();
    assert_eq!(t.columns["H1"], vec![2.0, 4.0]);
    // Tabs and blanks (spreadsheet paste) too.
    let t = DerivativeTable::from_csv("Ur\tH1\n1\t2\n3\t4", ThisTool).unwrap();
    assert_eq!(t.columns["H1"], vec![2.0, 4.0]);
    let t = DerivativeTable::from_csv("Ur H1\n1 2\n3 4", ThisTool).unwrap();
    assert_eq!(t.columns["H1"], vec![2.0, 4.0]);
}

#[test]
fn csv_problems_are_all_reported_with_paths() {
    let text = "U/fB,H1,H9,A1\n1,0,0,0\n3,x,0,0\n2,0,0,inf\n5,0,0\n";
    let paths = field_paths(DerivativeTable::from_csv(text, ThisTool).unwrap_err());
    assert!(paths.contains(&"derivatives.table.columns.H9".to_string()), "{paths:?}");
    assert!(paths.contains(&"derivatives.table.columns.H1[1]".to_string()), "{paths:?}");
    assert!(paths.contains(&"derivatives.table.csv".to_string()), "{paths:?}"); // ragged line 5
                                                                                // Unsorted and non-finite rows are reported once the cells parse.
    let paths = field_paths(
        DerivativeTable::from_csv("Ur,H1,A1\n1,0,0\n3,0,0\n2,0,inf\n", ThisTool).unwrap_err(),
    );
    assert_eq!(
        paths,
        vec!["derivatives.table.reduced_velocity[2]", "derivatives.table.columns.A1[2]"]
    );
    let paths = field_paths(DerivativeTable::from_csv("Ur,H1\n1,0\n", ThisTool).unwrap_err());
    assert_eq!(paths, vec!["derivatives.table.reduced_velocity"]);
    let paths = field_paths(DerivativeTable::from_csv("", ThisTool).unwrap_err());
    assert_eq!(paths, vec!["derivatives.table.csv"]);
    let paths = field_paths(DerivativeTable::from_csv("K,H1\n1,0\n2,0", ThisTool).unwrap_err());
    assert_eq!(paths, vec!["derivatives.table.csv"]);
    let paths =
        field_paths(DerivativeTable::from_csv("Ur,H1,h1\n1,0,0\n2,0,0", ThisTool).unwrap_err());
    assert_eq!(paths, vec!["derivatives.table.columns.H1"]);
    let paths =
        field_paths(DerivativeTable::from_csv("Ur,H1\n1,0\nnan,0\n-3,1", ThisTool).unwrap_err());
    assert_eq!(
        paths,
        vec!["derivatives.table.reduced_velocity[1]", "derivatives.table.reduced_velocity[2]"]
    );
}

#[test]
fn json_forms_parse_and_validate() {
    let json = r#"{"convention": "heave_down", "interpolation": "linear",
                   "reduced_velocity": [2, 4, 8], "columns": {"H1": [1, 2, 3], "A4": [0.1, 0.2, 0.3]}}"#;
    let t: DerivativeTable = serde_json::from_str(json).unwrap();
    assert_eq!(t.convention, HeaveDown);
    assert_eq!(t.interpolation, Interpolation::Linear);
    assert!(t.validate().is_empty());
    // Round trip through the columns form.
    let back: DerivativeTable = serde_json::from_str(&serde_json::to_string(&t).unwrap()).unwrap();
    assert_eq!(back, t);
    // CSV inside JSON gives the same table.
    let csv = r#"{"convention": "heave_down", "interpolation": "linear", "csv": "Ur,H1,A4\n2,1,0.1\n4,2,0.2\n8,3,0.3"}"#;
    assert_eq!(serde_json::from_str::<DerivativeTable>(csv).unwrap(), t);
    // Inside the model's `derivatives` field.
    let d: Derivatives = serde_json::from_str(&format!(r#"{{"table": {csv}}}"#)).unwrap();
    assert_eq!(d, Derivatives::Table(t));
    // Structural problems fail the parse; the message carries the paths.
    let bad_csv = r#"{"convention": "this_tool", "csv": "Ur,H9\n1,2\n3,4"}"#;
    let msg = serde_json::from_str::<DerivativeTable>(bad_csv).unwrap_err().to_string();
    assert!(msg.contains("derivatives.table.columns.H9"), "{msg}");
    for bad in [
        r#"{"reduced_velocity": [1, 2], "columns": {}}"#, // no convention
        r#"{"convention": "this_tool"}"#,                 // no data
        r#"{"convention": "this_tool", "csv": "Ur,H1\n1,2\n3,4", "reduced_velocity": [1]}"#, // both
        r#"{"convention": "this_tool", "reduced_velocity": [1, 2], "colums": {}}"#, // typo
        r#"{"convention": "h_down", "reduced_velocity": [1, 2]}"#, // unknown
    ] {
        assert!(serde_json::from_str::<DerivativeTable>(bad).is_err(), "{bad}");
    }
    // Semantic problems of the columns form are left to validate(), all at once, with paths.
    let json = r#"{"convention": "this_tool", "reduced_velocity": [1, 3, 2],
                   "columns": {"H1": [1, 2], "H9": [0, 0, 0], "A1": [0, 0, 0]}}"#;
    let t: DerivativeTable = serde_json::from_str(json).unwrap();
    let paths: Vec<String> = t.validate().into_iter().map(|e| e.field).collect();
    assert_eq!(
        paths,
        vec![
            "derivatives.table.reduced_velocity[2]",
            "derivatives.table.columns.H1",
            "derivatives.table.columns.H9"
        ]
    );
    // An invalid table cannot be evaluated at all (before issue 21 it gave zero derivatives with
    // a warning): checking it, once, gives the same problems as an error.
    assert_eq!(field_paths(t.checked().unwrap_err()), paths);
    let src = Derivatives::Table(t);
    assert_eq!(field_paths(Source::new(&src).unwrap_err()), paths);
}

#[test]
fn heave_down_tables_convert_to_this_tools_flat_plate() {
    // Scanlan's classical flat-plate derivatives in the heave-down convention (h and L down;
    // Scanlan & Tomko 1971, Simiu & Scanlan), written out independently of `flat_plate` (they
    // agree with the public heave-down implementation cited in tests/aero_flat_plate.rs at a = 0):
    // H1* = -2 pi F/K, H2* = -pi/(2K)(1 + F + 4G/K), H3* = -2 pi/K^2 (F - KG/4), H4* = pi/2 (1 + 4G/K),
    // A1* = pi F/(2K), A2* = -pi/(8K)(1 - F - 4G/K), A3* = pi/K^2 (F/2 - KG/8 + K^2/64), A4* = -pi G/(2K).
    let ur = [1.0, 2.0, 5.0, 10.0, 20.0];
    let mut csv = String::from("U/fB,H1,H2,H3,H4,A1,A2,A3,A4\n");
    for u in ur {
        let kk = 2.0 * PI / u;
        let (f, g) = stripflutter::aero::theodorsen(Exact, kk / 2.0).unwrap();
        let row = [
            -2.0 * PI * f / kk,
            -PI / (2.0 * kk) * (1.0 + f + 4.0 * g / kk),
            -2.0 * PI / (kk * kk) * (f - kk * g / 4.0),
            PI / 2.0 * (1.0 + 4.0 * g / kk),
            PI * f / (2.0 * kk),
            -PI / (8.0 * kk) * (1.0 - f - 4.0 * g / kk),
            PI / (kk * kk) * (f / 2.0 - kk * g / 8.0 + kk * kk / 64.0),
            -PI * g / (2.0 * kk),
        ];
        csv += &format!("{u},{}\n", row.map(|v| format!("{v:e}")).join(","));
    }
    let table = DerivativeTable::from_csv(&csv, HeaveDown).unwrap();
    let converted = table.to_this_tool();
    for (i, &u) in ur.iter().enumerate() {
        let want = flat_plate(Exact, 2.0 * PI / u).unwrap();
        for (got, want) in [at(&table, u).0, at(&converted, u).0].iter().zip([want, want]) {
            for j in 0..4 {
                assert!(
                    (got.h[j] - want.h[j]).abs() <= EXACT_TOL * want.h[j].abs().max(1.0),
                    "row {i} H{}",
                    j + 1
                );
                assert!(
                    (got.a[j] - want.a[j]).abs() <= EXACT_TOL * want.a[j].abs().max(1.0),
                    "row {i} A{}",
                    j + 1
                );
            }
        }
    }
    // The p-h couplings flip too (P5, P6, H5, H6), the rest do not.
    let t = DerivativeTable::from_csv(
        "Ur,H5,H6,A5,A6,P1,P2,P3,P4,P5,P6\n1,1,1,1,1,1,1,1,1,1,1\n2,1,1,1,1,1,1,1,1,1,1",
        HeaveDown,
    )
    .unwrap();
    let (d, _) = at(&t, 1.5);
    assert_eq!((d.h[4], d.h[5], d.a[4], d.a[5]), (-1.0, -1.0, 1.0, 1.0));
    assert_eq!(d.p, [1.0, 1.0, 1.0, 1.0, -1.0, -1.0]);
}

#[test]
fn interpolation_is_exact_where_it_must_be_and_never_overshoots() {
    // Straight lines are reproduced by both methods; a quadratic by the monotone cubic away from
    // the two end intervals (three-point slopes are exact for quadratics, and the limiter is not
    // active for a monotone quadratic: alpha^2 + beta^2 <= 5 < 9).
    let x = [1.0, 1.5, 2.5, 3.0, 4.5, 6.0];
    let line: Vec<f64> = x.iter().map(|v| 2.0 - 0.3 * v).collect();
    let quad: Vec<f64> = x.iter().map(|v| v * v).collect();
    for method in [Interpolation::Linear, Interpolation::MonotoneCubic] {
        let t = DerivativeTable {
            convention: ThisTool,
            interpolation: method,
            extrapolation: Extrapolation::Reduced,
            reduced_velocity: x.to_vec(),
            columns: [("H1".to_string(), line.clone()), ("A1".to_string(), quad.clone())].into(),
            axis: None,
        };
        for q in [1.2, 2.0, 2.9, 3.7, 5.9] {
            let (d, w) = at(&t, q);
            assert!(w.is_none());
            assert!((d.h[0] - (2.0 - 0.3 * q)).abs() < EXACT_TOL, "{method:?} line at {q}");
            if method == Interpolation::MonotoneCubic && (1.5..=4.5).contains(&q) {
                assert!((d.a[0] - q * q).abs() < EXACT_TOL * 10.0, "quadratic at {q}: {}", d.a[0]);
            }
        }
    }
    // Step data: a monotone interpolant stays within each interval's end values (Fritsch-Carlson's
    // property); an unlimited cubic spline would ring here.
    let t = DerivativeTable::from_csv("Ur,H1\n1,0\n2,0\n3,0\n4,1\n5,1\n6,1\n7,5\n8,5.1", ThisTool)
        .unwrap();
    let ys = &t.columns["H1"];
    let mut q: f64 = 1.0;
    let mut prev = f64::NEG_INFINITY;
    while q <= 8.0 {
        let v = at(&t, q).0.h[0];
        let k = ((q - 1.0).floor() as usize).min(6);
        let (lo, hi) = (ys[k].min(ys[k + 1]), ys[k].max(ys[k + 1]));
        assert!(v >= lo - EXACT_TOL && v <= hi + EXACT_TOL, "at {q}: {v} outside [{lo}, {hi}]");
        assert!(v >= prev - EXACT_TOL, "not monotone at {q}");
        prev = v;
        q += 0.01;
    }
}

#[test]
fn outside_the_table_the_reduced_coefficients_are_held_with_a_warning() {
    // H1 (K H1 = H1 / v), H3 (K^2 H3 = H3 / v^2) and H4 (held as it is), v proportional to U/(f B).
    let t = DerivativeTable::from_csv("Ur,H1,H3,H4\n2,-1,4,0.5\n4,-3,20,0.7\n", ThisTool).unwrap();
    assert_eq!(t.extrapolation, Extrapolation::Reduced);
    let (d, w) = at(&t, 1.0);
    assert!((d.h[0] + 0.5).abs() < EXACT_TOL && (d.h[2] - 1.0).abs() < EXACT_TOL && d.h[3] == 0.5, "{d:?}");
    assert!(w.unwrap().contains("below"));
    let (d, w) = at(&t, 100.0);
    assert!((d.h[0] + 75.0).abs() < EXACT_TOL * 75.0 && (d.h[2] - 12500.0).abs() < EXACT_TOL * 12500.0 && d.h[3] == 0.7, "{d:?}");
    assert!(w.unwrap().contains("above"));
    // The force coefficients K X and K^2 X are those of the end rows: quasi-steady beyond the top.
    let k = |ur: f64| 2.0 * PI / ur;
    assert!((k(100.0).powi(2) * at(&t, 100.0).0.h[2] - k(4.0).powi(2) * 20.0).abs() < EXACT_TOL);
    // The plain hold keeps the derivatives themselves.
    let mut hold = t.clone();
    hold.extrapolation = Extrapolation::Hold;
    let (d, w) = at(&hold, 1.0);
    assert_eq!((d.h[0], d.h[2], d.h[3]), (-1.0, 4.0, 0.5));
    assert!(w.unwrap().contains("end row held"));
    assert_eq!(at(&hold, 100.0).0.h[0], -3.0);
    let src = Derivatives::Table(t);
    // K = 0 is U/(f B) = inf: the last row, with a warning; NaN is an error naming it (zeros with
    // a warning before issue 21).
    let source = Source::new(&src).unwrap();
    let (d, w) = source.at(0.0).unwrap();
    assert_eq!(d.h[0], -3.0);
    assert!(w.is_some());
    let message = Error::from(source.at(f64::NAN).unwrap_err()).to_string();
    assert!(message.contains("reduced frequency K = B omega / U is NaN"), "{message}");
    let checked = match &src {
        Derivatives::Table(t) => t.checked().unwrap(),
        _ => unreachable!(),
    };
    assert!(matches!(checked.at(f64::NAN), Err(AeroError::ReducedVelocity(v)) if v.is_nan()));
    // U/(f B) = 2 pi / K: K = pi is the row at 2.
    let (d, w) = source.at(PI).unwrap();
    assert!((d.h[0] + 1.0).abs() < EXACT_TOL && w.is_none());
}

#[test]
fn reduced_interpolation_is_exact_for_power_laws() {
    // X = c v^n has a constant reduced coefficient: "reduced" reproduces it between rows exactly,
    // for each derivative with its own n (H1: 1, H3: 2, H4: 0), where "linear" does not.
    let ur = [1.0, 2.0, 5.0, 9.0];
    let csv: String = std::iter::once("Ur,H1,H3,H4".to_string())
        .chain(ur.iter().map(|u| format!("{u},{},{},{}", -3.0 * u, 7.0 * u * u, 0.25)))
        .collect::<Vec<_>>()
        .join("\n");
    let mut t = DerivativeTable::from_csv(&csv, ThisTool).unwrap();
    t.interpolation = Interpolation::Reduced;
    for q in [1.3, 3.0, 7.7] {
        let (d, w) = at(&t, q);
        assert!(w.is_none());
        for (got, want) in [(d.h[0], -3.0 * q), (d.h[2], 7.0 * q * q), (d.h[3], 0.25)] {
            assert!((got - want).abs() < EXACT_TOL * want.abs(), "at {q}: {got} vs {want}");
        }
    }
    t.interpolation = Interpolation::Linear;
    assert!((at(&t, 3.0).0.h[2] - 63.0).abs() > 1.0);
    let json = r#"{"convention": "this_tool", "interpolation": "reduced", "extrapolation": "hold",
                   "reduced_velocity": [1, 2], "columns": {"H1": [1, 2]}}"#;
    let t: DerivativeTable = serde_json::from_str(json).unwrap();
    assert_eq!((t.interpolation, t.extrapolation), (Interpolation::Reduced, Extrapolation::Hold));
}

/// The model's Theodorsen source against the notes' exact C(k) check values (5 digits, notes
/// Sec. 5, independent of this code's Hankel functions) through the notes' flat-plate formulas,
/// written out here: F and G are good to 5e-6, which moves each derivative by at most ~2e-5 of
/// its size (H2 and A2 mix F and G/K with either sign, so relative to the largest term).
const NOTES_DIGITS: f64 = 5e-5;

#[test]
fn theodorsen_source_gives_the_notes_flat_plate() {
    for (k, f, g) in [(0.05, 0.90901, -0.13064), (0.1, 0.83192, -0.17230), (0.2, 0.72758, -0.18862), (0.5, 0.59794, -0.15071), (1.0, 0.53943, -0.10027)] {
        let kk = 2.0 * k;
        let (d, w) = Source::Theodorsen(Exact).at(kk).unwrap();
        assert!(w.is_none());
        // (value, size of its largest term)
        let want = [
            (d.h[0], -2.0 * PI * f / kk, 2.0 * PI * f / kk),
            (d.h[1], PI / (2.0 * kk) * (1.0 + f + 4.0 * g / kk), PI / (2.0 * kk) * (1.0 + f + 4.0 * g.abs() / kk)),
            (d.h[2], 2.0 * PI / (kk * kk) * (f - kk * g / 4.0), 2.0 * PI / (kk * kk) * (f + kk * g.abs() / 4.0)),
            (d.h[3], PI / 2.0 * (1.0 + 4.0 * g / kk), PI / 2.0 * (1.0 + 4.0 * g.abs() / kk)),
            (d.a[0], -PI * f / (2.0 * kk), PI * f / (2.0 * kk)),
            (d.a[1], -PI / (8.0 * kk) * (1.0 - f - 4.0 * g / kk), PI / (8.0 * kk) * (1.0 + f + 4.0 * g.abs() / kk)),
            (d.a[2], PI / (kk * kk) * (f / 2.0 - kk * g / 8.0 + kk * kk / 64.0), PI / (kk * kk) * (f / 2.0 + kk * g.abs() / 8.0 + kk * kk / 64.0)),
            (d.a[3], PI * g / (2.0 * kk), PI * g.abs() / (2.0 * kk)),
        ];
        for (i, (got, expected, size)) in want.iter().enumerate() {
            assert!((got - expected).abs() <= NOTES_DIGITS * size, "k = {k}, derivative {i}: {got} vs {expected}");
        }
        assert!(d.h[4..].iter().chain(&d.a[4..]).chain(&d.p).all(|&v| v == 0.0));
    }
}

#[test]
fn tabulated_flat_plate_interpolates_to_the_analytic_values() {
    // 30 rows, U/(f B) = 0.5..40 evenly spaced.
    let ur: Vec<f64> = (0..30).map(|i| 0.5 + 39.5 * i as f64 / 29.0).collect();
    let table = tabulate_flat_plate(Exact, &ur).unwrap();
    assert!(table.validate().is_empty());
    let src = Derivatives::Table(table);
    let flat =
        |d: &FlutterDerivatives| [d.h[0], d.h[1], d.h[2], d.h[3], d.a[0], d.a[1], d.a[2], d.a[3]];
    // At the rows (through K = 2 pi / (U/fB) and back): exact up to rounding of that round trip.
    for &u in &ur {
        let (d, w) = Source::new(&src).unwrap().at(2.0 * PI / u).unwrap();
        assert!(w.is_none());
        let (got, want) = (flat(&d), flat(&flat_plate(Exact, 2.0 * PI / u).unwrap()));
        for (g, e) in got.iter().zip(want) {
            assert!((g - e).abs() <= 1e-9 * e.abs().max(1.0), "row {u}: {g} vs {e}");
        }
    }
    // Between the rows, over the mid range 2..30.
    let grid: Vec<f64> = (0..=2800).map(|i| 2.0 + i as f64 * 0.01).collect();
    let exact: Vec<[f64; 8]> =
        grid.iter().map(|u| flat(&flat_plate(Exact, 2.0 * PI / u).unwrap())).collect();
    let mut scale = [0.0f64; 8];
    for e in &exact {
        for j in 0..8 {
            scale[j] = scale[j].max(e[j].abs());
        }
    }
    let mut worst = [0.0f64; 8];
    for (u, e) in grid.iter().zip(&exact) {
        let got = flat(&Source::new(&src).unwrap().at(2.0 * PI / u).unwrap().0);
        for j in 0..8 {
            worst[j] = worst[j].max((got[j] - e[j]).abs() / scale[j]);
        }
    }
    eprintln!(
        "tabulated flat plate, worst error / max |value| on 2..30 (H1..H4, A1..A4): {:?}",
        worst.map(|w| format!("{w:.1e}"))
    );
    assert!(worst.iter().all(|&w| w < TABULATED_FLAT_PLATE_TOL), "{worst:?}");
}

/// Review item 12 of issue 21: the row limit counts a CSV's data rows, as the table holds them,
/// not its lines. A CSV of exactly `max_table_rows` data rows, with a header, a comment and blank
/// lines, is accepted (before, its 5 + 4 lines were over the limit of 5 and it was refused); one
/// data row more is refused at `derivatives.table.csv`, as the same table in JSON rows is at
/// `derivatives.table.reduced_velocity`.
#[test]
fn the_row_limit_counts_a_csvs_data_rows() {
    use serde_json::json;
    use stripflutter::model::{examples, validate};
    let limits = validate::Limits { max_table_rows: 5, ..validate::Limits::default() };
    let model = |table: serde_json::Value| {
        let mut v = examples::example("plate-section").unwrap();
        v["derivatives"] = json!({ "table": table });
        validate::parse(&v, &limits).map(|_| ())
    };
    let rows = |n: usize| (1..=n).map(|i| format!("{i},{}\n", -0.5 * i as f64)).collect::<String>();
    let csv = |n: usize| json!({"convention": "this_tool", "csv": format!("# measured\nU/fB,H1\n\n{}\n", rows(n))});
    model(csv(5)).unwrap_or_else(|e| panic!("5 data rows with a limit of 5: {e}"));
    let problems = |r: Result<(), Error>| match r {
        Err(Error::Invalid(list)) => list.into_iter().map(|f| f.to_string()).collect::<Vec<_>>(),
        other => panic!("{other:?}"),
    };
    assert_eq!(problems(model(csv(6))), ["derivatives.table.csv = 6 rows: the table may hold at most 5 rows"]);
    let json_rows = |n: usize| {
        let ur: Vec<f64> = (1..=n).map(|i| i as f64).collect();
        let h1: Vec<f64> = ur.iter().map(|u| -0.5 * u).collect();
        json!({"convention": "this_tool", "reduced_velocity": ur, "columns": {"H1": h1}})
    };
    model(json_rows(5)).unwrap();
    assert_eq!(problems(model(json_rows(6))), ["derivatives.table.reduced_velocity = 6 rows: the table may hold at most 5 rows"]);
}
