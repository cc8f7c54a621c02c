//! Every closed form of docs/model.md#closed-forms, to 1e-9 relative or better unless stated.

use rocking::prelude::*;
use rocking::samples;

// The relative error |a − b|/|b| (0 when a = b): the one helper of the test suites.
use rocking::analysis::convergence::relative_change as rel;

/// Prints the worst relative error a test reached (`cargo test -- --nocapture` shows it).
fn report(name: &str, worst: f64) {
    eprintln!("closed form {name}: worst relative error {worst:.2e}");
}

fn rigid(law: Law) -> Analysis {
    Analysis {
        kind: Kind::Rigid,
        law,
        ..Analysis::default()
    }
}

fn impacts(h: &History) -> Vec<&EventRecord> {
    h.events.iter().filter(|e| e.kind == EventKind::Impact).collect()
}

/// docs/model.md#cf-linear-rocking: rigid A-frame, linear law (constant moment), MODEL_B032,
/// θ0 = 0.32 θcr. RKN4 is exact for constant acceleration, so only round-off and the
/// event location (1e-13 s) remain: 1e-11 relative.
#[test]
fn rigid_linear_free_rocking_impacts() {
    let frame = samples::paper_model_wide();
    let sys = System::new(&Structure::AFrame(frame.clone()), &rigid(Law::Linear)).unwrap();
    let theta0 = 0.32 * frame.theta_cr();
    assert!(rel(theta0, 0.0507696838996485) < 1e-14);
    let mut h = History::default();
    simulate(&sys, &Quiet, Initial::Free { theta0 }, 60.0, &mut h).unwrap();
    let table = [
        (0.362071201297421, -0.280440331723285),
        (1.04962200097628, 0.266269415584036),
        (1.70243020616507, -0.252814569287495),
    ];
    let imp = impacts(&h);
    let mut table_worst: f64 = 0.0;
    for (e, (t, v)) in imp.iter().zip(table) {
        assert!(rel(e.t, t) < 1e-11, "t {} vs {}", e.t, t);
        assert!(rel(e.theta_dot_before, v) < 1e-11, "v {} vs {}", e.theta_dot_before, v);
        table_worst = table_worst.max(rel(e.t, t)).max(rel(e.theta_dot_before, v));
    }
    report("4.(i) rigid linear, table of t_n and θ̇_n", table_worst);
    // The general formulas, for the first 50 impacts: tₙ = t1[1 + 2γ(1−γⁿ⁻¹)/(1−γ)],
    // |θ̇ₙ⁻| = a t1 γⁿ⁻¹ with sign (−1)ⁿ.
    let a: f64 = 0.774544704793904;
    let gamma: f64 = 0.949469050859521;
    let t1 = (2.0 * theta0 / a).sqrt();
    assert!(rel(t1, 0.362071201297421) < 1e-14);
    let mut worst: f64 = 0.0;
    for (i, e) in imp.iter().take(50).enumerate() {
        let n = (i + 1) as i32;
        let tn = t1 * (1.0 + 2.0 * gamma * (1.0 - gamma.powi(n - 1)) / (1.0 - gamma));
        let vn = a * t1 * gamma.powi(n - 1) * if n % 2 == 0 { 1.0 } else { -1.0 };
        worst = worst.max(rel(e.t, tn)).max(rel(e.theta_dot_before, vn));
    }
    // Event times carry the 1e-13 s location tolerance; over 50 impacts the speeds fall
    // by γ⁴⁹ = 0.08, so the relative error of the last ones grows to about 1e-11.
    assert!(worst < 1e-10, "worst relative error {worst:e}");
    report("4.(i) rigid linear, 50 impacts (t_n, θ̇_n)", worst);
    // Peaks: the release itself (θ̇ = 0 at t = 0) is the first extremum, then θ0 γ²ⁿ after
    // impact n.
    for (n, (_, th)) in h.extrema.iter().take(20).enumerate() {
        let expect = theta0 * gamma.powi(2 * n as i32);
        assert!(rel(th.abs(), expect) < 1e-11, "peak {n}: {th} vs {expect}");
    }
}

/// docs/model.md#cf-linear-rocking: the run comes to rest at the first impact whose θ̇⁺ is below the
/// 1e-9 rad/s threshold, tₙ of the geometric series; the Zeno limit t∞ = t1(1+γ)/(1−γ)
/// is reached to that threshold's share (≈ 5e-8 s, 4e-9 relative).
#[test]
fn rigid_linear_free_rocking_duration() {
    for (frame, t1_ref, gamma_ref, t_inf) in [
        (
            samples::paper_model_wide(),
            0.362071201297421,
            0.949469050859521,
            13.968599702621,
        ),
        (
            samples::paper_model(),
            0.360176634362323,
            0.979950734196246,
            35.5689828558457,
        ),
    ] {
        let sys = System::new(&Structure::AFrame(frame.clone()), &rigid(Law::Linear)).unwrap();
        assert!(rel(sys.restitution(), gamma_ref) < 1e-14);
        let theta0 = 0.32 * frame.theta_cr();
        let s = simulate(&sys, &Quiet, Initial::Free { theta0 }, 60.0, &mut NoHistory).unwrap();
        let Outcome::AtRest { t } = s.outcome else {
            panic!("{:?}", s.outcome)
        };
        let (g, a): (f64, f64) = (gamma_ref, theta0 * 2.0 / (t1_ref * t1_ref));
        // First n with |θ̇⁺| = a t1 γⁿ < 1e-9.
        let n = (1..).find(|&n| a * t1_ref * g.powi(n) < 1e-9).unwrap();
        let tn = t1_ref * (1.0 + 2.0 * g * (1.0 - g.powi(n - 1)) / (1.0 - g));
        assert_eq!(s.impacts, n as u64);
        // Round-off accumulated over several hundred impacts: 1e-10.
        assert!(rel(t, tn) < 1e-10, "rest at {t} vs {tn}");
        assert!(rel(t, t_inf) < 1e-8, "rest at {t} vs Zeno limit {t_inf}");
        report("4.(i) rigid linear, time of rest vs t_N", rel(t, tn));
        report("4.(i) rigid linear, time of rest vs Zeno limit t∞", rel(t, t_inf));
        assert!(rel(t1_ref * (1.0 + g) / (1.0 - g), t_inf) < 1e-12);
    }
}

/// docs/model.md#cf-housner-block: Housner block, first-order law, θ0 = α/2. Between impacts
/// θ = α − (α−θ0) cosh pt, which RKN4 integrates with error O((p dt)⁴): dt = 1e-4 s
/// gives 1e-12.
#[test]
fn housner_block_impacts() {
    let block = samples::block();
    let analysis = Analysis {
        dt: 1e-4,
        ..rigid(Law::Housner)
    };
    let sys = System::new(&Structure::Block(block.clone()), &analysis).unwrap();
    let alpha = block.alpha();
    assert!(rel(sys.restitution(), 0.942307692307692) < 1e-14);
    let mut h = History::default();
    simulate(&sys, &Quiet, Initial::Free { theta0: alpha / 2.0 }, 3.0, &mut h).unwrap();
    let imp = impacts(&h);
    let mut worst: f64 = 0.0;
    for (e, t) in imp.iter().zip([0.49030360929541, 1.34280739612685, 2.10068512221735]) {
        assert!(rel(e.t, t) < 1e-9, "{} vs {}", e.t, t);
        worst = worst.max(rel(e.t, t));
    }
    // Impact speed |θ̇⁻| = p√(θ0(2α−θ0)).
    let p = block.p();
    let v1 = p * ((alpha / 2.0) * (2.0 * alpha - alpha / 2.0)).sqrt();
    assert!(rel(imp[0].theta_dot_before.abs(), v1) < 1e-9);
    report(
        "4.(ii) Housner block, impact times and speed",
        worst.max(rel(imp[0].theta_dot_before.abs(), v1)),
    );
    // γ = 1: impacts at T/4, 3T/4 and θ back to θ0 at T (Housner 1963).
    let t_period = 1.96121443718164;
    let analysis = Analysis {
        restitution: Restitution::Value(1.0),
        ..analysis
    };
    let sys = System::new(&Structure::Block(block), &analysis).unwrap();
    let mut h = History::default();
    simulate(
        &sys,
        &Quiet,
        Initial::Free { theta0: alpha / 2.0 },
        1.2 * t_period,
        &mut h,
    )
    .unwrap();
    let imp = impacts(&h);
    assert!(rel(imp[0].t, t_period / 4.0) < 1e-9);
    assert!(rel(imp[1].t, 3.0 * t_period / 4.0) < 1e-9);
    // extrema[0] is the release, [1] the far side at T/2, [2] back at θ0 at T.
    let (t_half, th_half) = h.extrema[1];
    assert!(rel(t_half, t_period / 2.0) < 1e-7, "{t_half}");
    assert!(rel(th_half, -alpha / 2.0) < 1e-10);
    let (t_ext, th) = h.extrema[2];
    assert!(rel(t_ext, t_period) < 1e-7, "{t_ext}"); // an extremum is flat: t is known to √ε
    assert!(rel(th, alpha / 2.0) < 1e-10);
    report(
        "4.(ii) Housner block, γ = 1: T/4, 3T/4",
        rel(imp[0].t, t_period / 4.0).max(rel(imp[1].t, 3.0 * t_period / 4.0)),
    );
}

/// Fixed-base pier, docs/model.md#cf-fixed-base: u1 of the damped oscillator under
/// F sin Ωt from rest (exact solution), F = −ΓA, Γ = (W+P)/(W+2P/3).
fn fixed_base_u1(t: f64, omega: f64, zeta: f64, big_omega: f64, f: f64) -> f64 {
    if zeta == 0.0 && (omega - big_omega).abs() < 1e-12 * omega {
        return f * ((omega * t).sin() - omega * t * (omega * t).cos()) / (2.0 * omega * omega);
    }
    let d = (omega * omega - big_omega * big_omega).powi(2) + (2.0 * zeta * omega * big_omega).powi(2);
    let x = f * (omega * omega - big_omega * big_omega) / d;
    let y = -2.0 * f * zeta * omega * big_omega / d;
    let wd = omega * (1.0 - zeta * zeta).sqrt();
    let c = -y;
    let s = (zeta * omega * c - big_omega * x) / wd;
    x * (big_omega * t).sin()
        + y * (big_omega * t).cos()
        + (-zeta * omega * t).exp() * (c * (wd * t).cos() + s * (wd * t).sin())
}

fn fixed_run(amp_g: f64, freq: f64, zeta: f64, dt: f64, duration: f64) -> History {
    let frame = samples::paper_model();
    let analysis = Analysis {
        kind: Kind::Fixed,
        dt,
        damping: Damping {
            sticking_horizontal: zeta,
            ..Damping::default()
        },
        ..Analysis::default()
    };
    let sys = System::new(&Structure::AFrame(frame.clone()), &analysis).unwrap();
    let ground = Harmonic::new(amp_g * frame.gravity, freq, duration + 1.0, 0.0).unwrap();
    let mut h = History::default();
    simulate(&sys, &ground, Initial::AtRest, duration, &mut h).unwrap();
    h
}

fn at(h: &History, t: f64) -> &Sample {
    h.samples.iter().find(|s| (s.t - t).abs() < 1e-12).unwrap()
}

#[test]
fn fixed_base_harmonic_from_rest() {
    let frame = samples::paper_model();
    let omega = frame.omega1().unwrap();
    assert!(rel(omega, 34.7625571372228) < 1e-13);
    let gamma_load = frame.load_mass() / frame.sticking_mass();
    // 0.05 g at 3 Hz, ζ = 0.0196: the table of §4.(iii). RKN4's global error is
    // O((ω dt)⁴): dt = 5e-5 s gives about 1e-11 relative.
    let f = -gamma_load * 0.05 * frame.gravity;
    let h = fixed_run(0.05, 3.0, 0.0196, 5e-5, 2.0);
    for (t, u) in [(0.25, 7.638030200538755e-04), (2.0, 4.412993098397144e-05)] {
        let s = at(&h, t);
        assert!(rel(s.u1, u) < 1e-9, "u1({t}) = {} vs {u}", s.u1);
        assert!(rel(fixed_base_u1(t, omega, 0.0196, 6.0 * std::f64::consts::PI, f), u) < 1e-12);
    }
    let worst = h
        .samples
        .iter()
        .map(|s| (s.u1 - fixed_base_u1(s.t, omega, 0.0196, 6.0 * std::f64::consts::PI, f)).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-9 * 7.6e-4, "worst {worst:e}");
    report(
        "4.(iii) fixed base, damped, all rows (abs error / 7.6e-4 m)",
        worst / 7.6e-4,
    );
    assert!(h.samples.iter().all(|s| s.u2 == 0.0), "u2 stays exactly 0");

    // Resonance, ζ = 0, f = f1.
    let f1 = omega / (2.0 * std::f64::consts::PI);
    let frame_f = -gamma_load * 0.05 * frame.gravity;
    let h = fixed_run(0.05, f1, 0.0, 5e-5, 3.0);
    let mut worst: f64 = 0.0;
    for (t, u) in [(1.0, -6.887666527266654e-03), (3.0, -1.722293735194079e-02)] {
        let s = at(&h, t);
        assert!(rel(s.u1, u) < 1e-9, "u1({t}) = {} vs {u}", s.u1);
        assert!(rel(fixed_base_u1(t, omega, 0.0, omega, frame_f), u) < 1e-12);
        worst = worst.max(rel(s.u1, u));
    }
    report("4.(iii) fixed base, resonance table", worst);
}

/// RKN4 convergence in a smooth phase: halving dt divides the error by 2⁴ = 16 (±2).
#[test]
fn fixed_base_convergence_rate() {
    let frame = samples::paper_model();
    let omega = frame.omega1().unwrap();
    let f = -frame.load_mass() / frame.sticking_mass() * 0.05 * frame.gravity;
    let err = |dt: f64| {
        let h = fixed_run(0.05, 3.0, 0.0196, dt, 1.0);
        (at(&h, 1.0).u1 - fixed_base_u1(1.0, omega, 0.0196, 6.0 * std::f64::consts::PI, f)).abs()
    };
    let (e1, e2) = (err(0.004), err(0.002));
    assert!((e1 / e2 - 16.0).abs() < 2.0, "ratio {}", e1 / e2);
    eprintln!("RKN4 convergence: error ratio for dt 0.004 -> 0.002 = {:.3}", e1 / e2);
}

/// docs/model.md#cf-uplift: rigid uplift under 0.2 g sin(4πt) from rest, about O' (σ = −1),
/// at t = arcsin(a_up/0.2g)/(4π). The event is a function of time only, located to 1e-13 s.
#[test]
fn rigid_uplift_time() {
    let frame = samples::paper_model();
    let sys = System::new(&Structure::AFrame(frame.clone()), &rigid(Law::Nonlinear)).unwrap();
    let ground = Harmonic::new(0.2 * frame.gravity, 2.0, 0.2, 0.0).unwrap();
    let mut h = History::default();
    simulate(&sys, &ground, Initial::AtRest, 0.1, &mut h).unwrap();
    let e = &h.events[0];
    assert_eq!(e.kind, EventKind::UpliftMinus);
    assert_eq!(e.outcome, Phase::Rock(Side::Minus));
    assert!(rel(e.t, 0.0421028575487967) < 1e-11, "{}", e.t);
    report("4.(iv) rigid uplift time", rel(e.t, 0.0421028575487967));
    assert!(rel(sys.a_up_rigid(), 0.990298784133945) < 1e-14);

    // Housner's first-order law uses a_up = g α; on the block, t = arcsin(α/0.2)/(4π)... with
    // α = 0.197 this needs 0.2 g > g α: use 0.25 g.
    let block = samples::block();
    let sys = System::new(&Structure::Block(block.clone()), &rigid(Law::Housner)).unwrap();
    let ground = Harmonic::new(0.25 * block.gravity, 2.0, 0.2, 0.0).unwrap();
    let mut h = History::default();
    simulate(&sys, &ground, Initial::AtRest, 0.1, &mut h).unwrap();
    let expect = (block.alpha() / 0.25).asin() / (4.0 * std::f64::consts::PI);
    assert!(rel(h.events[0].t, expect) < 1e-11, "{} vs {}", h.events[0].t, expect);
    report("4.(iv) Housner block uplift time", rel(h.events[0].t, expect));
}

/// docs/model.md#cf-uplift: flexible model under the ramp ẍg = −1.0 g/s · t, undamped: uplift
/// about O when s·u1 = u_c at t = 0.0956753757223155 s, and the mapped state.
#[test]
fn flexible_uplift_under_a_ramp() {
    let frame = samples::paper_model();
    let analysis = Analysis {
        dt: 1e-5,
        ..Analysis::default()
    };
    let sys = System::new(&Structure::AFrame(frame.clone()), &analysis).unwrap();
    let g = frame.gravity;
    let ground = rocking::excitation::FnMotion::new(move |t| -g * t, 1.0);
    let mut h = History::default();
    simulate(&sys, &ground, Initial::AtRest, 0.1, &mut h).unwrap();
    let e = &h.events[0];
    assert_eq!(e.kind, EventKind::UpliftPlus);
    assert!(rel(e.t, 0.0956753757223155) < 1e-10, "{}", e.t);
    assert!(
        rel(e.theta_dot_after, 7.994740307967744e-03) < 1e-9,
        "{}",
        e.theta_dot_after
    );
    let after = h
        .samples
        .iter()
        .find(|s| s.t == e.t && s.phase == Phase::Rock(Side::Plus))
        .unwrap();
    assert!(rel(after.v.unwrap(), -1.628331097512112e-04) < 1e-9, "{:?}", after.v);
    // v⁺ = −(u_c + u_s) exactly when u2 ≡ 0.
    let vexp = -(frame.u_c().unwrap() + frame.u_s().unwrap());
    assert!(rel(after.v.unwrap(), vexp) < 1e-12);
    report(
        "4.(iv) flexible ramp uplift (t, θ̇⁺, v⁺)",
        rel(e.t, 0.0956753757223155)
            .max(rel(e.theta_dot_after, 7.994740307967744e-03))
            .max(rel(after.v.unwrap(), -1.628331097512112e-04)),
    );
}

/// docs/model.md#cf-nonlinear-rocking: rigid A-frame, nonlinear law, free rocking, MODEL_B032,
/// θ0 = 0.32 θcr (quadrature). RKN4 with p·dt ≈ 5e-3: error ~1e-12.
#[test]
fn rigid_nonlinear_free_rocking() {
    let frame = samples::paper_model_wide();
    assert!(rel(frame.alpha(), 0.160133676197176) < 1e-13);
    let sys = System::new(&Structure::AFrame(frame.clone()), &rigid(Law::Nonlinear)).unwrap();
    let theta0 = 0.32 * frame.theta_cr();
    let mut h = History::default();
    simulate(&sys, &Quiet, Initial::Free { theta0 }, 2.5, &mut h).unwrap();
    let imp = impacts(&h);
    let table = [
        (0.422324547699856, 0.25740064396475),
        (1.19902471131656, 0.244393945115841),
        (1.91714135101276, 0.232044487104952),
    ];
    let mut worst: f64 = 0.0;
    for (e, (t, v)) in imp.iter().zip(table) {
        worst = worst.max(rel(e.t, t)).max(rel(e.theta_dot_before.abs(), v));
        assert!(rel(e.t, t) < 1e-9, "t {} vs {t}", e.t);
        assert!(
            rel(e.theta_dot_before.abs(), v) < 1e-9,
            "v {} vs {v}",
            e.theta_dot_before
        );
    }
    report("4.(v) rigid nonlinear free rocking (t_n, |θ̇_n|)", worst);
    // Energy: θ̇² = (2MgR_cm/I_o)(cos(α−θ0) − cos α) at the first impact.
    let k = 2.0 * frame.total_mass() * frame.gravity * frame.r_cm() / frame.i_o();
    let a = frame.alpha();
    let v1 = (k * ((a - theta0).cos() - a.cos())).sqrt();
    assert!(rel(imp[0].theta_dot_before.abs(), v1) < 1e-11);
}
