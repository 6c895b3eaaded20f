//! Full-mode flutter of a deck: all unknowns, banded matrices, Rayleigh damping
//! `C_s = a M + b K` with `a = 2 zeta w1 w2/(w1 + w2)`, `b = 2 zeta/(w1 + w2)` at the lowest heave
//! and torsion modes (paper Eq. 21-22), which gives mode `i` the ratio
//! `zeta_i = a / (2 w_i) + b w_i / 2`, `zeta` at both anchors.
//!
//! Fallback: without a symmetric heave or torsion mode among the computed modes (or with both at
//! one frequency), the anchors are the lowest and the highest frequency among the followed modes
//! ([`rayleigh_anchors`]), so each followed mode has `zeta_i <= zeta`, `zeta` at those two. Only
//! when every followed mode has one frequency `w` do the anchors coincide; the coefficients are
//! then the limit of Eq. 21-22 as `w2 -> w1 = w`, `a = zeta w`, `b = zeta / w`, exact at `w`
//! (multi-mode with `analysis.damping = "rayleigh"` takes the modal `2 zeta omega_i` then,
//! [`super::modal_damping`]). The run says so in a warning ([`rayleigh_warning`]). Anchors that
//! are not finite or sum to zero are an error.

use nalgebra::{Complex, DMatrix, DVector};

use super::*;

use crate::linalg::profile::{ComplexProfile, ProfileLuFailure};
use crate::structure::bridge::BridgeModel;

/// Deck on all unknowns (full-mode), in banded storage: `P(lambda) = lambda^2 M + lambda C + K` with
/// `C = a M + b K_s - C_aer`, `K = K_s - K_aer` has the structural band plus the reach of the
/// section load (knot-by-knot numbering keeps it close to that band), so a step costs a banded
/// complex LU ([`crate::linalg::banded::ComplexBandLu`], `~ n kd^2`) or, with a kept factorisation,
/// a banded solve (`~ n kd`); nothing of size `n x n` is formed.
///
/// A whole bridge (towers, piers, stays: [`crate::structure::bridge::BridgeModel`]) keeps the same
/// equation on all the bridge's unknowns: `M`, `K_s` are its profile matrices (the deck's band
/// plus a border of tower rows), the self-excited load acts on the deck's unknowns (the first),
/// and `P` is factored on the profile's envelope widened by the load's reach
/// ([`crate::linalg::profile::ComplexProfile`], LU without interchanges), so memory stays twice
/// the complex profile.
pub(super) struct FullSystem<'a> {
    /// The self-excited forces about the reference axis.
    pub(super) forces: Forces<'a>,
    pub(super) deck: &'a DeckModel,
    /// Rayleigh coefficients `(a, b)` of `C_s = a M + b K_s`.
    pub(super) rayleigh: (f64, f64),
    /// The self-excited load on the unknowns, `G^T (S (x) A) G`.
    pub(super) load: &'a SectionLoad,
    /// Sub- and superdiagonals of `P` (a deck alone).
    pub(super) band: usize,
    /// The whole bridge around the deck and the envelope of `P` on its unknowns, if there are towers.
    pub(super) bridge: Option<(&'a BridgeModel, Vec<usize>)>,
}

impl<'a> FullSystem<'a> {
    pub(super) fn new(forces: Forces<'a>, deck: &'a DeckModel, load: &'a SectionLoad, rayleigh: (f64, f64)) -> Self {
        let band = deck.mass_band.half_bandwidth().max(deck.stiffness_band.half_bandwidth()).max(load.reach());
        FullSystem { forces, deck, rayleigh, load, band, bridge: None }
    }

    /// The system on a whole bridge's unknowns (type docs).
    pub(super) fn with_bridge(mut self, whole: &'a BridgeModel) -> Self {
        let mut first = ComplexProfile::envelope(&whole.mass, std::iter::empty());
        self.load.entries(|i, j, _, _, w| {
            let (row, column) = (i.max(j), i.min(j));
            if w != 0.0 && column < first[row] {
                first[row] = column;
            }
        });
        self.bridge = Some((whole, first));
        self
    }

    /// `(yc, yk) -= (G(c) x, G(k) x)` for the section loads with 3x3 matrices `c` and `k` (on the
    /// deck's unknowns, the first of a bridge's).
    fn subtract_loads(
        &self,
        (c, k): (&Matrix3<f64>, &Matrix3<f64>),
        x: &DVector<Complex<f64>>,
        (yc, yk): (&mut DVector<Complex<f64>>, &mut DVector<Complex<f64>>),
    ) {
        let (fc, fk) = self.load.apply_both((c, k), x);
        let n = fc.len();
        yc.rows_mut(0, n).zip_apply(&fc, |y, f| *y -= f);
        yk.rows_mut(0, n).zip_apply(&fk, |y, f| *y -= f);
    }
}

impl Aeroelastic for FullSystem<'_> {
    fn dim(&self) -> usize {
        self.bridge.as_ref().map_or(self.deck.unknowns(), |(b, _)| b.unknowns())
    }
    fn width(&self) -> f64 {
        self.deck.width()
    }
    /// The dense matrices (for reference; the sweep uses [`FullSystem::pencil`]).
    fn matrices(&self, wind_speed: f64, k: f64) -> Result<Matrices> {
        let (a, b) = self.rayleigh;
        let (ka, ca) = self.forces.matrices(self.width(), wind_speed, k)?;
        let (mass, stiffness) = match &self.bridge {
            None => (self.deck.mass_dense(), self.deck.stiffness_dense()),
            Some((whole, _)) => {
                let n = whole.unknowns();
                (DMatrix::from_fn(n, n, |i, j| whole.mass.get(i, j)), DMatrix::from_fn(n, n, |i, j| whole.stiffness.get(i, j)))
            }
        };
        let m = self.load.unknowns();
        let mut damping = &mass * a + &stiffness * b;
        let mut stiffness = stiffness;
        damping.view_mut((0, 0), (m, m)).zip_apply(&self.load.matrix(&ca), |d, l| *d -= l);
        stiffness.view_mut((0, 0), (m, m)).zip_apply(&self.load.matrix(&ka), |d, l| *d -= l);
        Ok(Matrices { mass, damping, stiffness })
    }
    fn pencil(&self, wind_speed: f64, k: f64) -> Result<Box<dyn flutter::Pencil + '_>> {
        let (stiffness, damping) = self.forces.matrices(self.width(), wind_speed, k)?;
        Ok(Box::new(FullPencil { system: self, stiffness, damping }))
    }
    /// Only the section load depends on K: a forward difference of its 3x3 matrices.
    fn frequency_sensitivity(
        &self,
        wind_speed: f64,
        k: f64,
        x: &DVector<Complex<f64>>,
        _products: &[DVector<Complex<f64>>; 3],
    ) -> Result<[DVector<Complex<f64>>; 2]> {
        let h = flutter::FREQUENCY_STEP * k.abs().max(flutter::FREQUENCY_STEP);
        let (k0, c0) = self.forces.matrices(self.width(), wind_speed, k)?;
        let (k1, c1) = self.forces.matrices(self.width(), wind_speed, k + h)?;
        let zero = Complex::new(0.0, 0.0);
        let (mut dc, mut dk) = (DVector::from_element(x.len(), zero), DVector::from_element(x.len(), zero));
        self.subtract_loads((&((c1 - c0) / h), &((k1 - k0) / h)), x, (&mut dc, &mut dk));
        Ok([dc, dk])
    }
    fn reuse_factors(&self) -> bool {
        true
    }
    /// The banded mass matrix on all unknowns (displacements and rotations weighted by their
    /// inertia, so the MAC does not depend on their units); a bridge's profile mass.
    fn mass_product(&self, x: &DVector<Complex<f64>>) -> Result<DVector<Complex<f64>>> {
        Ok(match &self.bridge {
            None => self.deck.mass_band.mul_complex(x),
            Some((whole, _)) => whole.mass.mul_complex(x),
        })
    }
}

/// [`FullSystem`] at one wind speed and reduced frequency: its 3x3 aerodynamic matrices.
pub(super) struct FullPencil<'a> {
    pub(super) system: &'a FullSystem<'a>,
    /// `K_aer` per unit span on (p, h, alpha).
    pub(super) stiffness: Matrix3<f64>,
    /// `C_aer` per unit span on (p, h, alpha).
    pub(super) damping: Matrix3<f64>,
}

impl FullPencil<'_> {
    /// `P(lambda)` of a bridge on its envelope, factored without interchanges.
    fn factor_bridge(
        &self,
        whole: &BridgeModel,
        first: &[usize],
        lambda: Complex<f64>,
    ) -> std::result::Result<Box<dyn flutter::Factor>, flutter::Unfactored> {
        let (a, b) = self.system.rayleigh;
        let mut p = ComplexProfile::zeros(first.to_vec());
        let one = Complex::new(1.0, 0.0);
        // The envelope holds the bridge's and the load's pattern (`FullSystem::with_bridge`).
        p.add_symmetric(&[(lambda * lambda + lambda * a, &whole.mass), (lambda * b + one, &whole.stiffness)])
            .expect("P's envelope holds the bridge's");
        self.system.load.entries(|i, j, alpha, beta, w| {
            let (c, k) = (self.damping[(alpha, beta)], self.stiffness[(alpha, beta)]);
            if w != 0.0 && (c != 0.0 || k != 0.0) {
                p.add(i, j, -(lambda * (w * c) + w * k)).expect("P's envelope holds the load's pattern");
            }
        });
        match p.lu() {
            Ok(lu) => Ok(Box::new(lu)),
            // Growth past GROWTH_LIMIT is a pivot too small to factor without interchanges: as
            // a zero pivot, no eigenvalue and no factor to iterate with.
            Err(ProfileLuFailure::ZeroPivot { row, .. } | ProfileLuFailure::Growth { row, .. }) => Err(flutter::Unfactored::ZeroPivot { row }),
            Err(ProfileLuFailure::NonFinite { .. }) => Err(flutter::Unfactored::NonFinite),
        }
    }
}

impl flutter::Pencil for FullPencil<'_> {
    fn products(&self, x: &DVector<Complex<f64>>) -> [DVector<Complex<f64>>; 3] {
        let s = self.system;
        let (a, b) = s.rayleigh;
        let (mx, ksx) = match &s.bridge {
            Some((whole, _)) => match whole.mass.mul_complex_pair(&whole.stiffness, x) {
                Some(pair) => pair,
                None => (whole.mass.mul_complex(x), whole.stiffness.mul_complex(x)),
            },
            None => match s.deck.mass_band.mul_complex_pair(&s.deck.stiffness_band, x) {
                Some(pair) => pair,
                None => (s.deck.mass_band.mul_complex(x), s.deck.stiffness_band.mul_complex(x)),
            },
        };
        let mut cx = if a == 0.0 && b == 0.0 {
            DVector::from_element(x.len(), Complex::new(0.0, 0.0))
        } else {
            mx.zip_map(&ksx, |m, k| m * a + k * b)
        };
        let mut kx = ksx;
        s.subtract_loads((&self.damping, &self.stiffness), x, (&mut cx, &mut kx));
        [mx, cx, kx]
    }
    fn factor(&self, lambda: Complex<f64>) -> std::result::Result<Box<dyn flutter::Factor>, flutter::Unfactored> {
        let s = self.system;
        if let Some((whole, first)) = &s.bridge {
            return self.factor_bridge(whole, first, lambda);
        }
        let (a, b) = s.rayleigh;
        let mut p = crate::linalg::banded::ComplexBand::zeros(s.dim(), s.band, s.band);
        let one = Complex::new(1.0, 0.0);
        // The band holds the structure's band and the load's reach (`FullSystem::new`), so these
        // additions stay inside it.
        p.add_symmetric(&[(lambda * lambda + lambda * a, &s.deck.mass_band), (lambda * b + one, &s.deck.stiffness_band)])
            .expect("P's band holds the structural band");
        // The load's term of P, -(lambda C_aer + K_aer) per unit weight, once per (alpha, beta).
        let term: [[Complex<f64>; 3]; 3] =
            std::array::from_fn(|alpha| std::array::from_fn(|beta| -(lambda * self.damping[(alpha, beta)] + self.stiffness[(alpha, beta)])));
        s.load.entries(|i, j, alpha, beta, w| {
            let t = term[alpha][beta];
            if t != Complex::new(0.0, 0.0) {
                p.add(i, j, t * w).expect("P's band holds the load's reach");
            }
        });
        match p.lu() {
            Ok(lu) => Ok(Box::new(lu)),
            Err(crate::linalg::banded::LuFailure::Singular { .. }) => Err(flutter::Unfactored::Singular),
            Err(crate::linalg::banded::LuFailure::NonFinite { .. }) => Err(flutter::Unfactored::NonFinite),
        }
    }
}

/// Dense full-mode matrices `(M, C_s - C_aer, K_s - K_aer)` of a deck model at wind speed `U`
/// [m/s] and reduced frequency `K`, with the Rayleigh damping of [`run`], and the number of
/// unknowns: the yardstick of `stripflutter bench` (a dense state-space eigen-solve) and dense
/// references in tests. Costs `3 n^2` doubles; the sweep itself never forms these.
pub fn full_mode_matrices(model: &Model, wind_speed: f64, reduced_frequency: f64) -> Result<Matrices> {
    let setup = deck_setup(model)?;
    let load = SectionLoad::new(&setup.deck, &setup.kinematics, model.aero_load);
    let used: Vec<&Mode> = setup.chosen.iter().map(|&n| &setup.modes[n - 1]).collect();
    let rayleigh = run_rayleigh(model.damping_ratio, &setup.modes, &used)?;
    let forces = Forces::new(model, deck_reference(&setup.kinematics, setup.deck.width()))?;
    let system = FullSystem::new(forces, &setup.deck, &load, rayleigh);
    match &setup.bridge {
        Some(whole) => system.with_bridge(whole).matrices(wind_speed, reduced_frequency),
        None => system.matrices(wind_speed, reduced_frequency),
    }
}

/// The anchor modes of a run's Rayleigh damping, lower frequency first: the first symmetric heave
/// and torsion modes among `modes` (Eq. 21-22) when both exist at two frequencies, or (fallback)
/// the followed modes of `used` with the lowest and the highest frequency, so every followed mode
/// between them gets `zeta_i <= zeta`; these are one frequency only when every followed mode is.
fn rayleigh_anchors<'m>(modes: &'m [Mode], used: &[&'m Mode]) -> (&'m Mode, &'m Mode) {
    if let (Some(h), Some(t)) = (first_of(modes, ModeKind::Heave), first_of(modes, ModeKind::Torsion)) {
        if h.angular_frequency != t.angular_frequency {
            return if h.angular_frequency < t.angular_frequency { (h, t) } else { (t, h) };
        }
    }
    let by_frequency = |a: &&&Mode, b: &&&Mode| a.angular_frequency.total_cmp(&b.angular_frequency);
    let low = used.iter().min_by(by_frequency).expect("a run follows at least one mode");
    let high = used.iter().max_by(by_frequency).expect("a run follows at least one mode");
    (low, high)
}

/// Whether the anchors of [`rayleigh_anchors`] are one frequency (every followed mode is then).
pub(super) fn rayleigh_anchors_coincide(modes: &[Mode], used: &[&Mode]) -> bool {
    let (low, high) = rayleigh_anchors(modes, used);
    low.angular_frequency == high.angular_frequency
}

/// Rayleigh coefficients of a run, at [`rayleigh_anchors`].
pub(super) fn run_rayleigh(zeta: f64, modes: &[Mode], used: &[&Mode]) -> Result<(f64, f64)> {
    let (low, high) = rayleigh_anchors(modes, used);
    rayleigh_coefficients(zeta, low.angular_frequency, high.angular_frequency)
}

/// What the run says when its Rayleigh damping (ratio `zeta > 0`) falls back (module docs): the
/// anchors are not the first symmetric heave and torsion at two frequencies. `modal` is a
/// multi-mode run, which then takes the modal `2 zeta omega_i` when the anchors coincide.
pub(super) fn rayleigh_warning(zeta: f64, modes: &[Mode], used: &[&Mode], modal: bool) -> Option<String> {
    if !(zeta > 0.0) {
        return None;
    }
    let (heave, torsion) = (first_of(modes, ModeKind::Heave), first_of(modes, ModeKind::Torsion));
    let why = match (heave, torsion) {
        (Some(h), Some(t)) if h.angular_frequency != t.angular_frequency => return None,
        (Some(h), Some(t)) => format!("the first symmetric heave and torsion modes ({} and {}) have one frequency", h.number, t.number),
        _ => {
            let missing: Vec<&str> = [(heave, "heave"), (torsion, "torsion")].into_iter().filter(|(m, _)| m.is_none()).map(|(_, w)| w).collect();
            format!("the computed modes hold no symmetric {} mode", missing.join(" or "))
        }
    };
    let (low, high) = rayleigh_anchors(modes, used);
    Some(if low.angular_frequency != high.angular_frequency {
        format!(
            "Rayleigh damping: {why}, so its anchors are modes {} ({} Hz) and {} ({} Hz), the lowest and highest followed \
             frequencies: damping ratio {zeta} at those two and zeta_i = a/(2 omega_i) + b omega_i/2 (less) between them",
            low.number,
            short(low.frequency_hz),
            high.number,
            short(high.frequency_hz)
        )
    } else if modal {
        format!(
            "Rayleigh damping: {why}, and every followed mode has the one frequency {} Hz, so the anchors coincide: \
             modal damping 2 zeta omega_i, damping ratio {zeta} at each followed mode",
            short(low.frequency_hz)
        )
    } else {
        format!(
            "Rayleigh damping: {why}, and every followed mode has the one frequency {} Hz, so both anchors are mode {}: \
             C_s = a M + b K with a = zeta omega, b = zeta / omega (the limit of Eq. 21-22 as the anchors meet), \
             damping ratio {zeta} at that frequency",
            short(low.frequency_hz),
            low.number
        )
    })
}

/// Rayleigh coefficients `(a, b)` of `C_s = a M + b K` for damping ratio `zeta` at the anchor
/// angular frequencies `w1`, `w2` [rad/s] (Eq. 21-22). At `w1 = w2 = w` this is their limit,
/// `a = zeta w`, `b = zeta / w`: ratio `zeta` at `w`. An error when an anchor is not finite or
/// `w1 + w2 = 0` (Eq. 21-22 divide by it; a rigid-body mode has `w = 0`).
pub(super) fn rayleigh_coefficients(zeta: f64, w1: f64, w2: f64) -> Result<(f64, f64)> {
    if !(w1.is_finite() && w2.is_finite()) {
        return Err(Error::numerical(
            "Rayleigh damping",
            format!("an anchor angular frequency is not finite ({w1} and {w2} rad/s)"),
        ));
    }
    if !(w1 + w2 > 0.0) {
        return Err(Error::numerical(
            "Rayleigh damping",
            format!("the anchor angular frequencies {w1} and {w2} rad/s sum to {} (Eq. 21-22 divide by w1 + w2)", w1 + w2),
        ));
    }
    if w1 == w2 {
        return Ok((zeta * w1, zeta / w1));
    }
    Ok((2.0 * zeta * w1 * w2 / (w1 + w2), 2.0 * zeta / (w1 + w2)))
}

/// Relative size below which a column of the static aerodynamic stiffness counts as zero: the
/// terms `K^2 H4`, `K^2 A4`, ... vanish like `K^2` at the static reduced frequency (1e-12).
const STATIC_COLUMN: f64 = 1e-9;
/// Contraction of the inertia-relief fixed point below which it has converged (relative change).
const RELIEF_TOLERANCE: f64 = 1e-13;
/// Iterations of the inertia-relief fixed point at most; it contracts by `tau / (omega_1^2 + tau)`
/// = 1/101 per step, so 10 reach round-off.
const RELIEF_ITERATIONS: usize = 50;
/// Shift `tau = RELIEF_SHIFT omega_1^2` that makes `K_s + tau M` positive definite for a deck with
/// rigid-body modes.
const RELIEF_SHIFT: f64 = 1e-2;

/// Static divergence on all unknowns (full-mode): the lowest `U` with `det(K_s - U^2 K_1) = 0`,
/// `K_1 = G^T (S (x) A_1) G` the static section load per `U^2` ([`SectionLoad`]). By Sylvester's
/// determinant identity its roots are those of `det(I - U^2 (S (x) A_1) F)`, `F = G K_s^-1 G^T`
/// the static flexibility of the section motions; only the columns `J` of `A_1` that are not
/// zero matter (the pitch column for a flat plate), so the problem is
/// `det(I - U^2 E_J^T F (S (x) A_1 E_J))` of order `|J| (m + 3)`, each column one banded
/// Cholesky solve with `K_s`.
///
/// Rigid-body motions the supports allow (`R`, M-orthonormal) are left out, as multi-mode
/// leaves them out: the deck deforms under the self-equilibrated part of the load,
/// `K_s x = P^T f` with `x` M-orthogonal to `R`, `P = I - R R^T M` (inertia relief), solved by the
/// fixed point `x <- P (K_s + tau M)^-1 (P^T f + tau M x)`. An error when the stiffness cannot
/// be factored (a deck so slender or so near a mechanism that `K_s` is singular to working
/// precision without a rigid-body motion to deflate); the run then falls back to the chosen modes.
///
/// A whole bridge (`whole`): `K_s` is the bridge's profile stiffness, which its towers and piers
/// hold without rigid-body motion; its Cholesky factor ([`crate::linalg::profile`]) solves, the
/// load acting on the deck's unknowns (the first).
pub(super) fn full_divergence_speed(
    forces: &Forces,
    deck: &DeckModel,
    whole: Option<&BridgeModel>,
    load: &SectionLoad,
    modes: &[Mode],
) -> Result<Option<f64>> {
    // The aerodynamic width of the run (a cross-section's extent or `deck.aero_width`), as the
    // sweep's: not the flat plate's `deck.width` field.
    let (a1, _) = forces.matrices(deck.width(), 1.0, STATIC_REDUCED_FREQUENCY)?;
    let largest = a1.amax();
    let columns: Vec<usize> = (0..3).filter(|&j| (0..3).any(|i| a1[(i, j)].abs() > STATIC_COLUMN * largest)).collect();
    if columns.is_empty() {
        return Ok(None);
    }
    let rigid = match whole {
        Some(_) => Vec::new(),
        None => crate::structure::modal::mass_orthonormal(deck, deck.rigid_body_modes()?)?,
    };
    let solve = match whole {
        Some(b) => bridge_static_solver(b)?,
        None => static_solver(deck, &rigid, modes)?,
    };
    let splines = load.splines();
    let order = columns.len() * splines;
    let mut q = DMatrix::zeros(order, order);
    for (cj, &j) in columns.iter().enumerate() {
        let mut a = Matrix3::zeros();
        a.set_column(j, &a1.column(j));
        for k in 0..splines {
            let mut unit = vec![[0.0; 3]; splines];
            unit[k][j] = 1.0;
            let x = solve(&load.spread(&load.couple(&a, &unit)));
            let g = load.motion(&x);
            for (ci, &i) in columns.iter().enumerate() {
                for (m, gm) in g.iter().enumerate() {
                    q[(ci * splines + m, cj * splines + k)] = gm[i];
                }
            }
        }
    }
    Ok(flutter::divergence_speed(&DMatrix::identity(order, order), &q))
}

/// A static solve `f -> x`.
type StaticSolver<'a> = Box<dyn Fn(&DVector<f64>) -> DVector<f64> + 'a>;

/// `f -> x` with `K_s x = f` on a bridge's unknowns, `f` on the deck's (the first): the bridge's
/// profile Cholesky factor.
fn bridge_static_solver(whole: &BridgeModel) -> Result<StaticSolver<'static>> {
    let factor = whole.stiffness.cholesky()?;
    let n = whole.unknowns();
    Ok(Box::new(move |f| {
        let mut padded = DVector::zeros(n);
        padded.rows_mut(0, f.len()).copy_from(f);
        factor.solve(&padded)
    }))
}

/// `f -> x` with `K_s x = f` (a deck without rigid-body modes), or the inertia-relief response of
/// [`full_divergence_speed`] (M-orthonormal rigid modes `rigid`).
fn static_solver<'a>(deck: &'a DeckModel, rigid: &'a [DVector<f64>], modes: &[Mode]) -> Result<StaticSolver<'a>> {
    if rigid.is_empty() {
        let factor = deck.stiffness_band.cholesky()?;
        return Ok(Box::new(move |f| factor.solve(f)));
    }
    let lowest = modes.iter().find(|m| m.kind != ModeKind::Rigid).map_or(1.0, |m| m.angular_frequency.powi(2));
    let tau = RELIEF_SHIFT * lowest;
    let factor = deck.stiffness_band.add_scaled(tau, &deck.mass_band).cholesky()?;
    let mass = &deck.mass_band;
    // P x = x - R R^T M x; P^T f = f - M R R^T f.
    let project = move |x: &DVector<f64>| {
        let mx = mass.mul_vector(x);
        let mut out = x.clone();
        for r in rigid {
            out.axpy(-r.dot(&mx), r, 1.0);
        }
        out
    };
    let balance = move |f: &DVector<f64>| {
        let mut out = f.clone();
        for r in rigid {
            out.axpy(-r.dot(f), &mass.mul_vector(r), 1.0);
        }
        out
    };
    Ok(Box::new(move |f| {
        let b = balance(f);
        let mut x = project(&factor.solve(&b));
        for _ in 0..RELIEF_ITERATIONS {
            let next = project(&factor.solve(&(&b + mass.mul_vector(&x) * tau)));
            let change = (&next - &x).norm() / next.norm().max(f64::MIN_POSITIVE);
            x = next;
            if change <= RELIEF_TOLERANCE {
                break;
            }
        }
        x
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Eq. 21-22 at two anchors give `zeta` at both (`zeta_i = a/(2 w_i) + b w_i/2`); at one
    /// anchor their limit; anchors summing to zero or not finite are errors naming why.
    #[test]
    fn rayleigh_coefficients_fit_the_anchors_or_say_why_not() {
        let zeta = 0.02;
        let ratio = |(a, b): (f64, f64), w: f64| a / (2.0 * w) + b * w / 2.0;
        let two = rayleigh_coefficients(zeta, 1.0, 3.0).unwrap();
        assert!((ratio(two, 1.0) - zeta).abs() < 1e-16 && (ratio(two, 3.0) - zeta).abs() < 1e-16);
        assert_eq!(rayleigh_coefficients(zeta, 2.0, 2.0).unwrap(), (zeta * 2.0, zeta / 2.0));
        let zero = rayleigh_coefficients(zeta, 0.0, 0.0).unwrap_err().to_string();
        assert!(zero.contains("sum to 0") && zero.starts_with("Rayleigh damping"), "{zero}");
        let nan = rayleigh_coefficients(zeta, f64::NAN, 1.0).unwrap_err().to_string();
        assert!(nan.contains("not finite"), "{nan}");
    }

    /// Whether the bridge's profile LU, which factors `P(lambda)` without interchanges, is safe
    /// for flutter: the paper's plate (`seed-plate-full`, 2 x 10, consistent load) swept
    /// full-mode through the profile path (the deck as a "bridge" without towers, so the same
    /// matrices on the same unknowns) and through the deck's band LU with partial pivoting
    /// (LAPACK's `zgbtrf` scheme): the same critical speed and frequency, and every branch point
    /// the same, to the iteration's convergence, with the same number of factorisations (44 each)
    /// and the same warnings. Measured: U_F equal to 5e-15 relative, the points to 5e-13;
    /// [`PIVOTING_AGREEMENT`] bounds both.
    #[test]
    fn the_profile_lu_without_interchanges_sweeps_as_the_pivoted_band_lu() {
        /// The two factorisations differ in their interchanges and rounding; the points agree
        /// to 5e-13 (measured), far inside their own convergence `KEPT_TOLERANCE` (3e-10):
        /// 1e-10 bounds it, three times inside that.
        const PIVOTING_AGREEMENT: f64 = 1e-10;
        let (model, _) = crate::analysis::parse(&crate::model::examples::example("seed-plate-full").unwrap()).unwrap();
        let setup = deck_setup(&model).unwrap();
        let used: Vec<&Mode> = setup.chosen.iter().map(|&n| &setup.modes[n - 1]).collect();
        let load = SectionLoad::new(&setup.deck, &setup.kinematics, model.aero_load);
        let rayleigh = run_rayleigh(model.damping_ratio, &setup.modes, &used).unwrap();
        let forces = || Forces::new(&model, deck_reference(&setup.kinematics, setup.deck.width())).unwrap();
        let alone = BridgeModel::build(&setup.deck, &[], &[], &|_| None).unwrap();
        let band = FullSystem::new(forces(), &setup.deck, &load, rayleigh);
        let profile = FullSystem::new(forces(), &setup.deck, &load, rayleigh).with_bridge(&alone);
        let starts: Vec<BranchStart> = used.iter().map(|m| branch_start(m, m.vector.clone())).collect();
        let speeds = flutter::wind_speeds(90.0, 130.0, 5.0);
        let a = flutter::sweep(&band, &starts, &speeds, &mut |_| true);
        let b = flutter::sweep(&profile, &starts, &speeds, &mut |_| true);
        let (ca, cb) = (a.critical.as_ref().unwrap(), b.critical.as_ref().unwrap());
        assert!((ca.wind_speed / cb.wind_speed - 1.0).abs() < PIVOTING_AGREEMENT, "{} against {}", ca.wind_speed, cb.wind_speed);
        assert!((ca.point.eigenvalue - cb.point.eigenvalue).norm() < PIVOTING_AGREEMENT * ca.point.eigenvalue.norm());
        for (ba, bb) in a.branches.iter().zip(&b.branches) {
            for (k, (pa, pb)) in ba.points.iter().zip(&bb.points).enumerate() {
                match (pa, pb) {
                    (Some(pa), Some(pb)) => assert!(
                        (pa.eigenvalue - pb.eigenvalue).norm() < PIVOTING_AGREEMENT * pa.eigenvalue.norm(),
                        "mode {} at {} m/s: {} against {}",
                        ba.mode,
                        speeds[k],
                        pa.eigenvalue,
                        pb.eigenvalue
                    ),
                    (None, None) => {}
                    _ => panic!("mode {} at {} m/s: a point on one path only ({pa:?} against {pb:?})", ba.mode, speeds[k]),
                }
            }
        }
        assert_eq!(a.warnings, b.warnings);
    }

    /// Issue 22: the full-mode sweep's cost independent of the requested grid. The paper's plate
    /// (`seed-plate-full`, 2 x 10, 1 to 150 m/s on its 1 m/s grid) swept on every grid speed and
    /// with adaptive steps: the same critical speed to [`SAME_CRITICAL`] (both refine the same
    /// crossing by regula falsi, `SPEED_TOLERANCE`), the same critical frequency, the same
    /// source; every adaptive point equal to the grid's point at the same speed to
    /// [`SAME_POINT`], with points at the same speeds on both or neither; and the adaptive sweep
    /// at most [`COST_FRACTION`] of the grid's factorisations. Measured: the grid 311
    /// factorisations (1317 steps) over 150 speeds, adaptive 53 (607 steps) over 79 speeds; U_F
    /// 112.0915863565 m/s both, equal to 3e-15; the points to 3.6e-9.
    #[test]
    fn the_adaptive_full_mode_sweep_costs_a_fraction_of_the_1_m_s_grid_for_the_same_critical_speed() {
        /// Issue 22's requirement.
        const SAME_CRITICAL: f64 = 1e-6;
        /// Two converged points of the same root from different predictions: each within the
        /// iteration's convergence of the root (`EIGEN_TOLERANCE` 1e-10 where it converges
        /// quadratically, `NEAR_DEFECTIVE_TOLERANCE` 1e-7 near the heave branch's branch point
        /// at 78 m/s, where the largest difference, 3.6e-9, is measured): 1e-7.
        const SAME_POINT: f64 = 1e-7;
        /// A fifth of the grid's factorisations (measured: 53 / 311 = 0.17; 69, 0.22, when a
        /// continuation that loses its frequency still halves its step 8 times before it ends).
        const COST_FRACTION: f64 = 0.2;
        let (model, _) = crate::analysis::parse(&crate::model::examples::example("seed-plate-full").unwrap()).unwrap();
        assert_eq!((model.wind_speed.from, model.wind_speed.to, model.wind_speed.step), (1.0, 150.0, 1.0));
        let setup = deck_setup(&model).unwrap();
        let used: Vec<&Mode> = setup.chosen.iter().map(|&n| &setup.modes[n - 1]).collect();
        let load = SectionLoad::new(&setup.deck, &setup.kinematics, model.aero_load);
        let rayleigh = run_rayleigh(model.damping_ratio, &setup.modes, &used).unwrap();
        let forces = || Forces::new(&model, deck_reference(&setup.kinematics, setup.deck.width())).unwrap();
        let system = FullSystem::new(forces(), &setup.deck, &load, rayleigh);
        let starts: Vec<BranchStart> = used.iter().map(|m| branch_start(m, m.vector.clone())).collect();
        let speeds = flutter::wind_speeds(1.0, 150.0, 1.0);
        let grid = flutter::sweep(&system, &starts, &speeds, &mut |_| true);
        let adaptive = flutter::sweep_adaptive(&system, &starts, &speeds, &mut |_| true);
        let (cg, ca) = (grid.critical.as_ref().unwrap(), adaptive.critical.as_ref().unwrap());
        assert_eq!((cg.source, ca.source), (flutter::CriticalSource::Refined, flutter::CriticalSource::Refined));
        assert_eq!(cg.branch, ca.branch);
        assert!((ca.wind_speed / cg.wind_speed - 1.0).abs() < SAME_CRITICAL, "U_F {} adaptive against {} on the grid", ca.wind_speed, cg.wind_speed);
        assert!((ca.point.eigenvalue - cg.point.eigenvalue).norm() < SAME_CRITICAL * cg.point.eigenvalue.norm());
        assert!(
            (adaptive.factorisations as f64) <= COST_FRACTION * grid.factorisations as f64,
            "adaptive {} factorisations over {} speeds, the grid {} over {}",
            adaptive.factorisations,
            adaptive.wind_speeds.len(),
            grid.factorisations,
            grid.wind_speeds.len()
        );
        assert_eq!(adaptive.wind_speeds.first(), Some(&1.0));
        assert_eq!(adaptive.wind_speeds.last(), Some(&150.0));
        for (bg, ba) in grid.branches.iter().zip(&adaptive.branches) {
            assert_eq!(ba.points.len(), adaptive.wind_speeds.len());
            for (pa, u) in ba.points.iter().zip(&adaptive.wind_speeds) {
                let k = speeds.iter().position(|s| s == u).expect("an adaptive speed is a grid speed");
                match (&bg.points[k], pa) {
                    (Some(pg), Some(pa)) => assert!(
                        (pa.eigenvalue - pg.eigenvalue).norm() < SAME_POINT * pg.eigenvalue.norm(),
                        "mode {} at {u} m/s: {} adaptive against {}",
                        bg.mode,
                        pa.eigenvalue,
                        pg.eigenvalue
                    ),
                    (None, None) => {}
                    (g, a) => panic!("mode {} at {u} m/s: grid {:?}, adaptive {:?}", bg.mode, g.is_some(), a.is_some()),
                }
            }
        }
    }
}
