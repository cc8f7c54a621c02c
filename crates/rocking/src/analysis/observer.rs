//! Observers: what a run records. The loop pushes every grid sample, every event (with the
//! samples just before and just after it) and every located θ extremum; an observer keeps
//! what it wants. [`NoHistory`] keeps nothing, so a run that needs only its summary runs in
//! constant memory.

use crate::dynamics::{EventKind, Phase, Sample};

/// An event as it is recorded.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EventRecord {
    /// Time \[s\].
    pub t: f64,
    /// What happened.
    pub kind: EventKind,
    /// θ̇ just before \[rad/s\] (0 when not rocking).
    pub theta_dot_before: f64,
    /// θ̇ just after \[rad/s\] (0 when not rocking).
    pub theta_dot_after: f64,
    /// The phase entered.
    pub outcome: Phase,
    /// The horizontal impulse of the support in the event's map, the jump of the structure's
    /// momentum p_x⁺ − p_x⁻ \[N·s\] (docs/model.md#reactions): at an impact the impulse the
    /// ground delivers (M y_c θ̇⁻(1 − γ) in magnitude for a rigid body); 0 for overturning and
    /// coming to rest. Where the run computes the reactions
    /// ([`Observer::wants_reactions`]); None otherwise.
    pub impulse_h: Option<f64>,
    /// The vertical impulse p_y⁺ − p_y⁻ \[N·s\] (M b |θ̇⁻|(1 + γ), upward, at a rigid impact).
    pub impulse_v: Option<f64>,
}

/// Receives what a run produces.
pub trait Observer {
    /// A history row: every grid time, and just before and just after each event.
    fn sample(&mut self, _sample: &Sample) {}
    /// An event.
    fn event(&mut self, _event: &EventRecord) {}
    /// A located extremum of θ \[rad\] at time t \[s\] (recorded, the step is not split).
    fn extremum(&mut self, _t: f64, _theta: f64) {}
    /// Whether [`Observer::sample`] looks at the rows. An observer that does not (`false`)
    /// lets the run skip building a grid time's row where it provably raises no peak; the
    /// summary is the same to the bit either way.
    fn wants_samples(&self) -> bool {
        true
    }
    /// Whether the run computes the support's reactions for every row (the rows' `reaction`,
    /// the friction peaks and the lift-off by V < 0 in the summary; docs/model.md#reactions).
    /// They cost some 50 instructions a row, so a run computes them only where its observer
    /// asks ([`History`] and [`WithReactions`] do) and always under a vertical motion.
    fn wants_reactions(&self) -> bool {
        false
    }
}

/// An observer `O` that asks for the support's reactions ([`Observer::wants_reactions`]):
/// `WithReactions(NoHistory)` gives a summary with the friction peaks and nothing else.
#[derive(Debug, Clone, Copy, Default)]
pub struct WithReactions<O>(pub O);

impl<O: Observer> Observer for WithReactions<O> {
    fn sample(&mut self, sample: &Sample) {
        self.0.sample(sample);
    }
    fn event(&mut self, event: &EventRecord) {
        self.0.event(event);
    }
    fn extremum(&mut self, t: f64, theta: f64) {
        self.0.extremum(t, theta);
    }
    fn wants_samples(&self) -> bool {
        self.0.wants_samples()
    }
    fn wants_reactions(&self) -> bool {
        true
    }
}

/// Keeps nothing.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoHistory;

impl Observer for NoHistory {
    fn wants_samples(&self) -> bool {
        false
    }
}

/// Keeps everything in memory.
#[derive(Debug, Clone, Default)]
pub struct History {
    /// History rows in time order.
    pub samples: Vec<Sample>,
    /// Events in time order.
    pub events: Vec<EventRecord>,
    /// θ extrema (t \[s\], θ \[rad\]) in time order.
    pub extrema: Vec<(f64, f64)>,
}

impl Observer for History {
    fn sample(&mut self, sample: &Sample) {
        self.samples.push(*sample);
    }
    fn event(&mut self, event: &EventRecord) {
        self.events.push(*event);
    }
    fn extremum(&mut self, t: f64, theta: f64) {
        self.extrema.push((t, theta));
    }
    fn wants_reactions(&self) -> bool {
        true
    }
}

/// An optional observer: `None` keeps nothing.
impl<O: Observer> Observer for Option<O> {
    fn sample(&mut self, sample: &Sample) {
        if let Some(o) = self {
            o.sample(sample);
        }
    }
    fn event(&mut self, event: &EventRecord) {
        if let Some(o) = self {
            o.event(event);
        }
    }
    fn extremum(&mut self, t: f64, theta: f64) {
        if let Some(o) = self {
            o.extremum(t, theta);
        }
    }
    fn wants_samples(&self) -> bool {
        self.as_ref().is_some_and(O::wants_samples)
    }
    fn wants_reactions(&self) -> bool {
        self.as_ref().is_some_and(O::wants_reactions)
    }
}
