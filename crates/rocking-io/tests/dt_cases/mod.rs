//! The cases of the time-step study: every preset and a block, every kind, and every
//! motion the README shows, played as the binary plays them. Shared by the example
//! `dt_study` (the sweep) and the test `dt_study` (the check at the automatic dt).
#![allow(dead_code)]

use rocking::analysis::convergence::{largest_change, peak_changes};
use rocking::analysis::timestep::{at_dt, ExcitationScales};
use rocking::analysis::{simulate, Initial, NoHistory, Outcome, Peaks, Summary};
use rocking::dynamics::System;
use rocking::excitation::synthetic::Synthetic;
use rocking::excitation::{GroundMotion, Harmonic, Pulse, PulseShape, Quiet, Record};
use rocking::model::{Kind, Structure};
use rocking_io::records::{read_record, ReadOptions};
use std::fs::File;
use std::io::BufReader;

/// Free vibration after a motion [s], as the binary's default.
pub const TAIL: f64 = 5.0;
/// The target on the change of a peak when dt halves [-].
pub const TARGET: f64 = 0.005;
/// Halvings swept below the base step.
pub const HALVINGS: i32 = 9;

/// A motion as the binary plays it: the ground, the start, the duration, the time scales.
pub struct Motion {
    pub name: String,
    pub ground: Box<dyn GroundMotion>,
    pub initial: Initial,
    pub duration: f64,
    pub scales: ExcitationScales,
}

pub fn structures() -> Vec<(&'static str, Structure)> {
    let mut v: Vec<(&'static str, Structure)> = ["paper-model", "paper-model-wide", "paper-prototype"]
        .into_iter()
        .map(|n| (n, rocking_io::presets::preset(n).expect("a preset").structure))
        .collect();
    v.push(("block", Structure::Block(rocking::samples::block())));
    v
}

fn sampled(name: String, rec: Record, pga: f64) -> Motion {
    let rec = rec.scaled_to_pga(pga).expect("a PGA");
    let interval = rec.dt();
    let duration = rec.end_time() + TAIL;
    Motion {
        name,
        ground: Box::new(rec),
        initial: Initial::AtRest,
        duration,
        scales: ExcitationScales::sampled(interval),
    }
}

/// The README's motions for `kind` (g = 9.81 m/s²): the `simulate` examples (harmonic,
/// the fixed-base pier at 5.53 Hz, the Ricker pulse, free rocking from 0.32 θcr, the
/// synthetic motion of seed 42) and the `compare` levels 0.2, 0.34 and 0.5 g of the
/// synthetic motion of seed 1 (played 8× faster and in real time) and of El Centro played
/// 8× faster.
pub fn motions(kind: Kind, theta_cr: f64, el_centro: Option<&Record>) -> Vec<Motion> {
    let g = 9.81;
    let mut v = Vec::new();
    let harmonic = |a: f64, f: f64, d: f64| Motion {
        name: format!("harmonic {a},{f},{d}"),
        ground: Box::new(Harmonic::new(a * g, f, d, 0.0).unwrap()),
        initial: Initial::AtRest,
        duration: d + TAIL,
        scales: ExcitationScales::periodic(1.0 / f),
    };
    v.push(harmonic(0.2, 3.0, 10.0));
    if kind == Kind::Fixed {
        v.push(harmonic(0.2, 5.53, 10.0));
    }
    let ricker = Pulse::new(PulseShape::Ricker, 0.4 * g, 0.5).unwrap();
    v.push(Motion {
        name: "pulse ricker,0.4,0.5".into(),
        ground: Box::new(ricker),
        initial: Initial::AtRest,
        duration: ricker.end_time() + TAIL,
        scales: ExcitationScales::periodic(0.5),
    });
    if kind != Kind::Fixed {
        v.push(Motion {
            name: "free 0.32".into(),
            ground: Box::new(Quiet),
            initial: Initial::Free {
                theta0: 0.32 * theta_cr,
            },
            duration: 60.0,
            scales: ExcitationScales::none(),
        });
    }
    let seed42 = Synthetic::new(42, 0.3 * g, 20.0).unwrap().generate().unwrap();
    v.push(sampled("synthetic 42,0.3,20".into(), seed42, 0.3 * g));
    let synthetic = Synthetic::new(1, 0.3 * g, 20.0).unwrap().generate().unwrap();
    for pga in [0.2, 0.34, 0.5] {
        v.push(sampled(format!("synthetic 1 @{pga} g"), synthetic.clone(), pga * g));
        let fast = synthetic.clone().time_scaled(0.125).unwrap();
        v.push(sampled(format!("synthetic 1 x0.125 @{pga} g"), fast, pga * g));
        if let Some(ec) = el_centro {
            let fast = ec.clone().time_scaled(0.125).unwrap();
            v.push(sampled(format!("El Centro x0.125 @{pga} g"), fast, pga * g));
        }
    }
    v
}

pub fn el_centro() -> Option<Record> {
    let dir = std::env::var_os("ROCKING_RECORDS_DIR")?;
    let path = std::path::Path::new(&dir).join("elCentro.AT2");
    let f = File::open(&path).ok()?;
    let gr = read_record(BufReader::new(f), "elCentro.AT2", &ReadOptions::default()).ok()?;
    gr.to_record().ok()
}

pub fn peaks(sys: &System, m: &Motion, dt: f64) -> Option<Peaks> {
    run(sys, m, dt).map(|s| s.peaks)
}

/// The summary of the run at `dt`.
fn run(sys: &System, m: &Motion, dt: f64) -> Option<Summary> {
    let s = at_dt(sys, dt).ok()?;
    simulate(&s, &*m.ground, m.initial, m.duration, &mut NoHistory).ok()
}

/// (largest change, its peak's key) between dt and dt/2, leaving out the peak `skip`. A
/// structure that overturns at both steps is compared by its overturning time: under the
/// default criterion "fall" its peaks include the fall to π/2 (the deck acceleration near
/// π/2 is no result an engineer reads), and the time is what the run answers.
pub fn change_without(sys: &System, m: &Motion, dt: f64, skip: Option<&str>) -> (f64, &'static str) {
    match (run(sys, m, dt), run(sys, m, dt / 2.0)) {
        (Some(a), Some(b)) => match (a.outcome, b.outcome) {
            (Outcome::Overturned { t: ta }, Outcome::Overturned { t: tb }) => {
                (((ta - tb) / tb).abs(), "overturn_time_s")
            }
            (Outcome::Overturned { .. }, _) | (_, Outcome::Overturned { .. }) => (f64::INFINITY, "outcome"),
            _ => {
                let c: Vec<_> = peak_changes(&a.peaks, &b.peaks)
                    .into_iter()
                    .filter(|c| Some(c.key) != skip)
                    .collect();
                let worst = c.iter().max_by(|x, y| x.relative.total_cmp(&y.relative));
                (largest_change(&c), worst.map_or("-", |w| w.key))
            }
        },
        _ => (f64::INFINITY, "failed"),
    }
}

/// (largest change, its peak's key) between dt and dt/2.
pub fn change(sys: &System, m: &Motion, dt: f64) -> (f64, &'static str) {
    change_without(sys, m, dt, None)
}
