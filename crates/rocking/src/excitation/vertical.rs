//! A horizontal ground motion with a vertical one beside it: the pair a run takes when the
//! ground also moves up and down (docs/model.md#vertical).

use super::{GridStep, GroundMotion, StepMemo};

/// The horizontal motion `horizontal` (ẍg, positive towards +x) with the vertical motion
/// `vertical` (a_v \[m/s²\], positive upward). As a [`GroundMotion`] it is the horizontal
/// component, with [`GroundMotion::vertical`] giving the other; the ground is at rest once
/// both are, and the jumps of either end a step.
#[derive(Debug, Clone, Copy)]
pub struct WithVertical<H, V> {
    /// The horizontal component.
    pub horizontal: H,
    /// The vertical component.
    pub vertical: V,
}

impl<H: GroundMotion, V: GroundMotion> WithVertical<H, V> {
    /// The pair.
    pub fn new(horizontal: H, vertical: V) -> Self {
        WithVertical { horizontal, vertical }
    }
}

impl<H: GroundMotion, V: GroundMotion> GroundMotion for WithVertical<H, V> {
    fn accel(&self, t: f64) -> f64 {
        self.horizontal.accel(t)
    }
    /// The later of the two ends \[s\].
    fn end_time(&self) -> f64 {
        self.horizontal.end_time().max(self.vertical.end_time())
    }
    /// The earlier of the two components' next discontinuities \[s\].
    fn next_discontinuity(&self, t: f64) -> f64 {
        self.horizontal
            .next_discontinuity(t)
            .min(self.vertical.next_discontinuity(t))
    }
    #[inline(always)]
    fn accel_step(&self, step: GridStep, memo: &mut StepMemo) -> (f64, f64) {
        self.horizontal.accel_step(step, memo)
    }
    fn vertical(&self) -> Option<&dyn GroundMotion> {
        Some(&self.vertical)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::excitation::{FnMotion, Harmonic, Quiet};

    /// The pair is the horizontal motion with the vertical one beside it: it ends with the
    /// later of the two, jumps where either does, and a vertical motion alone pairs with
    /// [`Quiet`].
    #[test]
    fn the_pair_ends_with_the_later_and_jumps_with_either() {
        let h = FnMotion::new(|t| t, 2.0);
        let v = Harmonic::new(1.0, 1.0, 5.0, 0.0).unwrap();
        let pair = WithVertical::new(h, v);
        assert_eq!(pair.accel(1.5), 1.5);
        assert_eq!(pair.end_time(), 5.0);
        assert_eq!(pair.next_discontinuity(0.0), 2.0);
        assert_eq!(pair.next_discontinuity(2.0), 5.0);
        let v_at = pair.vertical().expect("a vertical component").accel(0.25);
        assert!((v_at - 1.0).abs() < 1e-15, "sin(π/2) = 1: {v_at}");
        let alone = WithVertical::new(Quiet, v);
        assert_eq!((alone.accel(0.25), alone.end_time()), (0.0, 5.0));
        assert!(Quiet.vertical().is_none());
    }
}
