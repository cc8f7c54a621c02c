//! Invariants of the simulator, as properties over random structures and motions.

use proptest::prelude::*;
use rocking::analysis::observer::WithReactions;
use rocking::prelude::*;
use rocking::samples;

fn frame(b_over_h: f64, w_over_p: f64) -> AFrame {
    let h = 2.0;
    let w = 1.789e4;
    AFrame::new(h, b_over_h * h, w, w / w_over_p)
        .unwrap()
        .with_stiffness(1.12e8)
        .unwrap()
}

fn rigid(law: Law, restitution: Restitution, dt: f64) -> Analysis {
    Analysis {
        kind: Kind::Rigid,
        law,
        restitution,
        dt,
        ..Analysis::default()
    }
}

fn run(sys: &System, ground: &dyn GroundMotion, initial: Initial, duration: f64) -> History {
    let mut h = History::default();
    simulate(sys, ground, initial, duration, &mut h).unwrap();
    h
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// A run whose observer keeps no rows skips the rigid rocking rows that provably raise
    /// no peak (docs/model.md#outputs), the friction demand's included. Its summary is the
    /// same to the bit as that of the run that keeps every row, and that run's peaks are the
    /// largest |values| over its rows.
    #[test]
    fn the_summary_is_the_same_whatever_the_rows_kept(
        b_over_h in 0.1f64..0.4, w_over_p in 1.0f64..100.0, a_over_a_up in 0.8f64..3.0, f in 0.5f64..6.0,
        law in prop_oneof![Just(Law::Nonlinear), Just(Law::Linear), Just(Law::Housner)],
        flexible in any::<bool>(),
    ) {
        // The Housner law is the block's; the A-frame takes the other two, in both kinds.
        let (structure, a_up, g, kind) = match law {
            Law::Housner => {
                let b = Block::new(1000.0, b_over_h, 1.0).unwrap();
                (Structure::Block(b.clone()), b.a_up(), b.gravity, Kind::Rigid)
            }
            _ => {
                let fr = frame(b_over_h, w_over_p);
                let kind = if flexible { Kind::Flexible } else { Kind::Rigid };
                (Structure::AFrame(fr.clone()), fr.a_up(), fr.gravity, kind)
            }
        };
        let sys = System::new(&structure, &Analysis { kind, law, ..Analysis::default() }).unwrap();
        let ground = Harmonic::new(a_over_a_up * a_up, f, 3.0, 0.0).unwrap();
        let mut h = History::default();
        let kept = simulate(&sys, &ground, Initial::AtRest, 6.0, &mut h).unwrap();
        let bare = simulate(&sys, &ground, Initial::AtRest, 6.0, &mut WithReactions(NoHistory)).unwrap();
        prop_assert_eq!(kept, bare);
        // Without the reactions: the same summary but the friction peaks.
        let plain = simulate(&sys, &ground, Initial::AtRest, 6.0, &mut NoHistory).unwrap();
        prop_assert_eq!(plain.peaks.deck_accel_g, kept.peaks.deck_accel_g);
        prop_assert_eq!(plain.impacts, kept.impacts);
        let demand = h.samples.iter().filter_map(|s| s.reaction.and_then(|r| r.friction_demand())).fold(0.0, f64::max);
        prop_assert_eq!(kept.peaks.friction_demand, Some(demand));
        let largest = |x: fn(&Sample) -> f64| h.samples.iter().map(|s| x(s).abs()).fold(0.0, f64::max);
        prop_assert_eq!(kept.peaks.deck_accel_g, largest(|s| s.deck_accel) / g);
        prop_assert_eq!(kept.peaks.deck_disp_m, largest(|s| s.u1));
        prop_assert_eq!(kept.peaks.theta_dot_rad_s, largest(|s| s.theta_dot));
    }

    /// Free rocking dissipates at impacts and conserves energy between them: the energy
    /// never grows. RKN4's energy error over a run is below 1e-9 relative at these steps.
    #[test]
    fn energy_never_grows_in_free_rocking(
        b_over_h in 0.05f64..0.4, w_over_p in 1.0f64..200.0, ratio in 0.05f64..0.9,
        law in prop_oneof![Just(Law::Nonlinear), Just(Law::Linear)],
    ) {
        let f = frame(b_over_h, w_over_p);
        let sys = System::new(&Structure::AFrame(f), &rigid(law, Restitution::Momentum, 0.0025)).unwrap();
        let theta0 = ratio * sys.alpha();
        let h = run(&sys, &Quiet, Initial::Free { theta0 }, 10.0);
        let e0 = sys.rocking_energy(theta0, 0.0);
        let mut last = e0;
        for s in &h.samples {
            let e = sys.rocking_energy(s.theta, s.theta_dot);
            prop_assert!(e <= last * (1.0 + 1e-9) + 1e-15, "energy grew from {last} to {e} at t = {}", s.t);
            last = e;
        }
    }

    /// With γ = 1 no energy is lost at impacts: the energy is conserved to the integrator's
    /// accuracy (RKN4, dt = 1e-3 s: below 1e-8 relative over 5 s).
    #[test]
    fn unit_restitution_conserves_energy(
        b_over_h in 0.05f64..0.4, ratio in 0.05f64..0.9,
    ) {
        let f = frame(b_over_h, 100.0);
        let sys = System::new(&Structure::AFrame(f), &rigid(Law::Nonlinear, Restitution::Value(1.0), 1e-3)).unwrap();
        let theta0 = ratio * sys.alpha();
        let h = run(&sys, &Quiet, Initial::Free { theta0 }, 5.0);
        let e0 = sys.rocking_energy(theta0, 0.0);
        let impacts = h.events.iter().filter(|e| e.kind == EventKind::Impact).count();
        prop_assert!(impacts >= 2);
        for s in &h.samples {
            let e = sys.rocking_energy(s.theta, s.theta_dot);
            prop_assert!(((e - e0) / e0).abs() < 1e-8, "t = {}: {e} vs {e0}", s.t);
        }
    }

    /// A mirrored ground motion gives the mirrored response: θ(−ẍg) = −θ(ẍg), for the rigid
    /// and the flexible pier. The equations are odd in (θ, σ, ẍg), so the two runs agree to
    /// round-off (1e-12 of the peak).
    #[test]
    fn mirrored_excitation_mirrored_response(
        amp in 0.12f64..0.4, freq in 1.0f64..6.0,
        kind in prop_oneof![Just(Kind::Rigid), Just(Kind::Flexible)],
    ) {
        let f = samples::paper_model();
        let analysis = Analysis { kind, ..Analysis::default() };
        let sys = System::new(&Structure::AFrame(f), &analysis).unwrap();
        let ground = Harmonic::new(amp * 9.81, freq, 3.0, 0.0).unwrap();
        let mirror = rocking::excitation::Mirrored(ground);
        let a = run(&sys, &ground, Initial::AtRest, 4.0);
        let b = run(&sys, &mirror, Initial::AtRest, 4.0);
        prop_assert_eq!(a.samples.len(), b.samples.len());
        let peak = a.samples.iter().map(|s| s.theta.abs()).fold(0.0, f64::max).max(1e-30);
        for (x, y) in a.samples.iter().zip(&b.samples) {
            prop_assert!((x.t - y.t).abs() < 1e-12);
            prop_assert!((x.theta + y.theta).abs() <= 1e-12 * peak, "t = {}: {} vs {}", x.t, x.theta, y.theta);
            prop_assert!((x.u1 + y.u1).abs() <= 1e-12 * peak.max(1e-3));
        }
    }

    /// θ is continuous at every switch: the rows just before and just after each event hold
    /// the same θ (to 1e-12 rad: θ = 0 is reached to the location tolerance).
    #[test]
    fn theta_is_continuous_at_every_switch(
        amp in 0.12f64..0.5, freq in 1.0f64..6.0,
        kind in prop_oneof![Just(Kind::Rigid), Just(Kind::Flexible)],
    ) {
        let f = samples::paper_model();
        let sys = System::new(&Structure::AFrame(f), &Analysis { kind, ..Analysis::default() }).unwrap();
        let ground = Harmonic::new(amp * 9.81, freq, 3.0, 0.0).unwrap();
        let h = run(&sys, &ground, Initial::AtRest, 4.0);
        let mut switches = 0;
        for w in h.samples.windows(2) {
            if w[0].t == w[1].t && w[0].phase != w[1].phase {
                switches += 1;
                prop_assert!((w[0].theta - w[1].theta).abs() < 1e-12, "t = {}: {} -> {}", w[0].t, w[0].theta, w[1].theta);
            }
        }
        prop_assert!(switches > 0);
    }

    /// Every rigid impact multiplies θ̇ by exactly γ (or ends in rest below 1e-9 rad/s).
    #[test]
    fn rigid_impacts_multiply_theta_dot_by_gamma(
        b_over_h in 0.05f64..0.4, ratio in 0.05f64..0.9, gamma in 0.5f64..1.0,
    ) {
        let f = frame(b_over_h, 100.0);
        let sys = System::new(&Structure::AFrame(f), &rigid(Law::Nonlinear, Restitution::Value(gamma), 0.0025)).unwrap();
        let theta0 = ratio * sys.alpha();
        let h = run(&sys, &Quiet, Initial::Free { theta0 }, 5.0);
        for e in h.events.iter().filter(|e| e.kind == EventKind::Impact) {
            if e.outcome == Phase::Rest {
                prop_assert!((gamma * e.theta_dot_before).abs() < 1e-9);
            } else {
                prop_assert_eq!(e.theta_dot_after, gamma * e.theta_dot_before);
            }
        }
    }

    /// docs/model.md#cf-rigid-limit: in free rocking the flexible model's θ history is identical, bit
    /// for bit, to the rigid model's until the first impact whose outcome is "stick".
    #[test]
    fn flexible_free_rocking_is_rigid_until_it_sticks(
        ratio in 0.02f64..0.9, law in prop_oneof![Just(Law::Nonlinear), Just(Law::Linear)],
    ) {
        let f = samples::paper_model();
        let flex = System::new(&Structure::AFrame(f.clone()), &Analysis { law, ..Analysis::default() }).unwrap();
        let rig = System::new(&Structure::AFrame(f), &Analysis { kind: Kind::Rigid, law, ..Analysis::default() }).unwrap();
        let theta0 = ratio * flex.alpha();
        let a = run(&flex, &Quiet, Initial::Free { theta0 }, 40.0);
        let b = run(&rig, &Quiet, Initial::Free { theta0 }, 40.0);
        let t_stick = a.events.iter().find(|e| e.outcome == Phase::Stick).map(|e| e.t).unwrap_or(f64::INFINITY);
        let mut compared = 0;
        for (x, y) in a.samples.iter().zip(&b.samples) {
            if x.t >= t_stick {
                break;
            }
            prop_assert_eq!(x.t, y.t);
            prop_assert_eq!(x.theta, y.theta);
            prop_assert_eq!(x.theta_dot, y.theta_dot);
            compared += 1;
        }
        prop_assert!(compared > 10);
    }
}

/// The flexible model tends to the rigid one as EA grows: the first uplift under
/// 0.2 g sin(4πt) approaches the rigid closed form 0.0421028575487967 s
/// (docs/model.md#cf-rigid-limit). The flexible frame's delay is a fraction of the horizontal
/// period 2π/ω1 ∝ k^(−1/2), so the error falls by about 10 for each factor 100 in k.
#[test]
fn flexible_tends_to_rigid_as_the_stiffness_grows() {
    let t_rigid = 0.0421028575487967;
    let mut errors = vec![];
    for factor in [1.0, 1e2, 1e4] {
        let f = AFrame {
            column_stiffness: Some(1.12e8 * factor),
            ..samples::paper_model()
        };
        // Resolve the stiffest axial mode: ω2·dt ≤ 0.1.
        let dt = (0.1 / f.omega2().unwrap()).min(2.5e-4);
        let sys = System::new(
            &Structure::AFrame(f),
            &Analysis {
                dt,
                ..Analysis::default()
            },
        )
        .unwrap();
        let ground = Harmonic::new(0.2 * 9.81, 2.0, 0.2, 0.0).unwrap();
        let h = run(&sys, &ground, Initial::AtRest, 0.1);
        let e = h.events.iter().find(|e| e.kind == EventKind::UpliftMinus).unwrap();
        errors.push((e.t - t_rigid).abs());
    }
    for w in errors.windows(2) {
        let ratio = w[0] / w[1];
        assert!((5.0..20.0).contains(&ratio), "{errors:?}");
    }
}
