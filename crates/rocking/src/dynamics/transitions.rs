//! Event functions (normalised, docs/model.md#events) and the state maps applied at each event
//! (§2.4, §2.5). Each event fires when its function is ≤ 0 at the start of a step and > 0
//! at its end.
//!
//! | phase | event | g | side entered |
//! |---|---|---|---|
//! | stick | `uplift+` | (e_L − u_c)/u_c, e_L = u1 s + u2 c + τ1 u̇1 + τ2 u̇2 | rock+ |
//! | stick | `uplift-` | (e_R − u_c)/u_c, e_R = −u1 s + u2 c − τ1 u̇1 + τ2 u̇2 | rock- |
//!
//! e_j is the total foot-end deformation, N_j = k(u_c − e_j) the total column force, damping
//! included (τ1 = C1/(2ks), τ2 = C2/(2kc); e_j = d_j undamped): a foot lifts when its total
//! force reaches zero (docs/model.md#uplift).
//! | rest | `uplift+` / `uplift-` | (∓ẍg − λa_up)/a_up | rock± |
//!
//! Under a vertical ground motion (λ = 1 + a_v/g) u_c becomes u_c + a_v(u_c − u_s)/g, and
//! the rigid threshold λa_up = g' tan α (docs/model.md#vertical-uplift).
//! | rock± | `impact` | −σθ/θ_ov (−σθ/α for `fall`) | stick, rest or rock∓ |
//! | rock± | `overturn` | (σθ − θ_ov)/θ_ov, θ_ov = α, θcr or π/2 (`fall`) | overturned |
//!
//! The θ extremum (σθ̇ changing sign) is located the same way but only recorded.

use super::{GroundAccel, Phase, Side, State, System, REST_THETA_DOT};
use crate::model::Kind;

/// What happened at an event.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EventKind {
    /// Uplift of the left foot: rocking about O (θ > 0) begins.
    UpliftPlus,
    /// Uplift of the right foot: rocking about O' (θ < 0) begins.
    UpliftMinus,
    /// θ reaches 0: the lifted foot lands.
    Impact,
    /// |θ| reaches the overturning angle.
    Overturn,
    /// The structure has come to rest.
    Rest,
}

/// An event located inside a step and applied there: every [`EventKind`] but coming to
/// rest, which the loop decides at a grid time.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum StepEvent {
    /// See [`EventKind::UpliftPlus`].
    UpliftPlus,
    /// See [`EventKind::UpliftMinus`].
    UpliftMinus,
    /// See [`EventKind::Impact`].
    Impact,
    /// See [`EventKind::Overturn`].
    Overturn,
}

impl StepEvent {
    /// The kind recorded for it.
    pub(crate) fn kind(self) -> EventKind {
        match self {
            StepEvent::UpliftPlus => EventKind::UpliftPlus,
            StepEvent::UpliftMinus => EventKind::UpliftMinus,
            StepEvent::Impact => EventKind::Impact,
            StepEvent::Overturn => EventKind::Overturn,
        }
    }
}

impl EventKind {
    /// The name used in `events.csv`.
    pub fn name(self) -> &'static str {
        match self {
            EventKind::UpliftPlus => "uplift+",
            EventKind::UpliftMinus => "uplift-",
            EventKind::Impact => "impact",
            EventKind::Overturn => "overturn",
            EventKind::Rest => "rest",
        }
    }
}

/// The values of the event functions of a phase: up to two (kind, g, dg/dt).
pub(crate) type EventValues = [Option<(StepEvent, f64, f64)>; 2];

impl System {
    /// The event functions of `state.phase` at ground acceleration `ag` and accelerations `acc`.
    /// dg/dt is NaN where it depends on the ground's rate of change.
    #[inline(always)]
    pub(crate) fn event_values<A: GroundAccel>(&self, state: &State, acc: &[f64; 2], ag: A) -> EventValues {
        match state.phase {
            Phase::Stick => match (&self.flex, self.analysis().kind) {
                (Some(f), Kind::Flexible) => {
                    let inv = self.inv_u_c;
                    let empty = f.emptying(ag);
                    // The total foot-end deformations and their rates (q̇, q̈ in place of q, q̇).
                    // Under a vertical motion the threshold moves too, at ȧ_v(u_c − u_s)/g, which
                    // is left out: u_c − u_s = P/(2kc) is some 1e-2 of u_c, and the locator
                    // keeps its bracket whatever the slope.
                    let (dl, dr) = f.foot_deformations(&state.q, &state.qd);
                    let (rl, rr) = f.foot_deformations(&state.qd, acc);
                    [
                        Some((StepEvent::UpliftPlus, (dl - empty) * inv, rl * inv)),
                        Some((StepEvent::UpliftMinus, (dr - empty) * inv, rr * inv)),
                    ]
                }
                _ => [None, None],
            },
            Phase::Rest => {
                let (a, inv) = (self.rest_threshold(ag), self.inv_a_up);
                let ah = ag.h();
                [
                    Some((StepEvent::UpliftPlus, (-ah - a) * inv, f64::NAN)),
                    Some((StepEvent::UpliftMinus, (ah - a) * inv, f64::NAN)),
                ]
            }
            Phase::Rock(side) => {
                let (si, s) = (side.sigma() * self.inv_theta_impact, side.sigma() * self.inv_theta_ov);
                let (th, thd) = (state.q[0], state.qd[0]);
                [
                    Some((StepEvent::Impact, -si * th, -si * thd)),
                    Some((StepEvent::Overturn, s * th - 1.0, s * thd)),
                ]
            }
            Phase::Overturned => [None, None],
        }
    }

    /// The values g of [`System::event_values`] alone, −∞ where a phase has no such event
    /// (it never crosses): what the loop compares at every step.
    #[inline(always)]
    pub(crate) fn event_g<A: GroundAccel>(&self, state: &State, ag: A) -> [f64; 2] {
        const NONE: f64 = f64::NEG_INFINITY;
        match state.phase {
            Phase::Stick => match (&self.flex, self.axial.is_some()) {
                (Some(f), true) => {
                    let inv = self.inv_u_c;
                    let empty = f.emptying(ag);
                    let (dl, dr) = f.foot_deformations(&state.q, &state.qd);
                    [(dl - empty) * inv, (dr - empty) * inv]
                }
                _ => [NONE, NONE],
            },
            Phase::Rest => {
                let (a, inv) = (self.rest_threshold(ag), self.inv_a_up);
                let ah = ag.h();
                [(-ah - a) * inv, (ah - a) * inv]
            }
            Phase::Rock(side) => self.rocking_event_g(side.sigma(), state.q[0]),
            Phase::Overturned => [NONE, NONE],
        }
    }

    /// [`System::event_g`] of rocking on side σ = `sigma` at θ = `theta` \[rad\]: the impact
    /// function −σθ/θ_ov (or /α) and the overturn function σθ/θ_ov − 1.
    #[inline(always)]
    pub(crate) fn rocking_event_g(&self, sigma: f64, theta: f64) -> [f64; 2] {
        let (si, s) = (sigma * self.inv_theta_impact, sigma * self.inv_theta_ov);
        [-si * theta, s * theta - 1.0]
    }

    /// The extremum function −σθ̇ of a rocking phase and its rate −σθ̈, given θ̈ = `acc[0]`.
    #[inline]
    pub(crate) fn extremum_value(&self, state: &State, acc: &[f64; 2]) -> Option<(f64, f64)> {
        match state.phase {
            Phase::Rock(side) => {
                let s = side.sigma();
                Some((-s * state.qd[0], -s * acc[0]))
            }
            _ => None,
        }
    }

    /// The state entered at an uplift on `side` from `state` (stick or rest) (§2.5):
    /// θ = 0, θ̇ = (h u̇1 + σ b u̇2)/R², v = (−σ s u1 + c u2) − u_s, v̇ = −σ s u̇1 + c u̇2.
    pub(crate) fn uplift(&self, state: &State, side: Side) -> State {
        let sigma = side.sigma();
        match (state.phase, &self.flex) {
            (Phase::Stick, Some(f)) => {
                let (q, qd) = (&state.q, &state.qd);
                let r2 = self.ref_point_distance * self.ref_point_distance;
                let theta_dot = (f.height * qd[0] + sigma * self.half_width * qd[1]) / r2;
                let v = (-sigma * f.sin_theta_cr * q[0] + f.cos_theta_cr * q[1]) - f.u_s;
                let vd = -sigma * f.sin_theta_cr * qd[0] + f.cos_theta_cr * qd[1];
                State {
                    phase: Phase::Rock(side),
                    q: [0.0, v],
                    qd: [theta_dot, vd],
                }
            }
            _ => State {
                phase: Phase::Rock(side),
                q: [0.0, 0.0],
                qd: [0.0, 0.0],
            },
        }
    }

    /// The state after an impact from `state` (rocking on side σ, θ = 0) (§2.4).
    ///
    /// Flexible: the trial sticking state `u1 = σ(u_c − u_s − v⁻)/(2s)`,
    /// `u2 = (u_c + u_s + v⁻)/(2c)`, `u̇1 = hθ̇⁻`, `u̇2 = 0` is kept if its free horizontal
    /// swing stays below the uplift threshold, `s·√(u1² + (u̇1/ω1)²) < u_c`, and the
    /// formerly supporting column's total force (damping included) is not tensile; otherwise the
    /// frame rocks on about the other foot with `θ̇⁺ = γθ̇⁻`, `v⁺ = Pc/(2k)`, `v̇⁺ = 0`.
    /// Rigid: always rocks on with γ, or comes to rest if |θ̇⁺| < 1e-9 rad/s. With γ ≤ 0
    /// the impact ends the rocking: the flexible frame sticks at rest in its static
    /// equilibrium (u = u̇ = 0), a rigid structure comes to rest
    /// (docs/model.md#restitution-nonpositive).
    ///
    /// Under a vertical motion the landing column's zero foot force makes v⁺ = λPc/(2k), and
    /// the trial state's column is emptied at u_c + a_v(u_c − u_s)/g, with λ and a_v of `ag`
    /// at the impact (docs/model.md#vertical-impact).
    pub(crate) fn impact<A: GroundAccel>(&self, state: &State, ag: A) -> State {
        let Phase::Rock(side) = state.phase else {
            return *state;
        };
        let sigma = side.sigma();
        let thd = state.qd[0];
        if let (Some(f), Some(_)) = (&self.flex, &self.axial) {
            if self.impact_ends_rocking {
                // γ ≤ 0: the rocking's motion ends in the impact; the frame sticks in its
                // static equilibrium, as a rigid one comes to rest
                // (docs/model.md#restitution-nonpositive).
                return State {
                    phase: Phase::Stick,
                    q: [0.0, 0.0],
                    qd: [0.0, 0.0],
                };
            }
            let v = state.q[1];
            let u_c = f.emptying(ag);
            let u1 = sigma * (u_c - f.u_s - v) / (2.0 * f.sin_theta_cr);
            let u2 = (u_c + f.u_s + v) / (2.0 * f.cos_theta_cr);
            let u1d = f.height * thd;
            let amp = u1.hypot(u1d / f.omega1);
            // The formerly supporting column's total force, damping included, must not be
            // tensile: otherwise that foot lifts at once (docs/model.md#impact-outcome).
            let (el, er) = f.foot_deformations(&[u1, u2], &[u1d, 0.0]);
            let support_holds = (if sigma > 0.0 { er } else { el }) <= u_c;
            if f.sin_theta_cr * amp < u_c && support_holds {
                return State {
                    phase: Phase::Stick,
                    q: [u1, u2],
                    qd: [u1d, 0.0],
                };
            }
            return State {
                phase: Phase::Rock(side.flip()),
                q: [0.0, f.v_land * ag.lambda(self.rotation.inv_g)],
                qd: [self.gamma * thd, 0.0],
            };
        }
        let after = self.gamma * thd;
        if self.impact_ends_rocking || after.abs() < REST_THETA_DOT {
            State {
                phase: Phase::Rest,
                q: [0.0, 0.0],
                qd: [0.0, 0.0],
            }
        } else {
            State {
                phase: Phase::Rock(side.flip()),
                q: [0.0, 0.0],
                qd: [after, 0.0],
            }
        }
    }

    /// The state released from rest at θ0 \[rad\] (docs/model.md#free-release): `θ = θ0`, `θ̇ = 0`, and
    /// for the flexible frame the supporting leg in static equilibrium,
    /// `v = −Wv cos φ/k` (φ = θcr − |θ0| for the nonlinear law, θcr for the linear one).
    /// Under a vertical motion, with λ of `ag` at the release: v = −λWv cos φ/k.
    pub(crate) fn released<A: GroundAccel>(&self, theta0: f64, ag: A) -> State {
        let v0 = match &self.axial {
            Some(a) => -a.wv * ag.lambda(a.inv_g) * a.phi(theta0.abs().sin_cos()).1 / a.k,
            None => 0.0,
        };
        State {
            phase: Phase::Rock(Side::of(theta0)),
            q: [theta0, v0],
            qd: [0.0, 0.0],
        }
    }

    /// The rigid uplift threshold from rest λ a_up = g' tan α \[m/s²\] (g'α under Housner's
    /// law), 0 where g' ≤ 0: without weight nothing holds the structure down, and with
    /// g' < 0 the support would have to pull (lift-off, docs/model.md#lift-off), which the
    /// model does not follow; the structure stays at rest unless a horizontal push turns it.
    #[inline(always)]
    pub(crate) fn rest_threshold<A: GroundAccel>(&self, ag: A) -> f64 {
        if A::VERTICAL {
            self.a_up_rigid * ag.lambda(self.rotation.inv_g).max(0.0)
        } else {
            self.a_up_rigid
        }
    }

    /// The side on which a rigid structure at rest uplifts at once under `ag` \[m/s²\], if any:
    /// `−σ ẍg > λ a_up`.
    pub(crate) fn immediate_uplift<A: GroundAccel>(&self, ag: A) -> Option<Side> {
        let (ah, a) = (ag.h(), self.rest_threshold(ag));
        if -ah > a {
            Some(Side::Plus)
        } else if ah > a {
            Some(Side::Minus)
        } else {
            None
        }
    }

    /// Whether a sticking state is still: the amplitudes of its free vibration in both modes
    /// are below 1e-6 u_c at the foot (so no uplift is possible and nothing is moving).
    pub(crate) fn sticking_is_still(&self, state: &State) -> bool {
        match &self.flex {
            Some(f) => {
                let a1 = state.q[0].hypot(state.qd[0] / f.omega1);
                let a2 = state.q[1].hypot(state.qd[1] / f.omega2);
                f.sin_theta_cr * a1 + f.cos_theta_cr * a2 < 1e-6 * f.u_c
            }
            None => true,
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::analysis::convergence::relative_change as rel;
    use crate::dynamics::test_frames::{system, MODEL, MODEL_WIDE};
    use crate::excitation::FnMotion;
    use crate::prelude::*;
    use crate::samples;

    /// The impact map from angular momentum about the new pivot (corrected Eqs. 8a, 8b):
    /// θ̇⁺/θ̇⁻ = γ = [W(h² − b²) + (2P/3)(h² − 2b²)] / [W(h² + b²) + (P/3)(2h² + 8b²)],
    /// 0.949469 for paper-model-wide (docs/model.md, Coefficient of restitution). The ratio is
    /// checked at each of the first impacts of a free rocking run of the rigid frame.
    #[test]
    fn impact_map_from_angular_momentum() {
        let f = MODEL_WIDE;
        let (h2, b2) = (f.h * f.h, f.b * f.b);
        let gamma = (f.w * (h2 - b2) + 2.0 * f.p / 3.0 * (h2 - 2.0 * b2))
            / (f.w * (h2 + b2) + f.p / 3.0 * (2.0 * h2 + 8.0 * b2));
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

    /// γ ≤ 0 (docs/model.md#restitution-nonpositive): the squat pier h = b = 1 m, W = 2e6 N,
    /// P = 1e5 N has γ = 1 − 2Mb²/I_o = −1/65 (the corrected Eq. 9 with r = h/b = 1 and
    /// W/P = 20: −(2/3)/(40 + 10/3)). Released from θ0 it lands once, with θ̇⁺ = 0: the rigid
    /// frame comes to rest, the flexible one sticks at rest; no rotation reversal follows.
    #[test]
    fn impact_with_nonpositive_restitution_ends_the_rocking() {
        let (w, p, h, b) = (2e6, 1e5, 1.0, 1.0);
        let squat = AFrame::new(h, b, w, p).unwrap().with_stiffness(5e9).unwrap();
        for kind in [Kind::Rigid, Kind::Flexible] {
            let sys = system(kind, Law::Nonlinear, squat.clone());
            // The rule's own value is kept and reported, with the flag.
            assert!(
                (sys.restitution() + 1.0 / 65.0).abs() < 1e-15,
                "γ = {}",
                sys.restitution()
            );
            assert!(sys.impact_ends_rocking());
            let mut history = History::default();
            let theta0 = 0.5 * squat.theta_cr();
            let s = simulate(&sys, &Quiet, Initial::Free { theta0 }, 2.0, &mut history).unwrap();
            assert!(s.impact_ends_rocking);
            let impacts: Vec<_> = history.events.iter().filter(|e| e.kind == EventKind::Impact).collect();
            // Every impact ends the rocking at once: never an impact that rocks on.
            let expected = if kind == Kind::Rigid { Phase::Rest } else { Phase::Stick };
            for e in &impacts {
                assert_eq!(
                    (e.theta_dot_after, e.outcome),
                    (0.0, expected),
                    "{kind:?} at t = {}",
                    e.t
                );
            }
            // One impact, then at rest for good: θ = 0 on every later row, and the flexible
            // frame in its static equilibrium (u1 = u2 = 0), so the run ends at rest then.
            assert_eq!(impacts.len(), 1, "{:?}", history.events);
            let first = impacts[0];
            let later: Vec<_> = history.samples.iter().filter(|x| x.t > first.t).collect();
            assert!(later.iter().all(|x| x.theta == 0.0 && x.u1 == 0.0 && x.u2 == 0.0));
            assert!(matches!(s.outcome, Outcome::AtRest { .. }), "{:?}", s.outcome);
        }
        // The fixed-base twin never impacts: no flag.
        assert!(!system(Kind::Fixed, Law::Nonlinear, squat).impact_ends_rocking());
    }

    /// With damping a foot lifts when its total force, damping included, reaches zero
    /// (docs/model.md#uplift): on the row just before each uplift, N_j = 0 for the lifting
    /// column to the event's location (1e-13 s, times the force's rate: 1e-6 N_0 here).
    #[test]
    fn damped_uplift_when_the_total_foot_force_reaches_zero() {
        let analysis = Analysis {
            damping: Damping {
                sticking_horizontal: 0.05,
                sticking_vertical: 0.02,
                rocking_axial: 0.02,
            },
            dt: 1e-4,
            ..Analysis::default()
        };
        let frame = samples::paper_model();
        let n0 = frame.n0();
        let sys = System::new(&Structure::AFrame(frame), &analysis).unwrap();
        let ground = Harmonic::new(0.2 * 9.81, 3.0, 1.0, 0.0).unwrap();
        let mut history = History::default();
        simulate(&sys, &ground, Initial::AtRest, 1.0, &mut history).unwrap();
        let mut uplifts = 0;
        for e in history
            .events
            .iter()
            .filter(|e| matches!(e.kind, EventKind::UpliftPlus | EventKind::UpliftMinus))
        {
            let before = history
                .samples
                .iter()
                .find(|x| x.t == e.t && x.phase == Phase::Stick)
                .expect("the row before the uplift");
            let lifting = match e.kind {
                EventKind::UpliftPlus => before.axial_force_left.unwrap(),
                _ => before.axial_force_right.unwrap(),
            };
            assert!(lifting.abs() < 1e-6 * n0, "N = {lifting} N at t = {}", e.t);
            uplifts += 1;
        }
        assert!(uplifts >= 1, "{uplifts} uplifts");
    }
}
