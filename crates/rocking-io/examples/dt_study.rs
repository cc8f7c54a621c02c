//! The time-step study behind `rocking::analysis::timestep`: for every preset and a block,
//! every kind, and every motion the README shows, the peaks at dt = base/2^k (k = 0..9),
//! the largest dt from which on every halving changes every peak by less than 0.5 %, and
//! the change when the automatic dt is halved.
//!
//! ```sh
//! ROCKING_RECORDS_DIR=/path/to/ground-motions cargo run --release -p rocking-io --example dt_study
//! ```
//!
//! Without `ROCKING_RECORDS_DIR` the El Centro rows are left out. With arguments
//! `STRUCTURE KIND MOTION` (a part of the motion's name), it prints that case's peaks at
//! every dt of the sweep instead.

use rocking::analysis::convergence::{largest_change, peak_changes};
use rocking::analysis::timestep::{at_dt, auto_dt, fastest_mode, ExcitationScales};
use rocking::analysis::{simulate, Initial, NoHistory, Peaks};
use rocking::dynamics::System;
use rocking::excitation::synthetic::Synthetic;
use rocking::excitation::{GroundMotion, Harmonic, Pulse, PulseShape, Quiet, Record};
use rocking::model::{Analysis, Kind, Structure};
use rocking_io::records::{read_record, ReadOptions};
use std::fs::File;
use std::io::BufReader;

/// Free vibration after a motion [s], as the binary's default.
const TAIL: f64 = 5.0;
/// The target on the change of a peak when dt halves [-].
const TARGET: f64 = 0.005;
/// Halvings swept below the base step.
const HALVINGS: i32 = 9;

/// A motion as the binary plays it: the ground, the start, the duration, the time scales.
struct Motion {
    name: String,
    ground: Box<dyn GroundMotion>,
    initial: Initial,
    duration: f64,
    scales: ExcitationScales,
}

fn structures() -> Vec<(&'static str, Structure)> {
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

/// The README's motions for `kind` (g = 9.81 m/s²).
fn motions(kind: Kind, theta_cr: f64, el_centro: Option<&Record>) -> Vec<Motion> {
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
    let synthetic = Synthetic::new(1, 0.3 * g, 20.0).unwrap().generate().unwrap();
    for pga in [0.2, 0.3, 0.34, 0.5] {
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

fn el_centro() -> Option<Record> {
    let dir = std::env::var_os("ROCKING_RECORDS_DIR")?;
    let path = std::path::Path::new(&dir).join("elCentro.AT2");
    let f = File::open(&path).ok()?;
    let gr = read_record(BufReader::new(f), "elCentro.AT2", &ReadOptions::default()).ok()?;
    gr.to_record().ok()
}

fn peaks(sys: &System, m: &Motion, dt: f64) -> Option<Peaks> {
    let s = at_dt(sys, dt).ok()?;
    simulate(&s, &*m.ground, m.initial, m.duration, &mut NoHistory)
        .ok()
        .map(|s| s.peaks)
}

/// (largest change, its peak's key) between dt and dt/2.
fn change(sys: &System, m: &Motion, dt: f64) -> (f64, &'static str) {
    match (peaks(sys, m, dt), peaks(sys, m, dt / 2.0)) {
        (Some(a), Some(b)) => {
            let c = peak_changes(&a, &b);
            let worst = c.iter().max_by(|x, y| x.relative.total_cmp(&y.relative));
            (largest_change(&c), worst.map_or("-", |w| w.key))
        }
        _ => (f64::INFINITY, "failed"),
    }
}

/// The peaks of one case at every dt of the sweep.
fn detail(sys: &System, m: &Motion) {
    let base = m.scales.sample_interval.unwrap_or(0.01);
    for k in 0..=HALVINGS {
        let dt = base / 2f64.powi(k);
        let s = at_dt(sys, dt).and_then(|s| Ok(simulate(&s, &*m.ground, m.initial, m.duration, &mut NoHistory)));
        match s {
            Ok(Ok(s)) => {
                let p = s.peaks;
                println!(
                    "dt {dt:.4e}: {} impacts {:>5}; accel {:.6} g, disp {:.6e} m, θ/θcr {:.6}, θ̇ {:.6}, v {:?}, OM {:.6}, P {:?}, T {:?}",
                    s.outcome.name(), s.impacts, p.deck_accel_g, p.deck_disp_m, p.theta_over_theta_cr,
                    p.theta_dot_rad_s, p.v_over_v_cr, p.om_over_om_cr, p.p_over_p_cr, p.tension_over_p_cr
                );
            }
            _ => println!("dt {dt:.4e}: failed"),
        }
    }
}

fn main() {
    let ec = el_centro();
    let only: Vec<String> = std::env::args().skip(1).collect();
    if ec.is_none() {
        eprintln!("ROCKING_RECORDS_DIR not set or elCentro.AT2 not found: El Centro left out");
    }
    println!(
        "{:<17} {:<9} {:<28} {:>10} {:>9} {:>10} {:<20} {:>10} {:>8}",
        "structure", "kind", "motion", "auto dt", "ω·dt", "change", "worst peak", "dt(0.5%)", "ω·dt"
    );
    let mut worst_auto: f64 = 0.0;
    for (name, structure) in structures() {
        let kinds: &[Kind] = match structure {
            Structure::Block(_) => &[Kind::Rigid],
            _ => &[Kind::Flexible, Kind::Rigid, Kind::Fixed],
        };
        for &kind in kinds {
            let sys = System::new(
                &structure,
                &Analysis {
                    kind,
                    ..Analysis::default()
                },
            )
            .unwrap();
            let w = fastest_mode(&sys).omega;
            for m in motions(kind, sys.theta_cr(), ec.as_ref()) {
                if let [s, k, mo] = only.as_slice() {
                    if s == name && k == kind.name() && m.name.contains(mo.as_str()) {
                        println!("{name} {} {}", kind.name(), m.name);
                        detail(&sys, &m);
                    }
                    continue;
                }
                let auto = auto_dt(&sys, &m.scales);
                let (c, key) = change(&sys, &m, auto.dt);
                worst_auto = worst_auto.max(c);
                // The largest dt of the sweep from which on every halving is within the target.
                let base = m.scales.sample_interval.unwrap_or(0.01);
                let mut converged = None;
                for k in (0..HALVINGS).rev() {
                    let dt = base / 2f64.powi(k);
                    if change(&sys, &m, dt).0 >= TARGET {
                        break;
                    }
                    converged = Some(dt);
                }
                let (cd, cw) = match converged {
                    Some(d) => (format!("{d:.3e}"), format!("{:.3}", w * d)),
                    None => ("none".into(), "-".into()),
                };
                println!(
                    "{name:<17} {:<9} {:<28} {:>10.3e} {:>9.3} {:>9.3}% {key:<20} {cd:>10} {cw:>8}   ({})",
                    kind.name(),
                    m.name,
                    auto.dt,
                    w * auto.dt,
                    100.0 * c,
                    auto.reason()
                );
            }
        }
    }
    println!("largest change at the automatic dt: {:.3} %", 100.0 * worst_auto);
}
