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

#[path = "../tests/dt_cases/mod.rs"]
mod dt_cases;

use dt_cases::*;
use rocking::analysis::timestep::{at_dt, auto_dt, fastest_mode};
use rocking::analysis::{simulate, NoHistory};
use rocking::dynamics::System;
use rocking::model::{Analysis, Kind, Structure};

/// The peaks of one case at every dt of the sweep.
fn detail(sys: &System, m: &Motion) {
    let base = m.scales.sample_interval.unwrap_or(0.01);
    for k in 0..=HALVINGS {
        let dt = base / 2f64.powi(k);
        let s = at_dt(sys, dt).map(|s| simulate(&s, &*m.ground, m.initial, m.duration, &mut NoHistory));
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
