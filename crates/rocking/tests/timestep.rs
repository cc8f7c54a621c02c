//! The automatic time step, as a property over random structures and motions: the run
//! ends (overturned, at rest, or at its end), every output is finite, and halving dt
//! changes every peak by less than 1 %.
//!
//! The motions keep their amplitude away from the uplift threshold a_up (below 0.3 a_up or
//! above 1.5 a_up): at the threshold the peak rotation of a barely rocking pier is not a
//! smooth function of anything, dt included (a 0.2 g motion on a block whose a_up is 0.2 g
//! changes its peak θ by 40 % when dt halves, at any dt).
//!
//! Harmonics last whole cycles: one that stops at a non-zero phase puts a jump of ẍg
//! inside a step, which the fixed-step loop integrates to first order only (1.4 % on a
//! slender rigid frame at 2.9 a_up, 5.88 cycles of 4.86 Hz, when dt = T/82 halves).
//!
//! A run that the `fall` criterion ends by its energy test is decided at the first grid time
//! after the ground stops (docs/model.md#fall), and its peaks include the motion up to
//! that time: up to one step more of a structure on its way over, which is not a matter of
//! integration (a slender block under 2.2 a_up, 2 cycles of 0.65 Hz, decided at 3.07 s with
//! dt = 0.01 s and at 3.065 s with 0.005 s, has a peak deck displacement 1.3 % larger; from
//! 0.0025 s on, where the ground's end falls between the same grid times, the peaks agree to
//! 1e-9). For those runs the decision times are compared instead, within a coarse step.
//!
//! 48 cases run in the default (debug) build in about a second; `ROCKING_PROPTEST_CASES=4000
//! cargo test --release -p rocking --test timestep` runs a heavier sample.

use proptest::prelude::*;
use rocking::analysis::convergence::peak_changes;
use rocking::analysis::timestep::{at_dt, auto_dt, ExcitationScales};
use rocking::prelude::*;

fn cases() -> u32 {
    std::env::var("ROCKING_PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(48)
}

#[derive(Debug, Clone, Copy)]
enum Motion {
    Harmonic {
        amp_over_aup: f64,
        freq: f64,
        cycles: f64,
    },
    Pulse {
        shape: PulseShape,
        amp_over_aup: f64,
        period: f64,
    },
    Free {
        ratio: f64,
    },
}

fn motion() -> impl Strategy<Value = Motion> {
    let amp = prop_oneof![0.05f64..0.3, 1.5f64..3.0];
    prop_oneof![
        (amp.clone(), 0.5f64..6.0, 1u32..6).prop_map(|(a, f, c)| Motion::Harmonic {
            amp_over_aup: a,
            freq: f,
            cycles: f64::from(c)
        }),
        (
            prop_oneof![Just(PulseShape::Sine), Just(PulseShape::Ricker)],
            amp,
            0.1f64..0.6
        )
            .prop_map(|(shape, a, period)| Motion::Pulse {
                shape,
                amp_over_aup: a,
                period
            }),
        (0.1f64..0.6).prop_map(|ratio| Motion::Free { ratio }),
    ]
}

fn structure() -> impl Strategy<Value = (Structure, Kind)> {
    let frame = (1.0f64..10.0, 0.08f64..0.3, 10.0f64..200.0, 1e7f64..1e9, 0usize..3).prop_map(
        |(h, b_over_h, w_over_p, k, kind)| {
            let w = 1.8e4 * h / 2.0;
            let f = AFrame::new(h, b_over_h * h, w, w / w_over_p)
                .and_then(|f| f.with_stiffness(k))
                .unwrap();
            let kind = [Kind::Flexible, Kind::Rigid, Kind::Fixed][kind];
            (Structure::AFrame(f), kind)
        },
    );
    let block = (0.1f64..1.0, 0.1f64..0.35).prop_map(|(b, b_over_h)| {
        (
            Structure::Block(Block::new(1000.0, b, b / b_over_h).unwrap()),
            Kind::Rigid,
        )
    });
    prop_oneof![3 => frame, 1 => block]
}

/// The ground, the start, the duration and the time scales of `m` on `sys`.
fn play(sys: &System, m: Motion) -> Option<(Box<dyn GroundMotion>, Initial, f64, ExcitationScales)> {
    let a_up = sys.a_up_rigid();
    Some(match m {
        Motion::Harmonic {
            amp_over_aup,
            freq,
            cycles,
        } => {
            let d = cycles / freq;
            let g = Harmonic::new(amp_over_aup * a_up, freq, d, 0.0).ok()?;
            (
                Box::new(g),
                Initial::AtRest,
                d + 1.0,
                ExcitationScales::periodic(1.0 / freq),
            )
        }
        Motion::Pulse {
            shape,
            amp_over_aup,
            period,
        } => {
            let p = Pulse::new(shape, amp_over_aup * a_up, period).ok()?;
            let end = p.end_time();
            (
                Box::new(p),
                Initial::AtRest,
                end + 1.0,
                ExcitationScales::periodic(period),
            )
        }
        Motion::Free { ratio } => {
            if sys.analysis().kind == Kind::Fixed {
                return None;
            }
            let theta0 = ratio * sys.alpha();
            (Box::new(Quiet), Initial::Free { theta0 }, 5.0, ExcitationScales::none())
        }
    })
}

/// The time of a run's overturning when the `fall` criterion's energy test decided it, at a
/// grid time once the ground had stopped.
fn decided_by_energy(s: &Summary) -> Option<f64> {
    match s.outcome {
        Outcome::Overturned { t } if t >= s.excitation_end_s => Some(t),
        _ => None,
    }
}

fn finite(p: &rocking::analysis::Peaks) -> bool {
    [
        p.deck_accel_g,
        p.deck_disp_m,
        p.theta_rad,
        p.theta_dot_rad_s,
        p.om_over_om_cr,
    ]
    .into_iter()
    .chain(p.v_over_v_cr)
    .chain(p.axial_force_max_n)
    .all(f64::is_finite)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases()))]

    #[test]
    fn the_automatic_step_is_converged((structure, kind) in structure(), m in motion()) {
        let sys = System::new(&structure, &Analysis { kind, ..Analysis::default() }).unwrap();
        let Some((ground, initial, duration, scales)) = play(&sys, m) else { return Ok(()) };
        let auto = auto_dt(&sys, &scales);
        let sys = at_dt(&sys, auto.dt).unwrap();
        let coarse = simulate(&sys, &*ground, initial, duration, &mut NoHistory);
        prop_assert!(coarse.is_ok(), "{coarse:?}");
        let coarse = coarse.unwrap();
        // It ends: overturned, at rest, or at its end, within the duration asked for.
        prop_assert!(coarse.simulated_time_s <= duration + auto.dt);
        prop_assert!(finite(&coarse.peaks), "{:?}", coarse.peaks);
        let fine = simulate(&at_dt(&sys, auto.dt / 2.0).unwrap(), &*ground, initial, duration, &mut NoHistory).unwrap();
        prop_assert_eq!(coarse.outcome.name(), fine.outcome.name());
        if let (Some(tc), Some(tf)) = (decided_by_energy(&coarse), decided_by_energy(&fine)) {
            prop_assert!((tc - tf).abs() <= auto.dt * (1.0 + 1e-9), "decided at {} s and {} s", tc, tf);
            return Ok(());
        }
        for c in peak_changes(&coarse.peaks, &fine.peaks) {
            prop_assert!(c.relative < 0.01, "dt = {} s ({}): {} changes from {} to {}", auto.dt, auto.reason(), c.label, c.coarse, c.fine);
        }
    }
}
