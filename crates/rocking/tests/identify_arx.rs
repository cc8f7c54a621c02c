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

#[test]
fn explore() {
    let f1 = paper_model().omega1().unwrap() / (2.0 * PI);
    for dt_s in [0.01, 0.001] {
        let (u, y) = table_and_deck(dt_s);
        let fit = fit_arx(&u, &y, dt_s, ArxOrder { na: 2, nb: 3, nk: 0 }).unwrap();
        let m = fit.modes[0];
        println!(
            "dt {dt_s}: clean f {} ({:e}) zeta {} ({:e}) cond {:e}",
            m.frequency_hz,
            m.frequency_hz / f1 - 1.0,
            m.damping_ratio,
            m.damping_ratio / ZETA - 1.0,
            fit.condition_number
        );
        let un = with_noise(&u, 0.05, 1);
        let yn = with_noise(&y, 0.05, 2);
        let (un, yn, dtf) = if dt_s < 0.005 {
            let d = (0.01 / dt_s) as usize;
            (
                decimate(&low_pass(&un, dt_s, 25.0).unwrap(), d),
                decimate(&low_pass(&yn, dt_s, 25.0).unwrap(), d),
                0.01,
            )
        } else {
            (un, yn, dt_s)
        };
        let sel = select_order(&un, &yn, dtf, 0, 30).unwrap();
        for c in &sel.candidates {
            let Some(f) = &c.fit else { continue };
            let phys: Vec<String> = f
                .physical_modes()
                .take(3)
                .map(|m| format!("{:.4}/{:.4}/{:.2}", m.frequency_hz, m.damping_ratio, m.peak_gain))
                .collect();
            println!(
                "  na {} mdl {:.1} aic {:.1} {:?}",
                c.order.na,
                c.mdl.unwrap(),
                c.aic.unwrap(),
                phys
            );
        }
        println!(
            "  chosen {} aic {}",
            sel.candidates[sel.chosen].order.na, sel.candidates[sel.aic_choice].order.na
        );
    }
}
