//! A state that leaves its physical bounds stops the run with an error, never a result
//! (analysis/bounds.rs).

use rocking::prelude::*;
use rocking::samples;
use rocking::SimError;

fn flexible(omega_dt: f64) -> System {
    let frame = Structure::AFrame(samples::paper_model());
    let w = System::new(&frame, &Analysis::default()).unwrap().fastest_omega();
    System::new(
        &frame,
        &Analysis {
            dt: omega_dt / w,
            ..Analysis::default()
        },
    )
    .unwrap()
}

fn free_release(sys: &System) -> Result<Summary, SimError> {
    let theta0 = 0.5 * samples::paper_model().theta_cr();
    simulate(sys, &Quiet, Initial::Free { theta0 }, 10.0, &mut NoHistory)
}

/// RKN4 is unstable for a linear mode beyond ω·dt = 2√2 ≈ 2.83: at ω·dt = 4 the axial
/// oscillation of the supporting leg grows by a constant factor per step, and the run must
/// stop with an error that names the time, the phase and the axial mode.
#[test]
fn an_unstable_time_step_is_an_error_not_a_result() {
    let err = free_release(&flexible(4.0)).unwrap_err();
    let SimError::OutOfBounds {
        t, phase, ref cause, ..
    } = err
    else {
        panic!("expected OutOfBounds, got {err:?}");
    };
    assert!(t > 0.0 && t < 10.0, "t = {t}");
    assert!(phase.starts_with("rock"), "phase {phase}");
    assert!(cause.contains("too large for the axial mode"), "{cause}");
    let msg = err.to_string();
    assert!(msg.contains("t = ") && msg.contains("column force"), "{msg}");
}

/// The same release at a stable, accurate step stays within every bound: the bounds are
/// far from physical states (no false alarm), and the energy of free rocking falls.
#[test]
fn a_stable_time_step_passes_the_bounds() {
    let s = free_release(&flexible(0.5)).unwrap();
    assert!(s.impacts > 5);
    let s = free_release(&flexible(2.0)).unwrap();
    assert!(s.impacts > 5);
}

/// Strong shaking is not a blow-up: the energy bound grows with the input ∫|ẍg|dt, so
/// 2 g at 3 Hz on the rigid and the fixed-base piers runs to its end or overturns.
#[test]
fn strong_shaking_is_not_out_of_bounds() {
    for kind in [Kind::Rigid, Kind::Fixed, Kind::Flexible] {
        let sys = System::new(
            &Structure::AFrame(samples::paper_model()),
            &Analysis {
                kind,
                dt: 2.5e-4,
                ..Analysis::default()
            },
        )
        .unwrap();
        let g = Harmonic::new(2.0 * 9.81, 3.0, 3.0, 0.0).unwrap();
        simulate(&sys, &g, Initial::AtRest, 3.0, &mut NoHistory).unwrap();
    }
}
