//! Output quantities of a state (docs/model.md#outputs): deck absolute acceleration and
//! displacement, column foot-end forces, base overturning moment.

use super::{Phase, Side, State, System, TrigCache};

/// Everything a history row holds. SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time t \[s\].
    pub t: f64,
    /// Ground acceleration ẍg \[m/s²\], positive towards +x.
    pub ground_accel: f64,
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
    /// Foot-end force of the left column, compression positive \[N\] (elastic kinds only).
    pub axial_force_left: Option<f64>,
    /// Foot-end force of the right column, compression positive \[N\] (elastic kinds only).
    pub axial_force_right: Option<f64>,
    /// Base overturning moment OM = b(V_R − V_L) \[N·m\].
    pub overturning_moment: f64,
}

impl System {
    /// The output quantities at time `t` \[s\] of `state`, whose accelerations are `acc`, under
    /// ground acceleration `ag` \[m/s²\].
    pub fn sample(&self, t: f64, ag: f64, state: &State, acc: &[f64; 2]) -> Sample {
        self.sample_cached(t, ag, state, acc, &TrigCache::default())
    }

    /// [`System::sample`] with the sine and cosine of σθ taken from `trig`.
    #[inline(always)]
    pub(crate) fn sample_cached(&self, t: f64, ag: f64, state: &State, acc: &[f64; 2], trig: &TrigCache) -> Sample {
        let (q, qd) = (&state.q, &state.qd);
        let mut out = Sample {
            t,
            ground_accel: ag,
            phase: state.phase,
            theta: 0.0,
            theta_dot: 0.0,
            u1: 0.0,
            u2: 0.0,
            v: None,
            deck_accel: ag,
            axial_force_left: None,
            axial_force_right: None,
            overturning_moment: 0.0,
        };
        match state.phase {
            Phase::Stick => {
                out.u1 = q[0];
                out.u2 = q[1];
                out.deck_accel = ag + acc[0];
                if let (Some(f), Some(s)) = (&self.flex, &self.sticking) {
                    let dl = q[0] * f.sin_theta_cr + q[1] * f.cos_theta_cr;
                    let dr = -q[0] * f.sin_theta_cr + q[1] * f.cos_theta_cr;
                    out.axial_force_left = Some(f.k * (f.u_c - dl));
                    out.axial_force_right = Some(f.k * (f.u_c - dr));
                    out.overturning_moment = f.height * (s.k1 * q[0] + s.c1 * qd[0]);
                }
            }
            Phase::Rest => {
                out.overturning_moment = -self.mass_times_cm_height * ag;
                if let Some(f) = &self.flex {
                    out.axial_force_left = Some(f.n0);
                    out.axial_force_right = Some(f.n0);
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
    /// force `−k v + (P/2) cos φ_v` (φ_v by the axial DOF's law), the other's 0:
    /// [`System::sample_cached`] of the flexible kind rocking, and of a stretch of it.
    #[inline(always)]
    pub(crate) fn flexible_rocking_sample(
        &self,
        sigma: f64,
        (ax, f): (&super::rocking::Axial, &super::FlexConstants),
        (t, ag): (f64, f64),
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
        let support = -f.k * v + 0.5 * f.column_weight * ax.phi(sc).1;
        let (left, right) = if sigma > 0.0 { (0.0, support) } else { (support, 0.0) };
        Sample {
            u2: base.u2 + f.u_s_over_c,
            v: Some(v),
            deck_accel: ag - sigma * vdd * sp + 2.0 * vd * thd * cp + l * (thdd * cp + sigma * thd * thd * sp),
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
    pub(crate) fn rigid_rocking_sample(
        &self,
        sigma: f64,
        (t, ag): (f64, f64),
        state: &State,
        acc: &[f64; 2],
        sc: (f64, f64),
    ) -> Sample {
        let (sp, cp) = self.ref_point_phi(sc);
        let l = self.ref_point_distance;
        let (thd, thdd) = (state.qd[0], acc[0]);
        Sample {
            deck_accel: ag + l * (thdd * cp + sigma * thd * thd * sp),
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
    fn rocking_sample_at(
        &self,
        sigma: f64,
        (t, ag): (f64, f64),
        state: &State,
        (l, sp, cp): (f64, f64, f64),
    ) -> Sample {
        Sample {
            t,
            ground_accel: ag,
            phase: state.phase,
            theta: state.q[0],
            theta_dot: state.qd[0],
            u1: sigma * (self.half_width - l * sp),
            u2: l * cp - self.ref_point_height,
            v: None,
            deck_accel: ag,
            axial_force_left: None,
            axial_force_right: None,
            overturning_moment: sigma * self.om_cr,
        }
    }
}
