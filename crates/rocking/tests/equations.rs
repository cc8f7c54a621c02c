//! One test per equation or state map of the model, each named after it and checked
//! against a value computed here from its own formula (docs/model.md gives the formulas
//! and their derivations), through the library's public API only.
//!
//! The constants are those of the presets (docs/model.md, "Values of the presets"):
//! paper-model h = 2 m, b = 0.20 m, W = 1.789e4 N, P = 171.2 N, k = 1.12e8 N/m,
//! g = 9.81 m/s²; paper-model-wide the same with b = 0.32 m.

use rocking::analysis::convergence::relative_change as rel;
use rocking::excitation::FnMotion;
use rocking::prelude::*;
use rocking::samples;
use std::f64::consts::PI;

/// The Table I constants, written out here rather than taken from the library.
struct Frame {
    h: f64,
    b: f64,
    w: f64,
    p: f64,
    k: f64,
    g: f64,
}

const MODEL: Frame = Frame {
    h: 2.0,
    b: 0.20,
    w: 1.789e4,
    p: 171.2,
    k: 1.12e8,
    g: 9.81,
};

const MODEL_WIDE: Frame = Frame { b: 0.32, ..MODEL };

impl Frame {
    fn r(&self) -> f64 {
        self.h.hypot(self.b)
    }
    /// (sin θcr, cos θcr) = (b/R, h/R).
    fn s_c(&self) -> (f64, f64) {
        (self.b / self.r(), self.h / self.r())
    }
    /// I_o = [(W + 2P/3)R² + 2Pb²]/g, the corrected one (the paper's lacks the 1/g).
    fn i_o(&self) -> f64 {
        ((self.w + 2.0 * self.p / 3.0) * self.r().powi(2) + 2.0 * self.p * self.b * self.b) / self.g
    }
    /// Ms = (W + 2P/3)/g, the mass of both sticking coordinates in Eq. 2.
    fn ms(&self) -> f64 {
        (self.w + 2.0 * self.p / 3.0) / self.g
    }
}

fn system(kind: Kind, law: Law, structure: rocking::model::AFrame) -> System {
    let analysis = Analysis {
        kind,
        law,
        ..Analysis::default()
    };
    System::new(&Structure::AFrame(structure), &analysis).unwrap()
}

/// Eq. 2: the sticking frame is Ms ü + K u = −Ls ẍg (1, 0) with K = diag(2ks², 2kc²).
/// The 2×2 stiffness-over-mass matrix is read from the library's accelerations (they are
/// linear in u, so unit displacements give its columns exactly); its eigenvalues, from the
/// closed form λ = tr/2 ± √(tr²/4 − det), are ω1² = 2ks²/Ms and ω2² = 2kc²/Ms, i.e.
/// f1 = 5.53263 Hz and f2 = 55.3263 Hz (docs/model.md, Values of the presets).
#[test]
fn eq_2_sticking_frequencies() {
    let sys = system(Kind::Flexible, Law::Nonlinear, samples::paper_model());
    let column = |u: [f64; 2]| sys.accel(Phase::Stick, 0.0, &u, &[0.0, 0.0]).map(|a| -a);
    let (c1, c2) = (column([1.0, 0.0]), column([0.0, 1.0]));
    let (tr, det) = (c1[0] + c2[1], c1[0] * c2[1] - c2[0] * c1[1]);
    let disc = (tr * tr / 4.0 - det).sqrt();
    let (lo, hi) = (tr / 2.0 - disc, tr / 2.0 + disc);
    let f = MODEL;
    let (s, c) = f.s_c();
    let w1_sq = 2.0 * f.k * s * s / f.ms();
    let w2_sq = 2.0 * f.k * c * c / f.ms();
    // The eigenvalue formula loses a few digits to the subtraction for the smaller one.
    assert!(rel(lo, w1_sq) < 1e-12, "ω1² = {lo}, expected {w1_sq}");
    assert!(rel(hi, w2_sq) < 1e-14, "ω2² = {hi}, expected {w2_sq}");
    assert!(rel(lo.sqrt() / (2.0 * PI), 5.53263) < 1e-5);
    assert!(rel(hi.sqrt() / (2.0 * PI), 55.3263) < 1e-5);
    // No coupling between u1 and u2 (K is diagonal).
    assert_eq!((c1[1], c2[0]), (0.0, 0.0));
}

/// Corrected Eq. 4b without ground motion: mv v̈ + k v + Wv cos φ = 0, mv = (W + 4P/3)/g,
/// Wv = W + 3P/2. Held at θ = 0 (φ = θcr) the supporting leg vibrates about its static
/// shortening v_eq = −Wv cos θcr/k at ωv = √(k/mv), fv = 39.1927 Hz (docs/model.md).
/// Integrated here with a classical RK4 of the test's own over one period from
/// v = v_eq + δ: v(T/4) = v_eq, v(T/2) = v_eq − δ, v(T) = v_eq + δ.
#[test]
fn eq_4b_axial_dof_vibrates_about_its_static_shortening_at_fv() {
    let sys = system(Kind::Flexible, Law::Nonlinear, samples::paper_model());
    let f = MODEL;
    let (_, c) = f.s_c();
    let mv = (f.w + 4.0 * f.p / 3.0) / f.g;
    let wv = f.w + 1.5 * f.p;
    let v_eq = -wv * c / f.k;
    let omega_v = (f.k / mv).sqrt();
    assert!(rel(omega_v / (2.0 * PI), 39.1927) < 2e-6);
    let vdd = |v: f64, vd: f64| sys.accel(Phase::Rock(Side::Plus), 0.0, &[0.0, v], &[0.0, vd])[1];
    // Equilibrium, to rounding of the gravity term against the stiffness term.
    assert!(vdd(v_eq, 0.0).abs() < 1e-9 * omega_v * omega_v * v_eq.abs());
    let delta = 0.1 * v_eq.abs();
    let period = 2.0 * PI / omega_v;
    let steps = 4000;
    let dt = period / steps as f64;
    let (mut v, mut vd) = (v_eq + delta, 0.0);
    let mut at = Vec::new();
    for i in 1..=steps {
        let k1 = (vd, vdd(v, vd));
        let k2 = (vd + 0.5 * dt * k1.1, vdd(v + 0.5 * dt * k1.0, vd + 0.5 * dt * k1.1));
        let k3 = (vd + 0.5 * dt * k2.1, vdd(v + 0.5 * dt * k2.0, vd + 0.5 * dt * k2.1));
        let k4 = (vd + dt * k3.1, vdd(v + dt * k3.0, vd + dt * k3.1));
        v += dt / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
        vd += dt / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
        if i % (steps / 4) == 0 {
            at.push(v);
        }
    }
    // RK4 at ωv·dt = 2π/4000: phase error ~ (ωv dt)⁴/120 per step, ~1e-9·δ over a period.
    let tol = 1e-8 * delta;
    assert!((at[0] - v_eq).abs() < tol, "v(T/4) − v_eq = {:e}", at[0] - v_eq);
    assert!((at[1] - (v_eq - delta)).abs() < tol, "v(T/2) = {:e}", at[1]);
    assert!((at[2] - v_eq).abs() < tol, "v(3T/4) − v_eq = {:e}", at[2] - v_eq);
    assert!((at[3] - (v_eq + delta)).abs() < tol, "v(T) = {:e}", at[3]);
}

/// The printed Eq. 4a for θ > 0 (σ = +1, where its b sin θ equals the corrected b sin|θ|):
/// I_o θ̈ + [(W + P/2) R sin(θcr − θ) + P(b cos θ + (R/2) sin(θcr − θ))]
///       + [(W + P/2) R cos(θcr − θ) + P(b sin θ + (R/2) cos(θcr − θ))] ẍg/g = 0,
/// with the corrected I_o. The library's compact form −M R_cm[g sin(α − θ) + ẍg cos(α − θ)]/I_o
/// agrees with it to rounding over 0 < θ < α and ground accelerations of either sign.
#[test]
fn eq_4a_corrected_agrees_with_the_printed_form_for_positive_theta() {
    let f = MODEL_WIDE;
    let sys = system(Kind::Rigid, Law::Nonlinear, samples::paper_model_wide());
    let tcr = (f.b / f.h).atan();
    let printed = |theta: f64, ag: f64| {
        let r = f.r();
        let gravity =
            (f.w + f.p / 2.0) * r * (tcr - theta).sin() + f.p * (f.b * theta.cos() + r / 2.0 * (tcr - theta).sin());
        let ground =
            (f.w + f.p / 2.0) * r * (tcr - theta).cos() + f.p * (f.b * theta.sin() + r / 2.0 * (tcr - theta).cos());
        -(gravity + ground * ag / f.g) / f.i_o()
    };
    let alpha = samples::paper_model_wide().alpha();
    let mut worst: f64 = 0.0;
    for i in 1..20 {
        let theta = alpha * i as f64 / 20.0;
        for ag in [-3.0, -0.5, 0.0, 0.7, 2.5] {
            let lib = sys.accel(Phase::Rock(Side::Plus), ag, &[theta, 0.0], &[0.3, 0.0])[0];
            let want = printed(theta, ag);
            // Absolute, against the scale of the terms (they cancel near the
            // quasi-static balance).
            let scale = f.w * f.r() * (1.0 + ag.abs() / f.g) / f.i_o();
            worst = worst.max((lib - want).abs() / scale);
        }
    }
    assert!(worst < 1e-14, "worst difference {worst:e} of the terms' scale");
    // For θ < 0 the corrected law is the mirror image (about O', with the ground reversed);
    // the printed b sin θ would not be.
    let theta = 0.5 * alpha;
    let plus = sys.accel(Phase::Rock(Side::Plus), 0.7, &[theta, 0.0], &[0.0, 0.0])[0];
    let minus = sys.accel(Phase::Rock(Side::Minus), -0.7, &[-theta, 0.0], &[0.0, 0.0])[0];
    assert!(rel(minus, -plus) < 1e-15);
}

/// The impact map from angular momentum about the new pivot (corrected Eqs. 8a, 8b):
/// θ̇⁺/θ̇⁻ = γ = [W(h² − b²) + (2P/3)(h² − 2b²)] / [W(h² + b²) + (P/3)(2h² + 8b²)],
/// 0.949469 for paper-model-wide (docs/model.md, Coefficient of restitution). The ratio is
/// checked at each of the first impacts of a free rocking run of the rigid frame.
#[test]
fn impact_map_from_angular_momentum() {
    let f = MODEL_WIDE;
    let (h2, b2) = (f.h * f.h, f.b * f.b);
    let gamma =
        (f.w * (h2 - b2) + 2.0 * f.p / 3.0 * (h2 - 2.0 * b2)) / (f.w * (h2 + b2) + f.p / 3.0 * (2.0 * h2 + 8.0 * b2));
    assert!((gamma - 0.949469).abs() < 5e-7, "γ = {gamma}");
    let frame = samples::paper_model_wide();
    let sys = system(Kind::Rigid, Law::Nonlinear, frame.clone());
    assert!(rel(sys.restitution(), gamma) < 1e-14);
    let mut history = History::default();
    let theta0 = 0.32 * frame.theta_cr();
    simulate(&sys, &Quiet, Initial::Free { theta0 }, 2.5, &mut history).unwrap();
    let impacts: Vec<_> = history.events.iter().filter(|e| e.kind == EventKind::Impact).collect();
    assert!(impacts.len() >= 3, "{} impacts", impacts.len());
    for e in impacts {
        // The rotation goes on in the same sense about the other foot, slower by γ.
        assert!(
            rel(e.theta_dot_after / e.theta_dot_before, gamma) < 1e-14,
            "at t = {}",
            e.t
        );
        let side = if e.theta_dot_after > 0.0 {
            Side::Plus
        } else {
            Side::Minus
        };
        assert_eq!(e.outcome, Phase::Rock(side));
    }
}

/// The uplift map (sticking to rocking, docs/model.md "State map at uplift"):
/// θ̇⁺ = (h u̇1 + σ b u̇2)/R², v⁺ = (−σ s u1 + c u2) − u_s. Under the ramp ẍg = −g t from
/// rest, u2 ≡ 0 and Eq. 2 has the closed form u1 = A(t − sin ω1t/ω1), u̇1 = A(1 − cos ω1t),
/// A = Ls g/K1; the frame lifts about O when s·u1 = u_c (solved here by Newton). Then
/// θ̇⁺ = h u̇1/R² (not u̇1/h, which would create energy) and v⁺ = −(u_c + u_s).
#[test]
fn uplift_map_from_sticking_to_rocking() {
    let f = MODEL;
    let (s, c) = f.s_c();
    let k1 = 2.0 * f.k * s * s;
    let ls = (f.w + f.p) / f.g;
    let w1 = (k1 / f.ms()).sqrt();
    let amp = ls * f.g / k1;
    let u_c = (f.w + 2.0 * f.p) / (2.0 * f.k * c);
    let u_s = (f.w + f.p) / (2.0 * f.k * c);
    let (u1, u1_dot) = (
        |t: f64| amp * (t - (w1 * t).sin() / w1),
        |t: f64| amp * (1.0 - (w1 * t).cos()),
    );
    let mut t_up: f64 = 0.1;
    for _ in 0..50 {
        t_up -= (s * u1(t_up) - u_c) / (s * u1_dot(t_up));
    }
    let theta_dot = f.h * u1_dot(t_up) / f.r().powi(2);
    let analysis = Analysis {
        dt: 1e-5,
        ..Analysis::default()
    };
    let sys = System::new(&Structure::AFrame(samples::paper_model()), &analysis).unwrap();
    let g = f.g;
    let ground = FnMotion::new(move |t| -g * t, 1.0);
    let mut history = History::default();
    simulate(&sys, &ground, Initial::AtRest, 0.1, &mut history).unwrap();
    let e = &history.events[0];
    assert_eq!(e.kind, EventKind::UpliftPlus);
    // RKN4 at ω1·dt = 3.5e-4 and the event located to 1e-13 s: 1e-9 relative.
    assert!(rel(e.t, t_up) < 1e-9, "t = {}, expected {t_up}", e.t);
    assert!(
        rel(e.theta_dot_after, theta_dot) < 1e-9,
        "θ̇⁺ = {}, expected {theta_dot}",
        e.theta_dot_after
    );
    let after = history
        .samples
        .iter()
        .find(|x| x.t == e.t && x.phase == Phase::Rock(Side::Plus))
        .unwrap();
    assert!(rel(after.v.unwrap(), -(u_c + u_s)) < 1e-9, "v⁺ = {:?}", after.v);
}
