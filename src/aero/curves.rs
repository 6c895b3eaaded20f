//! The flutter derivatives of a source as curves against reduced velocity, for the derivatives plot.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::{Derivatives, FlutterDerivatives, Source, DERIVATIVE_NAMES};
use crate::error::Result;

/// The derivatives of a source as curves against reduced velocity, for display.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct DerivativeCurves {
    /// Reduced velocities U/(f B) [-], rising.
    pub reduced_velocity: Vec<f64>,
    /// Each derivative that is not zero everywhere (`H1`..`P6`), in this tool's convention.
    pub columns: BTreeMap<String, Vec<f64>>,
}

/// Reduced-velocity range shown for Theodorsen's flat plate, U/(f B) [-]: from the torsional
/// regime of stiff decks (K ~ 12) to beyond the paper plate's flutter (U/(f B) ~ 26).
pub const FLAT_PLATE_RANGE: (f64, f64) = (0.5, 40.0);

/// `samples` (at least 2) points of every non-zero derivative of `src`, evaluated exactly as the
/// sweep evaluates them ([`Source::at`] at `K = 2 pi / (U/(f B))`, about the source's own axis):
/// over the table's own reduced velocities for a table, over [`FLAT_PLATE_RANGE`] (geometric
/// spacing) for Theodorsen and quasi-steady. An invalid table is [`crate::Error::Invalid`] with
/// its problems.
pub fn derivative_curves(src: &Derivatives, samples: usize) -> Result<DerivativeCurves> {
    let samples = samples.max(2);
    let source = Source::new(src)?;
    let (lo, hi) = match src {
        // A checked table has at least 2 rows, increasing.
        Derivatives::Table(t) => (t.reduced_velocity[0], t.reduced_velocity[t.reduced_velocity.len() - 1]),
        Derivatives::Theodorsen(_) | Derivatives::QuasiSteady(_) => FLAT_PLATE_RANGE,
    };
    let reduced_velocity: Vec<f64> = (0..samples)
        .map(|i| {
            let t = i as f64 / (samples - 1) as f64;
            match src {
                Derivatives::Table(_) => lo + (hi - lo) * t,
                Derivatives::Theodorsen(_) | Derivatives::QuasiSteady(_) => lo * (hi / lo).powf(t),
            }
        })
        .collect();
    let rows = reduced_velocity
        .iter()
        .map(|&ur| source.at(2.0 * std::f64::consts::PI / ur).map(|d| d.0))
        .collect::<std::result::Result<Vec<FlutterDerivatives>, _>>()?;
    let mut columns = BTreeMap::new();
    for (n, name) in DERIVATIVE_NAMES.iter().enumerate() {
        let values: Vec<f64> = rows
            .iter()
            .map(|d| match n / 6 {
                0 => d.h[n % 6],
                1 => d.a[n % 6],
                _ => d.p[n % 6],
            })
            .collect();
        if values.iter().any(|v| *v != 0.0) {
            columns.insert(name.to_string(), values);
        }
    }
    Ok(DerivativeCurves { reduced_velocity, columns })
}
