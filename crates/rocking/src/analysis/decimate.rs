//! Thinning a history: every N-th grid row, and always the rows at an event.
//!
//! The loop pushes, for each event, the sample just before it, the event, and the sample
//! just after it ([`Observer`]). [`EveryNth`] holds back one sample, so that it can tell a
//! row that precedes an event from a grid row; rows next to an event and the last row of
//! the run are always passed on. Grid rows are counted from the first (row 0 is kept).

use super::observer::{EventRecord, Observer};
use crate::dynamics::Sample;

/// Passes every `n`-th grid row, every row next to an event and the last row to `inner`;
/// every event and extremum is passed on. Call [`EveryNth::finish`] at the end of the run
/// to pass the sample it holds back.
#[derive(Debug)]
pub struct EveryNth<O> {
    inner: O,
    n: u64,
    grid_rows: u64,
    /// The sample held back, and whether it is next to an event.
    held: Option<(Sample, bool)>,
    after_event: bool,
}

impl<O: Observer> EveryNth<O> {
    /// Every `n`-th grid row (`n` ≥ 1; 1 keeps every row) to `inner`.
    pub fn new(inner: O, n: u64) -> Self {
        EveryNth {
            inner,
            n: n.max(1),
            grid_rows: 0,
            held: None,
            after_event: false,
        }
    }

    fn release(&mut self, s: Sample, at_event: bool) {
        if at_event {
            self.inner.sample(&s);
            return;
        }
        if self.grid_rows.is_multiple_of(self.n) {
            self.inner.sample(&s);
        }
        self.grid_rows += 1;
    }

    /// Passes the last sample on and returns the inner observer.
    pub fn finish(mut self) -> O {
        if let Some((s, _)) = self.held.take() {
            self.inner.sample(&s);
        }
        self.inner
    }
}

impl<O: Observer> Observer for EveryNth<O> {
    fn sample(&mut self, sample: &Sample) {
        if let Some((s, at_event)) = self.held.take() {
            self.release(s, at_event);
        }
        self.held = Some((*sample, self.after_event));
        self.after_event = false;
    }
    fn event(&mut self, event: &EventRecord) {
        if let Some((_, at_event)) = self.held.as_mut() {
            *at_event = true;
        }
        self.after_event = true;
        self.inner.event(event);
    }
    fn extremum(&mut self, t: f64, theta: f64) {
        self.inner.extremum(t, theta);
    }
    fn wants_samples(&self) -> bool {
        self.inner.wants_samples()
    }
    fn wants_reactions(&self) -> bool {
        self.inner.wants_reactions()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::History;
    use crate::dynamics::{EventKind, Phase};

    fn at(t: f64) -> Sample {
        Sample {
            t,
            ground_accel: 0.0,
            ground_accel_v: 0.0,
            reaction: None,
            phase: Phase::Stick,
            theta: 0.0,
            theta_dot: 0.0,
            u1: 0.0,
            u2: 0.0,
            v: None,
            deck_accel: 0.0,
            axial_force_left: None,
            axial_force_right: None,
            overturning_moment: 0.0,
        }
    }

    #[test]
    fn keeps_every_third_grid_row_the_event_rows_and_the_last() {
        let mut d = EveryNth::new(History::default(), 3);
        // Grid rows at t = 0..=9; an event at 4.5 between its before and after rows.
        for k in 0..10 {
            d.sample(&at(k as f64));
            if k == 4 {
                d.sample(&at(4.5));
                d.event(&EventRecord {
                    t: 4.5,
                    kind: EventKind::Impact,
                    theta_dot_before: 0.0,
                    theta_dot_after: 0.0,
                    outcome: Phase::Stick,
                    impulse_h: Some(0.0),
                    impulse_v: Some(0.0),
                });
                d.sample(&at(4.5));
            }
        }
        let h = d.finish();
        let t: Vec<f64> = h.samples.iter().map(|s| s.t).collect();
        // Grid rows 0, 3, 6, 9 (every third from the first), the two rows at 4.5, and the
        // last row (9, already a third).
        assert_eq!(t, vec![0.0, 3.0, 4.5, 4.5, 6.0, 9.0]);
        assert_eq!(h.events.len(), 1);
    }
}
