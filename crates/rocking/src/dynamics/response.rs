//! Output quantities of a state (docs/model.md#outputs): deck absolute acceleration and
//! displacement, column foot-end forces, base overturning moment.

use super::{GroundAccel, Phase, Side, State, System, TrigCache};

/// Everything a history row holds. SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time t \[s\].
    pub t: f64,
    /// Ground acceleration ẍg \[m/s²\], positive towards +x.
    pub ground_accel: f64,
    /// Vertical ground acceleration a_v \[m/s²\], positive upward; 0 without a vertical motion
    /// (docs/model.md#vertical).
    pub ground_accel_v: f64,
    /// The phase the structure is in at t (sticking, rest, rocking on a side, overturned).
    pub phase: Phase,
    /// Rotation θ \[rad\]; 0 when not rocking.
    pub theta: f64,
    /// Rotation rate θ̇ \[rad/s\].
    pub theta_dot: f64,
    /// Deck horizontal displacement u1 relative to the ground \[m\] (sticking: from static
    /// equilibrium; rocking: σ(b − L sin φ)).
    pub u1: f64,
    /// Deck vertical displacement u2 \[m\] (sticking: from static equilibrium; rocking:
    /// L cos φ − h + u_s/c).
    pub u2: f64,
    /// Axial elongation v of the supporting column \[m\] (flexible rocking only).
    pub v: Option<f64>,
    /// Deck (reference point) absolute horizontal acceleration \[m/s²\].
    pub deck_accel: f64,
    /// Total foot-end axial force of the left column, elastic and damping parts, compression
    /// positive \[N\] (elastic kinds only; docs/model.md#outputs).
    pub axial_force_left: Option<f64>,
    /// Total foot-end axial force of the right column, elastic and damping parts, compression
    /// positive \[N\] (elastic kinds only; docs/model.md#outputs).
    pub axial_force_right: Option<f64>,
    /// The ground's total horizontal reaction on the structure H \[N\], towards +x
    /// (docs/model.md#reactions).
    pub reaction_h: f64,
    /// The ground's total vertical reaction on the structure V \[N\], upward; negative where
    /// the support would have to pull (lift-off, docs/model.md#lift-off).
    pub reaction_v: f64,
    /// The friction coefficient the whole support must supply, |H|/V \[-\] (≥ 0); None where
    /// V ≤ 0.
    pub friction_demand: Option<f64>,
    /// The friction coefficient the most demanding foot must supply, |H_j|/V_j \[-\] (≥ 0): the
    /// whole support's in rocking and for a block; with both feet of the A-frame down, each
    /// foot's from its leg's axial force (about b/h; docs/model.md#reactions). None where a
    /// foot's V_j ≤ 0.
    pub foot_friction_demand: Option<f64>,
    /// Base overturning moment OM = b(V_R − V_L) \[N·m\]; in sticking `b c (N_R − N_L)`, in
    /// rocking σ OM_cr λ, the moment of the weight under g' = λg (docs/model.md#outputs).
    pub overturning_moment: f64,
}

impl System {
    /// The output quantities at time `t` \[s\] of `state`, whose accelerations are `acc`, under
    /// ground acceleration `ag` \[m/s²\] (ẍg as an `f64`, or ẍg and a_v as an [`super::Hv`]).
    pub fn sample<A: GroundAccel>(&self, t: f64, ag: A, state: &State, acc: &[f64; 2]) -> Sample {
        self.sample_cached(t, ag, state, acc, &TrigCache::default())
    }

    /// [`System::sample`] with the sine and cosine of σθ taken from `trig`.
    #[inline(always)]
    pub(crate) fn sample_cached<A: GroundAccel>(
        &self,
        t: f64,
        ag: A,
        state: &State,
        acc: &[f64; 2],
        trig: &TrigCache,
    ) -> Sample {
        let (q, qd) = (&state.q, &state.qd);
        let ah = ag.h();
        let mut out = Sample {
            t,
            ground_accel: ah,
            ground_accel_v: ag.v(),
            phase: state.phase,
            theta: 0.0,
            theta_dot: 0.0,
            u1: 0.0,
            u2: 0.0,
            v: None,
            deck_accel: ah,
            axial_force_left: None,
            axial_force_right: None,
            reaction_h: 0.0,
            reaction_v: 0.0,
            friction_demand: None,
            foot_friction_demand: None,
            overturning_moment: 0.0,
        };
        let lambda = ag.lambda(self.rotation.inv_g);
        let hv = (ah, ag.v());
        match state.phase {
            Phase::Stick => {
                out.u1 = q[0];
                out.u2 = q[1];
                out.deck_accel = ah + acc[0];
                if let (Some(f), Some(s)) = (&self.flex, &self.sticking) {
                    // The total forces, damping included: b·c·(N_R − N_L) = OM to rounding.
                    let (el, er) = f.foot_deformations(q, qd);
                    let empty = f.emptying(ag);
                    let (nl, nr) = (f.k * (empty - el), f.k * (empty - er));
                    out.axial_force_left = Some(nl);
                    out.axial_force_right = Some(nr);
                    out.overturning_moment = f.height * (s.k1 * q[0] + s.c1 * qd[0]);
                    let r = self.sticking_reaction(hv, acc);
                    out.set_reaction(r, self.foot_friction(r, (nl, nr)));
                }
            }
            Phase::Rest => {
                out.overturning_moment = -self.mass_times_cm_height * ah;
                if let Some(f) = &self.flex {
                    out.axial_force_left = Some(f.n0 * lambda);
                    out.axial_force_right = Some(f.n0 * lambda);
                }
                let r = self.rest_reaction(hv);
                let legs = self.rest_leg_forces(r.1, out.overturning_moment);
                let foot = match self.reaction.legs {
                    Some(_) => self.foot_friction(r, legs),
                    None => super::reaction::friction(r.0, r.1),
                };
                out.set_reaction(r, foot);
            }
            Phase::Rock(_) | Phase::Overturned => {
                let sigma = match state.phase {
                    Phase::Rock(side) => side.sigma(),
                    _ => Side::of(q[0]).sigma(),
                };
                return match (&self.axial, &self.flex) {
                    (Some(ax), Some(f)) => self.flexible_rocking_sample(sigma, (ax, f), (t, ag), state, acc, trig),
                    _ => self.rigid_rocking_sample(sigma, (t, ag), state, acc, trig.sin_cos(sigma * q[0])),
                };
            }
        }
        out
    }

    /// The sample of the flexible frame rocking on side σ = `sigma` (docs/model.md#outputs),
    /// whose axial DOF is `ax` and elastic constants `f`: with L = R + v and φ = φ0 − σθ,
    /// `u1 = σ(b − L sin φ)`, `u2 = L cos φ − h + u_s/c`, the deck acceleration
    /// `ẍg − σv̈ sin φ + 2v̇θ̇ cos φ + L(θ̈ cos φ + σθ̇² sin φ)`, and the supporting column's
    /// total force `−k v − Cv v̇ + (P/2) cos φ_v` (φ_v by the axial DOF's law), the other's 0:
    /// [`System::sample_cached`] of the flexible kind rocking, and of a stretch of it.
    #[inline(always)]
    pub(crate) fn flexible_rocking_sample<A: GroundAccel>(
        &self,
        sigma: f64,
        (ax, f): (&super::rocking::Axial, &super::FlexConstants),
        (t, ag): (f64, A),
        state: &State,
        acc: &[f64; 2],
        trig: &TrigCache,
    ) -> Sample {
        let (thd, thdd) = (state.qd[0], acc[0]);
        let (v, vd, vdd) = (state.q[1], state.qd[1], acc[1]);
        let sc = trig.sin_cos(sigma * state.q[0]);
        let (sp, cp) = self.ref_point_phi(sc);
        let l = self.ref_point_distance + v;
        let base = self.rocking_sample_at(sigma, (t, ag), state, (l, sp, cp));
        // Half the column's own weight, λ times under a vertical motion.
        let elastic = -f.k * v + 0.5 * f.column_weight * ag.lambda(ax.inv_g) * ax.phi(sc).1;
        // The total force, −Cv v̇ included; undamped (cv = 0) the term is skipped, which
        // keeps the undamped rocking loop's code as it was.
        let support = if ax.cv == 0.0 { elastic } else { elastic - ax.cv * vd };
        let (left, right) = if sigma > 0.0 { (0.0, support) } else { (support, 0.0) };
        let rigid = self.rigid_rocking_reaction(sigma, (ag.h(), ag.v()), (thd, thdd), sc);
        let axial = self.axial_reaction(sigma, (v, vd, vdd), (thd, thdd), (sp, cp));
        let (h, vr) = (rigid.0 + axial.0, rigid.1 + axial.1);
        let demand = super::reaction::friction(h, vr);
        Sample {
            reaction_h: h,
            reaction_v: vr,
            friction_demand: demand,
            foot_friction_demand: demand,
            u2: base.u2 + f.u_s_over_c,
            v: Some(v),
            deck_accel: ag.h() - sigma * vdd * sp + 2.0 * vd * thd * cp + l * (thdd * cp + sigma * thd * thd * sp),
            axial_force_left: Some(left),
            axial_force_right: Some(right),
            ..base
        }
    }

    /// The sample of a structure without an axial DOF rocking on side σ = `sigma`
    /// (docs/model.md#outputs): L = R, so the deck acceleration is
    /// `ẍg + R(θ̈ cos φ + σθ̇² sin φ)` and the displacement `u1 = σ(b − R sin φ)`,
    /// `u2 = R cos φ − h`, with φ = φ0 − σθ: [`System::sample_cached`] of a structure without
    /// an axial DOF, and of a stretch of its rocking, whose loop knows that at compile time.
    /// `sc` = (sin σθ, cos σθ).
    #[inline(always)]
    pub(crate) fn rigid_rocking_sample<A: GroundAccel>(
        &self,
        sigma: f64,
        (t, ag): (f64, A),
        state: &State,
        acc: &[f64; 2],
        sc: (f64, f64),
    ) -> Sample {
        let (sp, cp) = self.ref_point_phi(sc);
        let l = self.ref_point_distance;
        let (thd, thdd) = (state.qd[0], acc[0]);
        let (h, v) = self.rigid_rocking_reaction(sigma, (ag.h(), ag.v()), (thd, thdd), sc);
        let demand = super::reaction::friction(h, v);
        Sample {
            deck_accel: ag.h() + l * (thdd * cp + sigma * thd * thd * sp),
            reaction_h: h,
            reaction_v: v,
            friction_demand: demand,
            foot_friction_demand: demand,
            ..self.rocking_sample_at(sigma, (t, ag), state, (l, sp, cp))
        }
    }

    /// (sin φ, cos φ) of the reference point's angle φ = φ0 − σθ, given (sin σθ, cos σθ).
    #[inline(always)]
    pub(super) fn ref_point_phi(&self, (sq, cq): (f64, f64)) -> (f64, f64) {
        let (s0, c0) = self.ref_point_angle_sin_cos;
        (s0 * cq - c0 * sq, c0 * cq + s0 * sq)
    }

    /// What a rocking sample has by the geometry alone, the reference point at distance
    /// L = `l` \[m\] from the foot at the angle φ, (sin φ, cos φ) = (`sp`, `cp`): θ, θ̇,
    /// `u1 = σ(b − L sin φ)`, `u2 = L cos φ − h`, OM = σ OM_cr; the deck acceleration ẍg
    /// and no axial DOF or column forces, which the rocking samples give.
    #[inline(always)]
    fn rocking_sample_at<A: GroundAccel>(
        &self,
        sigma: f64,
        (t, ag): (f64, A),
        state: &State,
        (l, sp, cp): (f64, f64, f64),
    ) -> Sample {
        Sample {
            t,
            ground_accel: ag.h(),
            ground_accel_v: ag.v(),
            phase: state.phase,
            theta: state.q[0],
            theta_dot: state.qd[0],
            u1: sigma * (self.half_width - l * sp),
            u2: l * cp - self.ref_point_height,
            v: None,
            deck_accel: ag.h(),
            axial_force_left: None,
            axial_force_right: None,
            reaction_h: 0.0,
            reaction_v: 0.0,
            friction_demand: None,
            foot_friction_demand: None,
            overturning_moment: sigma * self.om_cr * ag.lambda(self.rotation.inv_g),
        }
    }
}

impl Sample {
    /// Sets the reaction (H, V) \[N\], its friction demand and the feet's `foot` \[-\].
    #[inline(always)]
    fn set_reaction(&mut self, (h, v): (f64, f64), foot: Option<f64>) {
        self.reaction_h = h;
        self.reaction_v = v;
        self.friction_demand = super::reaction::friction(h, v);
        self.foot_friction_demand = foot;
    }
}

#[cfg(test)]
mod tests {
    use crate::dynamics::State;
    use crate::prelude::*;
    use crate::samples;

    /// Damped sticking and fixed-base runs: on every sticking row OM = b(V_R − V_L) with
    /// V_j = c N_j, the vertical part of the total column force (docs/model.md#outputs):
    /// b c (N_R − N_L) = h(K1 u1 + C1 u̇1). The two sides are computed differently (OM from
    /// Eq. 2's restoring and damping forces, N_j from the total foot-end deformations), so
    /// they agree to the rounding of N_j ≈ N0: 1e-14·b c (|N_R| + |N_L|).
    #[test]
    fn damped_moment_is_b_times_the_difference_of_the_foot_reactions() {
        let damping = Damping {
            sticking_horizontal: 0.05,
            sticking_vertical: 0.02,
            rocking_axial: 0.02,
        };
        let frame = samples::paper_model();
        let (b, c) = (frame.half_width, frame.cos_cr());
        // 0.09 g sticks throughout (a_up = 0.1009 g), 0.2 g rocks and sticks again.
        let cases = [(Kind::Flexible, 0.09), (Kind::Flexible, 0.2), (Kind::Fixed, 0.2)];
        for (kind, pga) in cases {
            let ground = Harmonic::new(pga * 9.81, 3.0, 2.0, 0.0).unwrap();
            let analysis = Analysis {
                kind,
                damping,
                dt: 5e-4,
                ..Analysis::default()
            };
            let sys = System::new(&Structure::AFrame(frame.clone()), &analysis).unwrap();
            let mut history = History::default();
            simulate(&sys, &ground, Initial::AtRest, 2.0, &mut history).unwrap();
            let mut rows = 0;
            let mut damped = false;
            for x in history.samples.iter().filter(|x| x.phase == Phase::Stick) {
                let (l, r) = (x.axial_force_left.unwrap(), x.axial_force_right.unwrap());
                let from_forces = b * c * (r - l);
                let tol = 1e-14 * b * c * (l.abs() + r.abs());
                assert!(
                    (x.overturning_moment - from_forces).abs() <= tol,
                    "{kind:?} t = {}: OM = {}, b c (N_R − N_L) = {from_forces}",
                    x.t,
                    x.overturning_moment
                );
                // The damping part is not negligible here: the elastic forces alone miss.
                let elastic = 2.0 * frame.column_stiffness.unwrap() * frame.sin_cr() * x.u1 * b * c;
                damped |= (x.overturning_moment - elastic).abs() > 1e3 * tol;
                rows += 1;
            }
            assert!(rows > 100, "{kind:?}: {rows} sticking rows");
            assert!(damped, "{kind:?}: the damping force never showed");
        }
    }

    /// The supporting column's total force in rocking includes Cv v̇
    /// (docs/model.md#outputs): N = −k v − Cv v̇ + (P/2) cos φ, checked on a damped flexible
    /// free-rocking row against the formula with the row's own v and the state's v̇.
    #[test]
    fn damped_support_force_includes_the_axial_damping_force() {
        let analysis = Analysis {
            damping: Damping {
                rocking_axial: 0.05,
                ..Damping::default()
            },
            ..Analysis::default()
        };
        let frame = samples::paper_model();
        let sys = System::new(&Structure::AFrame(frame.clone()), &analysis).unwrap();
        let k = frame.column_stiffness.unwrap();
        let mv = frame.axial_mass();
        let cv = 2.0 * 0.05 * mv * (k / mv).sqrt();
        let (theta, v, vd) = (0.01, -2e-4, 3e-3);
        let state = State {
            phase: Phase::Rock(Side::Plus),
            q: [theta, v],
            qd: [0.0, vd],
        };
        let acc = sys.accel(state.phase, 0.0, &state.q, &state.qd);
        let x = sys.sample(0.0, 0.0, &state, &acc);
        let phi = frame.theta_cr() - theta;
        let expected = -k * v - cv * vd + 0.5 * frame.column_weight * phi.cos();
        assert!(
            (x.axial_force_right.unwrap() - expected).abs() < 1e-12 * k * v.abs(),
            "{x:?}"
        );
        assert_eq!(x.axial_force_left, Some(0.0));
    }
}
