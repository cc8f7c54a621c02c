//! A grid step as a sequence of segments: each ends at the step's end, at the earliest
//! event inside it (which is applied there), or at a discontinuity of the ground.

use super::ground::Excitation;
use super::run::Run;
use super::segment::{event_g, segment, segment_events, start_tolerance, Point, Segment, Stepped};
use super::stretch::Clock;
use crate::analysis::observer::Observer;
use crate::analysis::Outcome;
use crate::dynamics::{GroundAccel, Phase, State, StepEvent, TrigCache};
use crate::error::SimError;
use crate::excitation::GridStep;

/// The most events allowed inside one step before the run is declared chattering.
const EVENT_LIMIT: usize = 100_000;

/// Where the loop is: the state, its accelerations q̈, the ground's acceleration \[m/s²\] and
/// the time \[s\] there, and what the loop carries from step to step.
pub(super) struct Cursor<A> {
    pub(super) st: State,
    pub(super) acc: [f64; 2],
    pub(super) ag: A,
    pub(super) t: f64,
    /// Just after a transition: event functions starting within 1e-9 of 0 count as ≤ 0.
    pub(super) fresh: bool,
    /// The event functions g at the start of a segment are those at the end of the last one.
    pub(super) cached_v0: Option<[f64; 2]>,
    pub(super) rock_time: f64,
    pub(super) rest_since: Option<f64>,
    /// ∫|ẍg|dt \[m/s\] (∫(|ẍg| + |a_v|)dt with a vertical motion), for the energy bound.
    pub(super) impulse: f64,
    /// The ground's next discontinuity \[s\].
    pub(super) next_jump: f64,
    /// The time after which the ground is at rest for good \[s\].
    pub(super) quiet_from: f64,
    /// Grid steps checked so far.
    pub(super) checks: u64,
}

impl<A: GroundAccel> Cursor<A> {
    /// The first time \[s\] at which a grid time has more to check than the bounds and the
    /// output row: min(next jump, quiet_from). Before it [`Run::at_grid`] crosses no jump of
    /// the ground and the ground is not yet at rest for good.
    #[inline(always)]
    pub(super) fn busy_from(&self) -> f64 {
        self.next_jump.min(self.quiet_from)
    }

    /// The ground's ẍg at the middle and the end of the clock's next grid step, which starts
    /// at the cursor, with the impulse ∫|ẍg|dt brought up to its end.
    #[inline(always)]
    pub(super) fn ground_step<E: Excitation<A = A> + ?Sized>(
        &mut self,
        ground: &E,
        memo: &mut E::Memo,
        clock: &Clock,
    ) -> (A, A) {
        let step = GridStep {
            n: clock.done,
            dt: clock.dt,
            t: self.t,
            t_end: clock.next_end(),
        };
        let (ag_mid, ag_end) = ground.step(step, memo);
        let (a0, a1) = (E::magnitude(self.ag), E::magnitude(ag_end));
        self.impulse += if a1 > a0 { a1 } else { a0 } * clock.dt;
        (ag_mid, ag_end)
    }
}

impl<O: Observer + ?Sized> Run<'_, O> {
    /// Integrates the grid step to `t_end`, where ẍg = `ag_end`, segment by segment: ends a
    /// segment at each event (and applies it) and at each discontinuity of the ground.
    /// `first` is the step's first segment when a stretch has integrated it already (its end
    /// point and event functions; it was not clean). Returns the outcome if the structure
    /// overturned.
    #[inline(always)]
    pub(super) fn step<E: Excitation + ?Sized>(
        &mut self,
        c: &mut Cursor<E::A>,
        ground: &E,
        trig: &TrigCache,
        (t_end, ag_end, ag_mid): (f64, E::A, E::A),
        mut first: Option<(Point<E::A>, [f64; 2])>,
    ) -> Result<Option<Outcome>, SimError> {
        let sys = self.sys;
        let t_n = c.t;
        let mut events_here = 0usize;
        while c.t < t_end {
            let end = if c.next_jump < t_end {
                (c.next_jump, ground.at(c.next_jump))
            } else {
                (t_end, ag_end)
            };
            // The segment integrator, compiled for the current phase's equations.
            let seg = with_phase_rhs!(sys, c.st.phase, |rhs| {
                let ctx = (sys, rhs, ground, trig);
                let mid = (c.t == t_n && end.0 == t_end).then_some(ag_mid);
                let span = ((c.st, c.acc, c.ag, c.t), end);
                // The step's first segment, integrated already by a stretch that found it not clean.
                let (point, g1, clean) = match first.take() {
                    Some((point, g1)) => {
                        c.cached_v0 = None;
                        (point, g1, false)
                    }
                    None => {
                        self.stats.rhs_evaluations += 4;
                        let g0 = c.cached_v0.take().unwrap_or_else(|| event_g(sys, rhs, &c.st, c.ag));
                        segment(ctx, (span, mid), (g0, start_tolerance(c.fresh)))
                    }
                };
                if clean {
                    Stepped::Clean(point, g1)
                } else {
                    let span = ((c.st, c.acc, c.ag, c.t), end);
                    Stepped::Events(segment_events(ctx, span, (c.fresh, point, g1), &mut self.stats)?)
                }
            });
            match seg {
                Stepped::Clean(point, g1) => self.advance(c, ground, (point, Some(g1)), (end.0, t_end), None),
                Stepped::Events(seg) => {
                    events_here += seg.event.is_some() as usize;
                    if let Some(o) = self.after_events(c, ground, seg, (end.0, t_end), events_here)? {
                        return Ok(Some(o));
                    }
                }
            }
        }
        Ok(None)
    }

    /// The segment ended at `seg_end` (the step's end `t_end` or a jump of the ground)
    /// without an event: move there, with the event values g there and any extremum.
    #[inline(always)]
    pub(super) fn advance<E: Excitation + ?Sized>(
        &mut self,
        c: &mut Cursor<E::A>,
        ground: &E,
        (point, g1): (Point<E::A>, Option<[f64; 2]>),
        (seg_end, t_end): (f64, f64),
        extremum: Option<(f64, f64)>,
    ) {
        let sigma = match c.st.phase {
            Phase::Rock(side) => Some(side.sigma()),
            _ => None,
        };
        self.move_to(c, sigma, (point, g1), seg_end, extremum);
        if seg_end < t_end {
            self.cross_jump(c, ground);
        }
    }

    /// Moves the cursor to `point` at `seg_end` \[s\], the end of a segment without an
    /// event, whose phase rocks on side σ = `sigma` (`None` for the other phases; a stretch
    /// knows it from its equations): the rocking time, the α passages (with any extremum
    /// located inside), and the event values g there.
    #[inline(always)]
    pub(super) fn move_to<A: GroundAccel>(
        &mut self,
        c: &mut Cursor<A>,
        sigma: Option<f64>,
        (point, g1): (Point<A>, Option<[f64; 2]>),
        seg_end: f64,
        extremum: Option<(f64, f64)>,
    ) {
        if let Some(sigma) = sigma {
            c.rock_time += seg_end - c.t;
            self.alpha.segment(sigma, (c.t, &c.st), (seg_end, &point.0), extremum);
        }
        (c.st, c.acc, c.ag) = point;
        c.cached_v0 = g1;
        c.t = seg_end;
        c.fresh = false;
    }

    /// A segment in which an event or an extremum was located: record the extremum, apply
    /// the event (the `n`-th in this step) at its time. Returns the outcome if it overturned.
    #[inline(always)]
    pub(super) fn after_events<E: Excitation + ?Sized>(
        &mut self,
        c: &mut Cursor<E::A>,
        ground: &E,
        seg: Segment<E::A>,
        (seg_end, t_end): (f64, f64),
        n: usize,
    ) -> Result<Option<Outcome>, SimError> {
        if let Some((te, th)) = seg.extremum {
            self.peaks.theta(th);
            self.obs.extremum(te, th);
        }
        let Some(kind) = seg.event else {
            self.advance(c, ground, (seg.point, seg.end_values), (seg_end, t_end), seg.extremum);
            return Ok(None);
        };
        let t_seg = if seg.tau >= 1.0 {
            seg_end
        } else {
            c.t + seg.tau * (seg_end - c.t)
        };
        if let Phase::Rock(side) = c.st.phase {
            c.rock_time += t_seg - c.t;
            // A segment that ends in overturning is recorded at the located event.
            if kind != StepEvent::Overturn {
                self.alpha
                    .segment(side.sigma(), (c.t, &c.st), (t_seg, &seg.point.0), seg.extremum);
            }
        }
        if n > EVENT_LIMIT {
            return Err(SimError::Chatter {
                t: t_end,
                phase: c.st.phase.name(),
                limit: EVENT_LIMIT,
            });
        }
        let (before, acc_before, ag_ev) = seg.point;
        let (after, acc_after) = self.transition(t_seg, ag_ev, kind, &before, &acc_before);
        if after.phase == Phase::Overturned {
            self.alpha.overturned(t_seg, self.sys.overturn_angle());
            c.t = t_seg;
            return Ok(Some(Outcome::Overturned { t: t_seg }));
        }
        let (after, acc_after) = self.uplift_at_rest(t_seg, ag_ev, after, acc_after);
        if after.phase == Phase::Rest && c.st.phase != Phase::Rest {
            c.rest_since = Some(t_seg);
        }
        (c.st, c.acc, c.ag, c.t) = (after, acc_after, ag_ev, t_seg);
        c.fresh = true;
        Ok(None)
    }

    /// At a discontinuity of the ground, reached at `c.t`: the value after it, the
    /// accelerations with it, the next discontinuity; a rigid structure at rest uplifts at
    /// once if the new ẍg exceeds a_up.
    #[inline(always)]
    pub(super) fn cross_jump<E: Excitation + ?Sized>(&mut self, c: &mut Cursor<E::A>, ground: &E) {
        let (st, acc, ag, fresh) = self.after_jump(c.t, c.st, ground);
        (c.st, c.acc, c.ag) = (st, acc, ag);
        c.fresh = fresh;
        c.cached_v0 = None;
        c.next_jump = ground.next_discontinuity(c.t);
    }

    /// The state, q̈ and ẍg just after a jump of the ground at t, and whether a transition
    /// (uplift from rest) happened there. By value: the loop's state stays in registers.
    #[cold]
    #[inline(never)]
    pub(super) fn after_jump<E: Excitation + ?Sized>(
        &mut self,
        t: f64,
        st: State,
        ground: &E,
    ) -> (State, [f64; 2], E::A, bool) {
        // The next representable time after t ≥ 0 (f64::next_up is newer than the MSRV).
        let ag = ground.at(f64::from_bits(t.to_bits() + 1));
        let acc = self.sys.accel(st.phase, ag, &st.q, &st.qd);
        self.stats.rhs_evaluations += 1;
        let (after, acc) = self.uplift_at_rest(t, ag, st, acc);
        (after, acc, ag, after.phase != st.phase)
    }
}
