//! Ground motions: any ground acceleration of time, positive towards +x, in m/s².
//!
//! Free release is an initial condition ([`crate::analysis::Initial`]), not a ground motion.

pub mod harmonic;
pub mod intensity;
pub mod pulse;
pub mod record;
pub mod response_spectrum;
pub mod synthetic;
pub mod vertical;

pub use harmonic::Harmonic;
pub use pulse::{Pulse, PulseShape};
pub use record::Record;
pub use vertical::WithVertical;

/// A ground acceleration history ẍg(t).
pub trait GroundMotion {
    /// Ground acceleration ẍg \[m/s²\] at time `t` \[s\] (t ≥ 0), positive towards +x.
    fn accel(&self, t: f64) -> f64;
    /// The time \[s\] after which the ground is at rest for good (ẍg ≡ 0); 0 for no motion,
    /// `f64::INFINITY` if it never ends.
    fn end_time(&self) -> f64;
    /// The first known discontinuity of ẍg, or of its slope where the motion is otherwise
    /// smooth, strictly after `t` \[s\]: `f64::INFINITY` if there is none. The simulation
    /// loop ends a step there and starts the next from it (the output grid is kept), so
    /// that RKN4 keeps its order across the jump. At a discontinuity `accel` gives the
    /// value before it; the value after is `accel` at the next representable time.
    fn next_discontinuity(&self, _t: f64) -> f64 {
        f64::INFINITY
    }
    /// (ẍg(t_n + h/2), ẍg(t_n+1)) \[m/s²\], h = t_n+1 − t_n: the two new times of the RKN4
    /// grid step `step`, which a motion may evaluate together and from step n − 1, kept in
    /// `memo` (a harmonic rotates its phase). Equal to two calls of `accel` to within the
    /// rounding of the times themselves.
    #[inline(always)]
    fn accel_step(&self, step: GridStep, _memo: &mut StepMemo) -> (f64, f64) {
        let h = step.t_end - step.t;
        (self.accel(step.t + 0.5 * h), self.accel(step.t_end))
    }
    /// The vertical ground acceleration that goes with this horizontal one, a_v \[m/s²\]
    /// positive upward, if any ([`WithVertical`]): a run under a motion that has one takes
    /// g' = g + a_v in every phase (docs/model.md#vertical). None by default.
    fn vertical(&self) -> Option<&dyn GroundMotion> {
        None
    }
}

/// Step n of an output grid t_n = n·dt, for [`GroundMotion::accel_step`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GridStep {
    /// n \[-\], from 0.
    pub n: u64,
    /// dt \[s\], > 0: step n + 1 follows on the same grid when n and dt are the same.
    pub dt: f64,
    /// t_n ≥ 0 \[s\].
    pub t: f64,
    /// t_n+1 > t_n \[s\].
    pub t_end: f64,
}

/// What a motion carries from one grid step to the next in [`GroundMotion::accel_step`]:
/// owned by the simulation loop, opaque to it.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StepMemo {
    /// The grid step expected next: its n \[-\] and dt \[s\].
    pub(crate) n_next: u64,
    pub(crate) dt: f64,
    /// (sin, cos) of the half-step phase angle πf·dt.
    pub(crate) half: (f64, f64),
    /// The angle πf·dt \[rad\] that `half` is of (0 before the first: every dt is > 0).
    pub(crate) half_of: f64,
    /// (sin, cos) of the phase at the expected step's start.
    pub(crate) at: (f64, f64),
    /// Steps left before the phase is evaluated afresh by libm.
    pub(crate) left: u32,
}

/// `end` if `t < end`, else `f64::INFINITY`: the discontinuity of a motion that stops at `end`.
pub(crate) fn stop_after(t: f64, end: f64) -> f64 {
    if t < end {
        end
    } else {
        f64::INFINITY
    }
}

impl<T: GroundMotion + ?Sized> GroundMotion for &T {
    fn accel(&self, t: f64) -> f64 {
        (**self).accel(t)
    }
    fn vertical(&self) -> Option<&dyn GroundMotion> {
        (**self).vertical()
    }
    fn end_time(&self) -> f64 {
        (**self).end_time()
    }
    fn next_discontinuity(&self, t: f64) -> f64 {
        (**self).next_discontinuity(t)
    }
    #[inline(always)]
    fn accel_step(&self, step: GridStep, memo: &mut StepMemo) -> (f64, f64) {
        (**self).accel_step(step, memo)
    }
}

impl<T: GroundMotion + ?Sized> GroundMotion for Box<T> {
    fn accel(&self, t: f64) -> f64 {
        (**self).accel(t)
    }
    fn vertical(&self) -> Option<&dyn GroundMotion> {
        (**self).vertical()
    }
    fn end_time(&self) -> f64 {
        (**self).end_time()
    }
    fn next_discontinuity(&self, t: f64) -> f64 {
        (**self).next_discontinuity(t)
    }
    #[inline(always)]
    fn accel_step(&self, step: GridStep, memo: &mut StepMemo) -> (f64, f64) {
        (**self).accel_step(step, memo)
    }
}

/// No ground motion (free rocking and free vibration).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Quiet;

impl GroundMotion for Quiet {
    fn accel(&self, _t: f64) -> f64 {
        0.0
    }
    fn end_time(&self) -> f64 {
        0.0
    }
}

/// A ground motion given by a function of time, ẍg = f(t) \[m/s²\] for 0 ≤ t ≤ `end`, 0 after.
#[derive(Debug, Clone, Copy)]
pub struct FnMotion<F> {
    f: F,
    end: f64,
}

impl<F: Fn(f64) -> f64> FnMotion<F> {
    /// `f` gives ẍg \[m/s²\] of t \[s\]; `end` \[s\] ≥ 0, after which the ground is at rest
    /// (`f64::INFINITY` for never).
    pub fn new(f: F, end: f64) -> Self {
        FnMotion { f, end }
    }
}

impl<F: Fn(f64) -> f64> GroundMotion for FnMotion<F> {
    fn accel(&self, t: f64) -> f64 {
        if t <= self.end {
            (self.f)(t)
        } else {
            0.0
        }
    }
    fn end_time(&self) -> f64 {
        self.end
    }
    fn next_discontinuity(&self, t: f64) -> f64 {
        stop_after(t, self.end)
    }
}

/// A mirrored ground motion, −ẍg(t) (a vertical component goes with it unchanged).
#[derive(Debug, Clone, Copy)]
pub struct Mirrored<G>(pub G);

impl<G: GroundMotion> GroundMotion for Mirrored<G> {
    fn accel(&self, t: f64) -> f64 {
        -self.0.accel(t)
    }
    /// The vertical component is not mirrored: only x is reversed.
    fn vertical(&self) -> Option<&dyn GroundMotion> {
        self.0.vertical()
    }
    fn end_time(&self) -> f64 {
        self.0.end_time()
    }
    fn next_discontinuity(&self, t: f64) -> f64 {
        self.0.next_discontinuity(t)
    }
    #[inline(always)]
    fn accel_step(&self, step: GridStep, memo: &mut StepMemo) -> (f64, f64) {
        let (m, e) = self.0.accel_step(step, memo);
        (-m, -e)
    }
}
