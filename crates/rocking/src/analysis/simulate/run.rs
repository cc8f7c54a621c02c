//! The run's accumulated state (peaks, counters, the α tracker, the observer) and the
//! transitions applied to it: the rows before and after an event, the event's record, and
//! the immediate uplift of a rigid structure at rest.

use crate::analysis::alpha::AlphaTracker;
use crate::analysis::observer::{EventRecord, Observer};
use crate::analysis::summary::{PeakTracker, Stats};
use crate::dynamics::reaction::Reaction;
use crate::dynamics::{GroundAccel, Phase, Sample, Sampler, Side, State, StepEvent, System, TrigCache};

/// The loop's running state.
pub(super) struct Run<'a, O: ?Sized> {
    pub(super) sys: &'a System,
    pub(super) obs: &'a mut O,
    pub(super) peaks: PeakTracker,
    pub(super) stats: Stats,
    pub(super) impacts: u64,
    pub(super) uplifts: u64,
    pub(super) alpha: AlphaTracker,
    /// Whether the rows get the support's reactions ([`Observer::wants_reactions`], or a
    /// vertical motion).
    pub(super) reactions: bool,
}

impl<O: Observer + ?Sized> Run<'_, O> {
    /// The row of a grid time: the peaks raised, the observer given the row. A rigid rocking
    /// row that an observer without rows would not see and that provably raises no peak
    /// is not built ([`PeakTracker::rigid_rocking_below`]).
    #[inline(always)]
    pub(super) fn emit<S: Sampler, A: GroundAccel>(
        &mut self,
        sampler: &S,
        (t, ag): (f64, A),
        st: &State,
        acc: &[f64; 2],
        trig: &TrigCache,
    ) {
        // Under a vertical motion the rocking moment σ OM_cr λ varies: every row is built.
        let bounded = sampler
            .rigid_rocking_sigma(self.sys)
            .filter(|_| !A::VERTICAL && !self.obs.wants_samples());
        if let Some(sigma) = bounded {
            if self
                .peaks
                .rigid_rocking_below(self.sys, (sigma, ag.h(), self.reactions), st, acc)
            {
                return;
            }
        }
        let mut s = sampler.sample(self.sys, (t, ag), st, acc, trig);
        self.peaks.update(&s);
        if self.reactions {
            let row = (s.axial_force_left, s.axial_force_right, s.overturning_moment);
            s.reaction = Some(self.reaction(t, (st, acc, ag), row, trig));
        }
        self.obs.sample(&s);
        if let Some(sigma) = bounded {
            self.peaks
                .anchor_rigid_rocking(self.sys, sigma * st.q[0], self.reactions);
        }
    }

    /// The support's reaction at t \[s\] in `st` (q̈ = `acc`) under `ag`, with its row's legs'
    /// forces and overturning moment `row`, into the peaks (docs/model.md#reactions). Out of
    /// line, and given the row's few numbers by value, so that a run without the reactions
    /// keeps its rows in registers.
    #[inline(never)]
    fn reaction<A: GroundAccel>(
        &mut self,
        t: f64,
        (st, acc, ag): (&State, &[f64; 2], A),
        row: (Option<f64>, Option<f64>, f64),
        trig: &TrigCache,
    ) -> Reaction {
        let r = self.sys.reaction(st, acc, ag, row, trig);
        self.peaks.reaction(t, &r, self.sys.reaction.contact_by_v);
        r
    }

    /// The row at t \[s\] of `st` (q̈ = `acc`) under `ag`, raised into the peaks, with its
    /// reaction where the run computes them: a transition's rows.
    #[inline(always)]
    fn transition_row<A: GroundAccel>(&mut self, t: f64, ag: A, st: &State, acc: &[f64; 2]) -> Sample {
        let s = self.sys.sample(t, ag, st, acc);
        self.peaks.update(&s);
        if self.reactions {
            self.with_reaction(s, (st, acc, ag))
        } else {
            s
        }
    }

    /// `s` with its reaction ([`Run::reaction`]).
    #[cold]
    #[inline(never)]
    fn with_reaction<A: GroundAccel>(&mut self, mut s: Sample, (st, acc, ag): (&State, &[f64; 2], A)) -> Sample {
        let row = (s.axial_force_left, s.axial_force_right, s.overturning_moment);
        s.reaction = Some(self.reaction(s.t, (st, acc, ag), row, &TrigCache::default()));
        s
    }

    /// The support's impulses (J_h, J_v) \[N·s\] in the map of `event` from `before` to `after`,
    /// the momentum's jump (none in overturning), into the peaks at an impact.
    #[cold]
    #[inline(never)]
    fn impulses(&mut self, event: StepEvent, before: &State, after: &State) -> (Option<f64>, Option<f64>) {
        if after.phase == Phase::Overturned {
            return (Some(0.0), Some(0.0));
        }
        let (p0, p1) = (self.sys.momentum(before), self.sys.momentum(after));
        let j = (p1.0 - p0.0, p1.1 - p0.1);
        if event == StepEvent::Impact {
            self.peaks.impulse(j.0, j.1);
        }
        (Some(j.0), Some(j.1))
    }

    /// Applies `event` to `before` at time t; emits the rows and the record;
    /// returns the state after and its accelerations.
    pub(super) fn transition<A: GroundAccel>(
        &mut self,
        t: f64,
        ag: A,
        event: StepEvent,
        before: &State,
        acc: &[f64; 2],
    ) -> (State, [f64; 2]) {
        let sys = self.sys;
        let sample_before = self.transition_row(t, ag, before, acc);
        self.obs.sample(&sample_before);
        let after = match event {
            StepEvent::UpliftPlus => {
                self.uplifts += 1;
                sys.uplift(before, Side::Plus)
            }
            StepEvent::UpliftMinus => {
                self.uplifts += 1;
                sys.uplift(before, Side::Minus)
            }
            StepEvent::Impact => {
                self.impacts += 1;
                sys.impact(before, ag)
            }
            StepEvent::Overturn => State {
                phase: Phase::Overturned,
                ..*before
            },
        };
        let theta_dot = |s: &State| {
            if s.phase.is_rocking() || s.phase == Phase::Overturned {
                s.qd[0]
            } else {
                0.0
            }
        };
        // The support's impulses, where the run computes the reactions.
        let (impulse_h, impulse_v) = if self.reactions {
            self.impulses(event, before, &after)
        } else {
            (None, None)
        };
        self.obs.event(&EventRecord {
            t,
            kind: event.kind(),
            theta_dot_before: theta_dot(before),
            theta_dot_after: theta_dot(&after),
            outcome: after.phase,
            impulse_h,
            impulse_v,
        });
        if after.phase == Phase::Overturned {
            let mut s = sample_before;
            s.phase = Phase::Overturned;
            self.obs.sample(&s);
            return (after, *acc);
        }
        let acc_after = sys.accel(after.phase, ag, &after.q, &after.qd);
        self.stats.rhs_evaluations += 1;
        let s = self.transition_row(t, ag, &after, &acc_after);
        self.obs.sample(&s);
        (after, acc_after)
    }

    /// At rest (rigid) under a ground acceleration beyond a_up: uplift at once.
    pub(super) fn uplift_at_rest<A: GroundAccel>(
        &mut self,
        t: f64,
        ag: A,
        st: State,
        acc: [f64; 2],
    ) -> (State, [f64; 2]) {
        if st.phase == Phase::Rest {
            if let Some(side) = self.sys.immediate_uplift(ag) {
                let kind = if side == Side::Plus {
                    StepEvent::UpliftPlus
                } else {
                    StepEvent::UpliftMinus
                };
                return self.transition(t, ag, kind, &st, &acc);
            }
        }
        (st, acc)
    }
}
