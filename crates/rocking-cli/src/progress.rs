//! A progress bar on stderr for long runs: an observer wrapped around the run's own, so that
//! a run without a bar pays nothing for it.

use indicatif::{ProgressBar, ProgressStyle};
use rocking::analysis::{EventRecord, Observer};
use rocking::dynamics::Sample;

/// Steps a second of a release build with its history written, about (benchmarks/README.md).
const STEPS_PER_SECOND: f64 = 2e6;
/// Runs expected to take longer than this get a bar \[s\].
const SHOW_AFTER_S: f64 = 2.0;

/// A bar over `steps` grid steps of all runs, or `None` when the runs are expected to end
/// within about two seconds. indicatif hides it when stderr is not a terminal.
pub fn bar(steps: f64) -> Option<ProgressBar> {
    if steps / STEPS_PER_SECOND < SHOW_AFTER_S {
        return None;
    }
    let pb = ProgressBar::new(steps as u64);
    pb.set_style(
        ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {percent:>3}% of {len} steps, {eta} left")
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    Some(pb)
}

/// Passes everything to `inner` and advances `bar` by one for each grid step, in batches.
#[derive(Debug)]
pub struct Ticked<O> {
    pub inner: O,
    bar: ProgressBar,
    dt: f64,
    /// Time of the last update \[s\].
    shown: f64,
}

/// How many steps between two updates of the bar.
const BATCH: f64 = 10_000.0;

impl<O> Ticked<O> {
    /// `inner`, advancing `bar` as a run of step `dt` \[s\] goes.
    pub fn new(inner: O, bar: ProgressBar, dt: f64) -> Self {
        Ticked {
            inner,
            bar,
            dt,
            shown: 0.0,
        }
    }
}

impl<O: Observer> Observer for Ticked<O> {
    fn sample(&mut self, s: &Sample) {
        if s.t - self.shown >= BATCH * self.dt {
            self.bar.inc(((s.t - self.shown) / self.dt).round() as u64);
            self.shown = s.t;
        }
        self.inner.sample(s);
    }
    fn event(&mut self, e: &EventRecord) {
        self.inner.event(e);
    }
    fn extremum(&mut self, t: f64, theta: f64) {
        self.inner.extremum(t, theta);
    }
    fn wants_reactions(&self) -> bool {
        self.inner.wants_reactions()
    }
}
