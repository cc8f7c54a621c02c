//! One segment of a grid step: the current phase's equations integrated by one RKN4 step,
//! the event functions compared at its ends, and, where one crossed zero or θ̇ changed sign,
//! the earliest event and any θ extremum located inside by re-integrated part-steps.

use super::ground::Excitation;
use crate::analysis::summary::Stats;
use crate::dynamics::{GroundAccel, Rhs, State, StepEvent, System, TrigCache};
use crate::error::SimError;
use crate::integrator::{locate, rkn4_step_stages};

/// A point inside a step: the state there, its accelerations q̈ and the ground's acceleration
/// \[m/s²\] (ẍg, and a_v with a vertical motion).
pub(super) type Point<A> = (State, [f64; 2], A);

/// Event functions that start within this of 0 just after a transition count as ≤ 0.
const START_TOLERANCE: f64 = 1e-9;
/// The start values of the event functions at or below which they count as ≤ 0: 1e-9 just
/// after a transition (`fresh`), 0 otherwise.
#[inline(always)]
pub(super) fn start_tolerance(fresh: bool) -> f64 {
    if fresh {
        START_TOLERANCE
    } else {
        0.0
    }
}

/// Events are located to this in time \[s\].
const TIME_TOLERANCE: f64 = 1e-13;

/// What one segment [t, t_end] of a step found.
pub(super) struct Segment<A> {
    /// Fraction of the segment integrated [-]: 1 without an event.
    pub(super) tau: f64,
    /// The point reached: the segment's end, or the earliest event.
    pub(super) point: Point<A>,
    /// The earliest event, if any.
    pub(super) event: Option<StepEvent>,
    /// Without an event: the event functions g at the segment's end, which are the next
    /// segment's start values.
    pub(super) end_values: Option<[f64; 2]>,
    /// A θ extremum located inside the integrated part: (t \[s\], θ \[rad\]).
    pub(super) extremum: Option<(f64, f64)>,
}

/// A segment integrated: clean (its end point and event functions there), or with an
/// event or extremum located inside.
pub(super) enum Stepped<A> {
    Clean(Point<A>, [f64; 2]),
    Events(Segment<A>),
}

/// The start of a segment: (state, q̈, the ground's acceleration \[m/s²\], t \[s\]), and its
/// end: (t_end \[s\], the ground's acceleration there).
pub(super) type Span<A> = ((State, [f64; 2], A, f64), (f64, A));

/// The event functions g of the phase whose equations are `rhs` at state `s` under ẍg =
/// `ag` \[m/s²\]: by the phase's side where the equations are a rocking phase's.
#[inline(always)]
pub(super) fn event_g<R: Rhs, A: GroundAccel>(sys: &System, rhs: &R, s: &State, ag: A) -> [f64; 2] {
    match rhs.rocking_sigma() {
        Some(sigma) => sys.rocking_event_g(sigma, s.q[0]),
        None => sys.event_g(s, ag),
    }
}

/// Integrates the current phase, whose equations are `rhs`, over `span` with one RKN4
/// step from where the event functions are `g0` (an event function has crossed zero if it
/// ends above 0 from ≤ `tol0`, [`start_tolerance`]). Returns the end point, the event
/// functions g there, and whether the step is clean: no event function crossed zero upward
/// and θ̇ kept its sign. Compiled once for each phase's equations; a step that is not clean
/// goes on in [`segment_events`]. The caller counts its 4 evaluations of the equations.
#[inline(always)]
pub(super) fn segment<R: Rhs, E: Excitation + ?Sized>(
    (sys, rhs, ground, trig): (&System, &R, &E, &TrigCache),
    (span, mid): (Span<E::A>, Option<E::A>),
    (g0, tol0): ([f64; 2], f64),
) -> (Point<E::A>, [f64; 2], bool) {
    let ((st, acc, _, t), (t_end, ag_end)) = span;
    let h = t_end - t;
    // ẍg at the middle: known for a whole grid step (`GroundMotion::accel_step`).
    let ag_mid = match mid {
        Some(a) => a,
        None => ground.at(t + 0.5 * h),
    };
    // Inlined, also the middle stage's second evaluation (k3, with damping): a call would
    // put the stage's state in memory.
    let s = rkn4_step_stages(
        h,
        (&st.q, &st.qd, &acc),
        (
            #[inline(always)]
            |q, qd| rhs.accel(ag_mid, q, qd, trig),
            #[inline(always)]
            |q, qd, k2| rhs.accel_again(ag_mid, q, qd, k2, trig),
        ),
        #[inline(always)]
        |q, qd| rhs.accel(ag_end, q, qd, trig),
        rhs.velocity_free(),
    );
    let ns = State {
        phase: st.phase,
        q: s.q,
        qd: s.qd,
    };
    let end: Point<E::A> = (ns, rhs.accel(ag_end, &ns.q, &ns.qd, trig), ag_end);
    let g1 = event_g(sys, rhs, &ns, ag_end);
    let crossed = (g0[0] <= tol0 && g1[0] > 0.0) || (g0[1] <= tol0 && g1[1] > 0.0);
    // θ extremum: −σθ̇ from ≤ 0 to > 0 while rocking.
    let extremum = match rhs.rocking_sigma() {
        Some(sigma) => -sigma * st.qd[0] <= 0.0 && -sigma * ns.qd[0] > 0.0,
        None => false,
    };
    (end, g1, !(crossed || extremum))
}

/// The rest of [`segment`] when an event function or the extremum function changed sign:
/// locates them by re-integrating part-steps from the segment's start.
#[inline(never)]
pub(super) fn segment_events<R: Rhs, E: Excitation + ?Sized>(
    (sys, rhs, ground, trig): (&System, &R, &E, &TrigCache),
    span: Span<E::A>,
    (fresh, end, g1): (bool, Point<E::A>, [f64; 2]),
    stats: &mut Stats,
) -> Result<Segment<E::A>, SimError> {
    let ((st, acc, ag, t), (t_end, _)) = span;
    let tol0 = start_tolerance(fresh);
    let v0 = sys.event_values(&st, &acc, ag);
    let v1 = sys.event_values(&end.0, &end.1, end.2);
    let h = t_end - t;
    // One RKN step of τ·h from the start of the segment: the state, q̈ and ẍg there.
    let partial = |tau: f64| -> Point<E::A> {
        let hh = tau * h;
        let tt = t + hh;
        let (a_mid, a_end) = (ground.at(t + 0.5 * hh), ground.at(tt));
        let s = rkn4_step_stages(
            hh,
            (&st.q, &st.qd, &acc),
            (
                #[inline(always)]
                |q, qd| rhs.accel(a_mid, q, qd, trig),
                #[inline(always)]
                |q, qd, k2| rhs.accel_again(a_mid, q, qd, k2, trig),
            ),
            #[inline(always)]
            |q, qd| rhs.accel(a_end, q, qd, trig),
            rhs.velocity_free(),
        );
        let ns = State {
            phase: st.phase,
            q: s.q,
            qd: s.qd,
        };
        (ns, rhs.accel(a_end, &ns.q, &ns.qd, trig), a_end)
    };
    let tau_tol = TIME_TOLERANCE / h;
    let mut best: Option<(f64, StepEvent, Point<E::A>)> = None;
    for i in 0..2 {
        let (Some((kind, g0, r0)), Some((_, g1, r1))) = (v0[i], v1[i]) else {
            continue;
        };
        if !(g0 <= tol0 && g1 > 0.0) {
            continue;
        }
        let located = locate(g0.min(0.0), r0 * h, (g1, r1 * h, end), tau_tol, |tau| {
            let p = partial(tau);
            let (_, g, r) = sys.event_values(&p.0, &p.1, p.2)[i].expect("same phase, same events");
            (g, r * h, p)
        })
        .ok_or(SimError::EventLocation {
            t,
            event: kind.kind().name(),
        })?;
        stats.rhs_evaluations += 4 * located.evaluations as u64;
        stats.events_located += 1;
        if best.as_ref().is_none_or(|b| located.tau < b.0) {
            best = Some((located.tau, kind, located.value));
        }
    }
    let (seg_tau, seg, event) = match best {
        Some((tau, kind, p)) => (tau, p, Some(kind)),
        None => (1.0, end, None),
    };
    let mut extremum = None;
    // θ extremum inside the segment: located and recorded, the step is not split.
    if let (Some((e0, r0)), Some((e1, r1))) = (sys.extremum_value(&st, &acc), sys.extremum_value(&seg.0, &seg.1)) {
        if e0 <= 0.0 && e1 > 0.0 {
            let scale = seg_tau * h;
            let found = locate(e0, r0 * scale, (e1, r1 * scale, seg), tau_tol / seg_tau, |x| {
                let p = partial(x * seg_tau);
                let (e, r) = sys.extremum_value(&p.0, &p.1).unwrap_or((0.0, 0.0));
                (e, r * scale, p)
            });
            if let Some(found) = found {
                stats.rhs_evaluations += 4 * found.evaluations as u64;
                stats.events_located += 1;
                extremum = Some((t + found.tau * scale, found.value.0.q[0]));
            }
        }
    }
    Ok(Segment {
        tau: seg_tau,
        point: seg,
        event,
        end_values: event.is_none().then_some(g1),
        extremum,
    })
}
