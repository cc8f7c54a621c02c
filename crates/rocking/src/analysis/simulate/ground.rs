//! What the loop asks of the ground: its acceleration as the equations take it (ẍg alone, or
//! ẍg with a_v), at a time and over a grid step, where its jumps are, and when it ends.

use crate::dynamics::{GroundAccel, Hv};
use crate::excitation::{GridStep, GroundMotion, StepMemo};

/// The ground motion of a run, horizontal alone or with a vertical component.
pub(super) trait Excitation {
    /// The acceleration at one instant: `f64` (ẍg) or [`Hv`] (ẍg, a_v).
    type A: GroundAccel;
    /// What the motion carries from one grid step to the next.
    type Memo: Default;
    /// The acceleration at t \[s\].
    fn at(&self, t: f64) -> Self::A;
    /// The accelerations at the middle and the end of a grid step
    /// ([`GroundMotion::accel_step`]).
    fn step(&self, step: GridStep, memo: &mut Self::Memo) -> (Self::A, Self::A);
    /// The time \[s\] after which the ground is at rest for good: the later of the two.
    fn end_time(&self) -> f64;
    /// The next discontinuity strictly after t \[s\]: the earlier of the two.
    fn next_discontinuity(&self, t: f64) -> f64;
    /// The largest |component| of an acceleration \[m/s²\], for the energy bound's ∫|a|dt
    /// (the sum of the two components' magnitudes with a vertical one).
    fn magnitude(a: Self::A) -> f64;
}

/// A horizontal ground motion alone.
pub(super) struct Horizontal<'a, G: ?Sized>(pub(super) &'a G);

impl<G: GroundMotion + ?Sized> Excitation for Horizontal<'_, G> {
    type A = f64;
    type Memo = StepMemo;
    #[inline(always)]
    fn at(&self, t: f64) -> f64 {
        self.0.accel(t)
    }
    #[inline(always)]
    fn step(&self, step: GridStep, memo: &mut StepMemo) -> (f64, f64) {
        self.0.accel_step(step, memo)
    }
    fn end_time(&self) -> f64 {
        self.0.end_time()
    }
    #[inline(always)]
    fn next_discontinuity(&self, t: f64) -> f64 {
        self.0.next_discontinuity(t)
    }
    #[inline(always)]
    fn magnitude(a: f64) -> f64 {
        a.abs()
    }
}

/// A horizontal and a vertical ground motion together.
pub(super) struct Both<'a, G: ?Sized, V: ?Sized> {
    pub(super) horizontal: &'a G,
    pub(super) vertical: &'a V,
}

impl<G: GroundMotion + ?Sized, V: GroundMotion + ?Sized> Excitation for Both<'_, G, V> {
    type A = Hv;
    type Memo = (StepMemo, StepMemo);
    #[inline(always)]
    fn at(&self, t: f64) -> Hv {
        Hv {
            h: self.horizontal.accel(t),
            v: self.vertical.accel(t),
        }
    }
    #[inline(always)]
    fn step(&self, step: GridStep, memo: &mut (StepMemo, StepMemo)) -> (Hv, Hv) {
        let (hm, he) = self.horizontal.accel_step(step, &mut memo.0);
        let (vm, ve) = self.vertical.accel_step(step, &mut memo.1);
        (Hv { h: hm, v: vm }, Hv { h: he, v: ve })
    }
    fn end_time(&self) -> f64 {
        self.horizontal.end_time().max(self.vertical.end_time())
    }
    #[inline(always)]
    fn next_discontinuity(&self, t: f64) -> f64 {
        self.horizontal
            .next_discontinuity(t)
            .min(self.vertical.next_discontinuity(t))
    }
    #[inline(always)]
    fn magnitude(a: Hv) -> f64 {
        a.h.abs() + a.v.abs()
    }
}

/// A ground motion of any type, Sized, to be seen as a `dyn GroundMotion`.
pub(super) struct Dyn<'a, G: ?Sized>(pub(super) &'a G);

impl<G: GroundMotion + ?Sized> GroundMotion for Dyn<'_, G> {
    fn accel(&self, t: f64) -> f64 {
        self.0.accel(t)
    }
    fn end_time(&self) -> f64 {
        self.0.end_time()
    }
    fn next_discontinuity(&self, t: f64) -> f64 {
        self.0.next_discontinuity(t)
    }
    fn accel_step(&self, step: GridStep, memo: &mut StepMemo) -> (f64, f64) {
        self.0.accel_step(step, memo)
    }
    fn vertical(&self) -> Option<&dyn GroundMotion> {
        self.0.vertical()
    }
}
