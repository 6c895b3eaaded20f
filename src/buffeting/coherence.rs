//! The span integral of the buffeting load under Davenport's root-coherence, exact for shapes
//! linear between nodes.
//!
//! The cross-spectrum of a turbulence component between span positions `s1`, `s2` is
//! `S(f) exp(-a |s1 - s2|)`, `a = C f / U` (Davenport, "The spectrum of horizontal gustiness near
//! the ground in high winds", Q. J. R. Meteorol. Soc. 87 (1961) 194-211; `C` the decay constant).
//! The generalised forces of modal load shapes `g_i(s)` then have the cross-spectra
//! `S(f) int int g_i(s1) g_j(s2) exp(-a |s1 - s2|) ds1 ds2 = S(f) g_i^T W(a) g_j` for nodal values
//! `g` of shapes linear between the nodes, with
//! `W_kl = int int N_k(s1) N_l(s2) exp(-a |s1 - s2|) ds1 ds2` over the hat functions `N_k`.
//!
//! `W g` is formed without `W` in `O(N)` per shape: on an element of length `l` (`beta = a l`,
//! local `x = t / l`, end shapes `1 - x`, `x`) the pairs of distinct elements are separable,
//! `exp(-a (s2 - s1)) = exp(-a (x_e+1 - s1)) exp(-a (x_e' - x_e+1)) exp(-a (s2 - x_e'))`, so two
//! sweeps (to the right and to the left) carry the decayed sums, with the end integrals
//!
//! ```text
//! r_near = l int_0^1 (1 - x) e^(-beta x) dx,   r_far = l int_0^1 x e^(-beta x) dx = l (1 - e^-beta (1 + beta)) / beta^2
//! ```
//!
//! and the element's own block `l^2 [[J_s, J_c], [J_c, J_s]]` with
//!
//! ```text
//! T   = int int e^(-beta |x1 - x2|)     = 2 (beta - 1 + e^-beta) / beta^2
//! J_s = int int x1 x2 e^(-beta |x1 - x2|) = 2/(3 beta) - 1/beta^2 + 2 (1 - e^-beta (1 + beta)) / beta^4,   J_c = T/2 - J_s
//! ```
//!
//! (derived by direct integration; below `beta = 0.1` each from its power series
//! `sum_n (-beta)^n / n! c_n`, `c_n = 2/((n+1)(n+2))` for `T`, `2/((n+1)(n+2)(n+4))` for `J_s`,
//! `1/(n+2)` for `r_far / l` and `1/(n+1)` for `(r_near + r_far) / l`, which avoids the
//! cancellation of the closed forms). At `a = 0` (full coherence) `W = w w^T` with `w` the
//! trapezoid weights. A plain trapezoid over the nodes instead overestimates the load once the
//! node spacing exceeds the coherence length `U / (C f)` (`tests/buffeting_closed_forms.rs`:
//! 24-52 m spacing at 15 m/s, 0.28 Hz, C = 10 against one 20 times finer).

/// Below this `beta = a l` the element integrals are summed from their power series; above it
/// the closed forms lose at most `eps / beta^4 ~ 1e-12` of `J_s ~ 1/4` to cancellation.
const SERIES_BELOW: f64 = 0.1;
/// Terms of the power series: `beta^n / n!` at `beta = 0.1`, `n = 12` is 2e-21.
const SERIES_TERMS: usize = 12;

/// `sum_n (-beta)^n / n! c(n)` for `n < SERIES_TERMS`.
fn series(beta: f64, c: impl Fn(f64) -> f64) -> f64 {
    let (mut term, mut sum) = (1.0, 0.0);
    for n in 0..SERIES_TERMS {
        sum += term * c(n as f64);
        term *= -beta / (n as f64 + 1.0);
    }
    sum
}

/// The integrals of one element of length `l` [m] at decay `a` [1/m]: `(decay e^-beta,
/// r_near, r_far, l^2 J_s, l^2 J_c)`.
fn element(l: f64, a: f64) -> [f64; 5] {
    let b = a * l;
    let (total, far, t, js) = if b < SERIES_BELOW {
        (
            series(b, |n| 1.0 / (n + 1.0)),
            series(b, |n| 1.0 / (n + 2.0)),
            series(b, |n| 2.0 / ((n + 1.0) * (n + 2.0))),
            series(b, |n| 2.0 / ((n + 1.0) * (n + 2.0) * (n + 4.0))),
        )
    } else {
        let e = (-b).exp();
        let far = (1.0 - e * (1.0 + b)) / (b * b);
        ((1.0 - e) / b, far, 2.0 * (b - 1.0 + e) / (b * b), 2.0 / (3.0 * b) - 1.0 / (b * b) + 2.0 * far / (b * b))
    };
    [(-b).exp(), l * (total - far), l * far, l * l * js, l * l * (0.5 * t - js)]
}

/// The span kernel of one decay `a` on a set of nodes: the element integrals, ready to apply to
/// any number of nodal shapes.
pub struct Kernel {
    elements: Vec<[f64; 5]>,
}

impl Kernel {
    /// The kernel `exp(-a |s1 - s2|)` [`a` in 1/m, `a >= 0`] on nodes at `positions` [m]
    /// (increasing).
    pub fn new(positions: &[f64], a: f64) -> Kernel {
        // Element lengths repeat (a deck sampled evenly has one, the IABSE 2a bridge 7 to 9 (rounding) for its
        // 70 elements): each distinct length's integrals are evaluated once.
        let mut seen: Vec<(f64, [f64; 5])> = Vec::new();
        let elements = positions
            .windows(2)
            .map(|p| {
                let l = p[1] - p[0];
                match seen.iter().find(|(x, _)| *x == l) {
                    Some((_, e)) => *e,
                    None => {
                        let e = element(l, a);
                        seen.push((l, e));
                        e
                    }
                }
            })
            .collect();
        Kernel { elements }
    }

    /// `W G` for `n` shapes at once, stored node by node (`g[node * n + j]` is shape `j` at
    /// `node`), into `out` of the same layout: the shapes' sweeps run side by side, so the
    /// decayed sums of different shapes do not wait on one another.
    pub fn apply_block(&self, g: &[f64], n: usize, out: &mut [f64], carry: &mut Vec<f64>) {
        out.iter_mut().for_each(|x| *x = 0.0);
        carry.clear();
        carry.resize(n, 0.0);
        for (e, &[decay, near, far, js, jc]) in self.elements.iter().enumerate() {
            let (g0, rest) = g[e * n..].split_at(n);
            let g1 = &rest[..n];
            let (o0, rest) = out[e * n..].split_at_mut(n);
            let o1 = &mut rest[..n];
            let (c, a, b, x, y) = (&mut carry[..n], &g0[..n], &g1[..n], &mut o0[..n], &mut o1[..n]);
            for j in 0..n {
                x[j] += near * c[j] + js * a[j] + jc * b[j];
                y[j] += far * c[j] + jc * a[j] + js * b[j];
                c[j] = decay * c[j] + far * a[j] + near * b[j];
            }
        }
        carry.iter_mut().for_each(|x| *x = 0.0);
        for (e, &[decay, near, far, _, _]) in self.elements.iter().enumerate().rev() {
            let (g0, rest) = g[e * n..].split_at(n);
            let g1 = &rest[..n];
            let (o0, rest) = out[e * n..].split_at_mut(n);
            let o1 = &mut rest[..n];
            let (c, a, b, x, y) = (&mut carry[..n], &g0[..n], &g1[..n], &mut o0[..n], &mut o1[..n]);
            for j in 0..n {
                x[j] += far * c[j];
                y[j] += near * c[j];
                c[j] = decay * c[j] + near * a[j] + far * b[j];
            }
        }
    }

    /// `g^T W h` for nodal values `g`, `h`.
    pub fn quadratic(&self, g: &[f64], h: &[f64]) -> f64 {
        let mut wh = vec![0.0; h.len()];
        self.apply_block(h, 1, &mut wh, &mut Vec::new());
        g.iter().zip(&wh).map(|(a, b)| a * b).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The series and the closed forms meet at `beta = 0.1` (both sides evaluated there).
    #[test]
    fn series_meets_closed_form() {
        let b: f64 = SERIES_BELOW;
        let e = (-b).exp();
        let far = (1.0 - e * (1.0 + b)) / (b * b);
        let js = 2.0 / (3.0 * b) - 1.0 / (b * b) + 2.0 * far / (b * b);
        assert!((series(b, |n| 1.0 / (n + 2.0)) - far).abs() < 1e-12);
        assert!((series(b, |n| 2.0 / ((n + 1.0) * (n + 2.0) * (n + 4.0))) - js).abs() < 1e-11);
        assert!((series(b, |n| 2.0 / ((n + 1.0) * (n + 2.0))) - 2.0 * (b - 1.0 + e) / (b * b)).abs() < 1e-13);
    }
}
