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
        .filter(|s| ((s.t / DT_SIM).round() as usize) % every == 0)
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

#[test]
fn explore() {
    for law in [Law::Linear, Law::Nonlinear] {
        for dt_s in [0.01, 0.001] {
            let (t, th, thd, gamma) = free_rocking(dt_s, law);
            let amp = thd.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let ampt = th.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            for level in [0.0, 0.002, 0.01] {
                let nd: Vec<f64> = thd
                    .iter()
                    .zip(noise(thd.len(), level * amp, 3))
                    .map(|(a, b)| a + b)
                    .collect();
                let nt: Vec<f64> = th
                    .iter()
                    .zip(noise(th.len(), level * ampt, 4))
                    .map(|(a, b)| a + b)
                    .collect();
                let e = identify_restitution(&t, &nd, Signal::ThetaDot, "x").unwrap();
                let f = identify_restitution(&t, &nt, Signal::Theta, "x").unwrap();
                println!("{law:?} dt {dt_s} noise {level}: thdot n {} mean {:.6} err {:.2e} std {:.2e} | theta n {} mean {:.6} err {:.2e} std {:.2e}", e.impacts.len(), e.mean_ratio, e.mean_ratio - gamma, e.std_ratio, f.impacts.len(), f.mean_ratio, f.mean_ratio - gamma, f.std_ratio);
            }
        }
    }
}

#[test]
fn detail() {
    let (t, _th, thd, gamma) = free_rocking(0.001, Law::Linear);
    let amp = thd.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let nd: Vec<f64> = thd
        .iter()
        .zip(noise(thd.len(), 0.002 * amp, 3))
        .map(|(a, b)| a + b)
        .collect();
    let e = identify_restitution(&t, &nd, Signal::ThetaDot, "x").unwrap();
    for i in &e.impacts {
        println!(
            "t {:.5} before {:.5} ratio err {:.2e} hp {:?}",
            i.t,
            i.theta_dot_before,
            i.ratio - gamma,
            i.half_period_after
        );
    }
}
