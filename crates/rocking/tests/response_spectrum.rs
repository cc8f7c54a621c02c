//! The elastic response spectrum of a record against closed forms that are exact for a
//! piecewise-linear ground acceleration, and against a separate fine integration.

use rocking::excitation::response_spectrum::{response_spectrum, ResponseSpectrum};
use rocking::excitation::Record;
use std::f64::consts::PI;

fn spectrum(dt: f64, values: Vec<f64>, periods: &[f64], zeta: f64) -> ResponseSpectrum {
    response_spectrum(&Record::new(dt, values).unwrap(), periods, zeta).unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// A constant ground acceleration a₀ from t = 0 (every sample a₀), undamped, from rest:
/// u(t) = −(a₀/ω²)(1 − cos ωt) (Chopra, Dynamics of Structures, §4.3, the step force), so
/// Sd = 2|a₀|/ω² once the record lasts T/2. The recurrence is exact for this input, so
/// the only error is rounding over some hundred steps: 1e-12 of the value.
#[test]
fn an_undamped_step_peaks_at_twice_the_static_displacement() {
    let a0 = -1.3;
    let t = 0.8;
    let omega = 2.0 * PI / t;
    // dt = 0.01 divides T/2 = 0.4 s: the peak falls on a sample; 0.013 does not, and the
    // peak between samples is found.
    for dt in [0.01, 0.013] {
        let n = (1.0 / dt) as usize + 1;
        let s = spectrum(dt, vec![a0; n], &[t], 0.0);
        let sd = 2.0 * a0.abs() / (omega * omega);
        assert!(rel(s.sd[0], sd) < 1e-12, "dt {dt}: Sd {} against {sd}", s.sd[0]);
        assert!(rel(s.psa[0], 2.0 * a0.abs()) < 1e-12, "dt {dt}: PSA {}", s.psa[0]);
        assert!(rel(s.psv[0], omega * sd) < 1e-12);
    }
}

/// The damped step: the first peak, at t = π/ω_D, is (a₀/ω²)(1 + e^(−ζπ/√(1−ζ²)))
/// (Chopra §4.3, the overshoot of a damped step response), and the later ones are lower.
/// Exact input, rounding only: 1e-12.
#[test]
fn a_damped_step_overshoots_by_the_logarithmic_decrement() {
    let a0 = 0.7;
    for (t, zeta, dt) in [
        (0.5, 0.05, 0.005),
        (2.0, 0.2, 0.01),
        (0.05, 0.02, 0.01),
        (1.0, 0.9, 0.02),
    ] {
        let omega = 2.0 * PI / t;
        let n = (3.0 * t / dt) as usize + 3;
        let s = spectrum(dt, vec![a0; n], &[t], zeta);
        let overshoot = (-zeta * PI / (1.0 - zeta * zeta).sqrt()).exp();
        let sd = a0 / (omega * omega) * (1.0 + overshoot);
        assert!(rel(s.sd[0], sd) < 1e-12, "T {t}, ζ {zeta}: Sd {} against {sd}", s.sd[0]);
    }
}

/// A ramp ẍg = k·t, undamped, from rest: u = −(k/ω²)(t − sin(ωt)/ω) (Chopra §4.4, the
/// ramp force), which grows for ever, so Sd is its value at the record's end. Exact input:
/// 1e-12, and 1e-9 at T = 200 s, where the closed form evaluated here loses digits
/// (t − sin(ωt)/ω ≈ t³ω²/6 with ωt ≈ 0.07: a cancellation of 1e-13 of the value).
#[test]
fn an_undamped_ramp_follows_its_closed_form() {
    let k = 0.9;
    let dt = 0.01;
    let n = 236;
    let end = (n - 1) as f64 * dt;
    let values: Vec<f64> = (0..n).map(|i| k * i as f64 * dt).collect();
    for (t, tol) in [(1.0, 1e-12), (0.3, 1e-12), (0.02, 1e-12), (200.0, 1e-9)] {
        let s = spectrum(dt, values.clone(), &[t], 0.0);
        let omega = 2.0 * PI / t;
        let sd = k / (omega * omega) * (end - (omega * end).sin() / omega);
        assert!(rel(s.sd[0], sd) < tol, "T {t}: Sd {} against {sd}", s.sd[0]);
    }
}

/// A short random record, deterministic (a linear congruential generator).
fn random_record(n: usize, seed: u64) -> Vec<f64> {
    let mut x = seed;
    (0..n)
        .map(|_| {
            x = x
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            ((x >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 6.0
        })
        .collect()
}

/// Peak |u| of ü + 2ζωu̇ + ω²u = −ẍg by classical RK4 at dt/`sub`, the ground interpolated
/// linearly between the samples (each RK4 step inside one sample interval), from rest.
fn rk4_peak(values: &[f64], dt: f64, omega: f64, zeta: f64, sub: usize) -> f64 {
    let h = dt / sub as f64;
    let f = |u: f64, v: f64, a: f64| (v, -a - 2.0 * zeta * omega * v - omega * omega * u);
    let (mut u, mut v, mut peak) = (0.0_f64, 0.0_f64, 0.0_f64);
    for w in values.windows(2) {
        let ground = |s: f64| w[0] + (w[1] - w[0]) * s;
        for j in 0..sub {
            let (s0, s1) = (j as f64 / sub as f64, (j + 1) as f64 / sub as f64);
            let (am, a1) = (ground(0.5 * (s0 + s1)), ground(s1));
            let k1 = f(u, v, ground(s0));
            let k2 = f(u + 0.5 * h * k1.0, v + 0.5 * h * k1.1, am);
            let k3 = f(u + 0.5 * h * k2.0, v + 0.5 * h * k2.1, am);
            let k4 = f(u + h * k3.0, v + h * k3.1, a1);
            u += h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
            v += h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
            peak = peak.max(u.abs());
        }
    }
    peak
}

/// Against RK4 at dt/1000: its truncation error is of order (ωh)⁴ ≈ 1e-11 at T = 0.05 s,
/// and its peak, read at its own steps, is low by at most (ωh)²/8 ≈ 2e-7 of the value;
/// 1e-6 leaves room for both.
#[test]
fn the_recurrence_agrees_with_a_fine_runge_kutta_integration() {
    let dt = 0.01;
    let values = random_record(150, 7);
    let periods = [0.05, 0.13, 0.7, 3.0];
    for zeta in [0.0, 0.05, 0.3] {
        let s = spectrum(dt, values.clone(), &periods, zeta);
        for (i, &t) in periods.iter().enumerate() {
            let omega = 2.0 * PI / t;
            let want = rk4_peak(&values, dt, omega, zeta, 1000);
            assert!(
                rel(s.sd[i], want) < 1e-6,
                "T {t}, ζ {zeta}: Sd {} against RK4 {want}",
                s.sd[i]
            );
        }
    }
}

/// A stiff oscillator follows the ground: for a smooth record that starts at zero,
/// PSA → PGA as T → 0. At T = 1 ms under a 1.5 Hz sine the quasi-static response
/// −ẍg + 2ζẍg'/ω differs from the ground by 2ζ·(2π·1.5)/ω ≈ 1.5e-4 of the PGA; 1 % is the
/// engineering statement of the limit. T = 0 is the PGA by definition.
#[test]
fn short_periods_tend_to_the_pga() {
    let dt = 0.01;
    let values: Vec<f64> = (0..401).map(|i| 2.0 * (2.0 * PI * 1.5 * i as f64 * dt).sin()).collect();
    let rec = Record::new(dt, values).unwrap();
    let pga = rec.pga();
    for zeta in [0.0, 0.05] {
        let s = response_spectrum(&rec, &[0.0, 0.001], zeta).unwrap();
        assert_eq!(s.psa[0], pga);
        assert_eq!(s.sd[0], 0.0);
        assert!(
            rel(s.psa[1], pga) < 0.01,
            "ζ {zeta}: PSA(1 ms) {} against PGA {pga}",
            s.psa[1]
        );
    }
}

/// Linearity: the spectrum of a record scaled by f is f times its spectrum (to rounding,
/// 1e-13), and PSV, PSA are ω·Sd and ω²·Sd.
#[test]
fn the_spectrum_scales_with_the_record() {
    let values = random_record(300, 3);
    let periods = [0.02, 0.3, 1.0, 8.0];
    let r = Record::new(0.02, values).unwrap();
    let a = response_spectrum(&r, &periods, 0.05).unwrap();
    let b = response_spectrum(&r.clone().scaled(-2.5).unwrap(), &periods, 0.05).unwrap();
    for (i, &t) in periods.iter().enumerate() {
        let omega = 2.0 * PI / t;
        assert!(rel(b.sd[i], 2.5 * a.sd[i]) < 1e-13);
        assert!(rel(a.psv[i], omega * a.sd[i]) < 1e-15);
        assert!(rel(a.psa[i], omega * omega * a.sd[i]) < 1e-15);
    }
}

#[test]
fn bad_damping_and_periods_are_refused() {
    let r = Record::new(0.01, vec![0.0, 1.0, 0.0]).unwrap();
    for zeta in [1.0, -0.01, f64::NAN, 2.0] {
        let e = response_spectrum(&r, &[1.0], zeta).unwrap_err().to_string();
        assert!(e.contains("damping") && e.contains("[0, 1)"), "{e}");
    }
    for t in [-1.0, f64::INFINITY, f64::NAN] {
        let e = response_spectrum(&r, &[0.5, t], 0.05).unwrap_err().to_string();
        assert!(e.contains("period"), "{e}");
    }
}
