//! At each grid time t_n = n·dt: the finiteness and bounds checks, the `fall` criterion's
//! energy test once the ground is at rest for good, the output row, a discontinuity of the
//! ground on the grid, and coming to rest.

use super::ground::Excitation;
use super::run::Run;
use super::step::Cursor;
use crate::analysis::bounds::Bounds;
use crate::analysis::observer::{EventRecord, Observer};
use crate::analysis::Outcome;
use crate::dynamics::{EventKind, GroundAccel, Phase, Sampler, StepEvent, TrigCache};
use crate::error::SimError;

impl<O: Observer + ?Sized> Run<'_, O> {
    /// The state's finiteness and bounds at every 8th grid time: a state out of bounds only
    /// grows (a blow-up, a missed event that lets |θ| run on), and a NaN or infinity stays,
    /// so that is enough; the run's last state is checked too (the run fails, so no row of
    /// it is kept).
    #[inline(always)]
    fn check_every_8th<A>(&self, c: &mut Cursor<A>, bounds: &Bounds) -> Result<(), SimError> {
        if c.checks & 7 == 0 {
            bounds.check(self.sys, c.t, &c.st, c.impulse)?;
        }
        c.checks += 1;
        Ok(())
    }

    /// [`Run::at_grid`] at a grid time t before [`Cursor::busy_from`] (t < next jump and
    /// t < quiet_from), in a stretch of one phase, which cannot change here: the bounds
    /// every 8th step, the output row, and no jump to cross, no energy test, no coming to
    /// rest. The same calls in the same order as [`Run::at_grid`] there.
    #[inline(always)]
    pub(super) fn at_grid_plain<S: Sampler, A: GroundAccel>(
        &mut self,
        c: &mut Cursor<A>,
        sampler: &S,
        trig: &TrigCache,
        bounds: &Bounds,
    ) -> Result<(), SimError> {
        self.check_every_8th(c, bounds)?;
        self.emit(sampler, (c.t, c.ag), &c.st, &c.acc, trig);
        // Run::at_grid would clear rest_since here for a phase other than rest: it is clear
        // already, since the grid time before the stretch ended in this phase.
        debug_assert!(c.st.phase == Phase::Rest || c.rest_since.is_none());
        Ok(())
    }

    /// At a grid time: the bounds, the `fall` criterion's energy test once the ground is at
    /// rest for good, the output row, a discontinuity of the ground on the grid, and coming
    /// to rest. Returns the outcome if the run ends here.
    #[inline(always)]
    pub(super) fn at_grid<E: Excitation + ?Sized, S: Sampler>(
        &mut self,
        c: &mut Cursor<E::A>,
        (ground, sampler): (&E, &S),
        trig: &TrigCache,
        bounds: &Bounds,
    ) -> Result<Option<Outcome>, SimError> {
        let sys = self.sys;
        let t = c.t;
        self.check_every_8th(c, bounds)?;
        let quiet = t >= c.quiet_from;
        if quiet && sys.fall && sys.falls_for_good(&c.st, trig) {
            let st = c.st;
            self.transition(t, c.ag, StepEvent::Overturn, &st, &c.acc);
            return Ok(Some(Outcome::Overturned { t }));
        }
        self.emit(sampler, (t, c.ag), &c.st, &c.acc, trig);
        if c.next_jump <= t {
            self.cross_jump(c, ground);
        }
        if quiet {
            let still = match c.st.phase {
                Phase::Rest => true,
                Phase::Stick => sys.sticking_is_still(&c.st),
                _ => false,
            };
            if still {
                let t_rest = c.rest_since.unwrap_or(t).max(c.quiet_from).min(t);
                self.obs.event(&EventRecord {
                    t: t_rest,
                    kind: EventKind::Rest,
                    theta_dot_before: 0.0,
                    theta_dot_after: 0.0,
                    outcome: Phase::Rest,
                    impulse_h: Some(0.0),
                    impulse_v: Some(0.0),
                });
                return Ok(Some(Outcome::AtRest { t: t_rest }));
            }
        }
        if c.st.phase != Phase::Rest {
            c.rest_since = None;
        }
        Ok(None)
    }
}
