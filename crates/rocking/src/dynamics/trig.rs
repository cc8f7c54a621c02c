//! The rotation's sine and cosine for the equations of motion, by angle addition from an
//! anchor evaluated by libm.

use std::cell::Cell;

/// sin and cos of the rotation for the equations, at one libm evaluation per several steps.
///
/// It keeps the last (x, sin x, cos x), since the RKN stages k2 and k3 share their
/// positions and a step's end state is evaluated twice (its accelerations, then its
/// output), and an anchor (x0, sin x0, cos x0) evaluated by libm. An x within
/// [`TrigCache::REACH`] of the anchor is done by angle addition, sin(x0 + δ) =
/// sin x0 cos δ + cos x0 sin δ, with sin δ to δ⁵ and cos δ to δ⁴ (truncation below 3e-23
/// and 9e-20 for |δ| ≤ 2e-3, also small beside a small sin x0): a few ulps, and no growth,
/// since every value comes from an anchor evaluated by libm. Farther, libm is called and
/// gives the new anchor: every 8 steps or so while rocking at 0.1 rad/s with dt = 2.5 ms,
/// at every evaluation above 1 rad/s.
#[derive(Debug)]
pub(crate) struct TrigCache {
    last: Cell<(f64, f64, f64)>,
    anchor: Cell<(f64, f64, f64)>,
}

impl Default for TrigCache {
    fn default() -> Self {
        TrigCache {
            last: Cell::new((f64::NAN, 0.0, 1.0)),
            anchor: Cell::new((f64::NAN, 0.0, 1.0)),
        }
    }
}

impl TrigCache {
    /// The largest |x − x0| done by angle addition \[rad\].
    pub const REACH: f64 = 2e-3;

    /// (sin x, cos x).
    #[inline(always)]
    pub fn sin_cos(&self, x: f64) -> (f64, f64) {
        let (a, s, c) = self.last.get();
        if a == x {
            return (s, c);
        }
        let (s, c) = self.by_anchor(x);
        self.last.set((x, s, c));
        (s, c)
    }

    /// (sin x, cos x) without changing the cache: the last value if it is of x, libm's
    /// otherwise. What the outputs computed after a row use, so that a run's equations do
    /// not depend on which outputs it asks for.
    #[inline(always)]
    pub fn sin_cos_unchanged(&self, x: f64) -> (f64, f64) {
        let (a, s, c) = self.last.get();
        if a == x {
            (s, c)
        } else {
            libm::sincos(x)
        }
    }

    /// (sin x, cos x) by angle addition from the anchor, or from libm as a new anchor.
    #[inline(always)]
    fn by_anchor(&self, x: f64) -> (f64, f64) {
        let (x0, s0, c0) = self.anchor.get();
        let d = x - x0;
        let (s, c) = if d.abs() <= Self::REACH {
            // sin δ to δ⁵ and cos δ to δ⁴: truncation below 3e-23 and 9e-20 for |δ| ≤ 2e-3.
            let d2 = d * d;
            let sd = d + d * d2 * (-1.0 / 6.0 + d2 * (1.0 / 120.0));
            let cd = 1.0 + d2 * (-0.5 + d2 * (1.0 / 24.0));
            (s0 * cd + c0 * sd, c0 * cd - s0 * sd)
        } else {
            let (s, c) = libm::sincos(x);
            self.anchor.set((x, s, c));
            (s, c)
        };
        (s, c)
    }
}

#[cfg(test)]
mod trig_tests {
    use super::TrigCache;

    /// Angle addition from a libm anchor agrees with libm to 4e-16 absolute across the
    /// reach, however many values are asked in turn (no growth of the error), and for a
    /// small rotation |x| ≤ 0.01 sin x to 2 ulps of 0.01 and cos x to 2 ulps of 1.
    #[test]
    fn angle_addition_matches_libm() {
        let t = TrigCache::default();
        let mut worst: f64 = 0.0;
        for i in 0..200_000 {
            let x = 0.3 + 0.2 * (i as f64 * 0.001).sin() + 1e-7 * i as f64;
            let (s, c) = t.sin_cos(x);
            let (se, ce) = libm::sincos(x);
            worst = worst.max((s - se).abs()).max((c - ce).abs());
        }
        assert!(worst < 4e-16, "{worst:e}");
        let t = TrigCache::default();
        let mut worst: f64 = 0.0;
        for i in 1..200_000 {
            let x = 0.01 * (i as f64 * 1e-4).sin();
            let (s, c) = t.sin_cos(x);
            let (se, ce) = libm::sincos(x);
            worst = worst.max((s - se).abs()).max((c - ce).abs() * 0.01);
        }
        assert!(worst <= 2.0 * f64::EPSILON * 0.01, "{worst:e}");
    }
}
