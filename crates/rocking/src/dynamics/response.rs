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
    /// The ground's total reaction on the structure (docs/model.md#reactions), where the run
    /// computes it ([`crate::analysis::Observer::wants_reactions`], and always under a
    /// vertical motion); None otherwise.
    pub reaction: Option<super::reaction::Reaction>,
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
            reaction: None,
            overturning_moment: 0.0,
        };
        let lambda = ag.lambda(self.rotation.inv_g);
        match state.phase {
            Phase::Stick => {
                out.u1 = q[0];
                out.u2 = q[1];
                out.deck_accel = ah + acc[0];
                if let (Some(f), Some(s)) = (&self.flex, &self.sticking) {
                    // The total forces, damping included: b·c·(N_R − N_L) = OM to rounding.
                    let (el, er) = f.foot_deformations(q, qd);
                    let empty = f.emptying(ag);
                    out.axial_force_left = Some(f.k * (empty - el));
                    out.axial_force_right = Some(f.k * (empty - er));
                    out.overturning_moment = f.height * (s.k1 * q[0] + s.c1 * qd[0]);
                }
            }
            Phase::Rest => {
                out.overturning_moment = -self.mass_times_cm_height * ah;
                if let Some(f) = &self.flex {
                    out.axial_force_left = Some(f.n0 * lambda);
                    out.axial_force_right = Some(f.n0 * lambda);
                }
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
        Sample {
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
        Sample {
            deck_accel: ag.h() + l * (thdd * cp + sigma * thd * thd * sp),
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
            reaction: None,
            overturning_moment: sigma * self.om_cr * ag.lambda(self.rotation.inv_g),
        }
    }
}
