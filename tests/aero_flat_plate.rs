//! Flat-plate flutter derivatives against Theodorsen's lift and moment written directly in complex
//! form, about mid-chord and about a general pitch axis.
//!
//! Reference form (Theodorsen 1935; Bisplinghoff, Ashley & Halfman 1955, Eq. 5-308; Hodges &
//! Pierce 2011, Sec. 5.5), pitch axis `a` half-chords behind mid-chord, `h` positive DOWN (the
//! aeronautical plunge), lift `L` up, moment `M` nose-up about the axis, `b` half-chord:
//!
//! ```text
//! L = pi rho b^2 (h'' + U a' - b a a'') + 2 pi rho U b C(k) [h' + U a + b (1/2 - a) a']
//! M = pi rho b^2 [b a h'' - U b (1/2 - a) a' - b^2 (1/8 + a^2) a'']
//!     + 2 pi rho U b^2 (a + 1/2) C(k) [h' + U a + b (1/2 - a) a']
//! ```
//!
//! This tool's heave is up, so `h_down = -h`. For harmonic motion `x(t) = x e^{i omega t}` the
//! complex force amplitudes follow with `d/dt -> i omega`; Scanlan's form (notes Sec. 5) gives
//! `L = 1/2 rho U^2 K^2 [(H4 + i H1) h + B (H3 + i H2) alpha]`,
//! `M = 1/2 rho U^2 B K^2 [(A4 + i A1) h + B (A3 + i A2) alpha]`.

use nalgebra::Complex;
use std::f64::consts::PI;
use stripflutter::aero::{flat_plate, shift_axis, theodorsen, AeroError, FlutterDerivatives};
use stripflutter::model::TheodorsenKind::{self, Exact, Jones};

type C64 = Complex<f64>;

/// Both sides are the same few products of order-one numbers; 1e-12 relative is rounding.
const ALGEBRA_TOL: f64 = 1e-12;

const RHO: f64 = 1.225;
const U: f64 = 37.0;
const B: f64 = 40.0;

/// Theodorsen's complex (lift, moment) amplitudes per unit heave-up amplitude and per unit
/// nose-up pitch amplitude: ((L_h, L_a), (M_h, M_a)), axis at `a`.
fn theodorsen_forces(kind: TheodorsenKind, kk: f64, a: f64) -> ((C64, C64), (C64, C64)) {
    let b = B / 2.0;
    let omega = kk * U / B;
    let (f, g) = theodorsen(kind, kk / 2.0).unwrap();
    let c = C64::new(f, g);
    let iw = C64::new(0.0, omega);
    let lm = |hd: C64, al: C64| {
        // hd: heave-down amplitude, al: pitch amplitude.
        let (hd1, hd2) = (iw * hd, iw * iw * hd);
        let (al1, al2) = (iw * al, iw * iw * al);
        let q = hd1 + U * al + b * (0.5 - a) * al1; // 3/4-chord downwash term
        let l = PI * RHO * b * b * (hd2 + U * al1 - b * a * al2) + 2.0 * PI * RHO * U * b * c * q;
        let m = PI
            * RHO
            * b
            * b
            * (b * a * hd2 - U * b * (0.5 - a) * al1 - b * b * (0.125 + a * a) * al2)
            + 2.0 * PI * RHO * U * b * b * (a + 0.5) * c * q;
        (l, m)
    };
    let one = C64::new(1.0, 0.0);
    let zero = C64::new(0.0, 0.0);
    let (lh, mh) = lm(-one, zero); // h up = 1  <=>  h_down = -1
    let (la, ma) = lm(zero, one);
    ((lh, la), (mh, ma))
}

/// Scanlan's complex (lift, moment) amplitudes from derivatives, same layout.
fn scanlan_forces(d: &FlutterDerivatives, kk: f64) -> ((C64, C64), (C64, C64)) {
    let q = 0.5 * RHO * U * U * kk * kk;
    let (h, a) = (&d.h, &d.a);
    (
        (C64::new(h[3], h[0]) * q, C64::new(h[2], h[1]) * (q * B)),
        (C64::new(a[3], a[0]) * (q * B), C64::new(a[2], a[1]) * (q * B * B)),
    )
}

fn assert_close(what: &str, got: C64, want: C64, scale: f64) {
    assert!(
        (got - want).norm() <= ALGEBRA_TOL * scale,
        "{what}: derivatives give {got}, Theodorsen {want}"
    );
}

fn check(kind: TheodorsenKind, kk: f64, a: f64, d: &FlutterDerivatives) {
    let t = theodorsen_forces(kind, kk, a);
    let s = scanlan_forces(d, kk);
    let scale_l = t.0 .0.norm() + t.0 .1.norm() / B;
    let scale_m = t.1 .0.norm() + t.1 .1.norm() / B;
    assert_close("L_h", s.0 .0, t.0 .0, scale_l);
    assert_close("L_alpha", s.0 .1, t.0 .1, scale_l * B);
    assert_close("M_h", s.1 .0, t.1 .0, scale_m);
    assert_close("M_alpha", s.1 .1, t.1 .1, scale_m * B);
}

const REDUCED_FREQUENCIES: [f64; 7] = [0.01, 0.1, 0.3, 0.63, 1.0, 2.5, 8.0];

#[test]
fn flat_plate_derivatives_reproduce_theodorsen_about_mid_chord() {
    for kind in [Exact, Jones] {
        for kk in REDUCED_FREQUENCIES {
            let d = flat_plate(kind, kk).unwrap();
            check(kind, kk, 0.0, &d);
            assert!(d.h[4..].iter().chain(&d.a[4..]).chain(&d.p).all(|&v| v == 0.0));
        }
    }
}

#[test]
fn shifted_derivatives_reproduce_theodorsen_about_any_axis() {
    for kind in [Exact, Jones] {
        for kk in REDUCED_FREQUENCIES {
            for a in [-0.5, -0.2, 0.3, 0.6] {
                let d = shift_pitch_axis(&flat_plate(kind, kk).unwrap(), a);
                check(kind, kk, a, &d);
            }
        }
    }
}

/// The derivatives about Theodorsen's pitch axis `a` half-widths behind mid-width: the
/// horizontal shift of `aero::shift_axis` by `e_x / B = a/2`.
fn shift_pitch_axis(d: &FlutterDerivatives, a: f64) -> FlutterDerivatives {
    shift_axis(d, [0.5 * a, 0.0]).unwrap()
}

#[test]
fn shift_pitch_axis_is_a_group() {
    // Moving the axis by a1 then by a2 (measured from the new axis, same half-width unit) is one
    // move by a1 + a2; moving back undoes it. Exact algebra; 1e-12 relative is rounding.
    let mut d = flat_plate(Exact, 0.4).unwrap();
    d.h[4] = 0.7;
    d.h[5] = -1.3;
    d.p = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6];
    let two = shift_pitch_axis(&shift_pitch_axis(&d, 0.3), -0.1);
    let one = shift_pitch_axis(&d, 0.2);
    let back = shift_pitch_axis(&shift_pitch_axis(&d, 0.35), -0.35);
    for (x, y) in [(&two, &one), (&back, &d)] {
        for (u, v) in x.h.iter().chain(&x.a).chain(&x.p).zip(y.h.iter().chain(&y.a).chain(&y.p)) {
            assert!((u - v).abs() <= ALGEBRA_TOL * (1.0 + v.abs()), "{u} vs {v}");
        }
    }
    assert_eq!(shift_pitch_axis(&d, 0.0), d);
}

#[test]
fn quasi_steady_limits() {
    // K -> 0: lift slope 2 pi (K^2 H3 -> 2 pi), moment about mid-chord of the lift at the quarter
    // chord (K^2 A3 -> pi/2), quasi-steady heave damping K H1 -> -2 pi. The departure is
    // O(k ln k) with k = K/2: 1e-4 at K = 1e-5.
    const QS_TOL: f64 = 1e-4;
    for kind in [Exact, Jones] {
        let kk = 1e-5;
        let d = flat_plate(kind, kk).unwrap();
        assert!((kk * kk * d.h[2] - 2.0 * PI).abs() < QS_TOL * 2.0 * PI);
        assert!((kk * kk * d.a[2] - PI / 2.0).abs() < QS_TOL * PI);
        assert!((kk * d.h[0] + 2.0 * PI).abs() < QS_TOL * 2.0 * PI);
    }
}

#[test]
fn special_reduced_frequencies_never_give_nan() {
    for kind in [Exact, Jones] {
        for kk in [0.0, -0.0, 1e-300, -0.5, f64::INFINITY, f64::MAX] {
            let d = flat_plate(kind, kk).unwrap();
            assert!(d.h.iter().chain(&d.a).all(|v| v.is_finite()), "K = {kk}: {d:?}");
        }
        // Infinite K: only the added-mass terms survive (H4 = pi/2, A3 = pi/64).
        let d = flat_plate(kind, f64::INFINITY).unwrap();
        assert_eq!(d.h[3], PI / 2.0);
        assert_eq!(d.a[2], PI / 64.0);
        assert_eq!(flat_plate(kind, -0.5).unwrap(), flat_plate(kind, 0.5).unwrap());
        // K = NaN has no derivatives: an error carrying it (all zeros before issue 21).
        match flat_plate(kind, f64::NAN) {
            Err(AeroError::ReducedFrequency(k)) => assert!(k.is_nan()),
            other => panic!("{kind:?}: derivatives at K = NaN: {other:?}"),
        }
    }
}

#[test]
fn shifted_derivatives_match_scanlans_general_axis_flat_plate() {
    // Scanlan's flat-plate derivatives for a pitch axis at `a` half-widths behind mid-width, in
    // the heave-down convention (h and L down), as written out in a public MATLAB code
    // ("FPDerivs", found by code search; K = B omega / U, C = F + iG at k = K/2):
    //   H1* = -2 pi F/K,  H2* = -pi/(2K) (1 + 4G/K + (1 - 2a) F),
    //   H3* = -pi/K^2 (2F - (1/2 - a) G K + a K^2/4),  H4* = pi/2 (1 + 4G/K),
    //   A1* = pi F (1/2 + a)/K,  A2* = -pi/(2K^2) (K (1/2 - a)/2 - 2G (1/2 + a) + K F (a^2 - 1/4)),
    //   A3* = pi/(2K^2) (K^2 (a^2 + 1/8)/4 + 2F (1/2 + a) + K G (a^2 - 1/4)),
    //   A4* = -pi/(2K^2) (a K^2/2 + 2 K G (1/2 + a)).
    // Converted to this tool (flip H2, H3, A1, A4: aero::TableConvention), they must equal
    // shift_pitch_axis(flat_plate(K), a). Same algebra on O(1) numbers: ALGEBRA_TOL relative.
    for kk in REDUCED_FREQUENCIES {
        for a in [-0.4, 0.0, 0.25, 0.5] {
            let (f, g) = theodorsen(Exact, kk / 2.0).unwrap();
            let k2 = kk * kk;
            let star_h = [
                -2.0 * PI * f / kk,
                -PI / (2.0 * kk) * (1.0 + 4.0 * g / kk + (1.0 - 2.0 * a) * f),
                -PI / k2 * (2.0 * f - (0.5 - a) * g * kk + a * k2 / 4.0),
                PI / 2.0 * (1.0 + 4.0 * g / kk),
            ];
            let star_a = [
                PI * f * (0.5 + a) / kk,
                -PI / (2.0 * k2)
                    * (kk * (0.5 - a) / 2.0 - 2.0 * g * (0.5 + a) + kk * f * (a * a - 0.25)),
                PI / (2.0 * k2)
                    * (k2 * (a * a + 0.125) / 4.0 + 2.0 * f * (0.5 + a) + kk * g * (a * a - 0.25)),
                -PI / (2.0 * k2) * (a * k2 / 2.0 + 2.0 * kk * g * (0.5 + a)),
            ];
            let flip = [1.0, -1.0, -1.0, 1.0]; // H1..H4 heave-down -> this tool
            let flip_a = [-1.0, 1.0, 1.0, -1.0]; // A1..A4
            let d = shift_pitch_axis(&flat_plate(Exact, kk).unwrap(), a);
            for i in 0..4 {
                let (wh, wa) = (flip[i] * star_h[i], flip_a[i] * star_a[i]);
                assert!(
                    (d.h[i] - wh).abs() <= ALGEBRA_TOL * wh.abs().max(1.0),
                    "K {kk} a {a} H{}",
                    i + 1
                );
                assert!(
                    (d.a[i] - wa).abs() <= ALGEBRA_TOL * wa.abs().max(1.0),
                    "K {kk} a {a} A{}",
                    i + 1
                );
            }
        }
    }
}
