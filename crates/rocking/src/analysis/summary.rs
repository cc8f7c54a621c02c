//! Peaks of a run and the normalised quantities of the paper's Table II (docs/model.md#normalisation).

use super::Outcome;
use crate::dynamics::peak_bound::RigidRockingBound;
use crate::dynamics::reaction::Reaction;
use crate::dynamics::{Phase, Sample, State, System};

/// Counters of the work done.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Stats {
    /// Grid steps taken.
    pub steps: u64,
    /// Evaluations of the equations of motion.
    pub rhs_evaluations: u64,
    /// Events (and θ extrema) located inside a step.
    pub events_located: u64,
}

/// Peak values of a run, raw and normalised as in Table II. `None` where not defined.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peaks {
    /// max |deck absolute acceleration| \[g\].
    pub deck_accel_g: f64,
    /// max |u1| \[m\].
    pub deck_disp_m: f64,
    /// max |θ| \[rad\].
    pub theta_rad: f64,
    /// max |θ| / θcr \[-\].
    pub theta_over_theta_cr: f64,
    /// max |θ̇| \[rad/s\].
    pub theta_dot_rad_s: f64,
    /// v_p/v_cr = max |d_j|/u_c, d_j = u_c − N_j/k the foot-end deformation from static \[-\].
    pub v_over_v_cr: Option<f64>,
    /// The elongation side of v_p/v_cr (1 exactly for a lifted column) \[-\].
    pub v_elongation_over_v_cr: Option<f64>,
    /// The shortening side of v_p/v_cr \[-\].
    pub v_shortening_over_v_cr: Option<f64>,
    /// max |OM| / OM_cr \[-\].
    pub om_over_om_cr: f64,
    /// max column force, compression positive \[N\].
    pub axial_force_max_n: Option<f64>,
    /// max(N − N0)/P_cr \[-\] (needs `column_capacity`).
    pub p_over_p_cr: Option<f64>,
    /// "Tension": max(N0 − N)/P_cr \[-\] (needs `column_capacity`).
    pub tension_over_p_cr: Option<f64>,
    /// max |H|/V, the friction coefficient the whole support must supply \[-\] (≥ 0), over
    /// the rows with V > 0; None if there was none, or where the run did not compute the
    /// reactions ([`crate::analysis::Observer::wants_reactions`]) (docs/model.md#reactions).
    pub friction_demand: Option<f64>,
    /// The time of `friction_demand`'s peak \[s\] (the first row that reached it).
    pub friction_demand_t_s: Option<f64>,
    /// max |H_j|/V_j of the most demanding foot \[-\] (≥ 0) (docs/model.md#reactions).
    pub foot_friction_demand: Option<f64>,
    /// The largest |horizontal impulse| of an impact \[N·s\]; None without an impact, or where
    /// the run did not compute the reactions ([`crate::analysis::Observer::wants_reactions`]).
    pub impulse_h_n_s: Option<f64>,
    /// The largest |vertical impulse| of an impact \[N·s\]; None as `impulse_h_n_s`.
    pub impulse_v_n_s: Option<f64>,
}

/// What a run found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Summary {
    /// Why it ended.
    pub outcome: Outcome,
    /// Number of impacts.
    pub impacts: u64,
    /// Number of uplifts.
    pub uplifts: u64,
    /// Peaks.
    pub peaks: Peaks,
    /// Fraction of the simulated time spent rocking \[-\], in [0, 1].
    pub rocking_time_fraction: f64,
    /// The time \[s\] of the first row at which the support would have had to pull: the
    /// flexible frame's supporting column in tension, or, for a rigid structure where the run
    /// computes the reactions ([`crate::analysis::Observer::wants_reactions`], always under a
    /// vertical motion), the total vertical reaction V < 0 (g' < 0 at rest, the pivot's
    /// reaction in rocking). Within dt after the true time; None if never. The model keeps the contact
    /// regardless (docs/model.md#lift-off).
    pub lift_off_first_s: Option<f64>,
    /// The coefficient of restitution used \[-\]: the rule's value, ≤ 0 where
    /// `impact_ends_rocking`.
    pub restitution: f64,
    /// Whether every impact ended the rocking because γ ≤ 0 (θ̇⁺ = 0: sticking or rest;
    /// docs/model.md#restitution-nonpositive); false for the fixed-base kind.
    pub impact_ends_rocking: bool,
    /// Simulated time \[s\].
    pub simulated_time_s: f64,
    /// Time at which the ground came to rest for good \[s\].
    pub excitation_end_s: f64,
    /// Passages of |θ| beyond α: the first time, whether it came back, max |θ|/α.
    pub alpha: super::AlphaPassage,
    /// Work counters.
    pub stats: Stats,
}

/// m = max(m, x) by one comparison (a NaN x leaves m, as `f64::max` does).
#[inline(always)]
fn raise(m: &mut f64, x: f64) {
    if x > *m {
        *m = x;
    }
}

/// m = min(m, x) by one comparison.
#[inline(always)]
fn lower(m: &mut f64, x: f64) {
    if x < *m {
        *m = x;
    }
}

/// Running maxima, updated at every sample.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PeakTracker {
    deck_accel: f64,
    deck_disp: f64,
    theta: f64,
    theta_dot: f64,
    om: f64,
    n_max: f64,
    n_min: f64,
    /// max |H|/V and the time of the row that reached it (−1 before any row with V > 0).
    friction: (f64, f64),
    foot_friction: f64,
    /// The largest |J_h|, |J_v| of an impact \[N·s\] (−1 before any impact).
    impulse: (f64, f64),
    /// The time of the first row at which the support would have had to pull \[s\].
    pub lift_off: Option<f64>,
    /// The bound on rigid rocking rows ([`PeakTracker::rigid_rocking_below`]), anchored where
    /// one was last built.
    rock_bound: RigidRockingBound,
}

impl PeakTracker {
    pub fn new() -> Self {
        PeakTracker {
            deck_accel: 0.0,
            deck_disp: 0.0,
            theta: 0.0,
            theta_dot: 0.0,
            om: 0.0,
            n_max: f64::NEG_INFINITY,
            n_min: f64::INFINITY,
            friction: (-1.0, 0.0),
            foot_friction: -1.0,
            impulse: (-1.0, -1.0),
            lift_off: None,
            rock_bound: RigidRockingBound::default(),
        }
    }

    #[inline(always)]
    pub fn update(&mut self, s: &Sample) {
        raise(&mut self.deck_accel, s.deck_accel.abs());
        raise(&mut self.deck_disp, s.u1.abs());
        raise(&mut self.theta, s.theta.abs());
        raise(&mut self.theta_dot, s.theta_dot.abs());
        raise(&mut self.om, s.overturning_moment.abs());
        if let (Some(l), Some(r)) = (s.axial_force_left, s.axial_force_right) {
            // Both or neither: the elastic kinds define the two column forces together.
            raise(&mut self.n_max, l.max(r));
            lower(&mut self.n_min, l.min(r));
        }
        if let Phase::Rock(side) = s.phase {
            let support = if side.sigma() > 0.0 {
                s.axial_force_right
            } else {
                s.axial_force_left
            };
            if support.is_some_and(|n| n < 0.0) && self.lift_off.is_none() {
                self.lift_off = Some(s.t);
            }
        }
    }

    /// The reaction `r` of the row at t \[s\]: the friction peaks, compared as |H| > f V
    /// (V > 0), a division only for a new peak; lift-off where V < 0 and `contact_by_v` (a
    /// rigid structure).
    #[inline(always)]
    pub fn reaction(&mut self, t: f64, r: &Reaction, contact_by_v: bool) {
        if r.v > 0.0 && r.h.abs() > self.friction.0 * r.v {
            self.friction = (r.h.abs() / r.v, t);
        }
        if r.foot_v > 0.0 && r.foot_h.abs() > self.foot_friction * r.foot_v {
            self.foot_friction = r.foot_h.abs() / r.foot_v;
        }
        if contact_by_v && r.v < 0.0 && self.lift_off.is_none_or(|t0| t < t0) {
            self.lift_off = Some(t);
        }
    }

    /// Whether the run tracks the reactions' peaks: the first row with V > 0 sets them.
    #[inline(always)]
    fn tracks_reactions(&self) -> bool {
        self.friction.0 >= 0.0
    }

    /// An impact's impulses (J_h, J_v) \[N·s\].
    pub fn impulse(&mut self, jh: f64, jv: f64) {
        raise(&mut self.impulse.0, jh.abs());
        raise(&mut self.impulse.1, jv.abs());
    }

    /// For a rigid structure rocking on side σ = `sigma` under ẍg = `ag` \[m/s²\], with
    /// θ̈ = `acc[0]`: whether its row provably raises neither the deck acceleration's nor the
    /// deck displacement's peak ([`RigidRockingBound::below`]). Then θ, θ̇ and the
    /// overturning moment (OM_cr in rocking) are raised here, and the row need not be built
    /// (where the run tracks `reactions`, if its friction demand is provably below its peaks
    /// too, with V > 0: [`RigidRockingBound::reaction_below`]):
    /// the peaks are the same to the bit. Otherwise the caller builds the row, passes it to
    /// [`PeakTracker::update`], and anchors the bound there ([`PeakTracker::anchor_rigid_rocking`]).
    #[inline(always)]
    pub fn rigid_rocking_below(
        &mut self,
        sys: &System,
        (sigma, ag, reactions): (f64, f64, bool),
        state: &State,
        acc: &[f64; 2],
    ) -> bool {
        if self.rock_bound.below((sigma, ag), state, acc, self.deck_accel)
            && (!reactions
                || self.rock_bound.reaction_below(
                    (sigma, ag, sys.gravity()),
                    state,
                    acc,
                    self.friction.0.min(self.foot_friction),
                ))
        {
            raise(&mut self.theta, state.q[0].abs());
            raise(&mut self.theta_dot, state.qd[0].abs());
            raise(&mut self.om, sys.om_cr);
            return true;
        }
        false
    }

    /// Anchors the bound on rigid rocking rows at σθ = `x` \[rad\], with the peaks as they are.
    pub fn anchor_rigid_rocking(&mut self, sys: &System, x: f64, reactions: bool) {
        self.rock_bound = RigidRockingBound::at(sys, x, self.deck_disp, reactions);
    }

    #[inline]
    pub fn theta(&mut self, theta: f64) {
        self.theta = self.theta.max(theta.abs());
    }

    pub fn finish(&self, sys: &System) -> Peaks {
        let g = sys.gravity();
        let has_forces = self.n_max.is_finite();
        let flex = sys.flex.filter(|_| has_forces);
        let (elong, short) = match flex {
            Some(f) => (
                Some((f.u_c - self.n_min / f.k) / f.u_c),
                Some((self.n_max / f.k - f.u_c) / f.u_c),
            ),
            None => (None, None),
        };
        let v_over = match (elong, short) {
            (Some(e), Some(s)) => Some(e.max(s)),
            _ => None,
        };
        let cap = flex.and_then(|f| f.capacity.map(|c| (f.n0, c)));
        Peaks {
            deck_accel_g: self.deck_accel / g,
            deck_disp_m: self.deck_disp,
            theta_rad: self.theta,
            theta_over_theta_cr: self.theta / sys.theta_cr(),
            theta_dot_rad_s: self.theta_dot,
            v_over_v_cr: v_over,
            v_elongation_over_v_cr: elong,
            v_shortening_over_v_cr: short,
            om_over_om_cr: self.om / sys.om_cr,
            axial_force_max_n: flex.map(|_| self.n_max),
            p_over_p_cr: cap.map(|(n0, c)| (self.n_max - n0) / c),
            tension_over_p_cr: cap.map(|(n0, c)| (n0 - self.n_min) / c),
            friction_demand: self.tracks_reactions().then_some(self.friction.0),
            friction_demand_t_s: self.tracks_reactions().then_some(self.friction.1),
            foot_friction_demand: (self.foot_friction >= 0.0).then_some(self.foot_friction),
            impulse_h_n_s: (self.impulse.0 >= 0.0).then_some(self.impulse.0),
            impulse_v_n_s: (self.impulse.1 >= 0.0).then_some(self.impulse.1),
        }
    }
}
