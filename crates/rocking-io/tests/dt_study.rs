//! The automatic time step on the README's cases: every peak changes by less than 0.5 %
//! when it is halved (the target of `rocking::analysis::timestep`).
//!
//! About 15 s in a debug build, 2 s in release. The El Centro cases need
//! `ROCKING_RECORDS_DIR` (left out, and said so, without it). The sweep behind the targets
//! is the example `dt_study`.

mod dt_cases;

use dt_cases::*;
use rocking::analysis::timestep::auto_dt;
use rocking::dynamics::System;
use rocking::model::{Analysis, Kind, Structure};

/// Cases (structure, kind, motion, and the one peak left out, or all with `None`) whose
/// peaks are not a smooth function of dt at any dt, measured with the example down to
/// dt = 1e-5 s:
/// * barely rocking, with a peak ground acceleration near the uplift threshold, where any
///   perturbation changes the rocking (peak θ/θcr or deck displacement changing by
///   2-90 % between every pair of steps from 0.005 s down to 2e-5 s): `paper-model-wide`
///   (a_up = 0.16 g) flexible under the real-time synthetic motion at 0.2 and 0.34 g, and
///   the block at 0.2 g, where a_up = g·b/h = 0.2 g exactly: under the 0.2 g harmonic its
///   peak ground acceleration is the threshold itself, and it rocks by θ ≈ 3e-33 θcr or
///   6e-33 θcr as the last bits of the ground's values fall (a harmonic by rotation of its
///   phase is within a few ulps of its amplitude, on either side);
/// * OM/OM_cr of `paper-model-wide` flexible under the synthetic motion of seed 42, which
///   flips between 1.000 and 1.01-1.08 from one dt to the next while every other peak
///   converges to 1e-8. Its peak is the sticking frame's OM at the instant of an uplift
///   (5.5 % above OM_cr at dt = 1.5625e-4 s: the stick → rock switch of the model, see the
///   README's "What the model does not cover"), and which of the short stick-rock
///   sequences occur (104 to 192 impacts) changes with any perturbation.
const SENSITIVE: [(&str, Kind, &str, Option<&str>); 7] = [
    ("paper-model-wide", Kind::Flexible, "synthetic 1 @0.2 g", None),
    ("paper-model-wide", Kind::Flexible, "synthetic 1 @0.34 g", None),
    (
        "paper-model-wide",
        Kind::Flexible,
        "synthetic 42,0.3,20",
        Some("om_over_om_cr"),
    ),
    ("block", Kind::Rigid, "harmonic 0.2,3,10", None),
    ("block", Kind::Rigid, "synthetic 1 @0.2 g", None),
    ("block", Kind::Rigid, "synthetic 1 x0.125 @0.2 g", None),
    ("block", Kind::Rigid, "El Centro x0.125 @0.2 g", None),
];

#[test]
fn the_automatic_step_converges_on_the_readme_cases() {
    let ec = el_centro();
    if ec.is_none() {
        eprintln!("ROCKING_RECORDS_DIR not set: the El Centro cases are left out");
    }
    let mut failures = Vec::new();
    let mut worst: (f64, String) = (0.0, String::new());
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
            for m in motions(kind, sys.theta_cr(), ec.as_ref()) {
                let auto = auto_dt(&sys, &m.scales);
                let known = SENSITIVE
                    .iter()
                    .find(|(s, k, mo, _)| *s == name && *k == kind && *mo == m.name);
                if let Some((_, _, _, None)) = known {
                    eprintln!("sensitive, not checked: {name}, {}, {}", kind.name(), m.name);
                    continue;
                }
                let (c, key) = change_without(&sys, &m, auto.dt, known.and_then(|k| k.3));
                let case = format!(
                    "{name}, {}, {}: dt = {:e} s, {key} {:.3} %",
                    kind.name(),
                    m.name,
                    auto.dt,
                    100.0 * c
                );
                eprintln!("{case} ({})", auto.reason());
                if c > worst.0 {
                    worst = (c, case.clone());
                }
                if c >= TARGET {
                    failures.push(case);
                }
            }
        }
    }
    eprintln!("largest change: {}", worst.1);
    assert!(
        failures.is_empty(),
        "changes of 0.5 % or more:\n{}",
        failures.join("\n")
    );
}
