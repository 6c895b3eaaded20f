//! Every text field with a fixed set of values (support and restraint names, load
//! discretisation, method, damping, Theodorsen kind, table convention, interpolation and
//! extrapolation, bearing translations, stay layouts and sides, knots at changes, a beam deck's
//! soft wall, buffeting spectrum and admittance) takes its names
//! from one list next to its enum (`fields::Choice::ALL`). These tests hold that list to the two
//! other places a name must agree with: the typed model (serde) reads each listed name as its own
//! variant, and docs/model-format.md documents each one.

use serde::de::DeserializeOwned;
use stripflutter::aero::{Extrapolation, Interpolation, TableConvention};
use stripflutter::buffeting::{AdmittanceKind, Spectrum};
use stripflutter::fields::Choice;
use stripflutter::model::modal::{Axis, RotationSense};
use stripflutter::model::{AeroLoad, Damping, Integration, Method, NamedSupport, Restraint, TheodorsenKind};
use stripflutter::structure::bridge::layout::{LayoutKind, Side};
use stripflutter::structure::bridge::Translation;
use stripflutter::structure::section::beam::SoftWall;
use stripflutter::structure::segments::KnotsAtChanges;

const FORMAT: &str = include_str!("../docs/model-format.md");

fn holds<T: Choice + DeserializeOwned + std::fmt::Debug>(expected: &[&str]) {
    let names = T::names();
    assert_eq!(names, expected, "{}", std::any::type_name::<T>());
    for (name, &variant) in names.iter().zip(T::ALL) {
        let read: T = serde_json::from_value(serde_json::Value::String(name.clone())).unwrap();
        assert_eq!(read, variant, "{name}");
        assert_eq!(T::from_name(name), Some(variant));
        let documented = FORMAT.contains(&format!("`{name}`")) || FORMAT.contains(&format!("\"{name}\""));
        assert!(documented, "{name} is not in docs/model-format.md");
    }
    assert_eq!(T::from_name("no such name"), None);
}

#[test]
fn every_choice_name_is_read_by_the_typed_model_and_documented() {
    // The expected lists are docs/model-format.md's, typed here (the order messages show them).
    holds::<NamedSupport>(&["simply_supported", "simply_supported_v_free", "clamped", "free"]);
    holds::<Restraint>(&["u", "du_dy", "v", "dv_dy", "v_mid", "w", "dw_dy", "theta", "dtheta_dy"]);
    holds::<AeroLoad>(&["consistent", "lumped"]);
    holds::<Method>(&["multi_mode", "full_mode"]);
    holds::<TheodorsenKind>(&["jones", "exact"]);
    holds::<TableConvention>(&["this_tool", "heave_down"]);
    holds::<Interpolation>(&["monotone_cubic", "linear", "reduced"]);
    holds::<Extrapolation>(&["reduced", "hold"]);
    holds::<Integration>(&["trapezoidal", "consistent"]);
    holds::<Axis>(&["+x", "-x", "+y", "-y", "+z", "-z"]);
    holds::<RotationSense>(&["right_hand", "left_hand"]);
    holds::<Damping>(&["modal", "rayleigh"]);
    holds::<Translation>(&["u", "v", "w"]);
    holds::<LayoutKind>(&["fan", "semi_fan", "harp"]);
    holds::<Side>(&["start", "end", "both"]);
    holds::<KnotsAtChanges>(&["single", "double", "triple"]);
    holds::<SoftWall>(&["bottom_flange", "flanges"]);
    holds::<Spectrum>(&["von_karman", "kaimal"]);
    holds::<AdmittanceKind>(&["none", "exponential"]);
}
