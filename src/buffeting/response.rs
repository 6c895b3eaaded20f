//! The buffeting response of one model on its generalised coordinates (module docs of
//! [`crate::buffeting`]): the load spectra, the transfer function with the self-excited forces
//! at each frequency, RMS, peaks and spectra at the requested positions.

use nalgebra::{Complex, DMatrix, DVector};
use serde::Serialize;

use super::coherence::Kernel;
use super::load::{admittance, load_matrix};
use super::peak::peak_factor;
use super::spectrum::{spectrum, Component};
use super::Buffeting;
use crate::flutter::Aeroelastic;
use crate::Result;

/// How the load is integrated along the span.
pub enum Span {
    /// A section: unit length, the coordinates themselves; `shape[d][j]` is the component `d`
    /// (`p, h, alpha`) of coordinate `j`.
    Unit,
    /// Shapes linear between nodes at `positions` [m]: `shapes[d]` is nodes x coordinates for
    /// component `d` (`p, h, alpha`).
    Nodes {
        /// Node positions along the span y [m], increasing.
        positions: Vec<f64>,
        /// Component `p`, `h`, `alpha` of each coordinate at each node.
        shapes: [DMatrix<f64>; 3],
    },
}

/// What the response needs of a model: its aeroelastic system, the width and axis of its
/// forces, its span and the shapes at the response positions.
pub struct Geometry<'a> {
    /// The flutter sweep's system (its matrices at any `U`, `K`).
    pub system: &'a dyn Aeroelastic,
    /// Deck width B [m]
    pub width: f64,
    /// Axis of the coordinates' heave and rotation a [half-widths behind mid-width]
    pub axis_offset: f64,
    /// Air density rho [kg/m^3]
    pub air_density: f64,
    /// The load's span.
    pub span: Span,
    /// Response positions y [m] and, at each, the components `p, h, alpha` of every coordinate.
    pub points: Vec<(f64, [DVector<f64>; 3])>,
    /// Whether the model has a lateral degree of freedom (else `lateral` is left out).
    pub lateral: bool,
    /// The flutter speed U_F [m/s] of the system the response is computed on, if any.
    pub flutter_speed: Option<f64>,
    /// The static divergence speed U_D [m/s] of that system, if any: above it `K_s - K_ae` is
    /// not positive definite and no stationary response exists, though `H(omega)` is finite.
    pub divergence_speed: Option<f64>,
    /// Which analysis these two speeds come from, named in the notes (`the run's`, or `the chosen
    /// modes' multi-mode` when the run's flutter is full-mode on another basis).
    pub limit_source: &'static str,
    /// The highest wind speed of the flutter sweep U_1 [m/s]: above it stability is unchecked.
    pub sweep_to: f64,
    /// The frequencies of the modes the response is computed on f [Hz] (the default grid's ends).
    pub mode_frequencies_hz: Vec<f64>,
}

/// Lateral, vertical and torsional values at each wind speed (`null` where not computed).
#[derive(Clone, Debug, Serialize)]
pub struct Motion {
    /// Lateral (downwind) p [m]; absent for a section without sway.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lateral: Option<Vec<Option<f64>>>,
    /// Vertical (up) h [m].
    pub vertical: Vec<Option<f64>>,
    /// Torsion (nose-up) alpha [rad].
    pub torsion: Vec<Option<f64>>,
}

/// The response at one position.
#[derive(Clone, Debug, Serialize)]
pub struct Point {
    /// Position along the span y [m] (0 for a section).
    pub position: f64,
    /// Standard deviation sigma [m, rad] at each wind speed.
    pub rms: Motion,
    /// Expected peak g sigma [m, rad] over `duration_s` (Davenport) at each wind speed.
    pub peak: Motion,
    /// Zero up-crossing rate nu = sqrt(m2/m0) [Hz] at each wind speed.
    pub crossing_rate_hz: Motion,
}

/// The response spectra at one position.
#[derive(Clone, Debug, Serialize)]
pub struct PointSpectrum {
    /// Position y [m].
    pub position: f64,
    /// Lateral S_p [m^2/Hz]; absent without sway.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lateral: Option<Vec<f64>>,
    /// Vertical S_h [m^2/Hz].
    pub vertical: Vec<f64>,
    /// Torsion S_alpha [rad^2/Hz].
    pub torsion: Vec<f64>,
}

/// One-sided response spectra at one wind speed.
#[derive(Clone, Debug, Serialize)]
pub struct Spectra {
    /// Wind speed U [m/s].
    pub wind_speed: f64,
    /// Frequencies f [Hz].
    pub frequency_hz: Vec<f64>,
    /// At each position.
    pub points: Vec<PointSpectrum>,
}

/// The frequency grid used, stated in the result.
#[derive(Clone, Debug, Serialize)]
pub struct Grid {
    /// Lowest frequency [Hz].
    pub from: f64,
    /// Highest frequency [Hz].
    pub to: f64,
    /// Number of frequencies.
    pub count: usize,
    /// How the spectra are integrated.
    pub rule: &'static str,
}

/// The buffeting part of a run.
#[derive(Clone, Debug, Serialize)]
pub struct BuffetingResult {
    /// Wind speeds U [m/s].
    pub wind_speed: Vec<f64>,
    /// The frequency grid.
    pub frequency_hz: Grid,
    /// Duration T [s] of the peaks.
    pub duration_s: f64,
    /// The response at each position.
    pub points: Vec<Point>,
    /// Response spectra at `spectra.wind_speed`; absent when no wind speed (or not the given one) has a stationary response.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub spectra: Option<Spectra>,
    /// Why a value is `null` (a wind speed at or above flutter or divergence, a peak factor that does not apply, spectra not given).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub notes: Vec<String>,
}

/// Accumulated `int S df` and `int f^2 S df` of the three components at one point.
#[derive(Clone, Copy, Default)]
struct Moments {
    m0: [f64; 3],
    m2: [f64; 3],
    /// `int |S| df`: the scale a negative `m0` is judged against (rounding or not).
    abs: [f64; 3],
}

/// A variance `m0` below `-ROUNDING int |S| df` is not rounding of a zero response (`S_Q` is
/// positive semi-definite, so every `S_d(f) >= 0` up to rounding): an error, not a clamp. Each
/// `S_d(f)` is a sum of `n^2` products, so its rounding is a few `n^2` ulp of its terms' scale; 1e-10
/// leaves room for hundreds of modes.
const ROUNDING: f64 = 1e-10;

/// The buffeting response of `geometry` to the wind field of `input`.
pub fn buffeting(input: &Buffeting, geometry: &Geometry) -> Result<BuffetingResult> {
    let g = geometry;
    let n = g.system.dim();
    let b0 = load_matrix(&input.static_coefficients, g.width, g.axis_offset);
    // G_c: the load shape of component c (u, w) on each coordinate, nodes x coordinates.
    let load_shapes: [DMatrix<f64>; 2] = std::array::from_fn(|c| match &g.span {
        Span::Unit => DMatrix::from_fn(1, n, |_, j| (0..3).map(|d| g.points[0].1[d][j] * b0[(d, c)]).sum()),
        Span::Nodes { shapes, .. } => shapes[0].clone() * b0[(0, c)] + &shapes[1] * b0[(1, c)] + &shapes[2] * b0[(2, c)],
    });
    let floor = input.quasi_static_floor();
    let freqs = input.frequency_hz.grid(&g.mode_frequencies_hz, floor);
    let (from, to) = input.frequency_hz.resolve(&g.mode_frequencies_hz, floor);
    let df = (to - from) / (freqs.len() - 1) as f64;
    let t = &input.turbulence;
    let components = [(Component::U, t.intensity.u, t.length_scale.u, t.coherence_decay.map(|c| c.u)), (Component::W, t.intensity.w, t.length_scale.w, t.coherence_decay.map(|c| c.w))];
    let speeds = &input.wind_speeds;
    let below = |u: f64| g.flutter_speed.is_none_or(|uf| u < uf) && g.divergence_speed.is_none_or(|ud| u < ud) && u <= g.sweep_to;
    let spectra_speed = input.spectra_wind_speed.or_else(|| speeds.iter().copied().filter(|&u| below(u)).reduce(f64::max));
    let mut notes = Vec::new();
    // (The validator makes a given spectra_wind_speed one of wind_speeds.)
    if let Some(us) = input.spectra_wind_speed.filter(|&us| !below(us)) {
        notes.push(format!("buffeting.spectra_wind_speed = {us} m/s: no stationary response there (the notes on that wind speed say why): no spectra"));
    }
    let mut moments: Vec<Vec<Option<Moments>>> = vec![Vec::new(); g.points.len()];
    let mut spectra: Option<Spectra> = None;
    let nodes = load_shapes[0].nrows();
    // The load shapes node by node (`[node * n + j]`), for the kernel's block sweeps.
    let by_node: [Vec<f64>; 2] = std::array::from_fn(|c| (0..nodes * n).map(|i| load_shapes[c][(i / n, i % n)]).collect());
    let mut wg = vec![0.0; nodes * n];
    let mut carry = Vec::with_capacity(n);
    let mut upper = vec![0.0; n * n];
    let mut z = DVector::<Complex<f64>>::zeros(n);
    let mut part = DMatrix::<f64>::zeros(n, n);
    let mut sq = DMatrix::<f64>::zeros(n, n);
    // The response shapes as complex vectors, once.
    let shapes: Vec<[DVector<Complex<f64>>; 3]> =
        g.points.iter().map(|(_, s)| std::array::from_fn(|d| s[d].map(|x| Complex::new(x, 0.0)))).collect();
    for &u in speeds {
        if !below(u) {
            let source = g.limit_source;
            let flutter = g.flutter_speed.filter(|&uf| u >= uf);
            let divergence = g.divergence_speed.filter(|&ud| u >= ud);
            notes.push(match (flutter, divergence) {
                (Some(uf), Some(ud)) if ud < uf => format!(
                    "U = {u} m/s: at or above {source} static divergence speed U_D = {ud:.2} m/s, where there is no stationary response: no RMS"
                ),
                (Some(uf), _) => format!("U = {u} m/s: at or above {source} flutter speed U_F = {uf:.2} m/s, where there is no stationary response: no RMS"),
                (None, Some(ud)) => format!(
                    "U = {u} m/s: at or above {source} static divergence speed U_D = {ud:.2} m/s, where there is no stationary response: no RMS"
                ),
                (None, None) => format!(
                    "U = {u} m/s: above the flutter sweep (wind_speed.to = {} m/s), where stability was not checked: no RMS (raise wind_speed.to)",
                    g.sweep_to
                ),
            });
            moments.iter_mut().for_each(|m| m.push(None));
            continue;
        }
        let keep = spectra_speed == Some(u);
        let mut kept: Vec<[Vec<f64>; 3]> = if keep { vec![Default::default(); g.points.len()] } else { Vec::new() };
        let mut acc = vec![Moments::default(); g.points.len()];
        let q = 0.5 * g.air_density * u * g.width;
        for (k, &f) in freqs.iter().enumerate() {
            let chi = admittance(input.admittance.decay(), f * g.width / u);
            sq.fill(0.0);
            for (c, &(comp, intensity, length, decay)) in components.iter().enumerate() {
                if intensity == 0.0 {
                    continue;
                }
                let s = spectrum(t.spectrum, comp, intensity * u, length, u, f);
                let gc = &load_shapes[c];
                match &g.span {
                    Span::Unit => part.gemm_tr(1.0, gc, gc, 0.0),
                    Span::Nodes { positions, .. } => {
                        Kernel::new(positions, decay.unwrap_or(0.0) * f / u).apply_block(&by_node[c], n, &mut wg, &mut carry);
                        // part = G^T (W G), symmetric: the upper triangle, mirrored.
                        // part = G^T (W G), a sum of outer products node by node.
                        let g = &by_node[c];
                        upper.iter_mut().for_each(|x| *x = 0.0);
                        for (gk, wk) in g.chunks_exact(n).zip(wg.chunks_exact(n)) {
                            for (row, &gi) in upper.chunks_exact_mut(n).zip(gk) {
                                for (x, &w) in row.iter_mut().zip(wk) {
                                    *x += gi * w;
                                }
                            }
                        }
                        // upper[i n + j] = (G^T W G)_ij; column-major `part` takes its transpose, the same (W symmetric).
                        part.as_mut_slice().copy_from_slice(&upper);
                    }
                }
                sq += &part * s;
            }
            sq *= (q * chi) * (q * chi);
            let omega = 2.0 * std::f64::consts::PI * f;
            let m = g.system.matrices(u, g.width * omega / u)?;
            // S_d = phi^T H S_Q H^H phi = z^T S_Q conj(z), z = H^T phi: one LU of A^T = (H^T)^-1.
            let at = DMatrix::from_fn(n, n, |i, j| Complex::new(m.stiffness[(j, i)] - omega * omega * m.mass[(j, i)], omega * m.damping[(j, i)]));
            let lu = at.lu();
            let w = if k == 0 || k + 1 == freqs.len() { 0.5 * df } else { df };
            for (p, shape) in shapes.iter().enumerate() {
                for d in 0..3 {
                    z.copy_from(&shape[d]);
                    if !lu.solve_mut(&mut z) {
                        return Err(crate::Error::numerical("buffeting", format!("the impedance matrix is singular at U = {u} m/s, f = {f} Hz")));
                    }
                    // z^T S conj(z) = re^T S re + im^T S im for a real symmetric S.
                    let mut s = 0.0;
                    for (j, col) in sq.column_iter().enumerate() {
                        let (mut a, mut b) = (0.0, 0.0);
                        for (i, &x) in col.iter().enumerate() {
                            a += x * z[i].re;
                            b += x * z[i].im;
                        }
                        s += a * z[j].re + b * z[j].im;
                    }
                    if !s.is_finite() {
                        return Err(crate::Error::numerical("buffeting", format!("a non-finite response spectrum at U = {u} m/s, f = {f} Hz")));
                    }
                    acc[p].m0[d] += w * s;
                    acc[p].abs[d] += w * s.abs();
                    acc[p].m2[d] += w * f * f * s;
                    if keep {
                        kept[p][d].push(s);
                    }
                }
            }
        }
        for (p, a) in acc.into_iter().enumerate() {
            moments[p].push(Some(a));
        }
        if keep {
            spectra = Some(Spectra {
                wind_speed: u,
                frequency_hz: freqs.clone(),
                points: g
                    .points
                    .iter()
                    .zip(kept)
                    .map(|((y, _), [p, h, a])| PointSpectrum { position: *y, lateral: g.lateral.then_some(p), vertical: h, torsion: a })
                    .collect(),
            });
        }
    }
    let names = ["lateral", "vertical", "torsion"];
    // A negative variance beyond rounding is an error value.
    for ((y, _), ms) in g.points.iter().zip(&moments) {
        for (i, m) in ms.iter().enumerate() {
            let Some(m) = m else { continue };
            for d in 0..3 {
                if m.m0[d] < -ROUNDING * m.abs[d] {
                    return Err(crate::Error::numerical(
                        "buffeting",
                        format!("a negative variance m0 = {:e} of {} at y = {y} m, U = {} m/s (the load spectrum is not positive semi-definite)", m.m0[d], names[d], speeds[i]),
                    ));
                }
            }
        }
    }
    // Peaks left out, one note per reason: (component, position, speed) of each.
    let mut few_crossings: Vec<(usize, f64, f64, String)> = Vec::new();
    let mut zero: Vec<(usize, f64, f64)> = Vec::new();
    let points = g
        .points
        .iter()
        .zip(&moments)
        .map(|((y, _), ms)| {
            let series = |f: &dyn Fn(&Moments, usize) -> Option<f64>| -> [Vec<Option<f64>>; 3] {
                std::array::from_fn(|d| ms.iter().map(|m| m.as_ref().and_then(|m| f(m, d))).collect())
            };
            // m0 in [-ROUNDING int |S|, 0): a zero response rounded (checked above).
            let rms = series(&|m, d| Some(m.m0[d].max(0.0).sqrt()));
            let nu = series(&|m, d| (m.m0[d] > 0.0).then(|| (m.m2[d] / m.m0[d]).sqrt()));
            let mut peak: [Vec<Option<f64>>; 3] = Default::default();
            for d in 0..3 {
                for (i, m) in ms.iter().enumerate() {
                    let shown = d > 0 || g.lateral;
                    let value = match (m, nu[d][i]) {
                        (Some(m), Some(rate)) => match peak_factor(rate, input.duration_s) {
                            Ok(gf) => Some(gf * m.m0[d].sqrt()),
                            Err(why) => {
                                if shown {
                                    few_crossings.push((d, *y, speeds[i], why));
                                }
                                None
                            }
                        },
                        (Some(_), None) => {
                            if shown {
                                zero.push((d, *y, speeds[i]));
                            }
                            None
                        }
                        _ => None,
                    };
                    peak[d].push(value);
                }
            }
            let motion = |[p, h, a]: [Vec<Option<f64>>; 3]| Motion { lateral: g.lateral.then_some(p), vertical: h, torsion: a };
            Point { position: *y, rms: motion(rms), peak: motion(peak), crossing_rate_hz: motion(nu) }
        })
        .collect();
    let which = |d: &[usize]| {
        let mut c: Vec<&str> = d.iter().map(|&d| names[d]).collect();
        c.sort();
        c.dedup();
        c.join(", ")
    };
    if let Some((d, y, u, why)) = few_crossings.first() {
        notes.push(format!(
            "no peak at {} (position, component, wind speed) values ({}): Davenport's peak factor needs nu T above e; the first, y = {y} m, {} at U = {u} m/s: {why}",
            few_crossings.len(),
            which(&few_crossings.iter().map(|x| x.0).collect::<Vec<_>>()),
            names[*d]
        ));
    }
    if let Some((d, y, u)) = zero.first() {
        notes.push(format!(
            "no peak at {} (position, component, wind speed) values ({}): a zero response has no crossing rate; the first, y = {y} m, {} at U = {u} m/s",
            zero.len(),
            which(&zero.iter().map(|x| x.0).collect::<Vec<_>>()),
            names[*d]
        ));
    }
    Ok(BuffetingResult {
        wind_speed: speeds.clone(),
        frequency_hz: Grid {
            from,
            to,
            count: freqs.len(),
            rule: "linear spacing, trapezoid rule",
        },
        duration_s: input.duration_s,
        points,
        spectra,
        notes,
    })
}
