//! The work counters of canonical runs (`Summary.stats`), pinned to exact numbers that
//! follow from the loop's documented cost (ARCHITECTURE.md, "The loop"): one RKN4 step is
//! counted as 4 evaluations of the equations, the accelerations at the end of a step are
//! the next step's k1, the start costs one evaluation, every located event or θ extremum
//! re-integrates part-steps, and a transition evaluates the new phase once. A change of
//! these numbers is a change of the work a run does, to be explained.

use rocking::prelude::*;
use rocking::samples;

/// The fixed-base pier has no events: steps = duration/dt exactly, nothing located, and
/// 1 + 4·steps + 1 evaluations: the start, 4 a step, and one just after the ground's jump
/// at the harmonic's end (t = 1 s, a step boundary: the acceleration there is evaluated
/// again on the quiet side).
#[test]
fn fixed_base_counts_four_evaluations_a_step_and_nothing_else() {
    let frame = samples::paper_model();
    let dt = 2.5e-4;
    let analysis = Analysis {
        kind: Kind::Fixed,
        dt,
        ..Analysis::default()
    };
    let sys = System::new(&Structure::AFrame(frame.clone()), &analysis).unwrap();
    // Three whole cycles at 3 Hz: no jump of the ground inside the run.
    let ground = Harmonic::new(0.05 * frame.gravity, 3.0, 1.0, 0.0).unwrap();
    let s = simulate(&sys, &ground, Initial::AtRest, 1.0, &mut NoHistory).unwrap();
    let steps = 4000;
    assert_eq!(s.stats.steps, steps);
    assert_eq!(s.stats.events_located, 0);
    assert_eq!(s.stats.rhs_evaluations, 1 + 4 * steps + 1);
}

/// Rigid linear free rocking of MODEL_B032 from 0.32 θcr to rest (docs/model.md#cf-linear-rocking):
/// the closed form gives 376 impacts before |θ̇⁺| < 1e-9 rad/s, and one θ extremum before
/// each impact: the release itself (θ̇ = 0 at t = 0, located a few 1e-14 s in as θ̇ leaves
/// zero inward) and one between each two impacts, so 376 impacts plus 376 extrema are
/// located.
#[test]
fn linear_free_rocking_locates_each_impact_and_each_extremum_once() {
    let frame = samples::paper_model_wide();
    let analysis = Analysis {
        kind: Kind::Rigid,
        law: Law::Linear,
        ..Analysis::default()
    };
    let sys = System::new(&Structure::AFrame(frame.clone()), &analysis).unwrap();
    let theta0 = 0.32 * frame.theta_cr();
    let s = simulate(&sys, &Quiet, Initial::Free { theta0 }, 60.0, &mut NoHistory).unwrap();
    assert_eq!(s.impacts, 376);
    assert_eq!(s.stats.events_located, 376 + 376);
}
