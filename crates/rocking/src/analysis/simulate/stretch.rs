//! Runs of clean grid steps in one phase: the hot path of the loop.
//!
//! While the phase stays the same, no event function crosses zero, θ̇ keeps its sign and
//! the ground has no jump inside the step, a grid step is one RKN4 segment, an advance and
//! the grid-time checks. [`Run::stretch`] does exactly that, step after step, compiled
//! once for each phase's equations, so that the dispatch on the phase and the law happens
//! once a stretch instead of once a step and the loop's state stays in registers. It
//! computes what the general step would: the same calls in the same order, so a run's
//! results do not depend on where stretches begin and end. The first step it cannot
//! finish goes to the general step ([`Run::step`]) with what was already computed.

use super::ground::Excitation;
use super::run::Run;
use super::segment::{event_g, segment, start_tolerance, Point};
use super::step::Cursor;
use crate::analysis::bounds::Bounds;
use crate::analysis::observer::Observer;
use crate::analysis::Outcome;
use crate::dynamics::{Rhs, Sampler, TrigCache};
use crate::error::SimError;

/// The output grid t_n = n·dt: the step \[s\] and how many steps are done of how many.
pub(super) struct Clock {
    /// dt \[s\].
    pub(super) dt: f64,
    /// Steps to take.
    pub(super) n_steps: u64,
    /// Steps done.
    pub(super) done: u64,
    /// Steps done as a float, exact below 2⁵³: t_n = n·dt without an integer conversion.
    pub(super) done_f: f64,
}

impl Clock {
    /// The end of the next step \[s\].
    #[inline(always)]
    pub(super) fn next_end(&self) -> f64 {
        (self.done_f + 1.0) * self.dt
    }
    /// One more step done.
    #[inline(always)]
    pub(super) fn tick(&mut self) {
        self.done += 1;
        self.done_f += 1.0;
    }
}

/// A grid step begun by a stretch and left to the general step: the ground's acceleration at
/// its middle and end \[m/s²\], and its one segment integrated (the end point and the event
/// functions there), which was not clean.
pub(super) type Begun<A> = (A, A, Point<A>, [f64; 2]);

/// How a stretch ended.
pub(super) enum StretchEnd<A> {
    /// The run ends here.
    Outcome(Outcome),
    /// The next step is for the general step: begun, or not begun (a jump of the ground
    /// inside it, a new phase, or no step left).
    General(Option<Begun<A>>),
}

impl<O: Observer + ?Sized> Run<'_, O> {
    /// Clean grid steps of the cursor's phase, compiled for that phase's equations: one loop
    /// for each, in which the law and the axial DOF's presence are constants.
    #[inline(never)]
    pub(super) fn stretch_any<E: Excitation + ?Sized>(
        &mut self,
        c: &mut Cursor<E::A>,
        (ground, trig, bounds): (&E, &TrigCache, &Bounds),
        memo: &mut E::Memo,
        clock: &mut Clock,
    ) -> Result<StretchEnd<E::A>, SimError> {
        let env = (ground, trig, bounds);
        let done = clock.done;
        let end = with_phase_rhs!(self.sys, c.st.phase, |rhs| self.stretch(c, env, rhs, memo, clock));
        // The work counters of the stretch, counted once: a grid step, one segment of 4
        // evaluations, for each step done, and the segment of a step begun.
        let steps = clock.done - done;
        let begun = matches!(end, Ok(StretchEnd::General(Some(_)))) as u64;
        self.stats.steps += steps;
        self.stats.rhs_evaluations += 4 * (steps + begun);
        end
    }

    /// Clean grid steps of the current phase, whose equations are `rhs`, until a step is
    /// not clean, the ground jumps inside the next step, the phase changes at a grid time,
    /// the run ends, or no step is left.
    #[inline(always)]
    fn stretch<R: Rhs + Sampler, E: Excitation + ?Sized>(
        &mut self,
        c: &mut Cursor<E::A>,
        (ground, trig, bounds): (&E, &TrigCache, &Bounds),
        rhs: &R,
        memo: &mut E::Memo,
        clock: &mut Clock,
    ) -> Result<StretchEnd<E::A>, SimError> {
        let sys = self.sys;
        let phase = c.st.phase;
        // Before this time at_grid has only the bounds and the row to do (t < next_jump, t < quiet_from).
        let mut busy_from = c.busy_from();
        let sigma = rhs.rocking_sigma();
        // The event functions at the step's start, and whether it is just after a transition.
        let start_g = |c: &Cursor<E::A>| c.cached_v0.unwrap_or_else(|| event_g(sys, rhs, &c.st, c.ag));
        let (mut g0, mut tol0) = (start_g(c), start_tolerance(c.fresh));
        while clock.done < clock.n_steps {
            let t_end = clock.next_end();
            if c.next_jump < t_end {
                return Ok(StretchEnd::General(None));
            }
            let (ag_mid, ag_end) = c.ground_step(ground, memo, clock);
            let span = ((c.st, c.acc, c.ag, c.t), (t_end, ag_end));
            let ctx = (sys, rhs, ground, trig);
            let (point, g1, clean) = segment(ctx, (span, Some(ag_mid)), (g0, tol0));
            if !clean {
                return Ok(StretchEnd::General(Some((ag_mid, ag_end, point, g1))));
            }
            self.move_to(c, sigma, (point, Some(g1)), t_end, None);
            (g0, tol0) = (g1, 0.0);
            clock.tick();
            if c.t < busy_from {
                self.at_grid_plain(c, rhs, trig, bounds)?;
                continue;
            }
            if let Some(o) = self.at_grid(c, (ground, rhs), trig, bounds)? {
                return Ok(StretchEnd::Outcome(o));
            }
            if c.st.phase != phase {
                break;
            }
            busy_from = c.busy_from();
            (g0, tol0) = (start_g(c), start_tolerance(c.fresh));
        }
        Ok(StretchEnd::General(None))
    }
}
