//! Restitution from free-rocking records against the γ the simulator used.

use rand_chacha::rand_core::{RngCore, SeedableRng};
use rand_chacha::ChaCha20Rng;
use rocking::identify::{identify_restitution, Signal};
use rocking::prelude::*;
use rocking::samples::paper_model_wide;
use std::f64::consts::PI;

const DT_SIM: f64 = 2.5e-4;

/// Free rocking of the rigid b = 0.32 m frame from 0.32 θcr (the paper's free-rocking
/// test), sampled every `dt_s`: (t, θ, θ̇), and the γ used.
fn free_rocking(dt_s: f64, law: Law) -> (Vec<f64>, Vec<f64>, Vec<f64>, f64) {
    let frame = paper_model_wide();
    let theta0 = 0.32 * frame.theta_cr();
    let s = Structure::AFrame(frame);
    let gamma = s.restitution_momentum();
    let analysis = Analysis {
        kind: Kind::Rigid,
        law,
        dt: DT_SIM,
        ..Analysis::default()
    };
    let sys = System::new(&s, &analysis).unwrap();
    let mut h = History::default();
    simulate(&sys, &Quiet, Initial::Free { theta0 }, 60.0, &mut h).unwrap();
    let every = (dt_s / DT_SIM).round() as usize;
    let grid: Vec<&Sample> = h
        .samples
        .iter()
        .filter(|s| ((s.t / DT_SIM) - (s.t / DT_SIM).round()).abs() < 1e-6)
        .filter(|s| ((s.t / DT_SIM).round() as usize).is_multiple_of(every))
        .collect();
    let mut t = Vec::new();
    let mut th = Vec::new();
    let mut thd = Vec::new();
    for s in grid {
        if t.last().is_some_and(|l: &f64| (s.t - l).abs() < 1e-9) {
            continue;
        }
        t.push(s.t);
        th.push(s.theta);
        thd.push(s.theta_dot);
    }
    (t, th, thd, gamma)
}

fn noise(n: usize, sigma: f64, seed: u64) -> Vec<f64> {
    let mut rng = ChaCha20Rng::seed_from_u64(seed);
    let mut uniform = || (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
    (0..n)
        .map(|_| {
            let (u1, u2) = (1.0 - uniform(), uniform());
            sigma * (-2.0 * u1.ln()).sqrt() * (2.0 * PI * u2).cos()
        })
        .collect()
}

fn with_noise(x: &[f64], fraction: f64, seed: u64) -> Vec<f64> {
    let amp = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    x.iter()
        .zip(noise(x.len(), fraction * amp, seed))
        .map(|(a, b)| a + b)
        .collect()
}

/// Noise-free θ̇ sampled at 100 Hz and 1 kHz: the mean ratio is the γ the simulator used
/// (γ = 1 − 2Mb²/I_o), within 1e-3 at 100 Hz and 1e-4 at 1 kHz (the accuracy required), for the paper's
/// Eq. 5 and for the exact rotation.
#[test]
fn noise_free_theta_dot_gives_the_gamma_used() {
    for law in [Law::Linear, Law::Nonlinear] {
        for (dt_s, tol) in [(0.01, 1e-3), (0.001, 1e-4)] {
            let (t, _, thd, gamma) = free_rocking(dt_s, law);
            let e = identify_restitution(&t, &thd, Signal::ThetaDot, "x").unwrap();
            println!(
                "{law:?} {dt_s}: {} impacts, mean {} (err {:.1e})",
                e.impacts.len(),
                e.mean_ratio,
                e.mean_ratio - gamma
            );
            assert!((e.mean_ratio - gamma).abs() < tol);
            assert!(e.impacts.len() >= 20);
        }
    }
}

/// Noise-free θ at 1 kHz and at 100 Hz: each impact from the two arcs about its zero of θ,
/// fitted whole, gives γ to round-off for Eq. 5 (θ is exactly parabolic) and to 1e-4 for
/// the exact rotation (the arcs' truncation; measured below 3e-5 at 100 Hz, README). A
/// quarter of each side fitted locally gave 0.9276 at 100 Hz (ratios up to 1.075).
#[test]
fn noise_free_theta_gives_the_gamma_used() {
    for (law, tol) in [(Law::Linear, 1e-10), (Law::Nonlinear, 1e-4)] {
        for dt_s in [0.001, 0.01] {
            let (t, th, _, gamma) = free_rocking(dt_s, law);
            let e = identify_restitution(&t, &th, Signal::Theta, "x").unwrap();
            println!(
                "{law:?} {dt_s}: {} impacts, err {:.1e}",
                e.impacts.len(),
                e.mean_ratio - gamma
            );
            assert!((e.mean_ratio - gamma).abs() < tol, "{law:?} {dt_s} {}", e.mean_ratio);
            assert!(e.impacts.len() >= 20 && e.impacts.iter().all(|i| i.ratio < 1.0));
        }
    }
}

/// White noise of 0.05 % of the peak |θ̇| (three noise streams): within 1e-3 (the accuracy required) at
/// 1 kHz and at 100 Hz (measured up to 3.3e-4 and 7.3e-4; README). At 0.2 % noise the
/// 100 Hz mean misses 1e-3 (README), so that level is only in the table below.
#[test]
fn noisy_theta_dot() {
    for law in [Law::Linear, Law::Nonlinear] {
        for dt_s in [0.001, 0.01] {
            let tol = 1e-3;
            let (t, _, thd, gamma) = free_rocking(dt_s, law);
            for seed in [3, 5, 7] {
                let e = identify_restitution(&t, &with_noise(&thd, 0.0005, seed), Signal::ThetaDot, "x").unwrap();
                println!(
                    "{law:?} {dt_s} {seed}: mean {} (err {:.1e})",
                    e.mean_ratio,
                    e.mean_ratio - gamma
                );
                assert!((e.mean_ratio - gamma).abs() < tol);
            }
        }
    }
}

/// A record without impacts (a constant slope, θ̇ of one sign) is an error.
#[test]
fn a_record_without_impacts_is_an_error() {
    let t: Vec<f64> = (0..500).map(|k| k as f64 * 0.01).collect();
    let x: Vec<f64> = t.iter().map(|t| 0.1 + 0.01 * t).collect();
    assert!(identify_restitution(&t, &x, Signal::ThetaDot, "flat.csv").is_err());
    let c = vec![1.0; 500];
    assert!(identify_restitution(&t, &c, Signal::ThetaDot, "c.csv").is_err());
}

/// The figures of the README (`-- --ignored --nocapture`): every case and noise level.
#[test]
#[ignore]
fn table_of_errors() {
    for law in [Law::Linear, Law::Nonlinear] {
        for dt_s in [0.01, 0.001] {
            let (t, th, thd, gamma) = free_rocking(dt_s, law);
            for level in [0.0, 0.0005, 0.002] {
                for seed in [3, 5, 7] {
                    let e = identify_restitution(&t, &with_noise(&thd, level, seed), Signal::ThetaDot, "x").unwrap();
                    println!(
                        "{law:?} {dt_s} {level} {seed}: n {} skipped {} err {:.2e} std {:.1e}",
                        e.impacts.len(),
                        e.skipped,
                        e.mean_ratio - gamma,
                        e.std_ratio
                    );
                }
            }
            let e = identify_restitution(&t, &th, Signal::Theta, "x").unwrap();
            println!(
                "{law:?} {dt_s} θ: n {} err {:.2e}",
                e.impacts.len(),
                e.mean_ratio - gamma
            );
        }
    }
}
