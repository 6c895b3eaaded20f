//! The fast full-mode path (banded complex LU, sparse section load, kept factorisations with
//! residual inverse iteration) against a straightforward dense reference built here from the
//! public structural matrices: dense `M`, `K`, the section load assembled as dense matrices as the
//! notes' Sec. 6 states it, and Ruhe's iteration with a dense LU of `P(lambda)` on every step
//! (the engine's path for systems that do not keep factorisations). Plus an independent check of
//! converged points: each must be an eigenvalue of the dense state matrix
//! `[[-M^-1 C, -M^-1 K], [I, 0]]` at its own `(U, K)`, found by a Schur decomposition.

use nalgebra::{Complex, DMatrix, Matrix3};
use serde_json::{json, Value};
use stripflutter::structure::assembly::DeckModel;
use stripflutter::flutter::{self, Aeroelastic, BranchStart, Matrices};
use stripflutter::model::{AeroLoad, Model};
use stripflutter::structure::modal::{self, Mode, ModeKind};
use stripflutter::structure::kinematics::SectionKinematics;
use stripflutter::structure::section_load::SectionLoad;
use stripflutter::structure::supports::coefficient_index;
use stripflutter::model::examples;
use stripflutter::{aero, analysis};

/// Agreement of the fast and the dense path. Both iterate to a relative eigenvalue error of
/// ~1e-10 (`EIGEN_TOLERANCE`, `KEPT_TOLERANCE`), so their converged points differ by far less
/// (median 6e-11 on 2x10); 1e-6 is what the issue asks and leaves room for the near-defective
/// points where the heave branch turns non-oscillatory (both paths stop at 1e-7 there).
const PATH_AGREEMENT: f64 = 1e-6;
/// A converged eigenvalue against the nearest one of the dense state matrix: the Schur form of
/// an order-300 non-normal matrix is accurate to ~1e-12 relative for these well-separated roots;
/// the engine's point to 1e-10 in the eigenvalue change.
const STATE_EIGENVALUE: f64 = 1e-8;

fn plate(strips: usize, sections: usize, damping: f64) -> Value {
    let mut v = examples::example("seed-plate").unwrap();
    v["mesh"] = json!({"strips": strips, "sections": sections});
    v["damping_ratio"] = json!(damping);
    v
}

fn parse(v: &Value) -> Model {
    analysis::parse(v).unwrap_or_else(|e| panic!("{e}")).0
}

/// The section load of notes Sec. 6 as dense matrices: `G` (3 rows per spline, the kinematics'
/// weights times the rows of `T`), `S (x) A` entry by entry, and the product `G^T (S (x) A) G`.
fn dense_section_load(deck: &DeckModel, kinematics: &SectionKinematics, a: &Matrix3<f64>, load: AeroLoad) -> DMatrix<f64> {
    let n = deck.unknowns();
    let lines = deck.nodal_lines.len();
    let splines = deck.basis.count();
    let mut g = DMatrix::<f64>::zeros(3 * splines, n);
    for m in 0..splines {
        for (c, row) in kinematics.rows.iter().enumerate() {
            for &(line, dof, weight) in row {
                for &(j, t) in deck.transform.row(coefficient_index(m, line, dof, lines)) {
                    g[(3 * m + c, j)] += weight * t;
                }
            }
        }
    }
    let gram = deck.basis.gram();
    let integrals = deck.basis.integrals();
    let mut coupled = DMatrix::zeros(3 * splines, 3 * splines);
    for m in 0..splines {
        for k in 0..splines {
            let s = match load {
                AeroLoad::Consistent => gram.get(m, k),
                AeroLoad::Lumped if m == k => integrals[m],
                AeroLoad::Lumped => 0.0,
            };
            for alpha in 0..3 {
                for beta in 0..3 {
                    coupled[(3 * m + alpha, 3 * k + beta)] = s * a[(alpha, beta)];
                }
            }
        }
    }
    g.transpose() * coupled * g
}

/// Dense full-mode system: `M`, `C_s - C_aer`, `K_s - K_aer` on all unknowns.
struct DenseFull<'a> {
    model: &'a Model,
    deck: &'a DeckModel,
    kinematics: SectionKinematics,
    damping: DMatrix<f64>,
}

impl DenseFull<'_> {
    /// `(K_aer, C_aer)` on (p, h, alpha): the derivatives moved from mid-width to the reference
    /// axis, then the notes' matrices.
    fn aero(&self, wind_speed: f64, k: f64) -> (Matrix3<f64>, Matrix3<f64>) {
        let half = self.deck.deck.width / 2.0;
        let axis = (self.kinematics.axis - half) / half;
        let d = aero::shift_axis(&aero::Source::new(&self.model.derivatives).unwrap().at(k).unwrap().0, [0.5 * axis, 0.0]).unwrap();
        aero::line_matrices(&d, self.model.air_density, wind_speed, self.deck.deck.width, k)
    }
}

impl Aeroelastic for DenseFull<'_> {
    fn dim(&self) -> usize {
        self.deck.unknowns()
    }
    fn width(&self) -> f64 {
        self.deck.deck.width
    }
    fn matrices(&self, wind_speed: f64, k: f64) -> stripflutter::Result<Matrices> {
        let (ka, ca) = self.aero(wind_speed, k);
        let load = self.model.aero_load;
        Ok(Matrices {
            mass: self.deck.mass_dense(),
            damping: &self.damping - dense_section_load(self.deck, &self.kinematics, &ca, load),
            stiffness: self.deck.stiffness_dense() - dense_section_load(self.deck, &self.kinematics, &ka, load),
        })
    }
}

fn first(modes: &[Mode], kind: ModeKind) -> &Mode {
    modes.iter().find(|m| m.kind == kind && m.symmetric != Some(false)).unwrap()
}

/// Fast path (`analysis::run`, full mode) and the dense reference sweep of the same model.
fn both(strips: usize, sections: usize, zeta: f64) -> (analysis::RunResult, flutter::Sweep, Model, DeckModel) {
    let base = plate(strips, sections, zeta);
    let m0 = parse(&base);
    let deck = DeckModel::build(m0.deck.as_ref().unwrap(), &m0.mesh, &m0.supports).unwrap();
    let modes = modal::natural_modes(&deck, m0.modes).unwrap();
    let pick = |name: &str| modes.iter().find(|m| m.shape == name).unwrap_or_else(|| panic!("no {name}"));
    let (h, t) = (pick("symmetric heave 1"), pick("torsion 1"));
    let mut v = base.clone();
    v["analysis"] = json!({"method": "full_mode", "modes": [h.number, t.number]});
    let model = parse(&v);
    let fast = analysis::run(&model, &mut |_| true).unwrap();
    let (w1, w2) = (first(&modes, ModeKind::Heave).angular_frequency, first(&modes, ModeKind::Torsion).angular_frequency);
    let damping = if zeta > 0.0 {
        deck.mass_dense() * (2.0 * zeta * w1 * w2 / (w1 + w2)) + deck.stiffness_dense() * (2.0 * zeta / (w1 + w2))
    } else {
        DMatrix::zeros(deck.unknowns(), deck.unknowns())
    };
    let kinematics = SectionKinematics::flat(&deck.nodal_lines, deck.deck.width / 2.0);
    let reference_system = DenseFull { model: &model, deck: &deck, kinematics, damping };
    let starts: Vec<BranchStart> = [h, t]
        .iter()
        .map(|m| BranchStart { mode: m.number, shape: m.shape.clone(), angular_frequency: m.angular_frequency, vector: m.vector.clone() })
        .collect();
    let speeds = flutter::wind_speeds(model.wind_speed.from, model.wind_speed.to, model.wind_speed.step);
    let reference = flutter::sweep(&reference_system, &starts, &speeds, &mut |_| true);
    drop(reference_system);
    (fast, reference, model, deck)
}

fn relative(a: f64, b: f64, floor: f64) -> f64 {
    (a - b).abs() / b.abs().max(floor)
}

fn compare(strips: usize, sections: usize, zeta: f64) -> (analysis::RunResult, Model, DeckModel) {
    let (fast, reference, model, deck) = both(strips, sections, zeta);
    let (uf, ur) = (fast.flutter.critical_wind_speed, reference.critical.as_ref().map(|c| c.wind_speed));
    match (uf, ur) {
        (Some(a), Some(b)) => assert!(relative(a, b, 1.0) < PATH_AGREEMENT, "{strips}x{sections}: U_f fast {a}, dense {b}"),
        _ => assert_eq!(uf.is_some(), ur.is_some(), "{strips}x{sections}: fast {uf:?}, dense {ur:?}"),
    }
    let mut compared = 0;
    let mut one_sided = 0;
    for (bf, br) in fast.flutter.branches.iter().zip(&reference.branches) {
        assert_eq!(bf.mode, br.mode);
        for (i, p) in br.points.iter().enumerate() {
            match (p, bf.frequency_hz[i], bf.log_decrement[i]) {
                (Some(p), Some(f), Some(d)) => {
                    assert!(relative(f, p.frequency_hz(), 1e-12) < PATH_AGREEMENT, "mode {} U {}: f {f} vs {}", bf.mode, i + 1, p.frequency_hz());
                    // Decrements pass through zero: delta = -2 pi mu / omega carries an absolute
                    // error of ~2 pi times the relative eigenvalue error, so relative to 1e-2 near it.
                    assert!(relative(d, p.log_decrement(), 1e-2) < PATH_AGREEMENT, "mode {} U {}: delta {d} vs {}", bf.mode, i + 1, p.log_decrement());
                    compared += 1;
                }
                (None, None, None) => {}
                // The speed where a branch stops converging or turns non-oscillatory may differ
                // by one grid step between the two iterations.
                _ => one_sided += 1,
            }
        }
    }
    assert!(compared >= 150, "{strips}x{sections}: only {compared} points compared");
    assert!(one_sided <= 2, "{strips}x{sections}: {one_sided} points converged on one path only");
    (fast, model, deck)
}

/// Eigenvalues of the dense state matrix at `(U, K)`.
fn state_eigenvalues(model: &Model, wind_speed: f64, k: f64) -> Vec<Complex<f64>> {
    let m = analysis::full_mode_matrices(model, wind_speed, k).unwrap();
    let n = m.mass.nrows();
    let chol = m.mass.clone().cholesky().unwrap();
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, 0), (n, n)).copy_from(&-chol.solve(&m.damping));
    a.view_mut((0, n), (n, n)).copy_from(&-chol.solve(&m.stiffness));
    for i in 0..n {
        a[(n + i, i)] = 1.0;
    }
    let schur = nalgebra::linalg::Schur::try_new(a, f64::EPSILON, 60 * n).expect("Schur converges");
    schur.complex_eigenvalues().iter().copied().collect()
}

fn check_against_state_matrix(fast: &analysis::RunResult, model: &Model, indices: &[usize]) {
    let width = model.deck.as_ref().unwrap().width;
    for b in &fast.flutter.branches {
        for &i in indices {
            let (Some(f), Some(d)) = (b.frequency_hz[i], b.log_decrement[i]) else { continue };
            let u = b.wind_speed[i];
            let omega = 2.0 * std::f64::consts::PI * f;
            let lambda = Complex::new(-d * omega / (2.0 * std::f64::consts::PI), omega);
            let k = width * omega / u;
            let eig = state_eigenvalues(model, u, k);
            let nearest = eig.iter().map(|e| (e - lambda).norm()).fold(f64::INFINITY, f64::min);
            assert!(nearest < STATE_EIGENVALUE * lambda.norm(), "mode {} U {u}: lambda {lambda}, nearest state eigenvalue {nearest:e} away", b.mode);
        }
    }
    if let (Some(u), Some(f)) = (fast.flutter.critical_wind_speed, fast.flutter.critical_frequency_hz) {
        // At U_f the fluttering root is purely imaginary: i omega_f.
        let omega = 2.0 * std::f64::consts::PI * f;
        let eig = state_eigenvalues(model, u, width * omega / u);
        let nearest = eig.iter().map(|e| (e - Complex::new(0.0, omega)).norm()).fold(f64::INFINITY, f64::min);
        // delta(U_f) = 0 to the refinement tolerance: |mu| <= ~1e-6 omega.
        assert!(nearest < 1e-5 * omega, "U_f {u}: i omega_f {omega} is {nearest:e} from the nearest eigenvalue");
    }
}

#[test]
fn fast_full_mode_matches_dense_reference_on_1x4_with_damping() {
    let (fast, model, _) = compare(1, 4, 0.01);
    check_against_state_matrix(&fast, &model, &[0, 40, 100, 149]);
}

#[test]
fn fast_full_mode_matches_dense_reference_on_2x10() {
    let (fast, model, deck) = compare(2, 10, 0.0);
    assert_eq!(deck.unknowns(), fast.unknowns);
    check_against_state_matrix(&fast, &model, &[0, 60, 110]);
}

#[test]
fn sparse_section_load_is_the_dense_one() {
    let model = parse(&plate(3, 7, 0.0));
    let deck = DeckModel::build(model.deck.as_ref().unwrap(), &model.mesh, &model.supports).unwrap();
    let kinematics = SectionKinematics::flat(&deck.nodal_lines, 12.0);
    let a = Matrix3::new(1.0, -2.0, 3.5, 0.25, 5.0, -6.0, 7.0, 8.0, -9.5);
    for load in [AeroLoad::Consistent, AeroLoad::Lumped] {
        let reference = dense_section_load(&deck, &kinematics, &a, load);
        let fast = SectionLoad::new(&deck, &kinematics, load).matrix(&a);
        // Sums of the same few terms in another order: round-off of the largest entry.
        assert!((&fast - &reference).amax() <= 1e-12 * reference.amax(), "{load:?}");
    }
}
