//! ARX identification against the model's own modal constants: the fixed-base pier's
//! response computed by the simulator, sampled as a shake-table acquisition would.

use rand_chacha::rand_core::{RngCore, SeedableRng};
use rand_chacha::ChaCha20Rng;
use rocking::excitation::synthetic::Synthetic;
use rocking::identify::prefilter::{decimate, low_pass};
use rocking::identify::{fit_arx, select_order, ArxOrder};
use rocking::prelude::*;
use rocking::samples::paper_model;
use std::f64::consts::PI;
// The relative error |a − b|/|b|: the one helper of the test suites.
use rocking::analysis::convergence::relative_change as rel;

/// The paper's identified damping ratio (1.96 %).
const ZETA: f64 = 0.0196;
/// Simulation step [s]: divides both sampling intervals.
const DT_SIM: f64 = 2.5e-4;

/// Table and deck accelerations [m/s²] sampled every `dt_s` [s]: a Clough-Penzien motion
/// (seed 7, 0.3 g, 20 s, generated at 0.005 s), played as a record linear between the
/// sampling instants, so that the sampled response obeys an ARX(2,3) relation exactly.
fn table_and_deck(dt_s: f64) -> (Vec<f64>, Vec<f64>) {
    let base = Synthetic::new(7, 0.3 * 9.81, 20.0).unwrap().generate().unwrap();
    let values: Vec<f64> = base.samples().collect();
    // Keep the motion linear between sampling instants: at 100 Hz every other sample,
    // at 1 kHz the 200 Hz series itself (its knots are sampling instants).
    let rec = if dt_s > base.dt() {
        let step = (dt_s / base.dt()).round() as usize;
        Record::new(dt_s, values.iter().step_by(step).copied().collect()).unwrap()
    } else {
        base
    };
    let frame = paper_model();
    let analysis = Analysis {
        kind: Kind::Fixed,
        dt: DT_SIM,
        damping: Damping {
            sticking_horizontal: ZETA,
            ..Damping::default()
        },
        ..Analysis::default()
    };
    let sys = System::new(&Structure::AFrame(frame), &analysis).unwrap();
    let mut h = History::default();
    let duration = (rec.npts() - 1) as f64 * rec.dt();
    simulate(&sys, &rec, Initial::AtRest, duration, &mut h).unwrap();
    let every = (dt_s / DT_SIM).round() as usize;
    let deck: Vec<f64> = h.samples.iter().step_by(every).map(|s| s.deck_accel).collect();
    let table: Vec<f64> = (0..deck.len()).map(|k| rec.accel(k as f64 * dt_s)).collect();
    (table, deck)
}

/// Gaussian white noise of standard deviation `sigma` (Box-Muller over ChaCha20).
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

fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

fn with_noise(x: &[f64], fraction: f64, seed: u64) -> Vec<f64> {
    let n = noise(x.len(), fraction * rms(x), seed);
    x.iter().zip(n).map(|(a, b)| a + b).collect()
}

/// The fixed-base pier's own horizontal frequency f1 = ω1/2π (Eq. 2) [Hz].
fn f1() -> f64 {
    paper_model().omega1().unwrap() / (2.0 * PI)
}

/// Noise-free, the sampled response of a linear structure to an input linear between
/// samples obeys ARX(2,3) exactly, and its poles are e^(λ dt): the identified f1 and ζ are
/// the model's own to the simulator's accuracy (required: 1e-4 and 1e-3 relative).
#[test]
fn noise_free_fixed_base_pier_identifies_its_own_frequency_and_damping() {
    for dt_s in [0.01, 0.001] {
        let (u, y) = table_and_deck(dt_s);
        let fit = fit_arx(&u, &y, dt_s, ArxOrder { na: 2, nb: 3, nk: 0 }).unwrap();
        let m = fit.physical_modes().next().expect("one physical mode");
        println!(
            "dt {dt_s}: f {} Hz (rel {:.1e}), ζ {} (rel {:.1e}), cond {:.1}",
            m.frequency_hz,
            rel(m.frequency_hz, f1()),
            m.damping_ratio,
            rel(m.damping_ratio, ZETA),
            fit.condition_number
        );
        assert!(rel(m.frequency_hz, f1()) < 1e-4);
        assert!(rel(m.damping_ratio, ZETA) < 1e-3);
        assert!(fit.variance_explained > 1.0 - 1e-12);
    }
}

/// 5 % white noise (of each signal's RMS) on both signals: within 1 % and 15 % (the accuracy required).
/// At 100 Hz the order is chosen by MDL; at 1 kHz both signals are first low-passed at
/// 25 Hz and decimated to 100 Hz (the same filter on both keeps their relation).
#[test]
fn five_percent_noise_on_both_signals() {
    for dt_s in [0.01, 0.001] {
        let (u, y) = table_and_deck(dt_s);
        let (mut un, mut yn) = (with_noise(&u, 0.05, 1), with_noise(&y, 0.05, 2));
        let mut dt = dt_s;
        if dt_s < 0.01 {
            let n = (0.01 / dt_s).round() as usize;
            un = decimate(&low_pass(&un, dt_s, 25.0).unwrap(), n);
            yn = decimate(&low_pass(&yn, dt_s, 25.0).unwrap(), n);
            dt = 0.01;
        }
        let sel = select_order(&un, &yn, dt, 0, 20).unwrap();
        let m = *sel.fit().physical_modes().next().unwrap();
        println!(
            "dt {dt_s}: na {} f {} Hz (rel {:.1e}), ζ {} (rel {:.1e})",
            sel.fit().order.na,
            m.frequency_hz,
            rel(m.frequency_hz, f1()),
            m.damping_ratio,
            rel(m.damping_ratio, ZETA)
        );
        assert!(rel(m.frequency_hz, f1()) < 0.01);
        assert!(rel(m.damping_ratio, ZETA) < 0.15);
    }
}

/// Two modes (5 Hz, 2 %; 17 Hz, 4 %) given by their exact discrete poles e^(λ dt): an
/// ARX(4,4) fit returns both.
#[test]
fn a_two_mode_system_gives_both_modes() {
    let dt = 0.01;
    // (frequency, damping, weight): resonances of comparable height (a mode whose peak is
    // below 5 % of the strongest is marked weak).
    let modes = [(5.0, 0.02, 1.0), (17.0, 0.04, 4.0)];
    let u = noise(20_000, 1.0, 9);
    let mut y = vec![0.0; u.len()];
    for (f, zeta, weight) in modes {
        let w = 2.0 * PI * f;
        let (re, im) = (-zeta * w * dt, w * (1.0 - zeta * zeta).sqrt() * dt);
        let (a1, a2) = (-2.0 * re.exp() * im.cos(), (2.0 * re).exp());
        let mut out = [0.0f64; 2];
        for k in 0..u.len() {
            let prev = if k > 0 { u[k - 1] } else { 0.0 };
            let v = u[k] + 0.3 * prev - a1 * out[0] - a2 * out[1];
            out = [v, out[0]];
            y[k] += weight * v;
        }
    }
    let fit = fit_arx(&u, &y, dt, ArxOrder { na: 4, nb: 4, nk: 0 }).unwrap();
    let mut found: Vec<(f64, f64)> = fit
        .physical_modes()
        .map(|m| (m.frequency_hz, m.damping_ratio))
        .collect();
    found.sort_by(|a, b| a.0.total_cmp(&b.0));
    assert_eq!(found.len(), 2, "{found:?}");
    for ((f, z), (ef, ez, _)) in found.iter().zip(modes) {
        assert!(rel(*f, ef) < 1e-9 && rel(*z, ez) < 1e-9, "{f} {z}");
    }
}
