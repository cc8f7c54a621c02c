//! The ground's total reaction on the structure, (H, V) \[N\] (H towards +x, V upward), from
//! the rate of the structure's total momentum in each phase (docs/model.md#reactions), the
//! friction it asks of the support, and the momentum itself, whose jump at an impact is the
//! impulse the support delivers.
//!
//! With M the total mass, a_h and a_v the ground's accelerations and g' = g + a_v:
//!
//! * rest (rigid): `H = M a_h`, `V = M g'`;
//! * sticking (elastic frame, and the fixed-base twin): `H = M a_h + Ls ü1`, `V = M g' + Ls ü2`
//!   (the deck moves with u, a point of a column at the fraction λ of its length with λu);
//! * rocking on side σ, the centre of mass at R_cm and the angle φc = α − σθ from the pivot:
//!   `H = M[a_h + R_cm(θ̈ cos φc + σθ̇² sin φc)]`, `V = M[g' + R_cm(σθ̈ sin φc − θ̇² cos φc)]`;
//!   the flexible frame adds (Wv/g)·d²(v e)/dt², e = (−σ sin φ, cos φ) the supporting leg's
//!   direction, for the masses that its elongation v carries.

use super::{GroundAccel, Side, State, System, TrigCache};
use crate::dynamics::Phase;

/// The friction coefficient a reaction (H, V) asks of the support, |H|/V \[-\]; None where
/// V ≤ 0 (the support would have to pull).
#[inline(always)]
pub fn friction(h: f64, v: f64) -> Option<f64> {
    (v > 0.0).then(|| h.abs() / v)
}

/// The ground's reaction on the structure at one instant. SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reaction {
    /// The total horizontal reaction H \[N\], towards +x.
    pub h: f64,
    /// The total vertical reaction V \[N\], upward; negative where the support would have to
    /// pull (docs/model.md#lift-off).
    pub v: f64,
    /// The horizontal reaction on the most demanding foot H_j \[N\]: the whole support's in
    /// rocking and for a block; with both feet of the A-frame down, the less compressed
    /// leg's thrust (docs/model.md#reactions).
    pub foot_h: f64,
    /// The vertical reaction on that foot V_j \[N\], upward.
    pub foot_v: f64,
}

impl Reaction {
    /// The friction coefficient the whole support must supply, |H|/V \[-\] (≥ 0); None where
    /// V ≤ 0.
    pub fn friction_demand(&self) -> Option<f64> {
        friction(self.h, self.v)
    }
    /// The friction coefficient the most demanding foot must supply, |H_j|/V_j \[-\] (≥ 0):
    /// b/h with both feet of the A-frame down; None where that foot's V_j ≤ 0.
    pub fn foot_friction_demand(&self) -> Option<f64> {
        friction(self.foot_h, self.foot_v)
    }
}

/// The constants of the reactions, compiled once (docs/model.md#reactions).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ReactionConstants {
    /// M \[kg\].
    pub mass: f64,
    /// M R_cm \[kg·m\].
    pub mass_times_cm_distance: f64,
    /// R_cm \[m\]: the distance from a foot to the centre of mass.
    pub cm_distance: f64,
    /// (sin α, cos α) of the centre of mass seen from a foot at rest \[-\].
    pub cm_angle_sin_cos: (f64, f64),
    /// Ls \[kg\]: the load mass of the sticking frame (elastic kinds; 0 otherwise).
    pub load_mass: f64,
    /// Wv/g \[kg\]: the mass that the supporting leg's elongation carries (flexible kind; 0
    /// otherwise).
    pub axial_load_mass: f64,
    /// (sin θcr, cos θcr) of the A-frame's legs, for the share of each foot; None for a block,
    /// whose base is one contact.
    pub legs: Option<(f64, f64)>,
    /// Whether V < 0 means lift-off: for a rigid structure, whose contact is its pivot or
    /// its base. The flexible frame's contact is its supporting column's foot force (its V
    /// also holds the columns' own inertia, and dips below 0 by some P/W of the weight as a
    /// column lands with no force); the fixed-base pier is bolted down (docs/model.md#lift-off).
    pub contact_by_v: bool,
}

impl System {
    /// The reaction in `state` (q̈ = `acc`) under `ag`, with its row's legs' forces (N_L, N_R)
    /// and overturning moment, `(nl, nr, om)` (docs/model.md#reactions).
    #[inline(always)]
    pub(crate) fn reaction<A: GroundAccel>(
        &self,
        state: &State,
        acc: &[f64; 2],
        ag: A,
        (nl, nr, om): (Option<f64>, Option<f64>, f64),
        trig: &TrigCache,
    ) -> Reaction {
        let hv = (ag.h(), ag.v());
        let both = |(h, v): (f64, f64), legs: (f64, f64)| {
            let (foot_h, foot_v) = self.foot_reaction((h, v), legs);
            Reaction { h, v, foot_h, foot_v }
        };
        match state.phase {
            Phase::Stick => both(self.sticking_reaction(hv, acc), (nl.unwrap_or(0.0), nr.unwrap_or(0.0))),
            Phase::Rest => {
                let r = self.rest_reaction(hv);
                both(r, self.rest_leg_forces(r.1, om))
            }
            Phase::Rock(_) | Phase::Overturned => {
                let sigma = match state.phase {
                    Phase::Rock(side) => side.sigma(),
                    _ => Side::of(state.q[0]).sigma(),
                };
                let sc = trig.sin_cos_unchanged(sigma * state.q[0]);
                let (thd, thdd) = (state.qd[0], acc[0]);
                let (mut h, mut v) = self.rigid_rocking_reaction(sigma, hv, (thd, thdd), sc);
                if self.axial.is_some() {
                    let (x, y) = self.axial_reaction(
                        sigma,
                        (state.q[1], state.qd[1], acc[1]),
                        (thd, thdd),
                        self.ref_point_phi(sc),
                    );
                    (h, v) = (h + x, v + y);
                }
                Reaction {
                    h,
                    v,
                    foot_h: h,
                    foot_v: v,
                }
            }
        }
    }

    /// The reaction (H, V) \[N\] of a sticking frame under (a_h, a_v) = `(ah, av)` \[m/s²\],
    /// with (ü1, ü2) = `acc`.
    #[inline(always)]
    pub(crate) fn sticking_reaction(&self, (ah, av): (f64, f64), acc: &[f64; 2]) -> (f64, f64) {
        let r = &self.reaction;
        (
            r.mass * ah + r.load_mass * acc[0],
            r.mass * (self.g + av) + r.load_mass * acc[1],
        )
    }

    /// The reaction (H, V) \[N\] of a rigid structure at rest.
    #[inline(always)]
    pub(crate) fn rest_reaction(&self, (ah, av): (f64, f64)) -> (f64, f64) {
        let m = self.reaction.mass;
        (m * ah, m * (self.g + av))
    }

    /// The reaction (H, V) \[N\] of the rigid rotation on side σ = `sigma` with θ̇ = `thd`,
    /// θ̈ = `thdd` and `sc` = (sin σθ, cos σθ).
    #[inline(always)]
    pub(crate) fn rigid_rocking_reaction(
        &self,
        sigma: f64,
        (ah, av): (f64, f64),
        (thd, thdd): (f64, f64),
        (sq, cq): (f64, f64),
    ) -> (f64, f64) {
        let r = &self.reaction;
        let (sa, ca) = r.cm_angle_sin_cos;
        // φc = α − q: sin φc = sin α cos q − cos α sin q, cos φc = cos α cos q + sin α sin q.
        let (sp, cp) = (sa * cq - ca * sq, ca * cq + sa * sq);
        let thd2 = thd * thd;
        let mr = r.mass_times_cm_distance;
        (
            r.mass * ah + mr * (thdd * cp + sigma * thd2 * sp),
            r.mass * (self.g + av) + mr * (sigma * thdd * sp - thd2 * cp),
        )
    }

    /// What the flexible frame's supporting leg adds to the rigid rotation's reaction,
    /// (Wv/g)·d²(v e)/dt² \[N\], with (v, v̇, v̈), (θ̇, θ̈) and (sin φ, cos φ) of the leg.
    #[inline(always)]
    pub(crate) fn axial_reaction(
        &self,
        sigma: f64,
        (v, vd, vdd): (f64, f64, f64),
        (thd, thdd): (f64, f64),
        (sp, cp): (f64, f64),
    ) -> (f64, f64) {
        let m = self.reaction.axial_load_mass;
        let along = vdd - v * thd * thd;
        let across = 2.0 * vd * thd + v * thdd;
        (
            m * (cp * across - sigma * sp * along),
            m * (cp * along + sigma * sp * across),
        )
    }

    /// The reaction (H_j, V_j) \[N\] on the most demanding foot of an A-frame with both feet
    /// down, whose legs carry the axial forces (N_L, N_R) \[N\] (compression positive): a leg
    /// that carries axial force only pushes its foot along itself, so each foot's reaction is
    /// (±s N_j, c N_j) and asks |H_j|/V_j = s/c = b/h; the less compressed foot is reported
    /// (its V_j ≤ 0 where it is about to lift). The columns' own distributed weight and
    /// inertia, which such a leg carries only by bending, are left out of the feet's share
    /// (docs/model.md#reactions). (H, V) itself for a block (one contact).
    #[inline(always)]
    pub(crate) fn foot_reaction(&self, (h, v): (f64, f64), (nl, nr): (f64, f64)) -> (f64, f64) {
        match self.reaction.legs {
            // The left leg's thrust on the structure points to +x, the right one's to −x.
            Some((s, c)) if nl <= nr => (s * nl, c * nl),
            Some((s, c)) => (-s * nr, c * nr),
            None => (h, v),
        }
    }

    /// The legs' axial forces (N_L, N_R) \[N\] of a rigid A-frame at rest under the reaction
    /// (H, V) and the moment OM: V_R − V_L = OM/b, V_L + V_R = V, N_j = V_j/c.
    #[inline(always)]
    pub(crate) fn rest_leg_forces(&self, v: f64, om: f64) -> (f64, f64) {
        let c = self.reaction.legs.map_or(1.0, |l| l.1);
        let diff = om / self.half_width;
        (0.5 * (v - diff) / c, 0.5 * (v + diff) / c)
    }

    /// The structure's momentum relative to the ground (p_x, p_y) \[N·s\] in `state`: 0 at
    /// rest, (Ls u̇1, Ls u̇2) sticking, M R_cm θ̇ (cos φc, σ sin φc) rocking, plus
    /// (Wv/g)·d(v e)/dt for the flexible frame. Its jump at an event is the impulse the
    /// support delivers in the event's map (docs/model.md#reactions).
    pub(crate) fn momentum(&self, state: &State) -> (f64, f64) {
        let r = &self.reaction;
        match state.phase {
            Phase::Rest => (0.0, 0.0),
            Phase::Stick => (r.load_mass * state.qd[0], r.load_mass * state.qd[1]),
            Phase::Rock(_) | Phase::Overturned => {
                let sigma = match state.phase {
                    Phase::Rock(side) => side.sigma(),
                    _ => Side::of(state.q[0]).sigma(),
                };
                let (sq, cq) = (sigma * state.q[0]).sin_cos();
                let (sa, ca) = r.cm_angle_sin_cos;
                let (sp, cp) = (sa * cq - ca * sq, ca * cq + sa * sq);
                let thd = state.qd[0];
                let mr = r.mass_times_cm_distance * thd;
                let (mut px, mut py) = (mr * cp, mr * sigma * sp);
                if self.axial.is_some() {
                    let (sl, cl) = self.ref_point_phi((sq, cq));
                    let (v, vd) = (state.q[1], state.qd[1]);
                    let m = r.axial_load_mass;
                    px += m * (-sigma * sl * vd + cl * v * thd);
                    py += m * (cl * vd + sigma * sl * v * thd);
                }
                (px, py)
            }
        }
    }
}
