//! The support's reactions (docs/model.md#reactions): friction demand, impact impulses and
//! lift-off against closed forms, and the momentum balance of the reactions over a run.

use rocking::analysis::convergence::relative_change as rel;
use rocking::analysis::observer::WithReactions;
use rocking::excitation::FnMotion;
use rocking::prelude::*;
use rocking::samples;
use std::f64::consts::TAU;

const G: f64 = 9.81;

fn system(structure: Structure, kind: Kind, law: Law, dt: f64) -> System {
    let analysis = Analysis {
        kind,
        law,
        dt,
        ..Analysis::default()
    };
    System::new(&structure, &analysis).unwrap()
}

fn block_system(dt: f64) -> System {
    system(Structure::Block(samples::block()), Kind::Rigid, Law::Nonlinear, dt)
}

/// At rest the body moves with the ground: H = M a_h and V = M(g + a_v), so the friction
/// demand is |a_h|/(g + a_v) on every row; at the uplift instant from rest a_h = g' tan α and
/// the demand is tan α = b/h of the block.
#[test]
fn friction_demand_at_rest_and_at_uplift() {
    let sys = block_system(1e-3);
    let bl = samples::block();
    let tan_a = bl.half_width / bl.half_height;
    let ah = Harmonic::new(0.1 * G, 1.3, 3.0, 0.0).unwrap();
    let av = Harmonic::new(0.3 * G, 4.1, 3.0, 0.4).unwrap();
    let mut h = History::default();
    let s = simulate(&sys, &WithVertical::new(ah, av), Initial::AtRest, 3.0, &mut h).unwrap();
    // 0.1 g stays below g' tan α ≥ 0.7 g · 0.2.
    assert_eq!(s.uplifts, 0, "{s:?}");
    for x in &h.samples {
        let expected = x.ground_accel.abs() / (G + x.ground_accel_v);
        let got = x.reaction.unwrap().friction_demand().unwrap();
        assert!(
            (got - expected).abs() <= 1e-15 * expected.max(1e-300),
            "t = {}: {got} against {expected}",
            x.t
        );
        assert!(rel(x.reaction.unwrap().v, bl.mass * (G + x.ground_accel_v)) < 1e-15);
        assert_eq!(
            x.reaction.unwrap().foot_friction_demand(),
            x.reaction.unwrap().friction_demand(),
            "one contact"
        );
    }
    // Above the threshold the block lifts where the demand reaches tan α.
    let strong = Harmonic::new(0.4 * G, 1.3, 1.0, 0.0).unwrap();
    let mut h = History::default();
    simulate(&sys, &WithVertical::new(strong, av), Initial::AtRest, 1.0, &mut h).unwrap();
    let up = h
        .events
        .iter()
        .find(|e| matches!(e.kind, EventKind::UpliftPlus | EventKind::UpliftMinus))
        .expect("an uplift");
    let at: Vec<_> = h.samples.iter().filter(|x| x.t == up.t).collect();
    assert_eq!(at.len(), 2, "the rows before and after the uplift");
    for x in at {
        // The event is located to 1e-13 s; a_h changes by ~25 m/s³ · 1e-13 s.
        assert!(
            rel(x.reaction.unwrap().friction_demand().unwrap(), tan_a) < 1e-9,
            "{x:?}"
        );
    }
    let peaks = rocking::prelude::simulate(
        &sys,
        &WithVertical::new(strong, av),
        Initial::AtRest,
        1.0,
        &mut NoHistory,
    )
    .unwrap()
    .peaks;
    assert!(peaks.friction_demand.unwrap() >= tan_a * (1.0 - 1e-9));
}

/// A rigid impact changes the momentum by the impulse of the support: rocking about one
/// corner at θ = 0 the centre of mass moves at θ̇⁻(y_c, σb), after it at γθ̇⁻(y_c, −σb), so
/// |J_h| = M y_c |θ̇⁻|(1 − γ) and |J_v| = M b |θ̇⁻|(1 + γ), J_v upward.
#[test]
fn impact_impulses_are_the_closed_forms() {
    for (structure, y_c, b, m) in [
        (Structure::Block(samples::block()), 1.0, 0.2, 1000.0),
        (
            Structure::AFrame(samples::paper_model_wide()),
            {
                let f = samples::paper_model_wide();
                (f.deck_weight + f.column_weight) * f.height / (f.deck_weight + 2.0 * f.column_weight)
            },
            0.32,
            samples::paper_model_wide().total_mass(),
        ),
    ] {
        let sys = system(structure, Kind::Rigid, Law::Nonlinear, 1e-3);
        let gamma = sys.restitution();
        let mut h = History::default();
        let summary = simulate(
            &sys,
            &Quiet,
            Initial::Free {
                theta0: 0.5 * sys.alpha(),
            },
            5.0,
            &mut h,
        )
        .unwrap();
        let impacts: Vec<_> = h.events.iter().filter(|e| e.kind == EventKind::Impact).collect();
        assert!(impacts.len() >= 3);
        let mut largest: f64 = 0.0;
        for e in &impacts {
            let w = e.theta_dot_before.abs();
            let (jh, jv) = (e.impulse_h.unwrap(), e.impulse_v.unwrap());
            assert!(rel(jh.abs(), m * y_c * w * (1.0 - gamma)) < 1e-12, "{e:?}");
            assert!(rel(jv, m * b * w * (1.0 + gamma)) < 1e-12, "{e:?}");
            largest = largest.max(jv);
        }
        assert_eq!(summary.peaks.impulse_v_n_s, Some(largest));
        // Uplift and rest rows carry no impact: the free release has none but impacts.
        assert!(h
            .events
            .iter()
            .all(|e| e.kind == EventKind::Impact || e.impulse_v == Some(0.0)));
    }
}

/// Under a_v = −1.2 g sin ωt alone the weight of a block at rest vanishes, and the support
/// would have to pull, where 1 − 1.2 sin ωt = 0: t = asin(1/1.2)/ω, reported at the first row
/// after it. The block is not turned
/// (no horizontal push) and stays at rest in the model.
#[test]
fn lift_off_where_g_prime_turns_negative() {
    let f_hz = 2.0;
    let w = TAU * f_hz;
    let sys = block_system(1e-3);
    let av = Harmonic::new(1.2 * G, f_hz, 1.0, std::f64::consts::PI).unwrap();
    let mut h = History::default();
    let s = simulate(&sys, &WithVertical::new(Quiet, av), Initial::AtRest, 1.0, &mut h).unwrap();
    let expected = (1.0 / 1.2_f64).asin() / w;
    let got = s.lift_off_first_s.expect("a lift-off");
    // The first row at or after the instant: within one step dt = 1e-3 s after it.
    assert!(
        got >= expected && got < expected + 1e-3,
        "lift-off at {got} s, expected {expected} s"
    );
    // And it is a row's time: V < 0 there, V ≥ 0 one step before.
    let v_at = |t: f64| 1.0 - 1.2 * (w * t).sin();
    assert!(v_at(got) < 0.0 && v_at(got - 1e-3) >= 0.0);
    assert_eq!(s.uplifts, 0);
    assert!(h
        .samples
        .iter()
        .any(|x| x.reaction.unwrap().friction_demand().is_none() && x.reaction.unwrap().v < 0.0));
    // Without the vertical motion, none.
    let s = simulate(&sys, &Quiet, Initial::AtRest, 1.0, &mut NoHistory).unwrap();
    assert_eq!(s.lift_off_first_s, None);
}

/// With both feet of the A-frame down each foot's reaction is along its leg: b/h exactly at
/// rest (no horizontal load beyond the legs' thrust), and the whole support's demand 0.
#[test]
fn each_foot_of_the_frame_needs_b_over_h_at_rest() {
    let frame = samples::paper_model();
    let sys = system(Structure::AFrame(frame.clone()), Kind::Flexible, Law::Nonlinear, 1e-3);
    let mut h = History::default();
    let ground = FnMotion::new(|_| 0.0, 0.1);
    simulate(&sys, &ground, Initial::AtRest, 0.1, &mut h).unwrap();
    let x = &h.samples[0];
    assert!(
        rel(
            x.reaction.unwrap().foot_friction_demand().unwrap(),
            frame.half_width / frame.height
        ) < 1e-14,
        "{x:?}"
    );
    assert_eq!(x.reaction.unwrap().friction_demand(), Some(0.0));
    assert!(rel(x.reaction.unwrap().v, frame.total_mass() * G) < 1e-15);
}

/// The trapezoidal integral of a row quantity over the rows (rows at the same time, before
/// and after an event, add nothing).
fn integral(h: &History, f: impl Fn(&Sample) -> f64) -> (f64, f64) {
    let (mut sum, mut abs) = (0.0, 0.0);
    for w in h.samples.windows(2) {
        let dt = w[1].t - w[0].t;
        let (a, b) = (f(&w[0]), f(&w[1]));
        sum += 0.5 * dt * (a + b);
        abs += 0.5 * dt * (a.abs() + b.abs());
    }
    (sum, abs)
}

/// Momentum balance: from rest to rest the structure's momentum relative to the ground does
/// not change, so ∫(H − M a_h)dt + ΣJ_h = 0 and ∫(V − M g')dt + ΣJ_v = 0 over the run, the
/// sums over every event's momentum jump (the impacts' impulses, and the uplift map's
/// mismatch). The reactions come from the accelerations of each phase, the jumps from the
/// velocities: the balance closes to the trapezoidal rule's error, O(dt²). (γ = 0.7 brings
/// the rocking to rest within the run.)
#[test]
fn reactions_balance_the_momentum_over_a_run() {
    let damped = Analysis {
        kind: Kind::Flexible,
        dt: 2e-4,
        restitution: Restitution::Value(0.7),
        damping: Damping {
            sticking_horizontal: 0.05,
            sticking_vertical: 0.05,
            rocking_axial: 0.05,
        },
        ..Analysis::default()
    };
    let frame = samples::paper_model();
    let flexible = System::new(&Structure::AFrame(frame.clone()), &damped).unwrap();
    let rigid = System::new(
        &Structure::AFrame(frame.clone()),
        &Analysis {
            kind: Kind::Rigid,
            ..damped
        },
    )
    .unwrap();
    let m = frame.total_mass();
    for sys in [flexible, rigid] {
        let ah = Harmonic::new(0.3 * G, 2.5, 2.0, 0.0).unwrap();
        let av = Harmonic::new(0.2 * G, 6.0, 2.0, 0.0).unwrap();
        let mut h = History::default();
        let s = simulate(&sys, &WithVertical::new(ah, av), Initial::AtRest, 20.0, &mut h).unwrap();
        assert!(matches!(s.outcome, Outcome::AtRest { .. }), "{:?}", s.outcome);
        assert!(s.impacts > 0, "{s:?}");
        let (jh, jv): (f64, f64) = h.events.iter().fold((0.0, 0.0), |a, e| {
            (a.0 + e.impulse_h.unwrap(), a.1 + e.impulse_v.unwrap())
        });
        let (ih, scale_h) = integral(&h, |x| x.reaction.unwrap().h - m * x.ground_accel);
        let (iv, scale_v) = integral(&h, |x| x.reaction.unwrap().v - m * (G + x.ground_accel_v));
        let kind = sys.analysis().kind;
        assert!(
            (ih + jh).abs() < 1e-4 * scale_h,
            "{kind:?}: ∫ = {ih}, ΣJ_h = {jh}, scale {scale_h}"
        );
        assert!(
            (iv + jv).abs() < 1e-4 * scale_v,
            "{kind:?}: ∫ = {iv}, ΣJ_v = {jv}, scale {scale_v}"
        );
    }
}

/// A run that keeps no rows skips the rigid rocking rows that provably raise no peak; the
/// friction peaks are then the same to the bit as those of the run that builds every row.
#[test]
fn skipped_rows_leave_the_friction_peaks_as_they_are() {
    for law in [Law::Linear, Law::Nonlinear] {
        let sys = system(Structure::AFrame(samples::paper_model()), Kind::Rigid, law, 2.5e-3);
        let ground = Harmonic::new(0.2 * G, 3.0, 8.0, 0.0).unwrap();
        let all = simulate(&sys, &ground, Initial::AtRest, 8.0, &mut History::default()).unwrap();
        let some = simulate(&sys, &ground, Initial::AtRest, 8.0, &mut WithReactions(NoHistory)).unwrap();
        assert_eq!(all.peaks, some.peaks, "{law:?}");
        // Without the reactions asked for, the same peaks but the friction.
        let plain = simulate(&sys, &ground, Initial::AtRest, 8.0, &mut NoHistory).unwrap();
        assert_eq!(plain.peaks.friction_demand, None);
        assert_eq!(plain.peaks.deck_accel_g, all.peaks.deck_accel_g);
        assert!(all.peaks.friction_demand.unwrap() > 0.1, "{:?}", all.peaks);
    }
}
