//! The model's numeric fields, written once: each field's JSON path, unit, physical quantity,
//! default and range rule ([`FIELDS`]), and how a number is shown in a message. The validator
//! ([`crate::model::validate`]) takes names, requiredness and rules from here, the typed model its
//! defaults, the parameter study the fields it may vary from a default, the structure step its
//! checks, and the page (through the wasm layer) its units and placeholders. At the bottom of the
//! crate so that every step can check its inputs by the same rules.

use serde::Serialize;

/// The physical quantity of a field: what a unit written after its number must measure.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    /// Length [m]
    Length,
    /// Area [m^2]
    Area,
    /// Second moment of area [m^4]
    SecondMoment,
    /// Modulus or stress [Pa]
    Stress,
    /// Force per unit length [N/m]
    ForcePerLength,
    /// Mass density [kg/m^3]
    Density,
    /// Mass per unit length [kg/m]
    MassPerLength,
    /// Mass moment of inertia per unit length [kg m^2/m]
    MassMomentPerLength,
    /// Frequency [Hz]
    Frequency,
    /// Speed [m/s]
    Speed,
    /// Dimensionless ratio [-]
    Ratio,
    /// Damping ratio zeta [-] (the page also reads it written in %)
    DampingRatio,
    /// Position in half-widths b = B/2 [-]
    HalfWidths,
    /// Whole number [-]
    Count,
    /// Aerodynamic coefficient [-] or its slope per radian [1/rad]
    Coefficient,
    /// Mass (a generalised mass, in the mode's own normalisation) [kg]
    Mass,
    /// Duration [s]
    Duration,
}

/// The range a field's value must lie in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Rule {
    /// Greater than 0.
    Positive,
    /// At least 1.
    AtLeastOne,
    /// At least 0.
    AtLeastZero,
    /// At least 0 and below 1.
    DampingRatio,
    /// In (-1, 0.5).
    PoissonRatio,
    /// In (-1, 1) half-widths: on the section.
    OnSection,
    /// Any finite number.
    Finite,
}

impl Rule {
    /// Every rule, for [`Rule::is_range_words`].
    const ALL: [Rule; 7] = [Rule::Positive, Rule::AtLeastOne, Rule::AtLeastZero, Rule::DampingRatio, Rule::PoissonRatio, Rule::OnSection, Rule::Finite];

    /// The rule in words.
    fn words(self) -> &'static str {
        match self {
            Rule::Positive => "must be greater than 0",
            Rule::AtLeastOne => "must be at least 1",
            Rule::AtLeastZero => "must be at least 0",
            Rule::DampingRatio => "must be at least 0 and below 1",
            Rule::PoissonRatio => "must lie in (-1, 0.5)",
            Rule::OnSection => "must lie in (-1, 1) half-widths, on the section",
            Rule::Finite => NOT_FINITE,
        }
    }

    /// `None` when `value` obeys the rule, else the rule in words.
    pub fn check(self, value: f64) -> Option<&'static str> {
        if !value.is_finite() {
            return Some(NOT_FINITE);
        }
        let ok = match self {
            Rule::Positive => value > 0.0,
            Rule::AtLeastOne => value >= 1.0,
            Rule::AtLeastZero => value >= 0.0,
            Rule::DampingRatio => (0.0..1.0).contains(&value),
            Rule::PoissonRatio => value > -1.0 && value < 0.5,
            Rule::OnSection => value.abs() < 1.0,
            Rule::Finite => true,
        };
        (!ok).then_some(self.words())
    }

    /// Whether `rule` (a message's rule) is one of the field table's range rules: a problem of
    /// the value alone, whatever the other fields hold.
    pub fn is_range_words(rule: &str) -> bool {
        Rule::ALL.iter().any(|r| rule.starts_with(r.words()))
    }
}

/// The rule every number obeys.
const NOT_FINITE: &str = "must be a finite number";

/// What an absent field means.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Absent {
    /// Required whenever its object is given.
    Required,
    /// This value.
    Value(f64),
    /// Worked out from the rest of the model, as the words say.
    Derived(&'static str),
}

impl Absent {
    /// The default value, if it is a number.
    pub fn value(self) -> Option<f64> {
        match self {
            Absent::Value(v) => Some(v),
            _ => None,
        }
    }
}

/// One numeric field of the model.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Field {
    /// JSON path, e.g. `deck.span`.
    pub path: &'static str,
    /// SI unit as written in the docs and beside the page's input (`-` for none).
    pub unit: &'static str,
    /// What the number measures.
    pub quantity: Quantity,
    /// What an absent field means.
    pub default: Absent,
    /// Whole numbers only.
    pub integer: bool,
    /// Range rule.
    pub rule: Rule,
}

const fn field(path: &'static str, unit: &'static str, quantity: Quantity, default: Absent, rule: Rule) -> Field {
    Field { path, unit, quantity, default, integer: matches!(quantity, Quantity::Count), rule }
}

use Absent as D;
use Quantity as Q;

/// Every numeric field of the model (`docs/model-format.md` describes each).
#[rustfmt::skip]
pub const FIELDS: &[Field] = &[
    field("deck.span", "m", Q::Length, D::Required, Rule::Positive),
    field("deck.width", "m", Q::Length, D::Required, Rule::Positive),
    field("deck.thickness", "m", Q::Length, D::Required, Rule::Positive),
    field("deck.young_modulus", "Pa", Q::Stress, D::Required, Rule::Positive),
    field("deck.poisson_ratio", "-", Q::Ratio, D::Required, Rule::PoissonRatio),
    field("deck.density", "kg/m3", Q::Density, D::Required, Rule::Positive),
    field("deck.aero_width", "m", Q::Length, D::Derived("the extent of the section in x"), Rule::Positive),
    field("deck.cross_section.plates.from", "-", Q::Count, D::Required, Rule::Finite),
    field("deck.cross_section.plates.to", "-", Q::Count, D::Required, Rule::Finite),
    field("deck.cross_section.plates.thickness", "m", Q::Length, D::Required, Rule::Positive),
    field("deck.cross_section.plates.strips", "-", Q::Count, D::Value(1.0), Rule::AtLeastOne),
    field("deck.cross_section.line_masses.node", "-", Q::Count, D::Required, Rule::Finite),
    field("deck.cross_section.line_masses.mass", "kg/m", Q::MassPerLength, D::Required, Rule::AtLeastZero),
    field("deck.cross_section.line_masses.mass_moment", "kg m2/m", Q::MassMomentPerLength, D::Value(0.0), Rule::AtLeastZero),
    field("deck.beam.mass", "kg/m", Q::MassPerLength, D::Required, Rule::Positive),
    field("deck.beam.mass_moment", "kg m2/m", Q::MassMomentPerLength, D::Required, Rule::Positive),
    field("deck.beam.inertia_vertical", "m4", Q::SecondMoment, D::Required, Rule::Positive),
    field("deck.beam.inertia_lateral", "m4", Q::SecondMoment, D::Required, Rule::Positive),
    field("deck.beam.torsion_constant", "m4", Q::SecondMoment, D::Required, Rule::Positive),
    field("deck.materials.*.young_modulus", "Pa", Q::Stress, D::Required, Rule::Positive),
    field("deck.materials.*.poisson_ratio", "-", Q::Ratio, D::Required, Rule::PoissonRatio),
    field("deck.materials.*.density", "kg/m3", Q::Density, D::Required, Rule::Positive),
    field("deck.materials.*.young_modulus_across", "Pa", Q::Stress, D::Derived("young_modulus (isotropic)"), Rule::Positive),
    field("deck.materials.*.shear_modulus", "Pa", Q::Stress, D::Derived("young_modulus / (2 (1 + poisson_ratio))"), Rule::Positive),
    field("section.width", "m", Q::Length, D::Required, Rule::Positive),
    field("section.mass", "kg/m", Q::MassPerLength, D::Required, Rule::Positive),
    field("section.mass_moment", "kg m2/m", Q::MassMomentPerLength, D::Required, Rule::Positive),
    field("section.heave_frequency_hz", "Hz", Q::Frequency, D::Required, Rule::Positive),
    field("section.torsion_frequency_hz", "Hz", Q::Frequency, D::Required, Rule::Positive),
    field("section.heave_damping_ratio", "-", Q::DampingRatio, D::Value(0.0), Rule::DampingRatio),
    field("section.torsion_damping_ratio", "-", Q::DampingRatio, D::Value(0.0), Rule::DampingRatio),
    field("section.elastic_axis", "half-widths", Q::HalfWidths, D::Value(0.0), Rule::OnSection),
    field("section.mass_offset", "half-widths", Q::HalfWidths, D::Value(0.0), Rule::Finite),
    field("section.lateral_frequency_hz", "Hz", Q::Frequency, D::Derived("none: heave and pitch only"), Rule::Positive),
    field("section.lateral_damping_ratio", "-", Q::DampingRatio, D::Value(0.0), Rule::DampingRatio),
    field("modal.width", "m", Q::Length, D::Required, Rule::Positive),
    field("modal.elastic_axis", "half-widths", Q::HalfWidths, D::Value(0.0), Rule::OnSection),
    field("modal.segments.from", "m", Q::Length, D::Required, Rule::Finite),
    field("modal.segments.to", "m", Q::Length, D::Required, Rule::Finite),
    field("modal.segments.width", "m", Q::Length, D::Required, Rule::Positive),
    field("modal.modes.frequency_hz", "Hz", Q::Frequency, D::Required, Rule::Positive),
    field("modal.modes.generalized_mass", "kg", Q::Mass, D::Required, Rule::Positive),
    field("modal.modes.damping_ratio", "-", Q::DampingRatio, D::Derived("the model's damping_ratio"), Rule::DampingRatio),
    field("derivatives.quasi_steady.depth_ratio", "-", Q::Ratio, D::Required, Rule::Positive),
    field("derivatives.quasi_steady.drag", "-", Q::Coefficient, D::Required, Rule::Finite),
    field("derivatives.quasi_steady.drag_slope", "1/rad", Q::Coefficient, D::Value(0.0), Rule::Finite),
    field("derivatives.quasi_steady.lift", "-", Q::Coefficient, D::Value(0.0), Rule::Finite),
    field("derivatives.quasi_steady.lift_slope", "1/rad", Q::Coefficient, D::Required, Rule::Finite),
    field("derivatives.quasi_steady.moment", "-", Q::Coefficient, D::Value(0.0), Rule::Finite),
    field("derivatives.quasi_steady.moment_slope", "1/rad", Q::Coefficient, D::Required, Rule::Finite),
    field("derivatives.table.axis", "m", Q::Length, D::Derived("mid-width, at the height of the model's axis"), Rule::Finite),
    field("deck.segments.from", "m", Q::Length, D::Derived("none: spans says where"), Rule::Finite),
    field("deck.segments.to", "m", Q::Length, D::Derived("none: spans says where"), Rule::Finite),
    field("deck.segments.thickness", "m", Q::Length, D::Derived("the deck's thickness"), Rule::Positive),
    field("deck.segments.young_modulus", "Pa", Q::Stress, D::Derived("the deck's young_modulus"), Rule::Positive),
    field("deck.segments.poisson_ratio", "-", Q::Ratio, D::Derived("the deck's poisson_ratio"), Rule::PoissonRatio),
    field("deck.segments.density", "kg/m3", Q::Density, D::Derived("the deck's density"), Rule::Positive),
    field("deck.segments.plates.plate", "-", Q::Count, D::Required, Rule::Finite),
    field("deck.segments.plates.thickness", "m", Q::Length, D::Derived("the plate's thickness"), Rule::Positive),
    field("mesh.strips", "-", Q::Count, D::Value(2.0), Rule::AtLeastOne),
    field("mesh.sections", "-", Q::Count, D::Value(10.0), Rule::AtLeastOne),
    field("modes", "-", Q::Count, D::Value(10.0), Rule::AtLeastOne),
    field("air_density", "kg/m3", Q::Density, D::Value(1.225), Rule::Positive),
    field("damping_ratio", "-", Q::DampingRatio, D::Value(0.0), Rule::DampingRatio),
    field("loaded_line", "-", Q::Count, D::Derived("the middle nodal line"), Rule::Finite),
    field("analysis.cutoff_hz", "Hz", Q::Frequency, D::Derived("the first torsion frequency"), Rule::Positive),
    field("wind_speed.from", "m/s", Q::Speed, D::Value(1.0), Rule::Positive),
    field("wind_speed.to", "m/s", Q::Speed, D::Value(150.0), Rule::Finite),
    field("wind_speed.step", "m/s", Q::Speed, D::Value(1.0), Rule::Positive),
    field("towers.at", "m", Q::Length, D::Required, Rule::Finite),
    field("towers.base", "m", Q::Length, D::Required, Rule::Finite),
    field("towers.top", "m", Q::Length, D::Required, Rule::Finite),
    field("towers.area", "m2", Q::Area, D::Required, Rule::Positive),
    field("towers.inertia_along", "m4", Q::SecondMoment, D::Required, Rule::Positive),
    field("towers.inertia_across", "m4", Q::SecondMoment, D::Required, Rule::Positive),
    field("towers.sections", "-", Q::Count, D::Value(8.0), Rule::AtLeastOne),
    field("towers.cross_beams.height", "m", Q::Length, D::Required, Rule::Finite),
    field("towers.cross_beams.area", "m2", Q::Area, D::Required, Rule::Positive),
    field("towers.cross_beams.inertia", "m4", Q::SecondMoment, D::Required, Rule::Positive),
    field("towers.segments.to", "m", Q::Length, D::Required, Rule::Finite),
    field("towers.segments.area", "m2", Q::Area, D::Derived("the leg's own"), Rule::Positive),
    field("towers.segments.inertia_along", "m4", Q::SecondMoment, D::Derived("the leg's own"), Rule::Positive),
    field("towers.segments.inertia_across", "m4", Q::SecondMoment, D::Derived("the leg's own"), Rule::Positive),
    field("cables.tower", "-", Q::Count, D::Required, Rule::Finite),
    field("cables.leg", "-", Q::Count, D::Required, Rule::Finite),
    field("cables.height", "m", Q::Length, D::Required, Rule::Finite),
    field("cables.at", "m", Q::Length, D::Required, Rule::Finite),
    field("cables.node", "-", Q::Count, D::Required, Rule::Finite),
    field("cables.area", "m2", Q::Area, D::Required, Rule::Positive),
    field("cables.stress", "Pa", Q::Stress, D::Derived("no sag: E_eq = E"), Rule::Positive),
    field("stay_layouts.tower", "-", Q::Count, D::Required, Rule::Finite),
    field("stay_layouts.count", "-", Q::Count, D::Required, Rule::AtLeastOne),
    field("stay_layouts.first", "m", Q::Length, D::Required, Rule::Positive),
    field("stay_layouts.spacing", "m", Q::Length, D::Required, Rule::Positive),
    field("stay_layouts.top", "m", Q::Length, D::Required, Rule::Finite),
    field("stay_layouts.tower_spacing", "m", Q::Length, D::Derived("required for a semi-fan"), Rule::Positive),
    field("stay_layouts.area", "m2", Q::Area, D::Derived("each stay sized for dead_load at stress"), Rule::Positive),
    field("stay_layouts.dead_load", "N/m", Q::ForcePerLength, D::Derived("none: area is given"), Rule::Positive),
    field("stay_layouts.stress", "Pa", Q::Stress, D::Derived("no sag: E_eq = E"), Rule::Positive),
    // Buffeting (issue 23): the wind field, the static coefficients and the frequency grid.
    field("buffeting.wind_speeds", "m/s", Q::Speed, D::Required, Rule::Positive),
    field("buffeting.turbulence.intensity.u", "-", Q::Ratio, D::Required, Rule::AtLeastZero),
    field("buffeting.turbulence.intensity.w", "-", Q::Ratio, D::Required, Rule::AtLeastZero),
    field("buffeting.turbulence.length_scale.u", "m", Q::Length, D::Required, Rule::Positive),
    field("buffeting.turbulence.length_scale.w", "m", Q::Length, D::Required, Rule::Positive),
    field("buffeting.turbulence.coherence_decay.u", "-", Q::Ratio, D::Required, Rule::AtLeastZero),
    field("buffeting.turbulence.coherence_decay.w", "-", Q::Ratio, D::Required, Rule::AtLeastZero),
    field("buffeting.static_coefficients.depth_ratio", "-", Q::Ratio, D::Required, Rule::Positive),
    field("buffeting.static_coefficients.drag", "-", Q::Coefficient, D::Required, Rule::Finite),
    field("buffeting.static_coefficients.drag_slope", "1/rad", Q::Coefficient, D::Value(0.0), Rule::Finite),
    field("buffeting.static_coefficients.lift", "-", Q::Coefficient, D::Value(0.0), Rule::Finite),
    field("buffeting.static_coefficients.lift_slope", "1/rad", Q::Coefficient, D::Required, Rule::Finite),
    field("buffeting.static_coefficients.moment", "-", Q::Coefficient, D::Value(0.0), Rule::Finite),
    field("buffeting.static_coefficients.moment_slope", "1/rad", Q::Coefficient, D::Required, Rule::Finite),
    field("buffeting.admittance.decay", "-", Q::Ratio, D::Derived("required with kind = exponential"), Rule::Positive),
    field("buffeting.frequency_hz.from", "Hz", Q::Frequency, D::Derived("1/100 of the lowest mode frequency, or lower so that at most 1 % of each turbulence component's variance lies below it at the lowest wind speed"), Rule::Positive),
    field("buffeting.frequency_hz.to", "Hz", Q::Frequency, D::Derived("twice the highest mode frequency"), Rule::Positive),
    field("buffeting.frequency_hz.count", "-", Q::Count, D::Value(2000.0), Rule::AtLeastOne),
    field("buffeting.positions", "m", Q::Length, D::Derived("mid-span (a section: its one point)"), Rule::Finite),
    field("buffeting.spectra_wind_speed", "m/s", Q::Speed, D::Derived("the highest wind speed below flutter"), Rule::Positive),
    field("buffeting.duration_s", "s", Q::Duration, D::Value(600.0), Rule::Positive),
];

/// The field at `path`, if it is one of [`FIELDS`].
pub fn find(path: &str) -> Option<&'static Field> {
    FIELDS.iter().find(|f| f.path == path)
}

/// The documented default of the field at `path`. Only for paths in [`FIELDS`] with a default:
/// the typed model's `serde` defaults call this with their own path, so a missing entry is a
/// programming error caught by the unit test below, not an input error.
pub fn default_of(path: &str) -> f64 {
    find(path).and_then(|f| f.default.value()).unwrap_or_else(|| panic!("fields::FIELDS has no default for {path}"))
}

/// The fields directly inside the object at `parent` (`""` for the top level).
pub fn children(parent: &str) -> impl Iterator<Item = &'static Field> + '_ {
    FIELDS.iter().filter(move |f| match f.path.rsplit_once('.') {
        Some((p, _)) => p == parent,
        None => parent.is_empty(),
    })
}

/// The last name of a path: `deck.span` -> `span`.
pub fn name(f: &Field) -> &'static str {
    f.path.rsplit('.').next().unwrap_or(f.path)
}

/// The range rule of a numeric field, by JSON path; `None` when `value` obeys it (or the path is
/// not a numeric field: lists such as `mesh.knots[2]` are checked where they are read). Applied
/// to typed values only ([`check`], [`check_at`]), by the check of the type that owns the field,
/// which [`crate::model::validate::check`] calls once; the walk over the JSON checks the shape.
pub fn rule(path: &str, value: f64) -> Option<String> {
    if !value.is_finite() {
        return Some(NOT_FINITE.into());
    }
    find(path).and_then(|f| f.rule.check(value)).map(str::to_string)
}

/// The problem of `value` at `path` by the rule of the field `template` (its path in [`FIELDS`],
/// `towers.area` for `towers[2].area`), if it breaks it: the one way every typed check applies
/// the field table's ranges.
pub fn check_at(template: &str, path: impl Into<String>, value: f64) -> Option<crate::error::FieldError> {
    rule(template, value).map(|r| crate::error::FieldError::new(path, num(value), r))
}

/// As [`check_at`] for a field at its own path (`wind_speed.step`).
pub fn check(path: &str, value: f64) -> Option<crate::error::FieldError> {
    check_at(path, path, value)
}

/// A number as a message shows it: plain in 1e-4..1e9, else in exponent form (`1e-300`, not
/// three hundred zeros), as JSON would print it.
pub fn num(x: f64) -> String {
    if x == 0.0 || !x.is_finite() || (1e-4..1e9).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// A text field with a fixed set of values: an enum whose `serde` names are its JSON names.
/// `ALL` lists every variant once, next to the enum; the validator's "must be one of" lists and
/// the wasm's parsing of a name come from it, so a name is written once (in the enum).
pub trait Choice: Serialize + Copy + PartialEq + 'static {
    /// Every variant, in the order messages list them.
    const ALL: &'static [Self];

    /// The JSON name of this variant (its `serde` name).
    fn name(self) -> String {
        match serde_json::to_value(self) {
            Ok(serde_json::Value::String(s)) => s,
            _ => String::new(), // unreachable for unit variants; a test checks every list
        }
    }

    /// The JSON names of all variants, in [`Choice::ALL`] order.
    fn names() -> Vec<String> {
        Self::ALL.iter().map(|c| c.name()).collect()
    }

    /// The variant with JSON name `name`.
    fn from_name(name: &str) -> Option<Self> {
        Self::ALL.iter().copied().find(|c| c.name() == name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_default_obeys_its_own_rule() {
        for f in FIELDS {
            if let Some(d) = f.default.value() {
                assert_eq!(f.rule.check(d), None, "{}", f.path);
                assert!(!f.integer || d.fract() == 0.0, "{}", f.path);
            }
        }
    }

    #[test]
    fn paths_are_unique_and_children_find_them() {
        for (i, f) in FIELDS.iter().enumerate() {
            assert!(FIELDS[..i].iter().all(|g| g.path != f.path), "{} twice", f.path);
        }
        let deck: Vec<&str> = children("deck").map(name).collect();
        assert_eq!(deck, ["span", "width", "thickness", "young_modulus", "poisson_ratio", "density", "aero_width"]);
        assert!(children("").any(|f| f.path == "air_density"));
    }

    /// A damping ratio is one everywhere: every field ruled as a damping ratio (`0 <= zeta < 1`)
    /// measures a damping ratio (the page then reads `0.5 %` there, as the README promises), and
    /// every field that measures one is ruled as one. Before issue 21, `section.lateral_damping_ratio`
    /// and `modal.modes.damping_ratio` were tagged plain ratios and the page refused `0.5 %`.
    #[test]
    fn every_damping_ratio_is_a_damping_ratio() {
        for f in FIELDS {
            let named = name(f) == "damping_ratio" || name(f).ends_with("_damping_ratio");
            assert_eq!(named, f.quantity == Quantity::DampingRatio, "{}: quantity {:?}", f.path, f.quantity);
            assert_eq!(f.quantity == Quantity::DampingRatio, f.rule == Rule::DampingRatio, "{}: rule {:?}", f.path, f.rule);
        }
        for path in ["section.lateral_damping_ratio", "modal.modes.damping_ratio", "section.heave_damping_ratio", "damping_ratio"] {
            assert_eq!(find(path).map(|f| f.quantity), Some(Quantity::DampingRatio), "{path}");
        }
    }

    #[test]
    fn rules_in_words() {
        assert_eq!(rule("deck.poisson_ratio", 0.5).as_deref(), Some("must lie in (-1, 0.5)"));
        assert_eq!(rule("mesh.strips", 0.0).as_deref(), Some("must be at least 1"));
        assert_eq!(rule("damping_ratio", 1.0).as_deref(), Some("must be at least 0 and below 1"));
        assert_eq!(rule("deck.span", f64::NAN).as_deref(), Some("must be a finite number"));
        assert_eq!(rule("section.mass_offset", -3.0), None);
    }
}
