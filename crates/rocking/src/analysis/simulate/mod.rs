//! The one segmented loop all analyses share (docs/model.md#numerics): integrate the current
//! phase over a grid step with RKN4, detect events by sign change, locate the earliest
//! inside the step, apply the transition at the located time, integrate the rest of the
//! step, go on. The output grid t_n = n·dt is kept. Nothing is allocated per step.
//!
//! - this file: how a run starts and [`simulate`], the loop over grid steps;
//! - `run.rs`: the run's accumulated state (peaks, counters) and the transitions applied to it;
//! - `segment.rs`: one RKN4 step of the current phase, and the location of events inside it;
//! - `step.rs`: a grid step as a sequence of segments, split at events and ground jumps;
//! - `stretch.rs`: runs of clean steps in one phase, the hot path;
//! - `at_grid.rs`: what is checked and recorded at each grid time.

/// Evaluates `$body` with `$rhs` bound to the equations of `$sys` in `$phase`: one copy of
/// `$body` for each phase, law and presence of the axial DOF, in which the law and the
/// presence are constants, so that neither is tested per evaluation.
macro_rules! with_phase_rhs {
    ($sys:expr, $phase:expr, |$rhs:ident| $body:expr) => {{
        use crate::dynamics::{Phase, Still};
        use crate::model::Law;
        let sys = $sys;
        match $phase {
            Phase::Stick => {
                let $rhs = &sys.stick_rhs();
                $body
            }
            Phase::Rock(side) => match (sys.law(), sys.has_axial()) {
                (Law::Nonlinear, true) => {
                    let $rhs = &sys.rock_rhs_as(side, Law::Nonlinear);
                    $body
                }
                (Law::Nonlinear, false) => {
                    let $rhs = &sys.rock_rhs_rigid(side, Law::Nonlinear);
                    $body
                }
                (Law::Linear, true) => {
                    let $rhs = &sys.rock_rhs_as(side, Law::Linear);
                    $body
                }
                (Law::Linear, false) => {
                    let $rhs = &sys.rock_rhs_rigid(side, Law::Linear);
                    $body
                }
                (Law::Housner, _) => {
                    let $rhs = &sys.rock_rhs_as(side, Law::Housner);
                    $body
                }
            },
            Phase::Rest | Phase::Overturned => {
                let $rhs = &Still;
                $body
            }
        }
    }};
}

mod at_grid;
mod ground;
mod run;
mod segment;
mod step;
mod stretch;
#[cfg(test)]
mod tests;

use self::ground::{Both, Excitation, Horizontal};
use self::run::Run;
use self::step::Cursor;
use self::stretch::{Clock, StretchEnd};
use super::alpha::AlphaTracker;
use super::bounds::Bounds;
use super::observer::Observer;
use super::summary::{PeakTracker, Stats, Summary};
use super::Outcome;
use crate::dynamics::{AnyPhase, Phase, State, System, TrigCache};
use crate::error::{ModelError, SimError};
use crate::excitation::GroundMotion;
use crate::model::Kind;

/// How a run starts.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Initial {
    /// At rest: sticking with u = 0 (flexible, fixed), or at rest on both feet (rigid).
    #[default]
    AtRest,
    /// Free release from rest at rotation θ0 \[rad\], 0 < |θ0| < θ_ov; θ0 > 0 rocks about the
    /// right foot O. Not for the fixed-base kind.
    Free {
        /// θ0 \[rad\].
        theta0: f64,
    },
}

/// The initial state, under the ground's acceleration `ag0` at t = 0 (a free release puts
/// the supporting leg in its static equilibrium under g' there).
fn initial_state<A: crate::dynamics::GroundAccel>(sys: &System, initial: Initial, ag0: A) -> Result<State, SimError> {
    let kind = sys.analysis().kind;
    match initial {
        Initial::AtRest => Ok(State {
            phase: if kind == Kind::Rigid { Phase::Rest } else { Phase::Stick },
            q: [0.0, 0.0],
            qd: [0.0, 0.0],
        }),
        Initial::Free { theta0 } => {
            if kind == Kind::Fixed {
                return Err(ModelError::inconsistent(
                    "kind",
                    "free rocking needs kind = \"flexible\" or \"rigid\"; the fixed-base pier cannot rock".into(),
                )
                .into());
            }
            if !(theta0.is_finite() && theta0 != 0.0 && theta0.abs() < sys.overturn_angle()) {
                return Err(ModelError::out_of_range(
                    "theta0",
                    theta0,
                    "a rotation with 0 < |theta0| < the overturning angle [rad]",
                )
                .into());
            }
            Ok(sys.released(theta0, ag0))
        }
    }
}

/// Runs `sys` under `ground` from `initial` for `duration` \[s\] of simulated time (finite,
/// ≥ 0), pushing the history to `observer`. Ends early when the structure overturns, or
/// when it has come to rest with the ground at rest for good. A motion with a vertical
/// component ([`GroundMotion::vertical`], [`crate::excitation::WithVertical`]) takes the
/// effective gravity g' = g + a_v in every phase (docs/model.md#vertical).
pub fn simulate<G, O>(
    sys: &System,
    ground: &G,
    initial: Initial,
    duration: f64,
    observer: &mut O,
) -> Result<Summary, SimError>
where
    G: GroundMotion + ?Sized,
    O: Observer + ?Sized,
{
    match ground.vertical() {
        None => run_excitation(sys, &Horizontal(ground), initial, duration, observer),
        Some(vertical) => {
            // Both components by dynamic dispatch: one loop for every pair of motions, so that
            // the horizontal motion's own loop above is compiled as if the other did not exist.
            let horizontal = ground::Dyn(ground);
            let both = Both {
                horizontal: &horizontal as &dyn GroundMotion,
                vertical,
            };
            run_excitation(sys, &both, initial, duration, observer)
        }
    }
}

/// The run of [`simulate`] under either excitation.
fn run_excitation<E, O>(
    sys: &System,
    ground: &E,
    initial: Initial,
    duration: f64,
    observer: &mut O,
) -> Result<Summary, SimError>
where
    E: Excitation + ?Sized,
    O: Observer + ?Sized,
{
    use crate::dynamics::GroundAccel;
    if !(duration.is_finite() && duration >= 0.0) {
        return Err(ModelError::out_of_range("duration", duration, "a finite number >= 0 [s]").into());
    }
    let dt = sys.analysis().dt;
    let reactions = E::A::VERTICAL || observer.wants_reactions();
    let mut run = Run {
        sys,
        obs: observer,
        peaks: PeakTracker::new(),
        stats: Stats::default(),
        impacts: 0,
        uplifts: 0,
        alpha: AlphaTracker::new(sys.alpha()),
        reactions,
    };
    let trig = TrigCache::default();
    let ag = ground.at(0.0);
    let st = initial_state(sys, initial, ag)?;
    let bounds = Bounds::new(sys, &st, sys.overturn_angle());
    let acc = sys.accel(st.phase, ag, &st.q, &st.qd);
    run.stats.rhs_evaluations += 1;
    run.emit(&AnyPhase, (0.0, ag), &st, &acc, &trig);
    let (st, acc) = run.uplift_at_rest(0.0, ag, st, acc);
    let mut c = Cursor {
        st,
        acc,
        ag,
        t: 0.0,
        fresh: true,
        cached_v0: None,
        rock_time: 0.0,
        rest_since: (st.phase == Phase::Rest).then_some(0.0),
        impulse: 0.0,
        next_jump: ground.next_discontinuity(0.0),
        quiet_from: ground.end_time(),
        checks: 0,
    };
    let mut clock = Clock {
        dt,
        n_steps: (duration / dt - 1e-9).ceil().max(0.0) as u64,
        done: 0,
        done_f: 0.0,
    };
    let mut outcome = run_steps(&mut run, &mut c, (ground, &trig, &bounds), &mut clock)?;
    bounds.check(sys, c.t, &c.st, c.impulse)?;
    // Cut short by more than half a step before the excitation's end, or, without any
    // excitation (free rocking), before the structure came to rest.
    if outcome == Outcome::EndOfExcitation && (c.t + 0.5 * dt < c.quiet_from || c.quiet_from <= 0.0) {
        outcome = Outcome::DurationReached;
    }
    let simulated = c.t;
    let peaks = run.peaks.finish(sys);
    Ok(Summary {
        outcome,
        impacts: run.impacts,
        uplifts: run.uplifts,
        peaks,
        rocking_time_fraction: if simulated > 0.0 { c.rock_time / simulated } else { 0.0 },
        lift_off_first_s: run.peaks.lift_off,
        restitution: sys.restitution(),
        impact_ends_rocking: sys.impact_ends_rocking(),
        simulated_time_s: simulated,
        excitation_end_s: c.quiet_from,
        alpha: run.alpha.finish(peaks.theta_rad),
        stats: run.stats,
    })
}

/// Steps the cursor over the grid to the clock's last step: stretches of clean steps in
/// one phase, and the general step for each step that is not clean. Returns how the run
/// ended, [`Outcome::EndOfExcitation`] when the steps ran out.
fn run_steps<E, O>(
    run: &mut Run<'_, O>,
    c: &mut Cursor<E::A>,
    (ground, trig, bounds): (&E, &TrigCache, &Bounds),
    clock: &mut Clock,
) -> Result<Outcome, SimError>
where
    E: Excitation + ?Sized,
    O: Observer + ?Sized,
{
    let mut memo = E::Memo::default();
    while clock.done < clock.n_steps {
        // Clean steps of one phase, then the step that is not, by the general step.
        let begun = match run.stretch_any(c, (ground, trig, bounds), &mut memo, clock)? {
            StretchEnd::Outcome(o) => return Ok(o),
            StretchEnd::General(begun) => begun,
        };
        if clock.done >= clock.n_steps {
            break;
        }
        let t_end = clock.next_end();
        let (ag_mid, ag_end, first) = match begun {
            Some((ag_mid, ag_end, point, g1)) => (ag_mid, ag_end, Some((point, g1))),
            None => {
                let (ag_mid, ag_end) = c.ground_step(ground, &mut memo, clock);
                (ag_mid, ag_end, None)
            }
        };
        if let Some(o) = run.step(c, ground, trig, (t_end, ag_end, ag_mid), first)? {
            return Ok(o);
        }
        run.stats.steps += 1;
        clock.tick();
        if let Some(o) = run.at_grid(c, (ground, &AnyPhase), trig, bounds)? {
            return Ok(o);
        }
    }
    Ok(Outcome::EndOfExcitation)
}
