//! The typical section: heave `h` (up) and pitch `alpha` (nose-up) at the elastic axis, and, with
//! `section.lateral_frequency_hz`, sway `p` (downwind) as a third coordinate: `(h, alpha[, p])`.
//! The derivatives (about mid-width, or about a table's `axis` read with `x` from the leading edge
//! and `z` from the elastic axis) are moved to the elastic axis ([`aero::shift_axis`]); the forces are the notes' Sec. 5 with all 18 derivatives, the
//! sway coupling through `H5`, `H6`, `A5`, `A6` and the drag `P1..P6`. Sway has the section's mass
//! `m` and no static coupling (the mass offset is along the width).

use nalgebra::DMatrix;

use super::*;

/// Section on (h up, alpha nose-up at the elastic axis[, p downwind]).
pub(super) struct SectionSystem<'a> {
    /// The self-excited forces about the elastic axis.
    pub(super) forces: Forces<'a>,
    pub(super) section: &'a Section,
    pub(super) mass: DMatrix<f64>,
    pub(super) damping: DMatrix<f64>,
    pub(super) stiffness: DMatrix<f64>,
}

/// Number of coordinates of a section: 2, or 3 with sway.
pub(super) fn section_dim(s: &Section) -> usize {
    if s.lateral_frequency_hz.is_some() {
        3
    } else {
        2
    }
}

/// Index in the line matrices' `(p, h, alpha)` order of each section coordinate `(h, alpha, p)`.
const LINE_INDEX: [usize; 3] = [1, 2, 0];

/// Structural mass, damping and stiffness of a section on (h, alpha[, p]): mass centre `x_alpha b`
/// behind the elastic axis, so `M = [[m, -m x_alpha b], [-m x_alpha b, I_alpha]]` (and `m` on
/// sway), `K = diag(m omega_h^2, I_alpha omega_alpha^2[, m omega_p^2])`,
/// `C = diag(2 zeta_h m omega_h, 2 zeta_alpha I_alpha omega_alpha[, 2 zeta_p m omega_p])`.
pub(super) fn section_structure(s: &Section) -> Matrices {
    let n = section_dim(s);
    let b = s.width / 2.0;
    let tau = 2.0 * std::f64::consts::PI;
    let (wh, wa) = (tau * s.heave_frequency_hz, tau * s.torsion_frequency_hz);
    let sa = -s.mass * s.mass_offset * b;
    let mut mass = DMatrix::zeros(n, n);
    let mut damping = DMatrix::zeros(n, n);
    let mut stiffness = DMatrix::zeros(n, n);
    mass[(0, 0)] = s.mass;
    mass[(0, 1)] = sa;
    mass[(1, 0)] = sa;
    mass[(1, 1)] = s.mass_moment;
    damping[(0, 0)] = 2.0 * s.heave_damping_ratio * s.mass * wh;
    damping[(1, 1)] = 2.0 * s.torsion_damping_ratio * s.mass_moment * wa;
    stiffness[(0, 0)] = s.mass * wh * wh;
    stiffness[(1, 1)] = s.mass_moment * wa * wa;
    if let Some(f) = s.lateral_frequency_hz {
        let wp = tau * f;
        mass[(2, 2)] = s.mass;
        damping[(2, 2)] = 2.0 * s.lateral_damping_ratio * s.mass * wp;
        stiffness[(2, 2)] = s.mass * wp * wp;
    }
    Matrices { mass, damping, stiffness }
}

impl<'a> SectionSystem<'a> {
    /// The section of `model` (an invalid derivative table is [`Error::Invalid`]).
    pub(super) fn new(model: &'a Model, section: &'a Section) -> Result<Self> {
        let Matrices { mass, damping, stiffness } = section_structure(section);
        let forces = Forces::new(model, section_reference(section))?;
        Ok(SectionSystem { forces, section, mass, damping, stiffness })
    }

    /// `(K_aer, C_aer)` on (h, alpha[, p]) at the elastic axis: the derivatives moved to the axis
    /// ([`Forces::matrices`]), then the line matrices reordered from `(p, h, alpha)` (2-DOF: their
    /// (h, alpha) block).
    pub(super) fn aero(&self, wind_speed: f64, k: f64) -> Result<(DMatrix<f64>, DMatrix<f64>)> {
        let (ka, ca) = self.forces.matrices(self.section.width, wind_speed, k)?;
        let n = section_dim(self.section);
        let block = |a: Matrix3<f64>| DMatrix::from_fn(n, n, |i, j| a[(LINE_INDEX[i], LINE_INDEX[j])]);
        Ok((block(ka), block(ca)))
    }
}

impl Aeroelastic for SectionSystem<'_> {
    fn dim(&self) -> usize {
        section_dim(self.section)
    }
    fn width(&self) -> f64 {
        self.section.width
    }
    fn matrices(&self, wind_speed: f64, k: f64) -> Result<Matrices> {
        let (ka, ca) = self.aero(wind_speed, k)?;
        Ok(Matrices { mass: self.mass.clone(), damping: &self.damping - ca, stiffness: &self.stiffness - ka })
    }
    /// The section's structural mass matrix (no aerodynamic forces evaluated).
    fn mass_product(&self, x: &DVector<Complex<f64>>) -> Result<DVector<Complex<f64>>> {
        Ok(self.mass.map(|m| Complex::new(m, 0.0)) * x)
    }
}

/// The reference axis of a section: its elastic axis, `section.elastic_axis` half-widths behind
/// mid-width, at height 0.
pub(super) fn section_reference(section: &Section) -> aero::Reference {
    aero::Reference { width: section.width, offset: section.elastic_axis, mid_width: None, height: 0.0 }
}

/// A section run: its two or three coupled modes, the sweep, divergence, the flutter mode and the estimates.
pub(super) fn run_section(
    model: &Model,
    section: &Section,
    speeds: &[f64],
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<RunResult> {
    let modes = section_modes(section)?;
    let sys = SectionSystem::new(model, section)?;
    let starts: Vec<BranchStart> = modes.iter().map(|m| branch_start(m, m.vector.clone())).collect();
    let sweep = sweep_of(model, &sys, &starts, speeds, progress);
    let mut warnings = sweep.warnings.clone();
    let mut notes = sweep.notes.clone();
    if let Some(c) = table_coverage(model, &sweep, section.width) {
        c.file(&mut warnings, &mut notes);
    }
    let (unit, _) = sys.aero(1.0, STATIC_REDUCED_FREQUENCY)?;
    let (divergence, note) =
        table_divergence(model, flutter::divergence_speed(&sys.stiffness, &unit).filter(|u| *u <= model.wind_speed.to))?;
    warnings.extend(note);
    let flutter_mode = sweep
        .critical
        .as_ref()
        .map(|c| flutter_mode(vec![0.0], vec![c.point.vector[0]], vec![c.point.vector[1]], section.width / 2.0));
    Ok(RunResult {
        unknowns: section_dim(section),
        flutter: flutter_result(&sweep, divergence, flutter_mode, section.width),
        modes,
        estimates: estimates(&section.estimate_properties(model.air_density)),
        warnings,
        notes,
        section_properties: None,
        built_beams: Vec::new(),
        buffeting: None,
    })
}

/// Coupled natural modes of a section: K x = omega^2 M x on (h, alpha[, p]). Each is named by
/// its largest component, heave `|h|`, pitch `b |alpha|` or sway `|p|` (`b = B/2`); two modes of
/// the same kind among heave and pitch (strong coupling) are named by order.
pub(super) fn section_modes(s: &Section) -> Result<Vec<Mode>> {
    let st = section_structure(s);
    let n = section_dim(s);
    let pairs = crate::linalg::eigen::dense_generalised(&st.stiffness, &st.mass, n, "section modes")?;
    let b = s.width / 2.0;
    let mut modes: Vec<Mode> = pairs
        .into_iter()
        .map(|(omega2, v)| {
            let sway = if n == 3 { v[2].abs() } else { 0.0 };
            let kind = if sway > v[0].abs() && sway > b * v[1].abs() {
                ModeKind::Lateral
            } else if v[0].abs() / b >= v[1].abs() {
                ModeKind::Heave
            } else {
                ModeKind::Torsion
            };
            // Every section stiffness is positive (validated): only round-off can go below 0.
            let w = omega2.max(0.0).sqrt();
            Mode {
                number: 0,
                frequency_hz: w / (2.0 * std::f64::consts::PI),
                angular_frequency: w,
                shape: String::new(),
                kind,
                symmetric: None,
                vector: v,
            }
        })
        .collect();
    crate::linalg::sort::sort_by(&mut modes, |a, b| a.angular_frequency.total_cmp(&b.angular_frequency));
    let coupled: Vec<usize> = (0..n).filter(|&i| modes[i].kind != ModeKind::Lateral).collect();
    if coupled.len() == 2 && modes[coupled[0]].kind == modes[coupled[1]].kind {
        // Strongly coupled: name by order.
        modes[coupled[0]].kind = ModeKind::Heave;
        modes[coupled[1]].kind = ModeKind::Torsion;
    }
    for (i, m) in modes.iter_mut().enumerate() {
        m.number = i + 1;
        m.shape = match m.kind {
            ModeKind::Heave => "heave 1".into(),
            ModeKind::Lateral => "lateral 1".into(),
            _ => "torsion 1".into(),
        };
    }
    Ok(modes)
}
