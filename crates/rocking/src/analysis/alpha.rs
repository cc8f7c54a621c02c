//! Passages of |θ| beyond α, the angle at which the centre of mass is over the pivot: the
//! first time, whether the structure came back below α afterwards, and max |θ|/α. Under
//! the `fall` criterion a structure may pass α during the shaking and be brought back.
//!
//! Passages are found per integrated segment, from the state at its two ends and any θ
//! extremum located inside it; the time of the first is the root of the cubic Hermite
//! interpolant of (θ, θ̇) at the segment's ends, accurate to O(dt⁴).

use crate::dynamics::State;

/// What a run found about α.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AlphaPassage {
    /// The first time |θ| passed α \[s\], if it did.
    pub first_time_s: Option<f64>,
    /// Whether |θ| came back below α after passing it.
    pub came_back: bool,
    /// max |θ| / α \[-\], ≥ 0.
    pub max_theta_over_alpha: f64,
}

/// The running record of passages.
#[derive(Debug, Clone, Copy)]
pub(crate) struct AlphaTracker {
    alpha: f64,
    first: Option<f64>,
    came_back: bool,
}

impl AlphaTracker {
    pub fn new(alpha: f64) -> Self {
        AlphaTracker {
            alpha,
            first: None,
            came_back: false,
        }
    }

    /// A rocking segment from (t0, s0) to (t1, s1) on side σ, with a θ extremum
    /// `extremum` = (t, θ) located inside it, if any.
    #[inline(always)]
    pub fn segment(&mut self, sigma: f64, a: (f64, &State), b: (f64, &State), extremum: Option<(f64, f64)>) {
        let q1 = sigma * b.1.q[0];
        match self.first {
            None => {
                if q1 > self.alpha {
                    self.first = Some(self.crossing(sigma, (a.0, a.1.q[0], a.1.qd[0]), (b.0, b.1.q[0], b.1.qd[0])));
                } else if let Some((te, th)) = extremum.filter(|e| e.1.abs() > self.alpha) {
                    // Out and back inside one segment: the crossing is before the extremum.
                    self.first = Some(self.crossing(sigma, (a.0, a.1.q[0], a.1.qd[0]), (te, th, 0.0)));
                    self.came_back = true;
                }
            }
            Some(_) if !self.came_back && q1 < self.alpha => self.came_back = true,
            Some(_) => {}
        }
    }

    /// The overturn event at time t with the criterion's angle `theta_ov` \[rad\]: a passage
    /// of α if θ_ov ≥ α.
    pub fn overturned(&mut self, t: f64, theta_ov: f64) {
        if self.first.is_none() && theta_ov >= self.alpha {
            self.first = Some(t);
        }
    }

    pub fn finish(&self, max_theta: f64) -> AlphaPassage {
        AlphaPassage {
            first_time_s: self.first,
            came_back: self.came_back,
            max_theta_over_alpha: max_theta / self.alpha,
        }
    }

    /// The time in [t0, t1] at which σθ = α on the cubic Hermite interpolant of
    /// (θ0, θ̇0) at t0 and (θ1, θ̇1) at t1 (bisection; σθ0 ≤ α < σθ1).
    #[cold]
    fn crossing(&self, sigma: f64, a: (f64, f64, f64), b: (f64, f64, f64)) -> f64 {
        let (t0, y0, m0) = (a.0, sigma * a.1, sigma * a.2);
        let (t1, y1, m1) = (b.0, sigma * b.1, sigma * b.2);
        let h = t1 - t0;
        let at = |s: f64| {
            let (s2, s3) = (s * s, s * s * s);
            (2.0 * s3 - 3.0 * s2 + 1.0) * y0
                + (s3 - 2.0 * s2 + s) * h * m0
                + (-2.0 * s3 + 3.0 * s2) * y1
                + (s3 - s2) * h * m1
        };
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if at(mid) > self.alpha {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        t0 + 0.5 * (lo + hi) * h
    }
}
