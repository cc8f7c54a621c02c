//! Sticking phase, Eq. (2): `Ms ü1 + C1 u̇1 + K1 u1 = −Ls ẍg`, `Ms ü2 + C2 u̇2 + K2 u2 = −Ls a_v`
//! (the vertical load is 0 without a vertical ground motion, docs/model.md#vertical-sticking).
//! With uplift disabled the same equations are the fixed-base (conventional) pier.

use super::GroundAccel;

/// Constants of Eq. (2) (docs/model.md#sticking, docs/model.md#constants).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sticking {
    /// Ms = (W + 2P/3)/g \[kg\].
    pub ms: f64,
    /// Ls = (W + P)/g \[kg\].
    pub ls: f64,
    /// K1 = 2k s² \[N/m\].
    pub k1: f64,
    /// K2 = 2k c² \[N/m\].
    pub k2: f64,
    /// C1 = 2ζ1 Ms ω1 \[N·s/m\].
    pub c1: f64,
    /// C2 = 2ζ2 Ms ω2 \[N·s/m\].
    pub c2: f64,
    /// 1/Ms \[1/kg\].
    pub inv_ms: f64,
}

impl Sticking {
    /// (ü1, ü2) \[m/s²\] for the ground acceleration `ag` (ẍg, and a_v where it has one) \[m/s²\].
    #[inline]
    pub fn accel<A: GroundAccel>(&self, ag: A, q: &[f64; 2], qd: &[f64; 2]) -> [f64; 2] {
        let u2dd = if A::VERTICAL {
            -(self.ls * ag.v() + self.c2 * qd[1] + self.k2 * q[1]) * self.inv_ms
        } else {
            -(self.c2 * qd[1] + self.k2 * q[1]) * self.inv_ms
        };
        [
            -(self.ls * ag.h() + self.c1 * qd[0] + self.k1 * q[0]) * self.inv_ms,
            u2dd,
        ]
    }
}

#[cfg(test)]
mod tests {
    use crate::analysis::convergence::relative_change as rel;
    use crate::dynamics::test_frames::{system, MODEL};
    use crate::prelude::*;
    use crate::samples;
    use std::f64::consts::PI;

    /// Eq. 2: the sticking frame is Ms ü + K u = −Ls ẍg (1, 0) with K = diag(2ks², 2kc²).
    /// The 2×2 stiffness-over-mass matrix is read from the library's accelerations (they are
    /// linear in u, so unit displacements give its columns exactly); its eigenvalues, from the
    /// closed form λ = tr/2 ± √(tr²/4 − det), are ω1² = 2ks²/Ms and ω2² = 2kc²/Ms, i.e.
    /// f1 = 5.53263 Hz and f2 = 55.3263 Hz (docs/model.md, Values of the presets).
    #[test]
    fn eq_2_sticking_frequencies() {
        let sys = system(Kind::Flexible, Law::Nonlinear, samples::paper_model());
        let column = |u: [f64; 2]| sys.accel(Phase::Stick, 0.0, &u, &[0.0, 0.0]).map(|a| -a);
        let (c1, c2) = (column([1.0, 0.0]), column([0.0, 1.0]));
        let (tr, det) = (c1[0] + c2[1], c1[0] * c2[1] - c2[0] * c1[1]);
        let disc = (tr * tr / 4.0 - det).sqrt();
        let (lo, hi) = (tr / 2.0 - disc, tr / 2.0 + disc);
        let f = MODEL;
        let (s, c) = f.s_c();
        let w1_sq = 2.0 * f.k * s * s / f.ms();
        let w2_sq = 2.0 * f.k * c * c / f.ms();
        // The eigenvalue formula loses a few digits to the subtraction for the smaller one.
        assert!(rel(lo, w1_sq) < 1e-12, "ω1² = {lo}, expected {w1_sq}");
        assert!(rel(hi, w2_sq) < 1e-14, "ω2² = {hi}, expected {w2_sq}");
        assert!(rel(lo.sqrt() / (2.0 * PI), 5.53263) < 1e-5);
        assert!(rel(hi.sqrt() / (2.0 * PI), 55.3263) < 1e-5);
        // No coupling between u1 and u2 (K is diagonal).
        assert_eq!((c1[1], c2[0]), (0.0, 0.0));
    }
}
