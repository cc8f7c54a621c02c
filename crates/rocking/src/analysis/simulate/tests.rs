//! The simulation loop against values it does not compute: the output grid, a rigid frame
//! pushed by a constant ground acceleration (constant angular acceleration, which RKN4
//! integrates exactly: docs/model.md#numerics), and the peak times of constant-moment free
//! rocking (docs/model.md#cf-linear-rocking).

use crate::analysis::convergence::relative_change as rel;
use crate::dynamics::test_frames::{Frame, MODEL};
use crate::excitation::FnMotion;
use crate::prelude::*;
use crate::samples;

fn rigid(law: Law, overturn_angle: OverturnAngle, dt: f64) -> Analysis {
    Analysis {
        kind: Kind::Rigid,
        law,
        overturn_angle,
        dt,
        ..Analysis::default()
    }
}

/// docs/model.md#numerics: "The output grid is t_n = n·dt" and history.csv has "one row per
/// grid step plus two rows at each located event". A free release of the rigid
/// paper-model-wide under the linear law (impacts at irrational times, docs/model.md#cf-linear-rocking)
/// for 2.5 s at dt = 1e-3 s, which no binary fraction represents (a running sum t += dt
/// would drift from n·dt in the last bits): the rows at no event's time are exactly
/// t = n·dt, n = 0..=2500, and each event has two rows at its time.
#[test]
fn grid_rows_are_at_n_dt_exactly_and_each_event_adds_two() {
    let frame = samples::paper_model_wide();
    let dt = 1e-3;
    let analysis = rigid(Law::Linear, OverturnAngle::Fall, dt);
    let sys = System::new(&Structure::AFrame(frame.clone()), &analysis).unwrap();
    let mut h = History::default();
    let theta0 = 0.32 * frame.theta_cr();
    simulate(&sys, &Quiet, Initial::Free { theta0 }, 2.5, &mut h).unwrap();
    let at_event = |t: f64| h.events.iter().any(|e| e.t == t);
    let grid: Vec<f64> = h.samples.iter().map(|s| s.t).filter(|&t| !at_event(t)).collect();
    assert_eq!(grid.len(), 2501);
    for (n, t) in grid.iter().enumerate() {
        assert_eq!(t.to_bits(), (n as f64 * dt).to_bits(), "row {n}: t = {t:e}");
    }
    // Four impacts in 2.5 s (tₙ of docs/model.md#cf-linear-rocking: 0.362, 1.050, 1.702
    // and 2.322 s), none on the grid.
    assert_eq!(h.events.len(), 4);
    for e in &h.events {
        assert_eq!(e.kind, EventKind::Impact);
        assert_eq!(h.samples.iter().filter(|s| s.t == e.t).count(), 2, "at t = {}", e.t);
    }
}

/// Eq. 5 (docs/model.md#rocking-linear) on side σ = +1 under a constant ẍg = −A:
/// I_o θ̈ = (W + P) h A/g − (W + 2P) b, a constant, from the Table I constants.
fn constant_push_acceleration(f: &Frame, a: f64) -> f64 {
    ((f.w + f.p) * f.h * a / f.g - (f.w + 2.0 * f.p) * f.b) / f.i_o()
}

/// The rigid paper-model at rest under a constant ẍg = −0.3 g (beyond a_up = 0.1009 g).
fn constant_push(overturn_angle: OverturnAngle, duration: f64) -> (History, Summary) {
    let g = MODEL.g;
    let analysis = rigid(Law::Linear, overturn_angle, 0.0025);
    let sys = System::new(&Structure::AFrame(samples::paper_model()), &analysis).unwrap();
    let ground = FnMotion::new(move |_| -0.3 * g, f64::INFINITY);
    let mut h = History::default();
    let summary = simulate(&sys, &ground, Initial::AtRest, duration, &mut h).unwrap();
    (h, summary)
}

/// docs/model.md#coming-to-rest: a rigid structure that starts at rest under |ẍg| > a_up
/// lifts at once, on the side the ground pushes (−σẍg > a_up: σ = +1 for ẍg < 0). It then
/// rotates at the constant θ̈ of Eq. 5, which RKN4 integrates exactly
/// (docs/model.md#numerics): θ = θ̈t²/2 and θ̇ = θ̈t at every grid time, to round-off
/// (1e-12 relative).
#[test]
fn constant_push_lifts_at_once_and_rotates_at_constant_acceleration() {
    let (h, _) = constant_push(OverturnAngle::Fall, 0.3);
    let e = h.events[0];
    assert_eq!(
        (e.t, e.kind, e.outcome),
        (0.0, EventKind::UpliftPlus, Phase::Rock(Side::Plus))
    );
    assert_eq!(e.theta_dot_after, 0.0);
    let acc = constant_push_acceleration(&MODEL, 0.3 * MODEL.g);
    let rocking: Vec<_> = h.samples.iter().filter(|s| s.t > 0.0).collect();
    assert_eq!(rocking.len(), 120);
    for s in rocking {
        assert_eq!(s.phase, Phase::Rock(Side::Plus));
        let theta = 0.5 * acc * s.t * s.t;
        assert!(
            rel(s.theta, theta) < 1e-12,
            "θ({}) = {:e}, expected {theta:e}",
            s.t,
            s.theta
        );
        assert!(rel(s.theta_dot, acc * s.t) < 1e-12, "θ̇({}) = {:e}", s.t, s.theta_dot);
    }
}

/// docs/model.md#overturning: with `theta-cr` the frame has overturned when θ reaches
/// θcr = atan(b/h), located in time to 1e-13 s (docs/model.md#numerics). Under the constant
/// push θ = θ̈t²/2, so it overturns at t = √(2 θcr/θ̈) (0.453 s), 1e-12 relative.
#[test]
fn constant_push_overturns_at_the_closed_form_time() {
    let (h, summary) = constant_push(OverturnAngle::ThetaCr, 1.0);
    let theta_cr = (MODEL.b / MODEL.h).atan();
    let t_ov = (2.0 * theta_cr / constant_push_acceleration(&MODEL, 0.3 * MODEL.g)).sqrt();
    let Outcome::Overturned { t } = summary.outcome else {
        panic!("{:?}", summary.outcome)
    };
    assert!(rel(t, t_ov) < 1e-12, "overturned at {t}, expected {t_ov}");
    let last = h.events.last().unwrap();
    assert_eq!((last.t, last.kind), (t, EventKind::Overturn));
    let row = h.samples.last().unwrap();
    assert_eq!((row.t, row.phase), (t, Phase::Overturned));
    assert!(rel(row.theta, theta_cr) < 1e-12, "θ = {}", row.theta);
}

/// docs/model.md#cf-linear-rocking: constant-moment free rocking of the rigid
/// paper-model-wide from θ0 = 0.32 θcr peaks after impact n at tₙ + γⁿ t1, with
/// tₙ = t1[1 + 2γ(1 − γⁿ⁻¹)/(1 − γ)], t1 = 0.362071201297421 s, γ = 0.949469050859521.
/// θ̇ is linear in t there, so its zero is located to the 1e-13 s of the events (2e-13
/// relative at the first peak, 0.706 s): 1e-12. The release itself (θ̇ = 0 at t = 0) is the
/// first extremum.
#[test]
fn linear_free_rocking_peaks_at_the_closed_form_times() {
    let frame = samples::paper_model_wide();
    let analysis = rigid(Law::Linear, OverturnAngle::Fall, 0.0025);
    let sys = System::new(&Structure::AFrame(frame.clone()), &analysis).unwrap();
    let mut h = History::default();
    let theta0 = 0.32 * frame.theta_cr();
    simulate(&sys, &Quiet, Initial::Free { theta0 }, 8.0, &mut h).unwrap();
    let (t1, gamma): (f64, f64) = (0.362071201297421, 0.949469050859521);
    assert!(h.extrema[0].0.abs() < 1e-13, "release at {}", h.extrema[0].0);
    assert!(h.extrema.len() > 10, "{} extrema", h.extrema.len());
    for (n, &(t, _)) in h.extrema.iter().enumerate().skip(1).take(10) {
        let tn = t1 * (1.0 + 2.0 * gamma * (1.0 - gamma.powi(n as i32 - 1)) / (1.0 - gamma));
        let peak = tn + gamma.powi(n as i32) * t1;
        assert!(rel(t, peak) < 1e-12, "peak {n} at {t}, expected {peak}");
    }
}
