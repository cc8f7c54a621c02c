//! The one segmented loop all analyses share (docs/model.md#numerics): integrate the current
//! phase over a grid step with RKN4, detect events by sign change, locate the earliest
//! inside the step, apply the transition at the located time, integrate the rest of the
//! step, go on. The output grid t_n = n·dt is kept. Nothing is allocated per step.

use super::alpha::AlphaTracker;
use super::bounds::Bounds;
use super::observer::{EventRecord, Observer};
use super::summary::{PeakTracker, Stats, Summary};
use super::Outcome;
use crate::dynamics::{EventKind, Phase, Rhs, Side, State, Still, System, TrigCache};
use crate::error::{ModelError, SimError};
use crate::excitation::{GroundMotion, StepMemo};
use crate::integrator::{locate, rkn4_step_stages};
use crate::model::{Kind, Law};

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

/// A point inside a step: the state there, its accelerations q̈ and the ground's ẍg \[m/s²\].
type Point = (State, [f64; 2], f64);

/// Event functions that start within this of 0 just after a transition count as ≤ 0.
const START_TOLERANCE: f64 = 1e-9;
/// Events are located to this in time \[s\].
const TIME_TOLERANCE: f64 = 1e-13;
/// The most events allowed inside one step before the run is declared chattering.
const EVENT_LIMIT: usize = 100_000;

/// The initial state.
fn initial_state(sys: &System, initial: Initial) -> Result<State, SimError> {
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
            Ok(sys.released(theta0))
        }
    }
}

/// The loop's running state.
struct Run<'a, O: ?Sized> {
    sys: &'a System,
    obs: &'a mut O,
    peaks: PeakTracker,
    stats: Stats,
    impacts: u64,
    uplifts: u64,
    alpha: AlphaTracker,
}

impl<O: Observer + ?Sized> Run<'_, O> {
    #[inline(always)]
    fn emit(&mut self, t: f64, ag: f64, st: &State, acc: &[f64; 2], trig: &TrigCache) {
        let s = self.sys.sample_cached(t, ag, st, acc, trig);
        self.peaks.update(&s);
        self.obs.sample(&s);
    }

    /// Applies the event `kind` to `before` at time t; emits the rows and the record;
    /// returns the state after and its accelerations.
    fn transition(&mut self, t: f64, ag: f64, kind: EventKind, before: &State, acc: &[f64; 2]) -> (State, [f64; 2]) {
        let sys = self.sys;
        let sample_before = sys.sample(t, ag, before, acc);
        self.peaks.update(&sample_before);
        self.obs.sample(&sample_before);
        let after = match kind {
            EventKind::UpliftPlus => {
                self.uplifts += 1;
                sys.uplift(before, Side::Plus)
            }
            EventKind::UpliftMinus => {
                self.uplifts += 1;
                sys.uplift(before, Side::Minus)
            }
            EventKind::Impact => {
                self.impacts += 1;
                sys.impact(before)
            }
            EventKind::Overturn => State {
                phase: Phase::Overturned,
                ..*before
            },
            // Coming to rest is decided at the grid by the loop, not located in a step.
            EventKind::Rest => *before,
        };
        let theta_dot = |s: &State| {
            if s.phase.is_rocking() || s.phase == Phase::Overturned {
                s.qd[0]
            } else {
                0.0
            }
        };
        self.obs.event(&EventRecord {
            t,
            kind,
            theta_dot_before: theta_dot(before),
            theta_dot_after: theta_dot(&after),
            outcome: after.phase,
        });
        if after.phase == Phase::Overturned {
            let mut s = sample_before;
            s.phase = Phase::Overturned;
            self.obs.sample(&s);
            return (after, *acc);
        }
        let acc_after = sys.accel(after.phase, ag, &after.q, &after.qd);
        self.stats.rhs_evaluations += 1;
        let s = sys.sample(t, ag, &after, &acc_after);
        self.peaks.update(&s);
        self.obs.sample(&s);
        (after, acc_after)
    }

    /// At rest (rigid) under a ground acceleration beyond a_up: uplift at once.
    fn uplift_at_rest(&mut self, t: f64, ag: f64, st: State, acc: [f64; 2]) -> (State, [f64; 2]) {
        if st.phase == Phase::Rest {
            if let Some(side) = self.sys.immediate_uplift(ag) {
                let kind = if side == Side::Plus {
                    EventKind::UpliftPlus
                } else {
                    EventKind::UpliftMinus
                };
                return self.transition(t, ag, kind, &st, &acc);
            }
        }
        (st, acc)
    }
}

/// What one segment [t, t_end] of a step found.
struct Segment {
    /// Fraction of the segment integrated [-]: 1 without an event.
    tau: f64,
    /// The point reached: the segment's end, or the earliest event.
    point: Point,
    /// The earliest event, if any.
    event: Option<EventKind>,
    /// Without an event: the event functions g at the segment's end, which are the next
    /// segment's start values.
    end_values: Option<[f64; 2]>,
    /// A θ extremum located inside the integrated part: (t \[s\], θ \[rad\]).
    extremum: Option<(f64, f64)>,
}

/// A segment integrated: clean (its end point and event functions there), or with an
/// event or extremum located inside.
enum Stepped {
    Clean(Point, [f64; 2]),
    Events(Segment),
}

/// The start of a segment: (state, q̈, ẍg \[m/s²\], t \[s\]), and its end: (t_end \[s\], ẍg there).
type Span = ((State, [f64; 2], f64, f64), (f64, f64));

/// Integrates the current phase, whose equations are `rhs`, over `span` with one RKN4
/// step. Returns the end point, the event functions g there, and whether the step is clean:
/// no event function crossed zero upward and θ̇ kept its sign. Compiled once for each
/// phase's equations; a step that is not clean goes on in [`segment_events`].
#[inline(always)]
fn segment<R: Rhs, G: GroundMotion + ?Sized>(
    (sys, rhs, ground, trig): (&System, &R, &G, &TrigCache),
    (span, mid): (Span, Option<f64>),
    fresh: bool,
    g0: Option<[f64; 2]>,
    stats: &mut Stats,
) -> (Point, [f64; 2], bool) {
    let ((st, acc, ag, t), (t_end, ag_end)) = span;
    let h = t_end - t;
    // ẍg at the middle: known for a whole grid step (`GroundMotion::accel_step`).
    let ag_mid = match mid {
        Some(a) => a,
        None => ground.accel(t + 0.5 * h),
    };
    // Inlined even where the middle stage is called twice (k2, and k3 with damping): a call
    // would put the stage's state in memory.
    let s = rkn4_step_stages(
        h,
        (&st.q, &st.qd, &acc),
        #[inline(always)]
        |q, qd| rhs.accel(ag_mid, q, qd, trig),
        #[inline(always)]
        |q, qd| rhs.accel(ag_end, q, qd, trig),
        rhs.velocity_free(),
    );
    let ns = State {
        phase: st.phase,
        q: s.q,
        qd: s.qd,
    };
    let end: Point = (ns, rhs.accel(ag_end, &ns.q, &ns.qd, trig), ag_end);
    stats.rhs_evaluations += 4;
    let tol0 = if fresh { START_TOLERANCE } else { 0.0 };
    let g0 = match g0 {
        Some(g) => g,
        None => sys.event_g(&st, ag),
    };
    let g1 = sys.event_g(&ns, ag_end);
    let crossed = (g0[0] <= tol0 && g1[0] > 0.0) || (g0[1] <= tol0 && g1[1] > 0.0);
    // θ extremum: −σθ̇ from ≤ 0 to > 0 while rocking.
    let extremum = match st.phase {
        Phase::Rock(side) => -side.sigma() * st.qd[0] <= 0.0 && -side.sigma() * ns.qd[0] > 0.0,
        _ => false,
    };
    (end, g1, !(crossed || extremum))
}

/// The rest of [`segment`] when an event function or the extremum function changed sign:
/// locates them by re-integrating part-steps from the segment's start.
#[inline(never)]
fn segment_events<R: Rhs, G: GroundMotion + ?Sized>(
    (sys, rhs, ground, trig): (&System, &R, &G, &TrigCache),
    span: Span,
    (fresh, end, g1): (bool, Point, [f64; 2]),
    stats: &mut Stats,
) -> Result<Segment, SimError> {
    let ((st, acc, ag, t), (t_end, _)) = span;
    let tol0 = if fresh { START_TOLERANCE } else { 0.0 };
    let v0 = sys.event_values(&st, ag);
    let v1 = sys.event_values(&end.0, end.2);
    let h = t_end - t;
    // One RKN step of τ·h from the start of the segment: the state, q̈ and ẍg there.
    let partial = |tau: f64| -> Point {
        let hh = tau * h;
        let tt = t + hh;
        let (a_mid, a_end) = (ground.accel(t + 0.5 * hh), ground.accel(tt));
        let s = rkn4_step_stages(
            hh,
            (&st.q, &st.qd, &acc),
            #[inline(always)]
            |q, qd| rhs.accel(a_mid, q, qd, trig),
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
    let mut best: Option<(f64, EventKind, Point)> = None;
    for i in 0..2 {
        let (Some((kind, g0, r0)), Some((_, g1, r1))) = (v0[i], v1[i]) else {
            continue;
        };
        if !(g0 <= tol0 && g1 > 0.0) {
            continue;
        }
        let located = locate(g0.min(0.0), r0 * h, (g1, r1 * h, end), tau_tol, |tau| {
            let p = partial(tau);
            let (_, g, r) = sys.event_values(&p.0, p.2)[i].expect("same phase, same events");
            (g, r * h, p)
        })
        .ok_or(SimError::EventLocation { t, event: kind.name() })?;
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

/// Where the loop is: the state, its accelerations q̈, the ground's ẍg \[m/s²\] and the time
/// \[s\] there, and what the loop carries from step to step.
struct Cursor {
    st: State,
    acc: [f64; 2],
    ag: f64,
    t: f64,
    /// Just after a transition: event functions starting within 1e-9 of 0 count as ≤ 0.
    fresh: bool,
    /// The event functions g at the start of a segment are those at the end of the last one.
    cached_v0: Option<[f64; 2]>,
    rock_time: f64,
    rest_since: Option<f64>,
    /// ∫|ẍg|dt \[m/s\], for the energy bound.
    impulse: f64,
    /// The ground's next discontinuity \[s\].
    next_jump: f64,
    /// The time after which the ground is at rest for good \[s\].
    quiet_from: f64,
    /// Grid steps checked so far.
    checks: u64,
}

impl<O: Observer + ?Sized> Run<'_, O> {
    /// Integrates the grid step to `t_end`, where ẍg = `ag_end`, segment by segment: ends a
    /// segment at each event (and applies it) and at each discontinuity of the ground.
    /// Returns the outcome if the structure overturned.
    #[inline(always)]
    fn step<G: GroundMotion + ?Sized>(
        &mut self,
        c: &mut Cursor,
        ground: &G,
        trig: &TrigCache,
        (t_end, ag_end, ag_mid): (f64, f64, f64),
    ) -> Result<Option<Outcome>, SimError> {
        let sys = self.sys;
        let t_n = c.t;
        let mut events_here = 0usize;
        while c.t < t_end {
            let end = if c.next_jump < t_end {
                (c.next_jump, ground.accel(c.next_jump))
            } else {
                (t_end, ag_end)
            };
            // The segment integrator, compiled for the current phase's equations.
            macro_rules! integrate {
                ($rhs:expr) => {{
                    let ctx = (sys, $rhs, ground, trig);
                    let mid = (c.t == t_n && end.0 == t_end).then_some(ag_mid);
                    let span = ((c.st, c.acc, c.ag, c.t), end);
                    let (point, g1, clean) = segment(ctx, (span, mid), c.fresh, c.cached_v0.take(), &mut self.stats);
                    if clean {
                        Stepped::Clean(point, g1)
                    } else {
                        let span = ((c.st, c.acc, c.ag, c.t), end);
                        Stepped::Events(segment_events(ctx, span, (c.fresh, point, g1), &mut self.stats)?)
                    }
                }};
            }
            let seg = match c.st.phase {
                Phase::Stick => integrate!(&sys.stick_rhs()),
                // One copy for each law and for the rigid and flexible kinds, the law and the
                // axial DOF's presence constants: neither is tested per evaluation.
                Phase::Rock(side) => match (sys.law(), sys.has_axial()) {
                    (Law::Nonlinear, true) => integrate!(&sys.rock_rhs_as(side, Law::Nonlinear)),
                    (Law::Nonlinear, false) => integrate!(&sys.rock_rhs_rigid(side, Law::Nonlinear)),
                    (Law::Linear, true) => integrate!(&sys.rock_rhs_as(side, Law::Linear)),
                    (Law::Linear, false) => integrate!(&sys.rock_rhs_rigid(side, Law::Linear)),
                    (Law::Housner, _) => integrate!(&sys.rock_rhs_as(side, Law::Housner)),
                },
                Phase::Rest | Phase::Overturned => integrate!(&Still),
            };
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
    fn advance<G: GroundMotion + ?Sized>(
        &mut self,
        c: &mut Cursor,
        ground: &G,
        (point, g1): (Point, Option<[f64; 2]>),
        (seg_end, t_end): (f64, f64),
        extremum: Option<(f64, f64)>,
    ) {
        if let Phase::Rock(side) = c.st.phase {
            c.rock_time += seg_end - c.t;
            self.alpha
                .segment(side.sigma(), (c.t, &c.st), (seg_end, &point.0), extremum);
        }
        (c.st, c.acc, c.ag) = point;
        c.cached_v0 = g1;
        c.t = seg_end;
        c.fresh = false;
        if seg_end < t_end {
            self.cross_jump(c, ground);
        }
    }

    /// A segment in which an event or an extremum was located: record the extremum, apply
    /// the event (the `n`-th in this step) at its time. Returns the outcome if it overturned.
    #[inline(always)]
    fn after_events<G: GroundMotion + ?Sized>(
        &mut self,
        c: &mut Cursor,
        ground: &G,
        seg: Segment,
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
            if kind != EventKind::Overturn {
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
    fn cross_jump<G: GroundMotion + ?Sized>(&mut self, c: &mut Cursor, ground: &G) {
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
    fn after_jump<G: GroundMotion + ?Sized>(&mut self, t: f64, st: State, ground: &G) -> (State, [f64; 2], f64, bool) {
        // The next representable time after t ≥ 0 (f64::next_up is newer than the MSRV).
        let ag = ground.accel(f64::from_bits(t.to_bits() + 1));
        let acc = self.sys.accel(st.phase, ag, &st.q, &st.qd);
        self.stats.rhs_evaluations += 1;
        let (after, acc) = self.uplift_at_rest(t, ag, st, acc);
        (after, acc, ag, after.phase != st.phase)
    }

    /// At a grid time: the bounds, the `fall` criterion's energy test once the ground is at
    /// rest for good, the output row, a discontinuity of the ground on the grid, and coming
    /// to rest. Returns the outcome if the run ends here.
    #[inline(always)]
    fn at_grid<G: GroundMotion + ?Sized>(
        &mut self,
        c: &mut Cursor,
        ground: &G,
        trig: &TrigCache,
        bounds: &Bounds,
    ) -> Result<Option<Outcome>, SimError> {
        let sys = self.sys;
        let t = c.t;
        // 0·x is ±0 for a finite x and NaN for ±∞ or NaN: one comparison for all four.
        let (q, qd) = (c.st.q, c.st.qd);
        if 0.0 * q[0] + 0.0 * q[1] + 0.0 * qd[0] + 0.0 * qd[1] != 0.0 {
            return Err(SimError::NonFinite {
                t,
                phase: c.st.phase.name(),
            });
        }
        // A state out of bounds only grows (a blow-up, a missed event that lets |θ| run on):
        // every 8th grid step is enough, and the run's last state is checked too.
        if c.checks & 7 == 0 {
            bounds.check(sys, t, &c.st, c.impulse)?;
        }
        c.checks += 1;
        let quiet = t >= c.quiet_from;
        if quiet && sys.fall && sys.falls_for_good(&c.st, trig) {
            let st = c.st;
            self.transition(t, c.ag, EventKind::Overturn, &st, &c.acc);
            return Ok(Some(Outcome::Overturned { t }));
        }
        self.emit(t, c.ag, &c.st, &c.acc, trig);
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

/// Runs `sys` under `ground` from `initial` for `duration` \[s\] of simulated time (finite,
/// ≥ 0), pushing the history to `observer`. Ends early when the structure overturns, or
/// when it has come to rest with the ground at rest for good.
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
    if !(duration.is_finite() && duration >= 0.0) {
        return Err(ModelError::out_of_range("duration", duration, "a finite number >= 0 [s]").into());
    }
    let dt = sys.analysis().dt;
    let mut run = Run {
        sys,
        obs: observer,
        peaks: PeakTracker::new(),
        stats: Stats::default(),
        impacts: 0,
        uplifts: 0,
        alpha: AlphaTracker::new(sys.alpha()),
    };
    let trig = TrigCache::default();
    let st = initial_state(sys, initial)?;
    let bounds = Bounds::new(sys, &st, sys.overturn_angle());
    let ag = ground.accel(0.0);
    let acc = sys.accel(st.phase, ag, &st.q, &st.qd);
    run.stats.rhs_evaluations += 1;
    run.emit(0.0, ag, &st, &acc, &trig);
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
    let mut outcome = Outcome::EndOfExcitation;
    let mut memo = StepMemo::default();
    let n_steps = (duration / dt - 1e-9).ceil().max(0.0) as u64;
    // The step count as a float, exact below 2⁵³: t_n = n·dt without an integer conversion.
    let mut steps_done = 0.0;
    for _ in 0..n_steps {
        steps_done += 1.0;
        let t_end = steps_done * dt;
        let (ag_mid, ag_end) = ground.accel_step(c.t, t_end - c.t, &mut memo);
        let (a0, a1) = (c.ag.abs(), ag_end.abs());
        c.impulse += if a1 > a0 { a1 } else { a0 } * dt;
        if let Some(o) = run.step(&mut c, ground, &trig, (t_end, ag_end, ag_mid))? {
            outcome = o;
            break;
        }
        run.stats.steps += 1;
        if let Some(o) = run.at_grid(&mut c, ground, &trig, &bounds)? {
            outcome = o;
            break;
        }
    }
    bounds.check(sys, c.t, &c.st, c.impulse)?;
    // Cut short by more than half a step before the excitation's end.
    if outcome == Outcome::EndOfExcitation && c.t + 0.5 * dt < c.quiet_from {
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
        support_tension_flag: run.peaks.support_tension,
        restitution: sys.restitution(),
        simulated_time_s: simulated,
        excitation_end_s: c.quiet_from,
        alpha: run.alpha.finish(peaks.theta_rad),
        stats: run.stats,
    })
}
