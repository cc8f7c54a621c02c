//! Vertical ground motion (docs/model.md#vertical): the effective gravity g' = g + a_v in
//! every phase, checked against closed forms and against an integrator written here.

use rocking::analysis::convergence::relative_change as rel;
use rocking::analysis::timestep::{fastest_mode_under, ExcitationScales};
use rocking::excitation::FnMotion;
use rocking::prelude::*;
use rocking::samples;
use std::f64::consts::{PI, TAU};

const G: f64 = 9.81;

fn system(structure: Structure, kind: Kind, dt: f64) -> System {
    let analysis = Analysis {
        kind,
        dt,
        ..Analysis::default()
    };
    System::new(&structure, &analysis).unwrap()
}

fn block() -> Structure {
    Structure::Block(samples::block())
}

/// a = A sin(ωt) for t ≤ end \[m/s²\].
fn sine(amp: f64, f_hz: f64, end: f64) -> Harmonic {
    Harmonic::new(amp, f_hz, end, 0.0).unwrap()
}

/// A vertical motion of amplitude 0 is λ = 1 exactly: every row, event and peak is the same
/// bits as the run without one (only the vertical column is there, and 0).
#[test]
fn a_zero_vertical_motion_changes_nothing() {
    let cases = [
        (block(), Kind::Rigid),
        (Structure::AFrame(samples::paper_model()), Kind::Flexible),
        (Structure::AFrame(samples::paper_model()), Kind::Fixed),
    ];
    for (structure, kind) in cases {
        let sys = system(structure, kind, 5e-4);
        let h = sine(0.3 * G, 2.0, 3.0);
        let (mut a, mut b) = (History::default(), History::default());
        let sa = simulate(&sys, &h, Initial::AtRest, 4.0, &mut a).unwrap();
        let both = WithVertical::new(h, sine(0.0, 7.0, 3.0));
        let sb = simulate(&sys, &both, Initial::AtRest, 4.0, &mut b).unwrap();
        assert_eq!(a.samples, b.samples, "{kind:?}");
        assert_eq!(a.events, b.events, "{kind:?}");
        assert_eq!(sa.peaks, sb.peaks, "{kind:?}");
        assert!(a.samples.len() > 1000);
    }
}

/// Uplift from rest when |a_h| > g' tan α (docs/model.md#vertical-uplift). Under
/// a_h = A sin ωt with a_v = −0.3 g sin ωt (a vertical sine of phase π) the first peak of
/// |a_h| meets g' = 0.7 g: a rigid body lifts iff A > 0.7 g tan α. Just above, it lifts where
/// A sin ωt = g(1 − 0.3 sin ωt) tan α, i.e. sin ωt = g tan α/(A + 0.3 g tan α).
#[test]
fn uplift_threshold_is_g_prime_tan_alpha() {
    let f_hz = 1.0;
    let w = TAU * f_hz;
    for structure in [block(), Structure::AFrame(samples::paper_model())] {
        let sys = system(structure, Kind::Rigid, 1e-3);
        let tan_a = sys.a_up_rigid() / G;
        let a_star = 0.7 * G * tan_a;
        let run = |amp: f64| {
            let ground = WithVertical::new(sine(amp, f_hz, 0.5), Harmonic::new(0.3 * G, f_hz, 0.5, PI).unwrap());
            let mut h = History::default();
            simulate(&sys, &ground, Initial::AtRest, 0.5, &mut h).unwrap();
            h
        };
        let below = run(a_star * (1.0 - 1e-6));
        assert_eq!(below.events.iter().filter(|e| e.kind != EventKind::Rest).count(), 0);
        for amp in [a_star * (1.0 + 1e-6), a_star * 1.5] {
            let above = run(amp);
            let first = above.events.first().expect("an uplift");
            assert!(matches!(first.kind, EventKind::UpliftMinus), "{:?}", first.kind);
            let t = (G * tan_a / (amp + 0.3 * G * tan_a)).asin() / w;
            // Located to 1e-13 s; the closed form loses digits near the peak of the sine.
            let tol = if amp < a_star * 1.1 { 1e-5 } else { 1e-11 };
            assert!((first.t - t).abs() < tol, "uplift at {} s, expected {t} s", first.t);
            // Without the vertical motion the threshold would be g tan α: 0.7 of it lifts nothing.
            let mut h = History::default();
            simulate(&sys, &sine(amp, f_hz, 0.5), Initial::AtRest, 0.5, &mut h).unwrap();
            assert!(h.events.iter().all(|e| e.kind == EventKind::Rest) || amp > G * tan_a);
        }
    }
}

/// The flexible pier lifts when a column's total force reaches zero; at a low frequency (the
/// loading quasi-static against f1 = 5.5 Hz and f2 = 55 Hz) its threshold is the rigid one,
/// g' tan α, to the response of a sine started from rest, [sin ωt − (ω/ω1) sin ω1t]/(1 −
/// (ω/ω1)²): within ω/ω1 = 0.4 % at 0.02 Hz.
#[test]
fn flexible_uplift_threshold_is_g_prime_tan_alpha_quasi_statically() {
    let f_hz = 0.02;
    let sys = system(Structure::AFrame(samples::paper_model()), Kind::Flexible, 5e-4);
    let a_star = 0.7 * sys.a_up_rigid();
    let end = 1.0 / (4.0 * f_hz) + 2.0;
    let lifts = |amp: f64| {
        let ground = WithVertical::new(sine(amp, f_hz, end), Harmonic::new(0.3 * G, f_hz, end, PI).unwrap());
        let mut h = History::default();
        simulate(&sys, &ground, Initial::AtRest, end, &mut h).unwrap();
        h.events
            .iter()
            .any(|e| matches!(e.kind, EventKind::UpliftPlus | EventKind::UpliftMinus))
    };
    assert!(!lifts(a_star * 0.99));
    assert!(lifts(a_star * 1.01));
}

/// The fixed-base twin's vertical mode under a_v = A sin ωt from rest obeys
/// Ms ü2 + K2 u2 = −Ls a_v (docs/model.md#vertical-sticking), whose exact undamped solution is
/// u2 = −(Ls A/Ms)/(ω2² − ω²)·[sin ωt − (ω/ω2) sin ω2 t]; u1 stays 0.
#[test]
fn fixed_twin_vertical_mode_follows_the_exact_solution() {
    let frame = samples::paper_model();
    let (ms, ls) = (frame.sticking_mass(), frame.load_mass());
    let w2 = frame.omega2().unwrap();
    let (amp, f_hz) = (0.5 * G, 20.0);
    let w = TAU * f_hz;
    let sys = system(Structure::AFrame(frame), Kind::Fixed, 1e-4);
    let ground = WithVertical::new(Quiet, sine(amp, f_hz, 1.0));
    let mut h = History::default();
    simulate(&sys, &ground, Initial::AtRest, 1.0, &mut h).unwrap();
    let scale = ls * amp / ms / (w2 * w2 - w * w);
    let mut worst: f64 = 0.0;
    for s in &h.samples {
        let exact = -scale * ((w * s.t).sin() - (w / w2) * (w2 * s.t).sin());
        worst = worst.max((s.u2 - exact).abs());
        assert_eq!(s.u1, 0.0);
    }
    // RKN4 at ω2·dt = 0.035: a phase error of (ω2 dt)⁴/… per step, below 1e-5 of the
    // amplitude over 1 s.
    assert!(worst < 1e-5 * scale.abs(), "worst {worst:e} of {:e}", scale.abs());
    assert!(h.samples.len() > 9000);
}

/// Under a vertical motion the fixed-base pier's step must resolve its vertical mode f2.
#[test]
fn a_vertical_motion_makes_f2_the_fixed_piers_fastest_mode() {
    let sys = system(Structure::AFrame(samples::paper_model()), Kind::Fixed, 1e-3);
    let horizontal = ExcitationScales::periodic(0.5);
    assert_eq!(fastest_mode_under(&sys, &horizontal).name, "f1");
    let both = horizontal.with_vertical(ExcitationScales::sampled(0.01));
    assert_eq!(fastest_mode_under(&sys, &both).name, "f2");
    assert_eq!((both.period, both.sample_interval), (Some(0.5), Some(0.01)));
    assert!(rocking::analysis::timestep::check(&sys, &horizontal, 2e-2).is_ok());
    assert!(rocking::analysis::timestep::check(&sys, &both, 2e-2).is_err());
}

/// The block under a vertical motion alone, released from θ0, against a classical RK4
/// written here: θ̈ = −σ λ(t) p² sin(α − σθ), p² = 3g/(4R), λ = 1 + a_v/g, with impacts at
/// θ = 0 located by bisection of the step and θ̇⁺ = γθ̇⁻, γ = 1 − (3/2) sin² α (the block's
/// I_o = (4/3) m R²). Impact times and the speeds before them agree to 1e-6.
#[test]
fn block_under_vertical_motion_alone_matches_an_independent_integrator() {
    let bl = samples::block();
    let r = bl.half_width.hypot(bl.half_height);
    let alpha = (bl.half_width / bl.half_height).atan();
    let p2 = 3.0 * bl.gravity / (4.0 * r);
    let gamma = 1.0 - 1.5 * alpha.sin().powi(2);
    let (amp, f_hz, end) = (0.4 * G, 3.0, 8.0);
    let av = move |t: f64| if t <= end { amp * (TAU * f_hz * t).sin() } else { 0.0 };
    let theta0 = 0.5 * alpha;
    let duration = 8.0;

    // The library.
    let sys = system(block(), Kind::Rigid, 1e-4);
    let ground = WithVertical::new(Quiet, FnMotion::new(av, end));
    let mut h = History::default();
    simulate(&sys, &ground, Initial::Free { theta0 }, duration, &mut h).unwrap();
    let lib: Vec<(f64, f64)> = h
        .events
        .iter()
        .filter(|e| e.kind == EventKind::Impact)
        .map(|e| (e.t, e.theta_dot_before))
        .collect();

    // The test's own integrator.
    let rk4 = |t: f64, (th, om): (f64, f64), dt: f64, sigma: f64| {
        // σ fixed over the step: the side rocked on.
        let acc = |t: f64, th: f64| -sigma * (1.0 + av(t) / G) * p2 * (alpha - sigma * th).sin();
        let k1 = (om, acc(t, th));
        let k2 = (om + 0.5 * dt * k1.1, acc(t + 0.5 * dt, th + 0.5 * dt * k1.0));
        let k3 = (om + 0.5 * dt * k2.1, acc(t + 0.5 * dt, th + 0.5 * dt * k2.0));
        let k4 = (om + dt * k3.1, acc(t + dt, th + dt * k3.0));
        (
            th + dt / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0),
            om + dt / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1),
        )
    };
    let dt = 2e-5;
    let (mut t, mut st) = (0.0, (theta0, 0.0));
    let mut sigma: f64 = 1.0;
    let mut mine = Vec::new();
    while t < duration && mine.len() < 12 {
        let next = rk4(t, st, dt, sigma);
        if sigma * next.0 < 0.0 {
            // θ crosses 0 inside the step: bisect its length.
            let (mut lo, mut hi) = (0.0, dt);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if sigma * rk4(t, st, mid, sigma).0 < 0.0 {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            let at = rk4(t, st, hi, sigma);
            mine.push((t + hi, at.1));
            t += hi;
            st = (0.0, gamma * at.1);
            sigma = -sigma;
            continue;
        }
        st = next;
        t += dt;
    }
    assert!(
        lib.len() >= 4 && mine.len() >= lib.len().min(12),
        "{} and {} impacts",
        lib.len(),
        mine.len()
    );
    for (i, (l, m)) in lib.iter().zip(&mine).enumerate() {
        assert!((l.0 - m.0).abs() < 1e-6, "impact {i}: t = {} against {}", l.0, m.0);
        assert!((l.1 - m.1).abs() < 1e-6, "impact {i}: θ̇⁻ = {} against {}", l.1, m.1);
    }
    // The vertical motion changed the response: without it the first impact is elsewhere.
    let mut plain = History::default();
    simulate(&sys, &Quiet, Initial::Free { theta0 }, duration, &mut plain).unwrap();
    let t_plain = plain.events.iter().find(|e| e.kind == EventKind::Impact).unwrap().t;
    assert!(rel(t_plain, lib[0].0) > 1e-3, "{t_plain} against {}", lib[0].0);
}
