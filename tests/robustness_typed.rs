//! Typed models (built in Rust, not parsed from JSON) can hold what JSON cannot: NaN, infinities,
//! zero steps. `analysis::run` and `analysis::modes` re-check them with the same rules as the
//! validation pass and answer `Error::Invalid` with the field's path, never a panic or a hang.

use std::panic::{catch_unwind, AssertUnwindSafe};

use stripflutter::analysis;
use stripflutter::model::{Derivatives, Model};
use stripflutter::model::validate;
use stripflutter::Error;

fn base() -> Model {
    let mut v = stripflutter::model::examples::example("seed-plate").unwrap();
    v["mesh"] = serde_json::json!({"strips": 1, "sections": 2});
    v["wind_speed"] = serde_json::json!({"from": 10.0, "to": 150.0, "step": 20.0});
    analysis::parse(&v).unwrap().0
}

fn section() -> Model {
    analysis::parse(&stripflutter::model::examples::example("hodges-pierce").unwrap()).unwrap().0
}

/// Both entry points reject `m` with an input error on `field` whose rule contains `phrase`.
fn rejected(name: &str, m: &Model, field: &str, phrase: &str) {
    let check = |what: &str, r: std::thread::Result<Result<(), Error>>| match r {
        Err(_) => panic!("{name}: {what} panicked"),
        Ok(Ok(())) => panic!("{name}: {what} accepted the model"),
        Ok(Err(Error::Invalid(list))) => assert!(
            list.iter().any(|e| e.field == field && e.rule.contains(phrase)),
            "{name}: {what}: expected {field} ({phrase}) in {list:?}"
        ),
        Ok(Err(other)) => panic!("{name}: {what}: not an input error: {other}"),
    };
    check("validate::check", catch_unwind(|| validate::check(m, &validate::Limits::default()).map(|_| ())));
    check("run", catch_unwind(AssertUnwindSafe(|| analysis::run(m, &mut |_| true).map(|_| ()))));
    if m.deck.is_some() {
        check("modes", catch_unwind(|| analysis::modes(m).map(|_| ())));
    }
}

#[test]
fn non_finite_and_zero_values_in_typed_models_are_input_errors() {
    type Edit = fn(&mut Model);
    let deck: [(&str, &str, &str, Edit); 14] = [
        ("NaN span", "deck.span", "finite", |m| m.deck.as_mut().unwrap().span = f64::NAN),
        ("infinite width", "deck.width", "finite", |m| m.deck.as_mut().unwrap().width = f64::INFINITY),
        ("NaN thickness", "deck.thickness", "finite", |m| m.deck.as_mut().unwrap().thickness = f64::NAN),
        ("NaN Poisson ratio", "deck.poisson_ratio", "finite", |m| m.deck.as_mut().unwrap().poisson_ratio = f64::NAN),
        ("NaN air density", "air_density", "finite", |m| m.air_density = f64::NAN),
        ("infinite damping", "damping_ratio", "finite", |m| m.damping_ratio = f64::INFINITY),
        ("zero step", "wind_speed.step", "greater than 0", |m| m.wind_speed.step = 0.0),
        ("NaN step", "wind_speed.step", "finite", |m| m.wind_speed.step = f64::NAN),
        ("infinite last speed", "wind_speed.to", "finite", |m| m.wind_speed.to = f64::INFINITY),
        ("negative first speed", "wind_speed.from", "greater than 0", |m| m.wind_speed.from = -1.0),
        ("NaN cut-off", "analysis.cutoff_hz", "finite", |m| m.analysis.cutoff_hz = Some(f64::NAN)),
        ("NaN knot", "mesh.knots[1]", "finite", |m| m.mesh.knots = Some(vec![0.0, f64::NAN, 300.0])),
        ("zero sections", "mesh.sections", "at least 1", |m| m.mesh.sections = 0),
        ("absurd mesh", "mesh.sections", "above the limit", |m| m.mesh.sections = usize::MAX / 2),
    ];
    for (name, field, phrase, edit) in deck {
        let mut m = base();
        edit(&mut m);
        rejected(name, &m, field, phrase);
    }
    let sec: [(&str, &str, &str, Edit); 3] = [
        ("NaN mass offset", "section.mass_offset", "finite", |m| m.section.as_mut().unwrap().mass_offset = f64::NAN),
        ("infinite mass", "section.mass", "finite", |m| m.section.as_mut().unwrap().mass = f64::INFINITY),
        ("mass offset beyond the inertia", "section.mass_offset", "below mass_moment", |m| {
            m.section.as_mut().unwrap().mass_offset = 3.0
        }),
    ];
    for (name, field, phrase, edit) in sec {
        let mut m = section();
        edit(&mut m);
        rejected(name, &m, field, phrase);
    }
}

#[test]
fn non_finite_derivative_table_values_are_input_errors() {
    let table = stripflutter::aero::DerivativeTable {
        convention: stripflutter::aero::TableConvention::ThisTool,
        interpolation: Default::default(),
        extrapolation: Default::default(),
        reduced_velocity: vec![1.0, 5.0, f64::INFINITY],
        columns: [("H1".to_string(), vec![0.0, f64::NAN, 1.0])].into_iter().collect(),
        axis: None,
    };
    let mut m = base();
    m.derivatives = Derivatives::Table(table);
    rejected("infinite reduced velocity", &m, "derivatives.table.reduced_velocity[2]", "finite");
    rejected("NaN H1", &m, "derivatives.table.columns.H1[1]", "finite");
}
